// Tino as an installed package, used as a user would: `cmake --install` into
// a temporary prefix, examples/lab configured and built from there with
// find_package(Tino), its manifest written from its own registration code,
// its robot run on tino-sim in every door world its plan names with the
// outcome the plan predicts checked against the simulator's truth, and a KB
// error failing the build with tinoc's diagnostic located in the user's KB.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "geometry/geometry.hpp"
#include "support/files.hpp"
#include "map/map.hpp"
#include "sim/sim_server.hpp"
#include "support/mission_speed.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;
using namespace tino;

namespace {

const fs::path work = fs::path(TINO_BINARY_DIR) / "tests/package/work";
const fs::path prefix = work / "prefix";
const fs::path source = work / "lab";
const fs::path build = work / "build";

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

test::CommandResult cmake(const std::string& arguments) {
  return test::run_command(fmt::format("'{}' {}", TINO_PACKAGE_CMAKE, arguments));
}

// A fresh prefix and a fresh build of the example.
void install_and_build_the_example() {
  fs::remove_all(work);
  fs::create_directories(work);
  fs::copy(TINO_SOURCE_DIR "/examples/lab", source, fs::copy_options::recursive);

  auto r = cmake(fmt::format("--install '{}' --prefix {}", TINO_BINARY_DIR, quoted(prefix)));
  INFO(r.output);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(prefix / "lib/cmake/Tino/TinoConfig.cmake"));
  REQUIRE(fs::exists(prefix / "lib/cmake/Tino/TinoConfigVersion.cmake"));
  REQUIRE(fs::exists(prefix / "share/tino/standard.vocabulary.json"));
  for (const char* program : {"tinoc", "tino-sim", "tino-drive", "tino-robot"}) REQUIRE(fs::exists(prefix / "bin" / program));

  std::string options = fmt::format("-S {} -B {} -G '{}' -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH={} -DCMAKE_CXX_COMPILER='{}'",
                                    quoted(source), quoted(build), TINO_PACKAGE_GENERATOR, quoted(prefix),
                                    TINO_PACKAGE_CXX_COMPILER);
  if (std::string(TINO_PACKAGE_CXX_LAUNCHER).size()) options += fmt::format(" -DCMAKE_CXX_COMPILER_LAUNCHER='{}'", TINO_PACKAGE_CXX_LAUNCHER);
  if (std::string(TINO_PACKAGE_CXX_FLAGS).size())
    options += fmt::format(" '-DCMAKE_CXX_FLAGS={0}' '-DCMAKE_EXE_LINKER_FLAGS={0}'", TINO_PACKAGE_CXX_FLAGS);
  r = cmake(options);
  INFO(r.output);
  REQUIRE(r.code == 0);
  r = cmake(fmt::format("--build {}", quoted(build)));
  INFO(r.output);
  REQUIRE(r.code == 0);
}

std::unique_ptr<sim::SimServer> simulator(const map::Map& map, const std::map<std::string, bool>& doors) {
  sim::Scenario scenario;
  for (const auto& [door, open] : doors) scenario.doors.push_back({door, open});
  sim::ServerOptions server;
  server.port = 0;
  server.speed = test::mission_speed(20);
  server.log = [](std::string_view) {};
  auto s = std::make_unique<sim::SimServer>(
      sim::Simulation(sim::World(map), *pioneer::find_robot_params("pion1m"), scenario, {}), server);
  s->start();
  return s;
}

}  // namespace

