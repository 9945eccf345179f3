#include "grammars/kb/syntax_errors.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <optional>
#include <string>
#include <vector>

#include "frontend/snippet.hpp"

namespace tino::grammar {
namespace {

bool is_ident_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Skips white space and comments, as the grammar's skipper does.
char const* skip_blank(char const* p, char const* end) {
  while (p < end) {
    if (is_blank(*p)) {
      ++p;
    } else if (*p == '/' && p + 1 < end && p[1] == '/') {
      while (p < end && *p != '\n') ++p;
    } else if (*p == '/' && p + 1 < end && p[1] == '*') {
      std::string_view rest(p + 2, static_cast<std::size_t>(end - p - 2));
      std::size_t close = rest.find("*/");
      p = close == std::string_view::npos ? end : p + 2 + close + 2;
    } else {
      break;
    }
  }
  return p;
}

struct CodePoint {
  char32_t value = 0;
  std::size_t length = 1;
  bool valid = false;
};

CodePoint decode_utf8(char const* p, char const* end) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(p[i]); };
  unsigned char const lead = byte(0);
  if (lead < 0x80) return {lead, 1, true};
  std::size_t length = 0;
  char32_t value = 0;
  char32_t minimum = 0;
  if ((lead & 0xE0U) == 0xC0U) {
    length = 2, value = lead & 0x1FU, minimum = 0x80;
  } else if ((lead & 0xF0U) == 0xE0U) {
    length = 3, value = lead & 0x0FU, minimum = 0x800;
  } else if ((lead & 0xF8U) == 0xF0U) {
    length = 4, value = lead & 0x07U, minimum = 0x10000;
  } else {
    return {};
  }
  if (static_cast<std::size_t>(end - p) < length) return {};
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(i) & 0xC0U) != 0x80U) return {};
    value = (value << 6U) | (byte(i) & 0x3FU);
  }
  if (value < minimum || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {};
  return {value, length, true};
}

// Operator spellings that are not words, longest first among those sharing
// a prefix, so that a caret or a quote shows the whole operator.
constexpr std::array<std::string_view, 21> operator_spellings = {
    "|->", "->", "<=", "==", "≤", "⊑", "≐", "⊓", "⊔", "↦", "⊤", "∀", "∃ₖ", "∃_K", "∃", "notₖ", "⁺", "⁻", "${", "&", "|"};

bool is_operator_code_point(char32_t c) {
  switch (c) {
    case U'≤': case U'⊑': case U'≐': case U'⊓': case U'⊔': case U'↦': case U'⊤': case U'∀': case U'∃':
    case U'⁺': case U'⁻':
      return true;
    default:
      return false;
  }
}

// Could a token of the language start here? If not, the byte is reported
// as an unexpected character rather than as a missing construct.
bool is_token_start(char const* p, char const* end) {
  unsigned char const c = static_cast<unsigned char>(*p);
  if (c < 0x80) return is_ident_char(*p) || std::string_view("$;,.:(){}=<&|+-/\"").find(*p) != std::string_view::npos;
  CodePoint cp = decode_utf8(p, end);
  return cp.valid && is_operator_code_point(cp.value);
}

// The token that starts at p: an operator, a name (with `$` references), or
// one code point (one byte if it is not valid UTF-8).
std::string_view token_at(char const* p, char const* end) {
  if (p >= end) return {};
  std::string_view rest(p, static_cast<std::size_t>(end - p));
  for (std::string_view op : operator_spellings) {
    if (rest.starts_with(op) && op != "${") return op;
  }
  std::size_t n = 0;
  while (n < rest.size() && (is_ident_char(rest[n]) || rest[n] == '$')) ++n;
  if (n > 0) return rest.substr(0, n);
  CodePoint cp = decode_utf8(p, end);
  return rest.substr(0, cp.valid ? cp.length : 1);
}

// The token that ends at `end_of_token`.
std::string_view token_before(char const* begin, char const* end_of_token) {
  if (end_of_token <= begin) return {};
  std::string_view before(begin, static_cast<std::size_t>(end_of_token - begin));
  for (std::string_view op : operator_spellings) {
    if (before.ends_with(op)) return op;
  }
  std::size_t n = 0;
  while (n < before.size() && (is_ident_char(before[before.size() - 1 - n]) || before[before.size() - 1 - n] == '$')) ++n;
  if (n > 0) return before.substr(before.size() - n);
  std::size_t start = before.size() - 1;
  while (start > 0 && (static_cast<unsigned char>(before[start]) & 0xC0U) == 0x80U) --start;
  return before.substr(start);
}

