#include "frontend/parse.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

#include "frontend/expand_families.hpp"
#include "grammars/kb/kb_grammar.hpp"
#include "grammars/kb/syntax_errors.hpp"

namespace tino {
namespace {

namespace fs = std::filesystem;
namespace x3 = boost::spirit::x3;

// Runs `parse` with an X3 context made of the skipper and the file's ParseState.
template <typename Parse>
void with_parse_context(FileId file, const SourceManager& sources, DiagnosticEngine& diagnostics, Parse parse) {
  std::string_view text = sources.file(file).text();
  grammar::ParseState state{sources, diagnostics, file, text.data(), text.data() + text.size()};
  // Offsets stay relative to the file's first byte; a UTF-8 byte order mark
  // (some editors write one) is skipped.
  state.start = text.starts_with("\xEF\xBB\xBF") ? state.begin + 3 : state.begin;
  grammar::skipper_parser skipper;
  skipper.state = &state;
  const grammar::skipper_parser& const_skipper = skipper;
  auto const skipper_context = x3::make_context<x3::skipper_tag>(const_skipper);
  auto const context = x3::make_context<grammar::parse_state_tag>(state, skipper_context);
  static_assert(std::is_same_v<std::remove_cv_t<decltype(context)>, grammar::context_type>);
  parse(state, context);
  if (state.unterminated_comment != nullptr) {
    diagnostics.error("unterminated comment: `/*` without `*/`",
                      state.loc(state.unterminated_comment, state.unterminated_comment + 2));
  }
}

std::vector<ast::Statement> parse_statements(FileId file, const SourceManager& sources,
                                             DiagnosticEngine& diagnostics) {
  std::vector<ast::Statement> statements;
  // Every statement ends with `;`: one allocation instead of the doublings of a
  // vector of large variants (the AST of an 8 MB KB is tens of MB).
  std::string_view text = sources.file(file).text();
  statements.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), ';')));
  with_parse_context(file, sources, diagnostics, [&](grammar::ParseState& state, const grammar::context_type& context) {
    char const* first = state.start;
    // Statement lists catch their own syntax errors; nothing escapes here.
    grammar::rules::knowledge_base.parse(first, state.end, context, x3::unused, statements);
  });
  return statements;
}

struct FileText {
  std::string text;
  std::string error;  // empty if read
};

// Reads a regular file, or a pipe, FIFO or terminal as `-` would be read
// (`tinoc <(generate-kb)`).
FileText read_file(const fs::path& path) {
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) return {{}, "it is a directory"};
  if (fs::is_socket(status) || fs::is_block_file(status)) return {{}, "it is neither a file nor a pipe"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return {{}, std::strerror(errno)};
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) return {{}, std::strerror(errno)};
  return {std::move(out).str(), {}};
}

// Canonical form of a path used to recognise the same file reached twice.
fs::path identity_of(const fs::path& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path.lexically_normal() : canonical;
}

// Reads a file and, in place of each include, the statements of the
// included file, each file once.
class KbReader {
 public:
  KbReader(SourceManager& sources, DiagnosticEngine& diagnostics, ParseOptions options)
      : sources_(sources), diagnostics_(diagnostics), options_(options) {}

  void read(FileId file, const fs::path& identity, std::vector<ast::Statement>& out) {
    read_.insert(identity);
    chain_.push_back({identity, sources_.file(file).path(), file});
    std::vector<ast::Statement> statements = parse_statements(file, sources_, diagnostics_);
    // Without families, expansion only looks for a `$X` outside any family,
    // which a text without `$` cannot have: a large generated KB is not walked.
    const bool has_family = std::any_of(statements.begin(), statements.end(), [](const ast::Statement& s) {
      return boost::get<ast::x3::forward_ast<ast::Family>>(&s.get()) != nullptr;
    });
    if (has_family || sources_.file(file).text().find('$') != std::string_view::npos) {
      statements = expand_families(std::move(statements), sources_, diagnostics_);
    }
    const bool has_include = std::any_of(statements.begin(), statements.end(), [](const ast::Statement& s) {
      return boost::get<ast::Include>(&s.get()) != nullptr;
    });
    if (out.empty() && !has_include) {
      out = std::move(statements);  // the usual single file: its list is the KB's, not copied
      chain_.pop_back();
      return;
    }
    out.reserve(out.size() + statements.size());
    for (ast::Statement& statement : statements) {
      if (auto* include = boost::get<ast::Include>(&statement.get())) {
        follow(*include, file, out);
      } else {
        out.push_back(std::move(statement));
      }
    }
    chain_.pop_back();
  }

