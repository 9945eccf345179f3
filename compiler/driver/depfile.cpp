#include "driver/depfile.hpp"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

namespace tino::driver {

namespace {

// Make's quoting, as Ninja's depfile parser undoes it.
std::string escaped(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

std::string make_depfile(const std::vector<std::string>& targets, const SourceManager& sources) {
  std::string text;
  for (const std::string& target : targets) {
    if (!text.empty()) text += ' ';
    text += escaped(target);
  }
  text += ":";
  for (FileId id = 0; id < sources.size(); ++id) {
    const std::string& path = sources.file(id).path();
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) continue;
    text += " \\\n  ";
    text += escaped(path);
  }
  return text + "\n";
}

bool write_depfile(const std::string& path, const std::vector<std::string>& targets, const SourceManager& sources,
                   DiagnosticEngine& diagnostics) {
  std::ofstream out(path, std::ios::binary);
  out << make_depfile(targets, sources);
  out.close();
  if (!out) {
    diagnostics.error(fmt::format("cannot write the depfile `{}`", path));
    return false;
  }
  return true;
}

}  // namespace tino::driver
