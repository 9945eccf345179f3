#pragma once
// The runtime's standard vocabulary manifest, embedded into tinoc at build
// time (embed_vocabulary.cmake) from runtime/behaviors/standard.vocabulary.json:
// tinoc always checks bindings against it, and needs no file to do so.

#include <string_view>

namespace tino::bindings {

// How messages name the embedded manifest.
inline constexpr std::string_view standard_vocabulary_path = "runtime/behaviors/standard.vocabulary.json (built in)";

std::string_view standard_vocabulary_json();

}  // namespace tino::bindings
