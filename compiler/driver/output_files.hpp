#pragma once
// A run's output files, written all or nothing: the driver collects every
// file of the run (plans, activities, FOE views) and commits them once, at
// the end, when every step has succeeded. Each is written to a temporary file
// first and renamed into place only when all of them could be written, so a
// failed run leaves no partial output. "-" is standard output.

#include <string>
#include <utility>
#include <vector>

#include "frontend/diagnostics.hpp"

namespace tino::driver {

class OutputFiles {
 public:
  // `path` is relative to the working directory unless absolute.
  void add(std::string path, std::string text) { files_.emplace_back(std::move(path), std::move(text)); }
  bool empty() const { return files_.empty(); }
  // Writes every file; reports the first that cannot be written
  // (ErrorCategory::output) and then writes none.
  bool commit(DiagnosticEngine& diagnostics);
  // The paths commit() wrote, in the order they were added (not "-").
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> written_;
};

}  // namespace tino::driver
