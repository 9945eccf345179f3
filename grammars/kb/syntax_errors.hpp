#pragma once
// Turning a parse failure into a diagnostic a user understands, and finding
// where to resume after it. Kept out of the X3 templates so that this logic
// compiles once.

#include <string>
#include <string_view>

#include "grammars/kb/parse_state.hpp"

namespace tino::grammar {

// An expectation point failed at `where` (X3 expectation_failure); `which`
// is the name of the rule that was expected, e.g. "`;` after the statement"
// or "a concept expression after `{prev}`" ({prev} is replaced by the token
// before `where`, {next} by the token after it). A name starting with '!' is
// a whole message rather than "expected ...".
void report_expected(ParseState& state, char const* where, std::string_view which);

// No statement form matched at `at` (the first token of the statement).
void report_no_statement(ParseState& state, char const* at);

// A `}` outside any family.
void report_stray_brace(ParseState& state, char const* at);

// Where to resume after a syntax error at `from`: just after the next `;`,
// or just before a `}` that closes the enclosing family, skipping whole
// `{ ... }` blocks, comments and strings on the way. Always > from unless
// `from` is at a `}` or the end.
char const* recovery_point(char const* from, char const* end);

// True if `word` is a reserved word of the language (statement keywords and
// word operators).
bool is_reserved_word(std::string_view word);

}  // namespace tino::grammar
