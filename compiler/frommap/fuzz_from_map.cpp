// libFuzzer target: arbitrary bytes as the map of `tinoc --from-map`. A map
// is refused with diagnostics or becomes a KB; a KB that does not compile is
// a bug of --from-map (std::logic_error), which the fuzzer reports as a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "frommap/from_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tino::driver::Compilation compilation;
  (void)tino::frommap::kb_from_map_text({"fuzz.map", "", {}}, std::string(reinterpret_cast<const char*>(data), size),
                                        compilation);
  (void)compilation.diagnostics().render();
  return 0;
}
