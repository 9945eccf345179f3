#pragma once
// Shared by the --from-map tests: tinoc as a user runs it, files in a
// scratch folder.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/run_command.hpp"

namespace tino::test {

inline CommandResult tinoc(const std::string& arguments) {
  return run_command(std::string(TINOC_PATH) + " " + arguments);
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "tino-frommap-test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = scratch(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// What tinoc prints for a plan, from its name to the line before `kind:`.
inline std::string plan_listing(const std::string& output) {
  const auto begin = output.find("COND_PLAN_FOR_");
  const auto end = output.find("kind:", begin);
  return begin == std::string::npos || end == std::string::npos ? "" : output.substr(begin, end - begin);
}

// The 1-based line of `text` that contains `part` (0 if none).
inline int line_containing(const std::string& text, const std::string& part) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (contains(line, part)) return n;
  return 0;
}

}  // namespace tino::test
