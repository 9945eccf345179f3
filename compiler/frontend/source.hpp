#pragma once
// Source text of the KB files a compilation reads, with a line table per file
// so that a byte offset maps to line and column (columns count code points,
// so a caret lands under a Unicode operator such as `⊓`). A line ends at
// `\n`, `\r\n` or a lone `\r` (old Mac files, and the only reading under
// which every offset of a file lies on exactly one line).

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tino {

using FileId = std::uint32_t;

// A half-open byte range [begin, end) inside one file.
struct SourceLoc {
  FileId file = 0;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  // Nonzero when the node was made by expanding a family (`for X in ...`):
  // index into SourceManager::expansions(), so that a diagnostic can say which
  // member of the family it is about.
  std::uint32_t expansion = 0;

  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

struct LineColumn {
  std::uint32_t line = 1;    // 1-based
  std::uint32_t column = 1;  // 1-based, in code points
};

// Byte offsets [begin, end) of one line's text, its terminator excluded.
struct LineBounds {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text, std::optional<SourceLoc> included_from = {});

  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }
  // Where an `include` brought this file in; none for a file named on the
  // command line.
  const std::optional<SourceLoc>& included_from() const { return included_from_; }
  // Offsets past the end of the text are clamped to it.
  LineColumn line_column(std::uint32_t offset) const;
  std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }
  // Bounds of a 1-based line (clamped to the last line).
  LineBounds line_bounds(std::uint32_t line) const;
  // The text of a 1-based line, without its line terminator.
  std::string_view line_text(std::uint32_t line) const;

 private:
  std::string path_;
  std::string text_;
  std::optional<SourceLoc> included_from_;
  std::vector<std::uint32_t> line_starts_;
};

// One expansion of a family: where the `for` is and which values it bound,
// e.g. "X = 12".
struct Expansion {
  SourceLoc family;
  std::string bindings;
};

// Owns every file of a compilation, and the text of names that family
// expansion makes: the AST's names are views into either, valid as long as
// the SourceManager (the parser copies no name). FileIds index into it and
// stay valid, and so do the files' texts (a deque never moves its elements,
// so a short text kept in a string's own buffer does not move either).
class SourceManager {
 public:
  SourceManager() { expansions_.push_back({}); }  // index 0 means "not expanded"

  FileId add(std::string path, std::string text, std::optional<SourceLoc> included_from = {});
  const SourceFile& file(FileId id) const { return files_.at(id); }
  std::size_t size() const { return files_.size(); }

  std::uint32_t add_expansion(Expansion expansion);
  const Expansion& expansion(std::uint32_t index) const { return expansions_.at(index); }

  // Keeps a name that is in no file (`Door$X` expanded to `Door12`) for as
  // long as the sources, and returns a view of it.
  std::string_view keep_name(std::string name);

 private:
  std::deque<SourceFile> files_;
  std::vector<Expansion> expansions_;
  std::deque<std::string> made_names_;
};

// Number of UTF-8 code points in `bytes` (continuation bytes are not counted).
std::uint32_t count_code_points(std::string_view bytes);

}  // namespace tino
