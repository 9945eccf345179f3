// tinoc runs that once went wrong (issue 12): one FOE and one state
// numbering per run, outputs as one transaction, --stats without building the
// whole FOE, goals parsed with the grammar, pipes as KB files, probabilities
// that are never rounded to 1, minimal failure conditions, shortest clash
// paths. Each test is the regression test of one defect.

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "support/files.hpp"
#include "compile_helpers.hpp"
#include "driver/exit_codes.hpp"
#include "support/run_command.hpp"

using tino::test::contains;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

tino::test::CommandResult tinoc(const std::string& arguments) {
  return tino::test::run_command(std::string(TINOC_PATH) + " " + arguments);
}

fs::path fresh_directory(const std::string& name) { return tino::test::fresh_directory("tino-tinoc-runs-", name); }

fs::path write_kb(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Every step of a plan branch must be an edge of the FOE between the states
// the plan names: the plan and the FOE number states the same way.
// `knows_goal` in the FOE JSON is about the first goal of the run.
void check_branch(const Json& steps, const Json& foe, bool first_goal, int& checked) {
  auto has_edge = [&](int from, int to, const std::string& action, const char* outcome) {
    for (const Json& edge : foe["edges"]) {
      if (edge["from"] == from && edge["to"] == to && edge["action"] == action &&
          (outcome == nullptr ? edge["outcome"].is_null() : edge["outcome"] == outcome)) {
        return true;
      }
    }
    return false;
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Json& step = steps[i];
    const int state = step["state"];
    if (step["kind"] == "success") {
      if (first_goal) CHECK_MESSAGE(foe["states"][state]["knows_goal"] == true, "SUCCESS in s" << state);
      ++checked;
    } else if (step["kind"] == "action") {
      REQUIRE(i + 1 < steps.size());
      CHECK_MESSAGE(has_edge(state, steps[i + 1]["state"], step["action"], nullptr),
                    step["action"] << " from s" << state << " to s" << steps[i + 1]["state"]);
      ++checked;
    } else if (step["kind"] == "sense") {
      CHECK(has_edge(state, step["if_true"][0]["state"], step["action"], "+"));
      CHECK(has_edge(state, step["if_false"][0]["state"], step["action"], "-"));
      check_branch(step["if_true"], foe, first_goal, checked);
      check_branch(step["if_false"], foe, first_goal, checked);
      ++checked;
    }
  }
}

}  // namespace

TEST_CASE("one FOE per run: the plan's state numbers name the same states in the FOE's DOT and JSON") {
  fs::path dir = fresh_directory("numbering");
  // The demo's own run, which once numbered five of the plan's ten states differently.
  auto run = tinoc(fmt::format("kb/office.kb --goal Room12 --goal Room13 --emit plan-dot --dot {0}/foe.dot --json {0}/foe.json -o {0}",
                               dir.string()));
  REQUIRE_MESSAGE(run.code == 0, run.output);
  Json plans = Json::parse(tino::test::read_file(dir / "office_plans.json"));
  Json foe = Json::parse(tino::test::read_file(dir / "foe.json"));
  int checked = 0;
  REQUIRE(plans["plans"].size() == 2);
  check_branch(plans["plans"][0]["steps"], foe, true, checked);
  check_branch(plans["plans"][1]["steps"], foe, false, checked);
  CHECK(checked >= 15);
  // The plan DOT and the FOE DOT use the same numbers too.
  std::string plan_dot = tino::test::read_file(dir / "office_Room12.plan.dot");
  std::string foe_dot = tino::test::read_file(dir / "foe.dot");
  for (const Json& step : plans["plans"][0]["steps"]) {
    int state = step["state"];
    if (state == 0) continue;
    CHECK(contains(foe_dot, fmt::format("s{} [", state)));
  }
  CHECK(contains(plan_dot, "digraph"));
}

TEST_CASE("--stats, --dot and --json on a KB without init: stats, or an error before anything is written") {
  fs::path dir = fresh_directory("no-init");
  fs::path kb = write_kb(dir, "min.kb", "concept A, B;\nmoving M;\nA -> exists_K M and all M.B;\ngoal B from A;\n");
  fs::path out = dir / "out";
  auto stats = tinoc(kb.string() + " --stats -o " + out.string());
  CHECK_MESSAGE(stats.code == 0, stats.output);
  CHECK(contains(stats.output, "states: 2\nedges: 1\n"));
  CHECK(fs::exists(out / "min_activities.cpp"));
  fs::remove_all(out);
  auto dot = tinoc(kb.string() + " --dot " + (dir / "foe.dot").string() + " -o " + out.string());
  CHECK(dot.code == tino::driver::exit_input_error);
  CHECK(contains(dot.output, "error: --dot and --json show the FOE from the initial state, but the KB has no `init`"));
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(dir / "foe.dot"));
}

