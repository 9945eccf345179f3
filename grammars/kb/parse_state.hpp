#pragma once
// The per-file state the grammar's handlers share through the X3 context:
// which file is being parsed, where its text starts (to turn iterators into
// byte offsets), and where syntax errors go.

#include <cstddef>
#include <string_view>

#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino::grammar {

struct parse_state_tag;

struct ParseState {
  const SourceManager& sources;
  DiagnosticEngine& diagnostics;
  FileId file = 0;
  char const* begin = nullptr;
  char const* end = nullptr;
  char const* start = nullptr;  // where parsing starts (after a byte order mark)

  // Counts syntax errors reported so far; a statement list compares it
  // before and after a statement to know whether a handler reported one.
  std::size_t syntax_errors = 0;
  char const* last_error_where = nullptr;
  char const* unterminated_comment = nullptr;
  int nesting = 0;  // current depth of nested expressions and families

  SourceLoc loc(char const* from, char const* to) const {
    return SourceLoc{file, static_cast<std::uint32_t>(from - begin), static_cast<std::uint32_t>(to - begin), 0};
  }
};

}  // namespace tino::grammar
