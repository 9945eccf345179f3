#pragma once
// `tinoc --depfile FILE`: a Makefile-syntax dependency file (what Ninja and
// Make read, and CMake's add_custom_command(DEPFILE)) naming the files tinoc
// wrote as targets and every KB file it read, includes too, as their
// prerequisites, so that a build re-runs tinoc when any of them changes.

#include <string>
#include <vector>

#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino::driver {

// The text: `target...: prerequisite...`, one prerequisite per line. Sources
// that are not files (standard input, the command line) are left out.
std::string make_depfile(const std::vector<std::string>& targets, const SourceManager& sources);

// Writes it; a diagnostic and false when it cannot.
bool write_depfile(const std::string& path, const std::vector<std::string>& targets, const SourceManager& sources,
                   DiagnosticEngine& diagnostics);

}  // namespace tino::driver
