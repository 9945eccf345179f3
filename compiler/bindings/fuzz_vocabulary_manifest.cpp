// libFuzzer target: arbitrary bytes as a vocabulary manifest. A manifest is
// accepted or refused with a VocabularyError; the refusal's offset must lie
// inside the text, so that a diagnostic can be located.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bindings/standard_vocabulary.hpp"
#include "bindings/vocabulary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tino::bindings::Vocabulary vocabulary;
    vocabulary.add(tino::bindings::parse_manifest(tino::bindings::standard_vocabulary_json(), "standard"));
    const auto manifest = tino::bindings::parse_manifest(text, "fuzz.json");
    for (const auto& behavior : manifest.behaviors) (void)behavior.signature();
    vocabulary.add(manifest);
  } catch (const tino::bindings::VocabularyError& error) {
    if (error.offset() && *error.offset() > text.size()) std::abort();
  }
  return 0;
}