// The first word of the statement that contains `at`: the word after the
// closest `;`, `{` or `}` before it (comments are not looked at).
std::string_view statement_keyword(char const* begin, char const* at) {
  char const* start = at;
  while (start > begin && start[-1] != ';' && start[-1] != '{' && start[-1] != '}') --start;
  start = skip_blank(start, at);
  char const* stop = start;
  while (stop < at && is_ident_char(*stop)) ++stop;
  return {start, static_cast<std::size_t>(stop - start)};
}

void replace_all(std::string& text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// Symbols a user may copy from the thesis or type by habit, with what the
// language writes instead.
std::optional<std::string_view> replacement_for(char32_t c) {
  switch (c) {
    case U'→': case U'⟼': case U'⇒': case U'⟶': return "`↦` or `->` for a rule";
    case U'∧': case U'⋀': return "`⊓`, `and` or `&` for a conjunction";
    case U'∨': case U'⋁': return "`⊔`, `or` or `|` in a disjunction";
    case U'≼': case U'⪯': case U'⊆': case U'≦': case U'⊂': case U'⊏': return "`≤`, `⊑` or `<=` for a specialization";
    case U'≡': case U'≝': case U'≜': case U'≔': return "`≐` or `==` for a definition";
    case U'¬': return "the concept that stands for not-S (`sensing R senses S / NotS`) or `notₖ S`";
    case U'“': case U'”': case U'„': return "straight double quotes `\"` around a file name";
    case U'−': case U'–': return "`-` (ASCII hyphen-minus) for a negative outcome";
    case U'\u00A0': return "a plain space";
    default: return std::nullopt;
  }
}

// "unexpected character `é` (U+00E9)", or the same for a control character
// or a byte that is not UTF-8; with the byte length of what it describes
// and, for a symbol of another notation, what to write instead.
struct Unexpected {
  std::string message;
  std::size_t length = 1;
  std::optional<std::string_view> replacement;
};

Unexpected describe_unexpected(char const* p, char const* end) {
  CodePoint cp = decode_utf8(p, end);
  if (!cp.valid) {
    return {fmt::format("unexpected byte 0x{:02x} (the text is not valid UTF-8)", static_cast<unsigned char>(*p)), 1, {}};
  }
  auto code = static_cast<unsigned>(cp.value);
  if (cp.value < 0x20 || cp.value == 0x7F || (cp.value >= 0x80 && cp.value < 0xA0)) {
    return {fmt::format("unexpected control character U+{:04X}", code), cp.length, {}};
  }
  std::string_view text(p, cp.length);
  if (cp.value < 0x80) return {fmt::format("unexpected character `{}`", text), 1, {}};
  return {fmt::format("unexpected character `{}` (U+{:04X})", text, code), cp.length, replacement_for(cp.value)};
}

void report_unexpected(ParseState& state, char const* at, std::optional<std::string> expected) {
  Unexpected unexpected = describe_unexpected(at, state.end);
  Diagnostic& d = state.diagnostics.error(std::move(unexpected.message), state.loc(at, at + unexpected.length));
  if (unexpected.replacement) d.help(fmt::format("write {}", *unexpected.replacement));
  if (expected) d.note("expected " + *expected);
}

}  // namespace

bool is_reserved_word(std::string_view word) {
  static constexpr std::array<std::string_view, 24> reserved = {
      "concept", "disjoint", "role", "individual", "moving", "sensing", "sense", "persist",
      "init", "goal", "include", "for", "and", "or", "all", "forall",
      "exists", "top", "THING", "kappa", "notknown", "not_K", "exists_K", "E_K"};
  return std::find(reserved.begin(), reserved.end(), word) != reserved.end();
}

