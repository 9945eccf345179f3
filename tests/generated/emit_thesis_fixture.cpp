// Writes a generated-like folder (<dir>/<kb>/<kb>_activities.{hpp,cpp},
// <kb>_plans.json) from the thesis's plans built by hand, so that the checks
// over generated/ run on real emitter output before tinoc writes any.
//   tino_emit_thesis_fixture <dir> office|surveillance
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "codegen/emit.hpp"
#include "codegen/thesis_plans.hpp"

namespace {

bool write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out{file, std::ios::binary};
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <output dir> office|surveillance\n", argv[0]);
    return 2;
  }
  const std::string kb = argv[2];
  std::vector<tino::plan::ConditionalPlan> plans;
  if (kb == "office") {
    plans = {tino::testing::room12_from_corridor1(), tino::testing::room13_from_room12(),
             tino::testing::light_room10_off(), tino::testing::pkg_room12()};
  } else if (kb == "surveillance") {
    plans = tino::testing::surveillance_plans();
  } else {
    std::fprintf(stderr, "error: unknown fixture `%s` (office or surveillance)\n", kb.c_str());
    return 2;
  }
  const auto dir = std::filesystem::path{argv[1]} / kb;
  std::filesystem::create_directories(dir);
  const auto files = tino::codegen::emit_cpp_activities(plans);
  if (!write(dir / files.header_name, files.header_text) || !write(dir / files.source_name, files.source_text) ||
      !write(dir / (kb + "_plans.json"), tino::codegen::emit_plan_json(plans))) {
    std::fprintf(stderr, "error: cannot write into %s\n", dir.string().c_str());
    return 1;
  }
  return 0;
}
