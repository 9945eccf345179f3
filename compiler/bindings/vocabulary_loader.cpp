#include "bindings/vocabulary_loader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "bindings/standard_vocabulary.hpp"

namespace tino::bindings {

namespace {

SourceLoc at_offset(FileId file, std::string_view text, std::size_t offset) {
  const auto begin = static_cast<std::uint32_t>(std::min(offset, text.size()));
  // Under a quoted string, the whole string; otherwise one character.
  std::uint32_t end = begin + 1;
  if (begin < text.size() && text[begin] == '"') {
    const auto close = text.find('"', begin + 1);
    if (close != std::string_view::npos) end = static_cast<std::uint32_t>(close + 1);
  }
  return {file, begin, end, 0};
}

// Adds one manifest; false after reporting its error.
bool add_manifest(Vocabulary& vocabulary, FileId file, const SourceManager& sources, DiagnosticEngine& diagnostics) {
  const SourceFile& source = sources.file(file);
  try {
    vocabulary.add(parse_manifest(source.text(), source.path()));
    return true;
  } catch (const VocabularyError& error) {
    std::optional<std::size_t> offset = error.offset();
    if (!offset && !error.behavior().empty()) {
      const auto at = source.text().find(fmt::format("\"{}\"", error.behavior()));
      if (at != std::string_view::npos) offset = at;
    }
    diagnostics.error(fmt::format("bad vocabulary manifest: {}", error.what()),
                      at_offset(file, source.text(), offset.value_or(0)));
    return false;
  }
}

}  // namespace

std::optional<Vocabulary> load_vocabulary(const std::vector<std::string>& manifest_paths, SourceManager& sources,
                                          DiagnosticEngine& diagnostics) {
  Vocabulary vocabulary;
  const FileId standard = sources.add(std::string(standard_vocabulary_path), std::string(standard_vocabulary_json()));
  bool ok = add_manifest(vocabulary, standard, sources, diagnostics);
  for (const std::string& path : manifest_paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      diagnostics.error(fmt::format("cannot open the vocabulary file `{}`: {}", path, std::strerror(errno)));
      ok = false;
      continue;
    }
    std::ostringstream text;
    text << in.rdbuf();
    ok = add_manifest(vocabulary, sources.add(path, text.str()), sources, diagnostics) && ok;
  }
  if (!ok) return std::nullopt;
  return vocabulary;
}

}  // namespace tino::bindings
