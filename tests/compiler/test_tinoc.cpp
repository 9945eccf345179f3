// tinoc as a user runs it: exit codes, diagnostics on standard error, output
// files, and generated/ kept up to date with the KBs.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/files.hpp"
#include "compile_helpers.hpp"
#include "support/run_command.hpp"

using tino::test::contains;
namespace fs = std::filesystem;

namespace {

using Run = tino::test::CommandResult;

Run tinoc(const std::string& arguments) { return tino::test::run_command(std::string(TINOC_PATH) + " " + arguments); }

fs::path fresh_directory(const std::string& name) { return tino::test::fresh_directory("tino-tinoc-test-", name); }

}  // namespace

TEST_CASE("exit codes by meaning: input, usage, no plan, resource limit, output, internal") {
  fs::path dir = fresh_directory("codes");
  CHECK(tinoc("kb/office.kb --goal Room12 -o " + dir.string()).code == 0);
  CHECK(tinoc("kb/office.kb --check").code == 0);
  CHECK(tinoc("--version").code == 0);
  CHECK(tinoc("--help").code == 0);
  // 1: the KB, a goal or an initial state is wrong or cannot be read.
  CHECK(tinoc("kb/no-such.kb").code == 1);
  CHECK(tinoc("kb/office.kb --goal Coridor1 -o " + dir.string()).code == 1);
  CHECK(tinoc("kb/office.kb --init 'Corridor1 ⊓' --check").code == 1);
  // 2: the command line.
  CHECK(tinoc("").code == 2);                                // no KB
  CHECK(tinoc("kb/office.kb --max-states 0").code == 2);     // not a positive number
  CHECK(tinoc("kb/office.kb --no-such-option").code == 2);
  CHECK(tinoc("kb/office.kb --task Room12").code == 2);      // FROM:GOAL
  CHECK(tinoc("kb/office.kb --strong --weak").code == 2);
  // 3: no plan, or no strong plan under --strong.
  CHECK(tinoc("kb/two-doors.kb --strong -o " + dir.string()).code == 3);
  CHECK(tinoc("tests/diagnostics/no-plan/input.kb --goal Room13 -o " + dir.string()).code == 3);
  // 4: a resource limit.
  CHECK(tinoc("kb/office.kb --max-states 5 --dot " + (dir / "foe.dot").string()).code == 4);
  CHECK(tinoc("kb/office.kb --goal Room12 --max-states 5 -o " + dir.string()).code == 4);
  // 5: an output that cannot be written.
  CHECK(tinoc("kb/office.kb --goal Room12 -o /dev/null/out").code == 5);
}

TEST_CASE("a goal given on the command line is checked like the KB, caret and all") {
  Run run = tinoc("kb/office.kb --goal 'Room12 ⊓ Coridor1' --check");
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: unknown concept `Coridor1`\n  --> <command line>:1:10\n"));
  CHECK(contains(run.output, "1 | Room12 ⊓ Coridor1\n  |          ^^^^^^^^"));
  CHECK(contains(run.output, "help: did you mean `Corridor1`?"));
}

TEST_CASE("the KB can come from standard input") {
  Run run = tinoc("- --check < kb/two-doors.kb");
  CHECK(run.code == 0);
  Run bad = tinoc("- --check < tests/compiler/data/bad-stdin.kb");
  CHECK(bad.code == 1);
  CHECK(contains(bad.output, "error: unknown action or role `Missing`\n  --> <stdin>:2:8\n"));
}

TEST_CASE("tinoc prints the plan, its kind, probability, failing worlds and costs") {
  fs::path dir = fresh_directory("print");
  Run run = tinoc("kb/office.kb --goal Room12 --validate -o " + dir.string());
  REQUIRE(run.code == 0);
  CHECK(contains(run.output, "COND_PLAN_FOR_Room12: goal Room12 from Corridor1\n  FollowC1ToD4\n  SenseOpenDoor4\n"));
  CHECK(contains(run.output, "kind: weak\nsuccess probability: 0.75\nfails when: OpenDoor4 = false, OpenDoor8 = false\n"
                          "expected cost: 4.75\nworst-case cost: 7\n"));
  CHECK(contains(run.output, "warning: the plan for `Room12` is weak"));
  // The validation table: four worlds, the probabilities add up to one.
  CHECK(contains(run.output, "OpenDoor4=F OpenDoor8=F"));
  CHECK(contains(run.output, "FAIL    cost 6"));
  CHECK(fs::exists(dir / "office_activities.hpp"));
  CHECK(fs::exists(dir / "office_activities.cpp"));
  CHECK(fs::exists(dir / "office_plans.json"));
}