TEST_CASE("every output of a run is one transaction: a failure after planning writes nothing") {
  fs::path dir = fresh_directory("transaction");
  // The plan succeeds; the FOE for --dot then stops at the state limit.
  auto run = tinoc("kb/two-doors.kb --max-states 12 -o " + dir.string() + " --dot " + (dir / "foe.dot").string());
  CHECK_MESSAGE(run.code == tino::driver::exit_resource_limit, run.output);
  CHECK(contains(run.output, "the FOE grew past 12 states"));
  CHECK(fs::is_empty(dir));
  // An output that cannot be written: none is.
  fs::path blocker = write_kb(dir, "file", "");
  auto unwritable = tinoc("kb/two-doors.kb -o " + dir.string() + " --dot " + (blocker / "foe.dot").string());
  CHECK(unwritable.code == tino::driver::exit_output_error);
  CHECK_FALSE(fs::exists(dir / "two-doors_activities.cpp"));
}

TEST_CASE("--stats reports the FOE the planner built, and builds it whole only for --dot or --json") {
  fs::path dir = fresh_directory("stats");
  auto partial = tinoc("kb/office.kb --goal Room12 --stats -o " + dir.string());
  REQUIRE(partial.code == 0);
  CHECK(contains(partial.output, "FOE: partial, as far as planning built it"));
  auto whole = tinoc("kb/office.kb --goal Room12 --stats -o " + dir.string() + " --json " + (dir / "foe.json").string());
  REQUIRE(whole.code == 0);
  CHECK_FALSE(contains(whole.output, "FOE: partial"));
  std::size_t states = Json::parse(tino::test::read_file(dir / "foe.json"))["states"].size();
  CHECK(contains(whole.output, fmt::format("states: {}\n", states)));
}

TEST_CASE("command-line goals are parsed with the grammar: columns, nesting, and `or`") {
  auto typo = tinoc("kb/office.kb --goal 'OpenDoor1 ⊔ Nope' --check");
  CHECK(typo.code == tino::driver::exit_input_error);
  CHECK(contains(typo.output, "error: unknown concept `Nope`\n  --> <command line>:1:13\n"));
  auto word = tinoc("kb/office.kb --goal 'Lab or Nope' --check");
  CHECK(contains(word.output, "<command line>:1:8\n"));
  auto nested = tinoc("kb/office.kb --goal 'Room12 ⊔ (Room13 ⊔ Nope)' --check");
  CHECK(contains(nested.output, "error: unknown concept `Nope`\n  --> <command line>:1:20\n"));
  CHECK_FALSE(contains(nested.output, "expected `)`"));
}

