#pragma once
// Shared helpers for the front-end tests: parse a KB from a string and look
// at its statements and diagnostics.

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <vector>

#include "frontend/ast.hpp"
#include "frontend/ast_printer.hpp"
#include "frontend/parse.hpp"

// Lets doctest show the messages when a comparison fails.
namespace doctest {
template <>
struct StringMaker<std::vector<std::string>> {
  static String convert(const std::vector<std::string>& lines) {
    std::string out = "{";
    for (const std::string& line : lines) out += "\n  \"" + line + "\"";
    return (out + "\n}").c_str();
  }
};
}  // namespace doctest

namespace test {

namespace ast = tino::ast;

struct Parsed {
  tino::SourceManager sources;
  tino::DiagnosticEngine diagnostics{sources};
  ast::KnowledgeBase kb;

  // "line:column: message" of every diagnostic, in report order.
  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const tino::Diagnostic& d : diagnostics.diagnostics()) {
      if (d.loc) {
        tino::LineColumn lc = sources.file(d.loc->file).line_column(d.loc->begin);
        out.push_back(fmt::format("{}:{}: {}", lc.line, lc.column, d.message));
      } else {
        out.push_back(d.message);
      }
    }
    return out;
  }
  std::string source() const { return ast::to_source(kb); }
  // The text a node's location covers.
  std::string text_of(const tino::SourceLoc& loc) const {
    return std::string(sources.file(loc.file).text().substr(loc.begin, loc.end - loc.begin));
  }
};

// A note as the user reads it: "help: did you mean ...?".
inline std::string shown(const tino::DiagnosticNote& note) {
  return fmt::format("{}: {}", note.kind == tino::Severity::help ? "help" : "note", note.message);
}

inline std::unique_ptr<Parsed> parse(std::string text, std::string path = "test.kb") {
  auto parsed = std::make_unique<Parsed>();
  parsed->kb = tino::parse_kb_text(std::move(path), std::move(text), parsed->sources, parsed->diagnostics);
  return parsed;
}

// Parses text that must be free of errors.
inline std::unique_ptr<Parsed> parse_ok(std::string text) {
  auto parsed = parse(std::move(text));
  INFO(parsed->diagnostics.render());
  REQUIRE_FALSE(parsed->diagnostics.has_errors());
  return parsed;
}

template <typename T>
const T& statement_as(const Parsed& parsed, std::size_t index) {
  REQUIRE(index < parsed.kb.statements.size());
  const T* s = boost::get<T>(&parsed.kb.statements[index].get());
  INFO("statement " << index << ": " << ast::to_source(parsed.kb.statements[index]));
  REQUIRE(s != nullptr);
  return *s;
}

template <typename T>
const T* term_as(const ast::Term& term) {
  return boost::get<T>(&term.get());
}

inline const ast::All& all_of(const ast::Term& term) {
  auto* all = boost::get<ast::x3::forward_ast<ast::All>>(&term.get());
  REQUIRE(all != nullptr);
  return all->get();
}

// The name of a concept-name term, as the AST holds it (a view).
inline std::string_view name_view(const ast::Term& term) {
  auto* c = boost::get<ast::ConceptName>(&term.get());
  REQUIRE(c != nullptr);
  return c->name.text;
}

inline std::string name_of(const ast::Term& term) {
  auto* c = boost::get<ast::ConceptName>(&term.get());
  REQUIRE(c != nullptr);
  return std::string(c->name.text);
}

}  // namespace test
