#pragma once
// Files for tests that run programs: a whole file as text, and a scratch
// folder made empty for one test.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace tino::test {

// The file's bytes; empty when it cannot be read (the caller's CHECKs say so).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// `<temp>/<prefix><name>`, removed and made again.
inline std::filesystem::path fresh_directory(const std::string& prefix, const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace tino::test