void report_expected(ParseState& state, char const* where, std::string_view which) {
  ++state.syntax_errors;
  state.last_error_where = where;

  std::string expected(which);
  bool const whole_message = !expected.empty() && expected.front() == '!';
  if (whole_message) expected.erase(0, 1);

  char const* previous_end = where;
  while (previous_end > state.begin && is_blank(previous_end[-1])) --previous_end;
  std::string_view previous = token_before(state.begin, previous_end);
  char const* next = skip_blank(where, state.end);
  std::string_view next_token = token_at(next, state.end);

  if (previous.empty()) {
    replace_all(expected, " after `{prev}`", "");
  }
  // Quoted KB text is escaped: a control byte must not reach the terminal.
  replace_all(expected, "{prev}", escape_for_terminal(previous));
  replace_all(expected, "{next}", escape_for_terminal(next_token));

  if (next < state.end && !is_token_start(next, state.end)) {
    report_unexpected(state, next, expected);
    return;
  }
  if (whole_message) {
    state.diagnostics.error(expected, state.loc(next, next + next_token.size()));
    return;
  }
  std::string message = "expected " + expected;
  if (expected.starts_with("`;`") || expected.starts_with("`\"`")) {
    // Like Clang: a missing `;` (or closing quote) is shown right after the
    // token it should follow, not at the start of the next line.
    Diagnostic& d = state.diagnostics.error(std::move(message), state.loc(previous_end, previous_end));
    if (next_token == "+" || next_token == "-" || next_token == "⁺" || next_token == "⁻") {
      d.help(fmt::format("write a sensing outcome right after the action's name, without a "
                                     "space: `{}{}`",
                                     previous, next_token));
    }
    std::string_view keyword = statement_keyword(state.begin, where);
    if ((keyword == "moving" || keyword == "sensing") &&
        (next_token == "=" || next_token == "cost" || next_token == "prior" || next_token == "timeout")) {
      d.help("the optional parts of an action come in this order: `= Behavior(...)` (with its "
                         "`timeout N s`), `cost N`, `prior P` (sensing only)");
    }
    return;
  }
  if (is_reserved_word(next_token) && (expected.starts_with("a ") || expected.starts_with("an "))) {
    message += fmt::format(", but `{}` is a reserved word", next_token);  // a word: nothing to escape
  }
  Diagnostic& d = state.diagnostics.error(std::move(message), state.loc(next, next + next_token.size()));
  // `Concept A;` or `sensng S ...` reads as a concept expression that lacks
  // its operator: the first word was probably a misspelt keyword.
  if (expected.starts_with("`↦`, `≤` or `≐`")) {
    static const std::vector<std::string> keywords = {"concept", "disjoint", "role", "individual", "moving",
                                                      "sensing", "sense", "persist", "init", "goal",
                                                      "include", "for"};
    if (auto keyword = closest_name(std::string(previous), keywords)) {
      d.help(fmt::format("did you mean the keyword `{}`?", *keyword));
    }
  }
}

void report_no_statement(ParseState& state, char const* at) {
  ++state.syntax_errors;
  state.last_error_where = at;
  if (!is_token_start(at, state.end)) {
    report_unexpected(state, at, "a statement");
    return;
  }
  std::string_view token = token_at(at, state.end);
  state.diagnostics.error(fmt::format("expected a statement, found `{}`", token), state.loc(at, at + token.size()));
}

void report_stray_brace(ParseState& state, char const* at) {
  ++state.syntax_errors;
  state.last_error_where = at;
  state.diagnostics.error("unexpected `}`: no family is open here", state.loc(at, at + 1));
}

char const* recovery_point(char const* from, char const* end) {
  // Open braces since `from`: a family's block, or an inline pair such as
  // FILLS `∃R.{a}` and `${X}` (a `{` right after `.` or `$`), which is
  // skipped like any other token.
  std::vector<bool> open_is_block;
  int blocks = 0;
  char const* p = from;
  while (p < end) {
    char const c = *p;
    if (c == '/' && p + 1 < end && (p[1] == '/' || p[1] == '*')) {
      char const* after = skip_blank(p, end);
      p = after > p ? after : p + 1;
    } else if (c == '"') {
      ++p;
      while (p < end && *p != '"' && *p != '\n') ++p;
      if (p < end && *p == '"') ++p;
    } else if (c == '{') {
      char const* before = p;
      while (before > from && is_blank(before[-1])) --before;
      bool inline_pair = before > from && (before[-1] == '.' || before[-1] == '$');
      open_is_block.push_back(!inline_pair);
      blocks += inline_pair ? 0 : 1;
      ++p;
    } else if (c == '}') {
      if (open_is_block.empty()) return p;  // closes the enclosing family
      bool block = open_is_block.back();
      open_is_block.pop_back();
      ++p;
      if (block && --blocks == 0 && open_is_block.empty()) return p;  // skipped a whole family
    } else if (c == ';' && open_is_block.empty()) {
      return p + 1;
    } else {
      ++p;
    }
  }
  return end;
}

}  // namespace tino::grammar