// One case, in order, over one prefix and one build (CTest runs each case in
// a process of its own, possibly in parallel).
TEST_CASE("package: examples/lab built against the installed Tino reaches its goal where its plan says, KB errors fail its build") {
  install_and_build_the_example();
  // Its manifest, written from its own registration code.
  REQUIRE(fs::exists(build / "lab-robot"));
  const auto manifest = nlohmann::json::parse(tino::test::read_file(build / "lab.vocabulary.json"));
  CHECK(manifest["tino_vocabulary"] == 1);
  CHECK(manifest["name"] == "lab");
  REQUIRE(manifest["behaviors"].size() == 1);
  CHECK(manifest["behaviors"][0]["name"] == "Dock");
  CHECK(manifest["behaviors"][0]["parameters"][0]["kinds"] == nlohmann::json::array({"room"}));

  const auto list = test::run_command(quoted(build / "lab-robot") + " --list");
  CHECK(list.code == 0);
  CHECK(list.output == "lab:COND_PLAN_FOR_Docked\n");

  // Its robot on tino-sim in every door world of its plan, checked against the simulator's truth.
  const map::Map map = map::load_map(TINO_SOURCE_DIR "/examples/lab/lab.map");
  const auto plans = nlohmann::json::parse(tino::test::read_file(build / "lab_activities.tinoc/lab_plans.json"));
  REQUIRE(plans["plans"].size() == 1);
  const auto& plan = plans["plans"][0];
  REQUIRE(plan["activity"] == "COND_PLAN_FOR_Docked");
  REQUIRE(plan["worlds"].size() == 4);
  for (const auto& world : plan["worlds"]) {
    // The KB senses Open<Door> for each door it may cross.
    std::map<std::string, bool> doors;
    for (const auto& [proposition, open] : world["world"].items()) {
      REQUIRE(proposition.rfind("Open", 0) == 0);
      doors[proposition.substr(4)] = open.get<bool>();
    }
    const bool success = world["outcome"] == "success";
    CAPTURE(world.dump());
    auto sim = simulator(map, doors);
    const auto r = test::run_command(fmt::format("{} -r tcp:127.0.0.1:{} -a COND_PLAN_FOR_Docked --max-time 300",
                                                 quoted(build / "lab-robot"), sim->port()));
    MESSAGE(r.output);
    // The run's picture, named by its world (lab-FrontDoor-open-BackDoor-closed.svg).
    std::string svg_name = "lab";
    for (const auto& [door, open] : doors) svg_name += fmt::format("-{}-{}", door, open ? "open" : "closed");
    sim->with_simulation([&](sim::Simulation& s) {
      std::ofstream(fs::path(TINO_BINARY_DIR) / "tests/package" / (svg_name + ".svg"))
          << sim::render_svg(s.world(), s.recorder(), s.params().radius_mm);
    });
    const auto truth = sim->snapshot().truth.pose;
    const bool in_lab = map.find_room("Lab")->contains({truth.x_mm, truth.y_mm});
    CAPTURE(truth.x_mm);
    CAPTURE(truth.y_mm);
    CAPTURE(truth.th_rad);
    if (success) {
      CHECK(r.code == 0);
      CHECK(r.output.find("start DockAtBench [Dock(Lab)]") != std::string::npos);
      CHECK(in_lab);
      // Dock's own doing: at the bench (the Lab's centre), facing east, within
      // its tolerances (120 mm, 6 degrees) and the odometry's drift.
      CHECK(std::hypot(truth.x_mm - 9000, truth.y_mm - 3000) < 400);
      CHECK(std::abs(std::remainder(truth.th_rad, 2 * std::numbers::pi)) < geometry::deg_to_rad(15));
    } else {
      CHECK(r.code == 1);
      CHECK(r.output.find("COND_PLAN_FOR_Docked failed") != std::string::npos);
      CHECK_FALSE(in_lab);
    }
  }

  // An error in the KB fails the build with tinoc's diagnostic, located in the KB.
  const fs::path kb = source / "lab.kb";
  const std::string good = tino::test::read_file(kb);
  std::ofstream(kb, std::ios::app) << "moving Fly = Soar(Hal);\nHal ↦ ∃ₖ Fly;\n";
  const auto r = cmake(fmt::format("--build {}", quoted(build)));
  std::ofstream(kb, std::ios::trunc) << good;
  CHECK(r.code != 0);
  MESSAGE(r.output);
  CHECK(r.output.find(kb.string() + ":") != std::string::npos);
  CHECK(r.output.find("error:") != std::string::npos);
  // Restored, it builds again (the edit re-ran tinoc, and so does the repair).
  CHECK(cmake(fmt::format("--build {}", quoted(build))).code == 0);

  // find_package(Tino) against this build tree works as well: the targets
  // where they were built, the functions and manifest from the sources.
  const fs::path from_tree = work / "build-from-tree";
  auto r2 = cmake(fmt::format("-S {} -B {} -G '{}' -DTino_DIR='{}' -DCMAKE_CXX_COMPILER='{}'{}", quoted(source),
                              quoted(from_tree), TINO_PACKAGE_GENERATOR, TINO_BINARY_DIR, TINO_PACKAGE_CXX_COMPILER,
                              std::string(TINO_PACKAGE_CXX_FLAGS).empty()
                                  ? ""
                                  : fmt::format(" '-DCMAKE_CXX_FLAGS={0}' '-DCMAKE_EXE_LINKER_FLAGS={0}'", TINO_PACKAGE_CXX_FLAGS)));
  INFO(r2.output);
  REQUIRE(r2.code == 0);
  r2 = cmake(fmt::format("--build {} --target lab_behaviors_manifest", quoted(from_tree)));
  INFO(r2.output);
  CHECK(r2.code == 0);
  CHECK(tino::test::read_file(from_tree / "lab.vocabulary.json") == tino::test::read_file(build / "lab.vocabulary.json"));
}
