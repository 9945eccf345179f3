#pragma once
// Output files written all or nothing: each is written to a temporary file
// first and renamed into place only when every one of them could be
// written, so a failed run never leaves a partial output. "-" is standard
// output.

#include <string>
#include <utility>
#include <vector>

#include "frontend/diagnostics.hpp"

namespace tino::driver {

class OutputFiles {
 public:
  explicit OutputFiles(std::string directory) : directory_(std::move(directory)) {}
  // `name` is relative to the directory unless absolute.
  void add(std::string name, std::string text) { files_.emplace_back(std::move(name), std::move(text)); }
  bool commit(DiagnosticEngine& diagnostics);
  // The paths commit() wrote, in the order they were added (not "-").
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string directory_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> written_;
};

}  // namespace tino::driver