TEST_CASE("several goals and tasks in one call, one activity each, repeated names suffixed") {
  fs::path dir = fresh_directory("tasks");
  Run run = tinoc("kb/office.kb --goal Room11 --goal Room12 --task Room10:Room11 --emit colbert -o " + dir.string());
  REQUIRE(run.code == 0);
  std::string colbert = tino::test::read_file(dir / "office.colbert");
  CHECK(contains(colbert, "act COND_PLAN_FOR_Room11()"));
  CHECK(contains(colbert, "act COND_PLAN_FOR_Room12()"));
  CHECK(contains(colbert, "act COND_PLAN_FOR_Room11_2()"));
}

TEST_CASE("--emit fond-pddl writes a domain and a problem per goal") {
  fs::path dir = fresh_directory("fond");
  Run run = tinoc("kb/office.kb --goal Room12 --task Room12:Room13 --weak --emit fond-pddl -o " + dir.string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  for (const char* room : {"12", "13"}) {
    CAPTURE(room);
    std::string domain = tino::test::read_file(dir / fmt::format("office_Room{}.domain.pddl", room));
    std::string problem = tino::test::read_file(dir / fmt::format("office_Room{}.problem.pddl", room));
    CHECK(contains(domain, "; KB: kb/office.kb"));
    CHECK(contains(domain, "(oneof"));
    // office.kb writes its rooms and doors as families: the typed encoding.
    CHECK(contains(domain, ":typing"));
    CHECK(contains(problem, "(:goal"));
    CHECK(contains(problem, fmt::format("(k-Room_ Room-{})", room)));
  }
  // The semantics of the encoding (its state space is the FOE, typed or
  // not) is checked in tests/fond.
}

TEST_CASE("a failed run leaves no output file behind") {
  fs::path dir = fresh_directory("partial");
  Run run = tinoc("kb/two-doors.kb --strong -o " + dir.string() + " --dot " + (dir / "foe.dot").string());
  CHECK(run.code == 3);
  CHECK(fs::is_empty(dir));
}

TEST_CASE("--dot and --json write the FOE, --stats counts it") {
  fs::path dir = fresh_directory("foe");
  Run run = tinoc("kb/two-doors.kb --dot " + (dir / "foe.dot").string() + " --json " + (dir / "foe.json").string() +
                  " --stats -o " + dir.string());
  REQUIRE(run.code == 0);
  CHECK(contains(run.output, "states: 20\nedges: 36\n"));
  CHECK(contains(tino::test::read_file(dir / "foe.dot"), "digraph FOE {"));
  CHECK(contains(tino::test::read_file(dir / "foe.json"), "\"format\": \"tino-foe\""));
}

// generated/<name>/ holds what `tinoc kb/<name>.kb --weak --emit colbert -o
// generated/<name>` writes (scripts/regenerate.sh); it must be up to date.
TEST_CASE("generated/ is what tinoc generates from kb/ today") {
  fs::path root = TINO_SOURCE_DIR;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(root / "generated")) {
    if (!entry.is_directory()) continue;
    std::string name = entry.path().filename().string();
    fs::path dir = fresh_directory("regen-" + name);
    // As scripts/regenerate.sh: a KB's own behaviors are in kb/<name>.vocabulary.json.
    const std::string manifest = "kb/" + name + ".vocabulary.json";
    const std::string vocabulary = fs::exists(root / manifest) ? " --vocabulary " + manifest : "";
    Run run = tinoc("kb/" + name + ".kb" + vocabulary + " --weak --emit colbert -o " + dir.string());
    REQUIRE_MESSAGE(run.code == 0, run.output);
    for (const auto& file : fs::directory_iterator(entry.path())) {
      if (file.path().filename() == "README.md") continue;
      CHECK_MESSAGE(fs::exists(dir / file.path().filename()), file.path().string() << " is no longer generated");
      CHECK_MESSAGE(tino::test::read_file(file.path()) == tino::test::read_file(dir / file.path().filename()),
                    file.path().string() << " is out of date: run scripts/regenerate.sh");
    }
    for (const auto& file : fs::directory_iterator(dir)) {
      CHECK_MESSAGE(fs::exists(entry.path() / file.path().filename()), file.path().filename().string() << " is not checked in");
    }
    ++checked;
  }
  CHECK(checked >= 5);
}
