// libFuzzer target: arbitrary bytes as a KB file, as a concept expression
// and as a goal, each with its diagnostics rendered (snippets included). Includes are parsed but not followed, so that the fuzzer
// cannot read the file system through `include "..."`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "frontend/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  {
    tino::SourceManager sources;
    tino::DiagnosticEngine diagnostics(sources);
    tino::parse_kb_text("/nonexistent-tino-fuzz-dir/fuzz.kb", text, sources, diagnostics, {.follow_includes = false});
    (void)diagnostics.render();
  }
  {
    tino::SourceManager sources;
    tino::DiagnosticEngine diagnostics(sources);
    tino::parse_concept_text("<command line>", text, sources, diagnostics);
    (void)diagnostics.render();
  }
  {
    tino::SourceManager sources;
    tino::DiagnosticEngine diagnostics(sources);
    tino::parse_goal_text("<command line>", text, sources, diagnostics);
    (void)diagnostics.render();
  }
  return 0;
}
