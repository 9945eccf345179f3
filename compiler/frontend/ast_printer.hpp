#pragma once
// Prints an AST back as KB source in the canonical ASCII spelling
// (`<=`, `==`, `and`, `or`, `->`, `top`, `all R.C`, `exists R.{a}`,
// `exists_K R`, `not_K S`, outcomes `R+`/`R-`), one statement per line.
// Parsing the output gives the same AST again (up to locations); tests use it
// to compare ASTs, and `tinoc --emit ast` shows what the parser understood.

#include <string>

#include "frontend/ast.hpp"

namespace tino::ast {

std::string to_source(const KnowledgeBase& kb);
std::string to_source(const Statement& statement);
std::string to_source(const Conjunction& conjunction);
std::string to_source(const RoleRef& role);

}  // namespace tino::ast
