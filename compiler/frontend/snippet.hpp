#pragma once
// The source excerpt under a diagnostic, as rustc draws it:
//
//      |
//   12 | Coridor1 ↦ ∃ₖ FollowC1ToC5;
//      | ^^^^^^^^ label
//
// The KB's bytes are never echoed raw: control characters, bidirectional
// overrides and bytes that are not UTF-8 are shown escaped (`␛`, `\u{202E}`,
// `\xFF`), a tab as four spaces, and a line wider than the window is cut to a
// window around the span with `...` where text is left out. The span is
// clamped to the line it starts on.

#include <cstdint>
#include <string>
#include <string_view>

#include "frontend/source.hpp"

namespace tino {

// Widest source excerpt drawn, in columns.
inline constexpr std::uint32_t snippet_window_columns = 120;

// `gutter` is the width of the line-number column (at least the digits of
// the span's line).
std::string render_snippet(const SourceFile& file, const SourceLoc& loc, std::string_view label, std::size_t gutter);

// Width of the line-number column a snippet of `loc` needs.
std::size_t snippet_gutter(const SourceFile& file, const SourceLoc& loc);

// `text` with the bytes a terminal would act on escaped the way snippets show
// them, for KB text quoted inside a message.
std::string escape_for_terminal(std::string_view text);

}  // namespace tino