 private:
  void follow(const ast::Include& include, FileId including, std::vector<ast::Statement>& out) {
    if (!options_.follow_includes) {
      diagnostics_.error(fmt::format("`include \"{}\"` is not followed here (includes are disabled)", include.path),
                         include.loc);
      return;
    }
    fs::path written(include.path);
    fs::path target = written.is_absolute() ? written : fs::path(sources_.file(including).path()).parent_path() / written;
    target = target.lexically_normal();
    fs::path identity = identity_of(target);

    auto in_chain = std::find_if(chain_.begin(), chain_.end(), [&](const auto& link) { return link.identity == identity; });
    if (in_chain != chain_.end()) {
      // Each file of the cycle, and the include that leads on to the next.
      Diagnostic& d = diagnostics_.error(fmt::format("`{}` includes itself", in_chain->display), include.loc);
      for (auto link = in_chain; link + 1 != chain_.end(); ++link) {
        d.note(fmt::format("`{}` includes `{}`", link->display, link[1].display),
               sources_.file(link[1].file).included_from());
      }
      d.label = "this include closes the cycle";
      return;
    }
    if (read_.contains(identity)) return;  // already read on another path: once is enough

    FileText file = read_file(target);
    if (!file.error.empty()) {
      diagnostics_.error(fmt::format("cannot open included file `{}`: {}", include.path, file.error), include.loc);
      return;
    }
    FileId id = sources_.add(target.string(), std::move(file.text), include.loc);
    read(id, identity, out);
  }

  struct Link {
    fs::path identity;
    std::string display;
    FileId file = 0;
  };
  SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  ParseOptions options_;
  std::set<fs::path> read_;
  std::vector<Link> chain_;
};

}  // namespace

ast::KnowledgeBase parse_kb_file(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics) {
  if (path == "-") {
    std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    return parse_kb_text("<stdin>", std::move(text), sources, diagnostics);
  }
  FileText file = read_file(path);
  if (!file.error.empty()) {
    diagnostics.error(fmt::format("cannot open `{}`: {}", path, file.error));
    return {};
  }
  return parse_kb_text(path, std::move(file.text), sources, diagnostics);
}

ast::KnowledgeBase parse_kb_text(std::string display_path, std::string text, SourceManager& sources,
                                 DiagnosticEngine& diagnostics) {
  return parse_kb_text(std::move(display_path), std::move(text), sources, diagnostics, ParseOptions{});
}

ast::KnowledgeBase parse_kb_text(std::string display_path, std::string text, SourceManager& sources,
                                 DiagnosticEngine& diagnostics, const ParseOptions& options) {
  fs::path identity = identity_of(display_path);
  FileId file = sources.add(std::move(display_path), std::move(text));
  ast::KnowledgeBase kb;
  KbReader(sources, diagnostics, options).read(file, identity, kb.statements);
  return kb;
}

namespace {

// Parses all of `text` with `rule`; `what` names it in "expected ...".
template <typename Rule, typename Attribute>
std::optional<Attribute> parse_whole_text(const Rule& rule, std::string_view what, std::string origin, std::string text,
                                          SourceManager& sources, DiagnosticEngine& diagnostics) {
  FileId file = sources.add(std::move(origin), std::move(text));
  const std::size_t errors_before = diagnostics.error_count();
  std::optional<Attribute> result;
  with_parse_context(file, sources, diagnostics, [&](grammar::ParseState& state, const grammar::context_type& context) {
    char const* first = state.start;
    Attribute attribute;
    try {
      if (!rule.parse(first, state.end, context, x3::unused, attribute)) {
        grammar::report_expected(state, first, what);
        return;
      }
      x3::skip_over(first, state.end, context);
      if (first != state.end) {
        grammar::report_expected(state, first, fmt::format("!unexpected `{{next}}` after the {}", what.substr(what.find(' ') + 1)));
        return;
      }
      result = std::move(attribute);
    } catch (const x3::expectation_failure<char const*>& failure) {
      grammar::report_expected(state, failure.where(), failure.which());
    }
  });
  if (diagnostics.error_count() != errors_before) result.reset();  // e.g. a number out of range, reported by the grammar
  return result;
}

}  // namespace

std::optional<ast::Conjunction> parse_concept_text(std::string origin, std::string text, SourceManager& sources,
                                                   DiagnosticEngine& diagnostics) {
  return parse_whole_text<decltype(grammar::rules::concept_expression), ast::Conjunction>(
      grammar::rules::concept_expression, "a concept expression", std::move(origin), std::move(text), sources, diagnostics);
}

std::optional<std::vector<ast::Conjunction>> parse_goal_text(std::string origin, std::string text, SourceManager& sources,
                                                             DiagnosticEngine& diagnostics) {
  return parse_whole_text<decltype(grammar::rules::goal_expression), std::vector<ast::Conjunction>>(
      grammar::rules::goal_expression, "a goal", std::move(origin), std::move(text), sources, diagnostics);
}

}  // namespace tino
