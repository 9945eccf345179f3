#pragma once
// The parser driver: KB text -> ast::KnowledgeBase, with includes followed
// and families expanded. The grammar itself is in grammars/kb (Spirit X3).

#include <optional>
#include <string>

#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino {

// Reads and parses a KB file ("-" = standard input, shown as "<stdin>"), follows its includes
// (paths relative to the including file's folder), and expands families. Every error goes to
// `diagnostics`; the result holds every statement that parsed, in source order (an included
// file's statements at the place of its include), with no ast::Include and no ast::Family left.
ast::KnowledgeBase parse_kb_file(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics);

// The same from text in memory (tests, fuzzing); includes resolve relative to display_path's folder.
ast::KnowledgeBase parse_kb_text(std::string display_path, std::string text, SourceManager& sources,
                                 DiagnosticEngine& diagnostics);

struct ParseOptions {
  // When false, an include is reported as an error instead of read (the
  // fuzzer must not read the file system).
  bool follow_includes = true;
};
ast::KnowledgeBase parse_kb_text(std::string display_path, std::string text, SourceManager& sources,
                                 DiagnosticEngine& diagnostics, const ParseOptions& options);

// One concept expression (a conjunction), e.g. from `tinoc --goal 'Corridor1 ⊓ LightRoom10Off'`;
// origin is shown as the file name ("<command line>").
std::optional<ast::Conjunction> parse_concept_text(std::string origin, std::string text, SourceManager& sources,
                                                   DiagnosticEngine& diagnostics);

// A goal, e.g. from `tinoc --goal 'Lab ⊔ (Store ⊓ OpenDoor5)'`: the
// alternatives of its disjunctive normal form, each a conjunction.
std::optional<std::vector<ast::Conjunction>> parse_goal_text(std::string origin, std::string text, SourceManager& sources,
                                                             DiagnosticEngine& diagnostics);

}  // namespace tino
