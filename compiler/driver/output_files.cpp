#include "driver/output_files.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace tino::driver {

bool OutputFiles::commit(DiagnosticEngine& diagnostics) {
  namespace fs = std::filesystem;
  std::vector<std::pair<fs::path, fs::path>> renames;  // temporary -> target
  std::string to_stdout;
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& [temporary, target] : renames) fs::remove(temporary, ignored);
  };
  for (const auto& [name, text] : files_) {
    if (name == "-") {
      to_stdout += text;
      continue;
    }
    fs::path target(name);
    std::error_code error;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), error);
    fs::path temporary = target;
    temporary += ".tmp";
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (error || !out) {
      diagnostics.error(fmt::format("cannot write `{}`{}", target.string(), error ? ": " + error.message() : ""))
          .with_category(ErrorCategory::output);
      discard();
      return false;
    }
    renames.emplace_back(temporary, target);
  }
  for (const auto& [temporary, target] : renames) {
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error) {
      diagnostics.error(fmt::format("cannot write `{}`: {}", target.string(), error.message()))
          .with_category(ErrorCategory::output);
      discard();
      return false;
    }
    written_.push_back(target.string());
  }
  std::fwrite(to_stdout.data(), 1, to_stdout.size(), stdout);
  return true;
}

}  // namespace tino::driver
