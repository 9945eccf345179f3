#pragma once
// Stage 1 of the pipeline, source -> AST: the KB files read as one KB, in
// order, includes followed and families expanded (frontend/parse.hpp).
//
// The stages, each a type built once from the one before and handed on
// (the way Soufflé's and Fast Downward's are):
//
//   ParsedKb -> ElaboratedKb -> ReasonedKb -> Extension -> plans -> outputs
//   (AST)       (kb::Model)     (TBox, NFs)   (the FOEs)
//
// A stage refers to the stage it was built from, which must outlive it and
// stay where it is (the driver keeps each on its stack; driver::Compilation
// keeps them as members). Every stage reports into one Session.

#include <optional>
#include <string>
#include <vector>

#include "frontend/ast.hpp"
#include "pipeline/session.hpp"

namespace tino::pipeline {

struct ParsedKb {
  ast::KnowledgeBase ast;
  // The files named on the command line, not the ones they include: a KB's
  // own `goal`s are planned, an included KB's are not.
  std::vector<FileId> main_files;

  bool is_main_file(FileId file) const;
};

// Parses the KB files ("-" for standard input) as one KB, in order. Empty
// after a syntax error (the diagnostics say which).
std::optional<ParsedKb> parse(Session& session, const std::vector<std::string>& paths);
// One KB given as text (tests, the KB a robot carries on board).
std::optional<ParsedKb> parse_text(Session& session, std::string display_path, std::string text);

}  // namespace tino::pipeline
