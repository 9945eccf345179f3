#include "frontend/source.hpp"

#include <algorithm>

namespace tino {

std::uint32_t count_code_points(std::string_view bytes) {
  return static_cast<std::uint32_t>(std::count_if(bytes.begin(), bytes.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  }));
}

SourceFile::SourceFile(std::string path, std::string text, std::optional<SourceLoc> included_from)
    : path_(std::move(path)), text_(std::move(text)), included_from_(included_from) {
  line_starts_.push_back(0);
  const auto size = static_cast<std::uint32_t>(text_.size());
  for (std::uint32_t i = 0; i < size; ++i) {
    if (text_[i] == '\n' || (text_[i] == '\r' && (i + 1 == size || text_[i + 1] != '\n'))) {
      line_starts_.push_back(i + 1);
    }
  }
}

LineColumn SourceFile::line_column(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  auto line_index = static_cast<std::uint32_t>(std::distance(line_starts_.begin(), next) - 1);
  // An offset on a line's terminator is shown at the end of that line's text.
  LineBounds bounds = line_bounds(line_index + 1);
  offset = std::min(offset, bounds.end);
  return {line_index + 1, count_code_points(std::string_view(text_).substr(bounds.begin, offset - bounds.begin)) + 1};
}

LineBounds SourceFile::line_bounds(std::uint32_t line) const {
  line = std::clamp<std::uint32_t>(line, 1, line_count());
  std::uint32_t begin = line_starts_[line - 1];
  std::uint32_t end = line < line_starts_.size() ? line_starts_[line] : static_cast<std::uint32_t>(text_.size());
  while (end > begin && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) --end;
  return {begin, end};
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  LineBounds bounds = line_bounds(line);
  return std::string_view(text_).substr(bounds.begin, bounds.end - bounds.begin);
}

FileId SourceManager::add(std::string path, std::string text, std::optional<SourceLoc> included_from) {
  files_.emplace_back(std::move(path), std::move(text), included_from);
  return static_cast<FileId>(files_.size() - 1);
}

std::uint32_t SourceManager::add_expansion(Expansion expansion) {
  expansions_.push_back(std::move(expansion));
  return static_cast<std::uint32_t>(expansions_.size() - 1);
}

std::string_view SourceManager::keep_name(std::string name) {
  return made_names_.emplace_back(std::move(name));
}

}  // namespace tino
