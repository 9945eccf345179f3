#include <cstdio>
#include <exception>
#include <fstream>

#include <fmt/format.h>

#include "behaviors/register_behaviors.hpp"

namespace tino::behaviors {

int write_vocabulary_manifest(int argc, char** argv, std::string name, VocabularyRegistration registration) {
  const std::string program = argc > 0 ? argv[0] : "manifest writer";
  if (argc != 2) {
    fmt::print(stderr, "usage: {} OUTPUT.json (writes the manifest of the {} vocabulary)\n", program, name);
    return 2;
  }
  try {
    Vocabulary vocabulary(name);
    registration(vocabulary);
    std::ofstream out(argv[1], std::ios::binary);
    out << vocabulary.manifest();
    out.close();
    if (!out) {
      fmt::print(stderr, "{}: error: cannot write `{}`\n", program, argv[1]);
      return 2;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: the {} vocabulary: {}\n", program, name, e.what());
    return 2;
  }
  return 0;
}

}  // namespace tino::behaviors
