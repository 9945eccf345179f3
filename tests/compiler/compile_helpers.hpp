#pragma once
// Runs tinoc's pipeline on KB text for the compiler's tests.

#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "driver/compilation.hpp"

namespace tino::test {

// Parses, elaborates and reasons over `text`; `ok` says whether all three
// passed. The rendered diagnostics are kept for assertions.
struct Compiled {
  std::unique_ptr<driver::Compilation> compilation = std::make_unique<driver::Compilation>();
  bool ok = false;
  std::string diagnostics;

  driver::Compilation& operator*() { return *compilation; }
  driver::Compilation* operator->() { return compilation.get(); }
};

inline Compiled compile(const std::string& text, const std::string& path = "test.kb") {
  Compiled c;
  c.ok = c->parse_text(path, text) && c->elaborate() && c->reason();
  c.diagnostics = c->diagnostics().render();
  return c;
}

inline Compiled compile_file(const std::string& path) {
  Compiled c;
  c.ok = c->parse({std::string(TINO_SOURCE_DIR) + "/" + path}) && c->elaborate() && c->reason();
  c.diagnostics = c->diagnostics().render();
  return c;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace tino::test