TEST_CASE("a disjunctive goal's activity name keeps its structure") {
  fs::path dir = fresh_directory("names");
  auto run = tinoc("kb/office.kb --goal 'Room12 ⊔ (Room13 ⊓ OpenDoor6)' --weak --emit colbert -o " + dir.string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  CHECK(contains(tino::test::read_file(dir / "office.colbert"), "act COND_PLAN_FOR_Know_Room12_or_Room13_and_OpenDoor6()"));
  CHECK(contains(run.output, "goal Room12 ⊔ (Room13 ⊓ OpenDoor6)"));
}

TEST_CASE("the KB's goal statement accepts `⊔`") {
  fs::path dir = fresh_directory("goal-or");
  std::string kb = tino::test::read_file("kb/two-doors.kb");
  kb.replace(kb.find("goal Room12;"), 12, "goal Know4: OpenDoor4 ⊔ ClosedDoor4;");
  fs::path path = write_kb(dir, "two.kb", kb);
  auto run = tinoc(path.string() + " --emit colbert -o " + (dir / "out").string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  CHECK(contains(run.output, "kind: strong\n"));
  CHECK(contains(tino::test::read_file(dir / "out" / "two.colbert"), "COND_PLAN_FOR_Know4"));
}

TEST_CASE("a weak plan's probability is never printed as 1") {
  fs::path dir = fresh_directory("near-one");
  std::string kb = tino::test::read_file("kb/two-doors.kb");
  kb.replace(kb.find("= SenseDoor(Door4);"), 19, "= SenseDoor(Door4) prior 0.999999;");
  fs::path path = write_kb(dir, "near.kb", kb);
  auto run = tinoc(path.string() + " -o " + (dir / "out").string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  CHECK(contains(run.output, "success probability: 0.9999995\n"));
  CHECK(contains(run.output, "weak: it succeeds with probability 0.9999995"));
  CHECK_FALSE(contains(run.output, "probability 1\n"));
}

TEST_CASE("\"fails when\" lists the minimal conditions, not every world") {
  fs::path dir = fresh_directory("fails-when");
  auto run = tinoc("kb/office.kb --goal Room12 -o " + dir.string());
  REQUIRE(run.code == 0);
  CHECK(contains(run.output, "fails when: OpenDoor4 = false, OpenDoor8 = false\n"));
  // Sense A; if A, go on and sense B. It fails when A is false, whatever B
  // is: two conditions for three failing worlds.
  fs::path path = write_kb(dir, "ab.kb", R"(
concept Start, Mid, Room;
moving Go;
moving Enter;
sensing SenseA senses A / NotA;
sensing SenseB senses B / NotB;
sense SenseA when Start;
sense SenseB when Mid;
Start ⊓ A ↦ ∃ₖ Go ⊓ ∀Go.Mid;
Mid ⊓ B ↦ ∃ₖ Enter ⊓ ∀Enter.Room;
persist A, B through moving;
init Start;
goal Room;
)");
  auto ab = tinoc(path.string() + " --validate -o " + (dir / "out").string());
  REQUIRE_MESSAGE(ab.code == 0, ab.output);
  CHECK(contains(ab.output, "A=F B=T"));  // the validation table still has every world
  CHECK(contains(ab.output, "fails when: A = true, B = false\nfails when: A = false\n"));
  CHECK(contains(ab.output, "= note: it fails when A = false\n"));
  CHECK_FALSE(contains(ab.output, "A = false, B"));
  auto strong = tinoc(path.string() + " --strong -o " + (dir / "out").string());
  CHECK(strong.code == tino::driver::exit_no_plan);
}

TEST_CASE("a KB can be read from a pipe or a FIFO, like -") {
  // popen runs /bin/sh, which may not know <(...): bash does.
  auto bash = tino::test::run_command(fmt::format("bash -c \"'{}' <(cat kb/two-doors.kb) --check\"", TINOC_PATH));
  CHECK_MESSAGE(bash.code == 0, bash.output);
  fs::path dir = fresh_directory("fifo");
  fs::path fifo = dir / "kb.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto fed = tino::test::run_command(fmt::format("cat kb/two-doors.kb > '{}' & '{}' '{}' --check", fifo.string(), TINOC_PATH, fifo.string()));
  CHECK_MESSAGE(fed.code == 0, fed.output);
}

TEST_CASE("an inconsistent init is found by --check, at its location, with a caret") {
  fs::path dir = fresh_directory("init");
  fs::path kb = write_kb(dir, "bad.kb", "sensing SenseOpen senses Open / Closed;\ninit Open ⊓ Closed;\ngoal Open;\n");
  auto check = tinoc(kb.string() + " --check");
  CHECK(check.code == tino::driver::exit_input_error);
  CHECK(contains(check.output, "error: the initial state is inconsistent: it knows both `Open` and `Closed`"));
  CHECK(contains(check.output, fmt::format("  --> {}:2:1\n", kb.string())));
  CHECK(contains(check.output, "2 | init Open ⊓ Closed;\n  | ^^^^^^^^^^^^^^^^^^^\n"));
  auto run = tinoc(kb.string() + " -o " + (dir / "out").string());
  CHECK(run.code == tino::driver::exit_input_error);
  CHECK(contains(run.output, fmt::format("  --> {}:2:1\n", kb.string())));
}

TEST_CASE("a clash in a reachable state is reported with a shortest path from init") {
  // The planner goes the long way round (C1 -> C5 -> C7 -> D8) before it
  // meets the clash after EnterD8; breadth first it is 4 actions.
  fs::path dir = fresh_directory("clash");
  std::string kb = tino::test::read_file("kb/two-doors.kb");
  kb.replace(kb.find("CloseToDoor8 ⊓ OpenDoor8 ↦ ∃ₖ EnterD8 ⊓ ∀EnterD8.Room12;"),
             std::string("CloseToDoor8 ⊓ OpenDoor8 ↦ ∃ₖ EnterD8 ⊓ ∀EnterD8.Room12;").size(),
             "concept Dark;\ndisjoint Dark, Room12;\nCloseToDoor8 ⊓ OpenDoor8 ↦ ∃ₖ EnterD8 ⊓ ∀EnterD8.Room12 ⊓ ∀EnterD8.Dark;");
  fs::path path = write_kb(dir, "clash.kb", kb);
  auto run = tinoc(path.string() + " --goal Room12 --dot " + (dir / "foe.dot").string() + " -o " + (dir / "out").string());
  CHECK(run.code == tino::driver::exit_input_error);
  CHECK(contains(run.output, "a shortest path from init (5 actions): FollowC1ToC5, FollowC5ToC7, FollowC7ToD8, SenseOpenDoor8+, EnterD8"));
  CHECK_FALSE(fs::exists(dir / "foe.dot"));
}
