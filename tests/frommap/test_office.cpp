// --from-map on the thesis's office (kb/office.map): the KB a designer
// writes by hand (kb/office.kb) and the same Room12 plan, costs in metres.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "frommap_helpers.hpp"

using namespace tino::test;

TEST_CASE("from kb/office.map: a KB whose Room12 plan is the thesis's, action for action") {
  const auto kb = scratch("office.kb");
  const auto written = tinoc("--from-map kb/office.map -o " + kb.string());
  REQUIRE_MESSAGE(written.code == 0, written.output);
  CHECK(written.output.empty());  // no warning on the thesis's map

  const auto ours = tinoc(kb.string() + " --map kb/office.map --init Corridor1 --goal Room12 --validate -o " +
                          scratch("office-out").string());
  REQUIRE_MESSAGE(ours.code == 0, ours.output);
  const auto thesis = tinoc("kb/office.kb --goal Room12 -o " + scratch("office-thesis-out").string());
  REQUIRE(thesis.code == 0);
  CHECK(plan_listing(ours.output) == plan_listing(thesis.output));
  // Section 8.1.4's listing: sense Door4; enter, or go round by Corridor5 and
  // Corridor7 to Door8, sense it and enter.
  CHECK(contains(plan_listing(ours.output),
                 "  FollowC1ToD4\n  SenseOpenDoor4\n  if OpenDoor4\n    EnterD4\n    SUCCESS\n"
                 "  else ClosedDoor4\n    FollowC1ToC5\n    FollowC5ToC7\n    FollowC7ToD8\n"
                 "    SenseOpenDoor8\n    if OpenDoor8\n      EnterD8\n"));
  CHECK(contains(ours.output, "success probability: 0.75\n"));
}

TEST_CASE("the office KB: the concepts, moves and bindings of kb/office.kb, in families") {
  const auto run = tinoc("--from-map kb/office.map");
  REQUIRE(run.code == 0);
  const std::string& kb = run.output;
  CHECK(contains(kb, "for C in 1, 5, 7 {\n  Corridor$C ≤ Corridor;\n}\n"));
  CHECK(contains(kb, "for D, C in (2, 1), (3, 1), (4, 1), (6, 5), (8, 7) {\n  CloseToDoor$D ≤ Corridor$C;\n}\n"));
  CHECK(contains(kb, "disjoint CloseToDoor2, CloseToDoor3, CloseToDoor4;\n"));
  // Junctions: Corridor5 meets Corridor1 and Corridor7; Corridor1 and Corridor7 do not meet.
  CHECK(contains(kb,
                 "for A, B in (1, 5), (5, 1), (5, 7), (7, 5) {\n"
                 "  Corridor$A ↦ ∃ₖ FollowC${A}ToC$B ⊓ ∀FollowC${A}ToC$B.Corridor$B;\n}\n"));
  CHECK(contains(kb, "moving FollowC1ToD4 = FollowCorridor(Corridor1, Door4) cost "));
  CHECK(contains(kb, "  sensing SenseOpenDoor$D senses OpenDoor$D / ClosedDoor$D = SenseDoor(Door$D) cost 0;\n"));
  CHECK(contains(kb, "  sense SenseOpenDoor$D when CloseToDoor$D;\n  sense SenseOpenDoor$D when Room$R;\n"));
  CHECK(contains(kb, "  persist OpenDoor$D through moving;\n"));
  CHECK_FALSE(contains(kb, "\ninit "));  // left to the user
  CHECK_FALSE(contains(kb, "\ngoal "));
}

// The costs, worked out by hand from kb/office.map's coordinates (mm):
// Corridor1's centre line runs along y = 8000 from x = 6000 (its junction
// with Corridor5) to 16000; Door2, Door4 and Door3 stop the robot at x =
// 8950, 12450 and 13450; EnterDoor goes 1 m to the gap and 1 m beyond.
// How each start is averaged: compiler/frommap/path_costs.hpp.
TEST_CASE("costs are path lengths in metres") {
  const auto run = tinoc("--from-map kb/office.map");
  REQUIRE(run.code == 0);
  const auto cost_of = [&](const std::string& action) {
    const auto at = run.output.find("moving " + action + " = ");
    REQUIRE(at != std::string::npos);
    const auto c = run.output.find(" cost ", at);
    return std::stod(run.output.substr(c + 6));
  };
  // From Corridor1's other points (6000, 8950, 13450, 16000) to Door4 at 12450.
  CHECK(cost_of("FollowC1ToD4") == doctest::Approx((6450 + 3500 + 1000 + 3550) / 4.0 / 1000).epsilon(0.002));
  // Passing through Corridor5 (x = 6000): from its junction with Corridor1 (y = 8000) to Corridor7's (y = 1000).
  CHECK(cost_of("FollowC5ToC7") == doctest::Approx(7.0));
  // Corridor1 meets no other corridor: from its doors and far end (8950, 12450, 13450, 16000) to x = 6000.
  CHECK(cost_of("FollowC1ToC5") == doctest::Approx((2950 + 6450 + 7450 + 10000) / 4.0 / 1000).epsilon(0.002));
  CHECK(cost_of("EnterD4") == doctest::Approx(2.0));
  // Room12 has Door4 and Door8; inside points 1 m past each gap, 3 m apart.
  CHECK(cost_of("ExitD4") == doctest::Approx((0 + 3000) / 2.0 / 1000 + 2.0));
  CHECK(cost_of("ExitD2") == doctest::Approx(2.0));

  // The plan's cost in a world is the sum of its steps' costs.
  const auto kb = write_text("office-costs.kb", run.output);
  const auto plan =
      tinoc(kb.string() + " --init Corridor1 --goal Room12 --validate -o " + scratch("costs-out").string());
  REQUIRE(plan.code == 0);
  CHECK(contains(plan.output, fmt::format("SUCCESS cost {}", cost_of("FollowC1ToD4") + cost_of("EnterD4"))));
}

TEST_CASE("--init and --goal: written into the KB, checked against it") {
  const auto kb = scratch("office-init-goal.kb");
  auto run = tinoc("--from-map kb/office.map --init Corridor1 --goal Room12 --goal 'Room13' -o " + kb.string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  const std::string text = read_text(kb);
  CHECK(contains(text, "\ninit Corridor1;\n"));
  CHECK(contains(text, "\ngoal Room12;\ngoal Room13;\n"));
  run = tinoc(kb.string() + " --map kb/office.map -o " + scratch("init-goal-out").string());
  CHECK_MESSAGE(run.code == 0, run.output);
  CHECK(contains(run.output, "COND_PLAN_FOR_Room13"));

  run = tinoc("--from-map kb/office.map --init Coridor1 -o " + scratch("never.kb").string());
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: unknown concept `Coridor1`\n  --> <command line>:1:1\n"));
  CHECK(contains(run.output, "help: did you mean `Corridor1`?"));
  CHECK_FALSE(std::filesystem::exists(scratch("never.kb")));
}

TEST_CASE("--from-map on the command line: a KB file besides it is a usage error") {
  CHECK(tinoc("kb/office.kb --from-map kb/office.map").code == 2);
  CHECK(tinoc("").code == 2);
  CHECK(tinoc("--from-map no-such.map").code == 1);
}
