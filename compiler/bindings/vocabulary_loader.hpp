#pragma once
// The vocabulary of one tinoc run: the standard manifest built into tinoc,
// then every `--vocabulary FILE`, in order. A manifest's errors become
// diagnostics located in its file (the file joins the SourceManager).

#include <optional>
#include <string>
#include <vector>

#include "bindings/vocabulary.hpp"
#include "frontend/diagnostics.hpp"

namespace tino::bindings {

std::optional<Vocabulary> load_vocabulary(const std::vector<std::string>& manifest_paths, SourceManager& sources,
                                          DiagnosticEngine& diagnostics);

}  // namespace tino::bindings
