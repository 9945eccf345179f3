// The source excerpt of a diagnostic: bounded by its line whatever the span
// and the line terminators, with the KB's bytes escaped before they reach a
// terminal, and windowed on long lines.

#include <doctest/doctest.h>

#include "frontend/snippet.hpp"
#include "parse_helpers.hpp"

using namespace test;

namespace {

std::string snippet_of(std::string text, tino::SourceLoc loc) {
  tino::SourceFile file("t.kb", std::move(text));
  return tino::render_snippet(file, loc, "", tino::snippet_gutter(file, loc));
}

}  // namespace

TEST_CASE("the 13-byte KB with an unterminated comment and a lone CR is diagnosed in a few lines") {
  // It once made the caret width underflow: 4 GiB of `^`.
  auto p = parse("conc/* x\nco\r");
  std::string shown = p->diagnostics.render();
  CHECK(shown.size() < 1000);
  CHECK(shown.find("error: unterminated comment: `/*` without `*/`\n  --> test.kb:1:5\n") != std::string::npos);
  CHECK(shown.find("1 | conc/* x\n  |     ^^\n") != std::string::npos);
}

TEST_CASE("a lone CR ends a line, like LF and CRLF") {
  tino::SourceFile file("t.kb", "a\rbc\r\nd\ne\r");
  CHECK(file.line_count() == 5);
  CHECK(file.line_text(1) == "a");
  CHECK(file.line_text(2) == "bc");
  CHECK(file.line_text(3) == "d");
  CHECK(file.line_text(4) == "e");
  CHECK(file.line_text(5).empty());
  CHECK(file.line_column(3).line == 2);
  CHECK(file.line_column(3).column == 2);
  // An offset on a terminator is the end of its line's text.
  CHECK(file.line_column(4).line == 2);
  CHECK(file.line_column(4).column == 3);
  auto p = parse("concept A;\rconcept B\rconcept C;");
  CHECK(p->messages() == std::vector<std::string>{"2:10: expected `;` after the statement"});
}

TEST_CASE("a span is clamped to the line it starts on, at most one caret past its end") {
  // Past the end of the line, past the end of the text, over several lines.
  CHECK(snippet_of("ab\ncd", {0, 1, 100, 0}) == "  |\n1 | ab\n  |  ^\n");
  CHECK(snippet_of("ab\r", {0, 2, 3, 0}) == "  |\n1 | ab\n  |   ^\n");
  CHECK(snippet_of("ab\r", {0, 3, 3, 0}) == "  |\n2 | \n  | ^\n");
  CHECK(snippet_of("ab", {0, 50, 60, 0}) == "  |\n1 | ab\n  |   ^\n");
  CHECK(snippet_of("", {0, 0, 0, 0}) == "  |\n1 | \n  | ^\n");
  CHECK(snippet_of("ab", {0, 2, 1, 0}) == "  |\n1 | ab\n  |   ^\n");
}

TEST_CASE("control bytes, bidirectional overrides and bytes that are not UTF-8 are escaped") {
  CHECK(snippet_of("A\x1b[31m ≤ B;", {0, 0, 1, 0}) == "  |\n1 | A\xE2\x90\x9B[31m ≤ B;\n  | ^\n");
  CHECK(snippet_of("A \xff B", {0, 2, 3, 0}) == "  |\n1 | A \\xFF B\n  |   ^^^^\n");
  CHECK(snippet_of("x\u202Ey", {0, 4, 5, 0}) == "  |\n1 | x\\u{202E}y\n  |          ^\n");
  CHECK(snippet_of("\tA", {0, 1, 2, 0}) == "  |\n1 |     A\n  |     ^\n");
  CHECK(tino::escape_for_terminal("a\x07" "b\x7f") == "a\xE2\x90\x87" "b\xE2\x90\xA1");
  auto p = parse("A ≤ B\x1b;");
  std::string shown = p->diagnostics.render();
  CHECK(shown.find('\x1b') == std::string::npos);
}

TEST_CASE("a very long line is shown as a window around the span") {
  std::string line = std::string(1'000'000, ' ') + "Nope ≤ ;";
  auto p = parse(line);
  std::string shown = p->diagnostics.render();
  CHECK(shown.size() < 2000);
  CHECK(shown.find("1 | ...") != std::string::npos);
  CHECK(shown.find("Nope ≤ ;") != std::string::npos);
  // The caret is still under the `;`.
  std::size_t text_line = shown.find("1 | ...");
  std::size_t caret_line = shown.find("\n  | ", text_line) + 1;
  std::size_t semicolon = shown.find(';', text_line) - text_line;
  std::size_t caret = shown.find('^', caret_line) - caret_line;
  CHECK(tino::count_code_points(std::string_view(shown).substr(text_line, semicolon)) == caret);
}
