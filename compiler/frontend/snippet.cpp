#include "frontend/snippet.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tino {
namespace {

// One unit of a line as drawn: a code point, or one byte that is not UTF-8.
struct Glyph {
  std::uint32_t offset = 0;  // of its first byte, from the line's start
  std::uint32_t bytes = 1;
  std::string shown;
  std::uint32_t columns = 1;
};

// The code point at `text[i]` and its length; length 0 when the bytes there
// are not well-formed UTF-8 (overlong forms and surrogates included).
std::pair<char32_t, std::uint32_t> decode(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char lead = byte(i);
  if (lead < 0x80) return {lead, 1};
  std::uint32_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || i + length > text.size()) return {0, 0};
  char32_t value = lead & (0xFF >> (length + 1));
  for (std::uint32_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0, 0};
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  const char32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (value < smallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {0, 0};
  return {value, length};
}

bool is_bidi_control(char32_t c) { return (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069) || c == 0x200E || c == 0x200F || c == 0x061C; }

Glyph glyph_at(std::string_view text, std::uint32_t i) {
  auto [value, length] = decode(text, i);
  if (length == 0) return {i, 1, fmt::format("\\x{:02X}", static_cast<unsigned char>(text[i])), 4};
  if (value == '\t') return {i, 1, "    ", 4};
  // C0 controls have a picture each (U+2400 + c); DEL is U+2421.
  if (value < 0x20) {
    std::string picture = "\xE2\x90";
    picture += static_cast<char>(0x80 + value);
    return {i, 1, std::move(picture), 1};
  }
  if (value == 0x7F) return {i, 1, "\u2421", 1};
  if ((value >= 0x80 && value < 0xA0) || is_bidi_control(value) || value == 0xFEFF) {
    std::string shown = fmt::format("\\u{{{:04X}}}", static_cast<std::uint32_t>(value));
    auto columns = static_cast<std::uint32_t>(shown.size());
    return {i, length, std::move(shown), columns};
  }
  return {i, length, std::string(text.substr(i, length)), 1};
}

// Calls f(glyph) for each glyph of `text`, in order, without keeping them: a
// line may be megabytes long.
template <typename F>
void for_each_glyph(std::string_view text, F f) {
  for (std::uint32_t i = 0; i < text.size();) {
    Glyph g = glyph_at(text, i);
    i += g.bytes;
    f(g);
  }
}

}  // namespace

std::string escape_for_terminal(std::string_view text) {
  std::string out;
  for_each_glyph(text, [&](const Glyph& g) { out += g.shown; });
  return out;
}

std::size_t snippet_gutter(const SourceFile& file, const SourceLoc& loc) {
  return fmt::formatted_size("{}", file.line_column(loc.begin).line);
}

std::string render_snippet(const SourceFile& file, const SourceLoc& loc, std::string_view label, std::size_t gutter) {
  const std::uint32_t line = file.line_column(loc.begin).line;
  const LineBounds bounds = file.line_bounds(line);
  std::string_view text = file.text().substr(bounds.begin, bounds.end - bounds.begin);
  // The span, clamped to its first line, as offsets within the line.
  const std::uint32_t begin = std::clamp(loc.begin, bounds.begin, bounds.end) - bounds.begin;
  const std::uint32_t end = std::clamp(loc.end, loc.begin, bounds.end) - bounds.begin;

  std::uint64_t caret_from = 0;   // columns before the span
  std::uint64_t caret_width = 0;  // columns of the span
  std::uint64_t line_width = 0;
  for_each_glyph(text, [&](const Glyph& g) {
    if (g.offset < begin) caret_from += g.columns;
    else if (g.offset < std::max(end, begin + 1)) caret_width += g.columns;
    line_width += g.columns;
  });
  caret_width = std::max<std::uint64_t>(caret_width, 1);  // an empty span, or one at the end of the line

  // The window of columns drawn: all of a short line; on a long one, some
  // context before the span and as much of it as fits.
  std::uint64_t window_from = 0;
  std::uint64_t window_to = line_width;
  if (line_width > snippet_window_columns) {
    constexpr std::uint64_t context = snippet_window_columns / 3;
    window_from = caret_from > context ? caret_from - context : 0;
    window_to = std::min(line_width, window_from + snippet_window_columns);
  }
  std::string shown = window_from > 0 ? "..." : "";
  std::uint64_t column = 0;
  for_each_glyph(text, [&](const Glyph& g) {
    if (column >= window_from && column + g.columns <= window_to) shown += g.shown;
    column += g.columns;
  });
  if (window_to < line_width) shown += "...";
  std::uint64_t caret_column = (window_from > 0 ? 3 : 0) + (caret_from - window_from);
  std::uint64_t caret_end = std::min(caret_from + caret_width, std::max(window_to, caret_from + 1));
  std::string carets(static_cast<std::size_t>(caret_end - caret_from), '^');
  std::string pad(gutter, ' ');
  std::string out = fmt::format("{0} |\n{1:>{2}} | {3}\n{0} | {4}{5}", pad, line, gutter, shown,
                                std::string(static_cast<std::size_t>(caret_column), ' '), carets);
  if (!label.empty()) out += fmt::format(" {}", label);
  out += '\n';
  return out;
}

}  // namespace tino
