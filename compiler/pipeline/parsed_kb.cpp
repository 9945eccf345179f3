#include "pipeline/parsed_kb.hpp"

#include <algorithm>
#include <iterator>

#include "frontend/parse.hpp"

namespace tino::pipeline {

bool ParsedKb::is_main_file(FileId file) const {
  return std::find(main_files.begin(), main_files.end(), file) != main_files.end();
}

std::optional<ParsedKb> parse(Session& session, const std::vector<std::string>& paths) {
  PhaseTimer timer(session, "parse");
  ParsedKb parsed;
  for (const std::string& path : paths) {
    parsed.main_files.push_back(static_cast<FileId>(session.sources().size()));
    ast::KnowledgeBase part = parse_kb_file(path, session.sources(), session.diagnostics());
    parsed.ast.statements.insert(parsed.ast.statements.end(), std::make_move_iterator(part.statements.begin()),
                                 std::make_move_iterator(part.statements.end()));
  }
  if (session.diagnostics().has_errors()) return std::nullopt;
  return parsed;
}

std::optional<ParsedKb> parse_text(Session& session, std::string display_path, std::string text) {
  PhaseTimer timer(session, "parse");
  ParsedKb parsed;
  parsed.main_files.push_back(static_cast<FileId>(session.sources().size()));
  parsed.ast = parse_kb_text(std::move(display_path), std::move(text), session.sources(), session.diagnostics());
  if (session.diagnostics().has_errors()) return std::nullopt;
  return parsed;
}

}  // namespace tino::pipeline
