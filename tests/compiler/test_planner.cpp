// Golden tests against the thesis: the plans tinoc extracts have the
// structure of the published listings (sections 8.1.4, 8.2, 8.3 and Fig. 6.4):
// the same actions in the same order on every branch, FAIL where they have
// FAIL. The listings are the seed's text verbatim (tests/codegen/thesis_plans),
// Fig. 6.4 b) is transcribed from the figure; both sides are compared after
// the thesis's own abbreviations are normalised.

#include <doctest/doctest.h>

#include <filesystem>
#include <regex>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/thesis_plans.hpp"
#include "compile_helpers.hpp"
#include "driver/planning.hpp"

using tino::test::compile_file;

namespace {

struct Planned {
  tino::test::Compiled compiled;
  std::vector<tino::driver::PlannedGoal> plans;
};

Planned plan_for(const char* kb, const std::string& goal, const std::string& from = "",
                 tino::driver::PlanPolicy policy = tino::driver::PlanPolicy::best) {
  Planned p{compile_file(kb), {}};
  REQUIRE_MESSAGE(p.compiled.ok, p.compiled.diagnostics);
  auto& c = *p.compiled;
  auto goal_expr = c.resolve_goal("<test>", goal);
  REQUIRE(goal_expr);
  tino::driver::GoalRequest request{"", *goal_expr, std::nullopt, goal, from};
  if (!from.empty()) {
    request.from = c.resolve_expression("<test>", from);
    REQUIRE(request.from);
  }
  tino::driver::PlanningStage stage(c.session(), c.extension(1'000'000), std::filesystem::path(kb).stem().string(), kb);
  p.plans = stage.run({request}, c.model().init, policy);
  return p;
}

// Our Colbert listing, normalised; light detection is one sensing action per
// room in our KB (DetectLightRoom10), DETECTLIGHT in the thesis.
std::string colbert(const tino::driver::PlannedGoal& planned) {
  std::string text = tino::codegen::normalise_colbert_listing(tino::codegen::emit_colbert({planned.plan}));
  return std::regex_replace(text, std::regex("DETECTLIGHTROOM[0-9]+"), "DETECTLIGHT");
}

std::string thesis(const char* listing) { return tino::codegen::normalise_colbert_listing(listing); }

}  // namespace

TEST_CASE("Room12 from Corridor1: the plan of section 8.1.4, weak, success 3/4, expected cost 4.75") {
  auto p = plan_for("kb/office.kb", "Room12");
  REQUIRE(p.plans.size() == 1);
  CHECK(colbert(p.plans[0]) == thesis(tino::testing::seed_room12_listing));
  const auto& plan = p.plans[0].plan;
  CHECK_FALSE(plan.strong);
  CHECK(plan.success_probability == doctest::Approx(0.75));
  CHECK(plan.expected_cost == doctest::Approx(4.75));  // semantics.md section 3
  CHECK(plan.worst_case_cost == doctest::Approx(7));
  // It fails in exactly one world: both doors closed.
  int failing = 0;
  for (const auto& row : plan.worlds) {
    if (row.success) continue;
    ++failing;
    CHECK(row.world == tino::plan::World{{"OpenDoor4", false}, {"OpenDoor8", false}});
  }
  CHECK(failing == 1);
}

TEST_CASE("Room13 from Room12: the plan of section 8.2, with two doors out of Room12") {
  auto p = plan_for("kb/office.kb", "Room13", "Room12");
  REQUIRE(p.plans.size() == 1);
  CHECK(colbert(p.plans[0]) == thesis(tino::testing::seed_room13_listing));
  CHECK(p.plans[0].plan.success_probability == doctest::Approx(3.0 / 8.0));
}

TEST_CASE("Corridor1 ⊓ LightRoom10Off from Corridor1: the light check of section 8.2") {
  auto p = plan_for("kb/surveillance.kb", "Corridor1 ⊓ LightRoom10Off", "Corridor1");
  REQUIRE(p.plans.size() == 1);
  CHECK(p.plans[0].plan.goal_name == "LightRoom10Off");
  CHECK(colbert(p.plans[0]) == thesis(tino::testing::seed_light_room10_off_listing));
  CHECK(p.plans[0].plan.success_probability == doctest::Approx(0.25));
}

TEST_CASE("PkgRoom12 from Corridor1 ⊓ PkgRoom10: the mail delivery plan of section 8.3") {
  auto p = plan_for("kb/mail.kb", "PkgRoom12", "Corridor1 ⊓ PkgRoom10");
  REQUIRE(p.plans.size() == 1);
  CHECK(colbert(p.plans[0]) == thesis(tino::testing::seed_pkg_room12_listing));
  CHECK(p.plans[0].plan.success_probability == doctest::Approx(3.0 / 8.0));
}

TEST_CASE("Fig. 6.4: a weak plan without the disjunction, a strong one with it") {
  auto weak = plan_for("kb/two-doors.kb", "Room12");
  REQUIRE(weak.plans.size() == 1);
  CHECK_FALSE(weak.plans[0].plan.strong);
  CHECK(weak.plans[0].plan.success_probability == doctest::Approx(0.75));

  auto strong = plan_for("kb/two-doors-one-open.kb", "Room12", "", tino::driver::PlanPolicy::strong);
  REQUIRE_MESSAGE(strong.plans.size() == 1, strong.compiled->diagnostics().render());
  CHECK(strong.plans[0].plan.strong);
  CHECK(strong.plans[0].plan.success_probability == doctest::Approx(1.0));
  // If Door4 is known closed, Door8 is known open: no sensing on it (Fig. 6.4 b).
  CHECK(colbert(strong.plans[0]) == thesis(R"(
act COND_PLAN_FOR_Room12()
{
  start FOLLOWC1D4;
  start SENSEOPEND4;
  if (SENSEOPEND4_T) {
    start ENTERD4;
  }
  else {
    start FOLLOWC1C5;
    start FOLLOWC5C7;
    start FOLLOWC7D8;
    start ENTERD8;
  }
}
)"));
  // The plan senses only Door4. Conditioning on consistency (no world has
  // both doors closed) leaves three equally likely worlds, two with Door4 open.
  REQUIRE(strong.plans[0].plan.worlds.size() == 2);
  CHECK(strong.plans[0].plan.worlds[0].probability == doctest::Approx(2.0 / 3.0));
  CHECK(strong.plans[0].plan.worlds[1].probability == doctest::Approx(1.0 / 3.0));
  CHECK(strong.plans[0].plan.expected_cost == doctest::Approx(4.0));
}

TEST_CASE("--strong makes a weak best plan an error that names the failing worlds") {
  auto p = plan_for("kb/two-doors.kb", "Room12", "", tino::driver::PlanPolicy::strong);
  CHECK(p.plans.empty());
  std::string text = p.compiled->diagnostics().render();
  CHECK(tino::test::contains(text, "error: no strong plan for `Room12`: the best plan succeeds with probability 0.75"));
  CHECK(tino::test::contains(text, "= note: it fails when OpenDoor4 = false, OpenDoor8 = false"));
}

TEST_CASE("no plan at all says which part of the goal is never known") {
  auto p = plan_for("kb/office.kb", "Room12 ⊓ ClosedDoor2");
  CHECK(p.plans.empty());
  std::string text = p.compiled->diagnostics().render();
  CHECK(tino::test::contains(text, "error: no plan reaches `Room12 ⊓ ClosedDoor2`"));
  CHECK(tino::test::contains(text, "`ClosedDoor2` is known in"));
  CHECK(tino::test::contains(text, "no reachable state knows all of the goal (424 states explored)"));
}

TEST_CASE("information goals: OpenDoor4 (8.1.4), and knowing whether Door4 is open") {
  // The thesis's goal OpenDoor4 is reached only when the door is open.
  auto open = plan_for("kb/office.kb", "OpenDoor4");
  REQUIRE(open.plans.size() == 1);
  CHECK(open.plans[0].plan.success_probability == doctest::Approx(0.5));
  CHECK(open.plans[0].plan.root.action == "FollowC1ToD4");
  // Knowing whether (semantics.md section 4) is a strong plan of two actions.
  auto whether = plan_for("kb/office.kb", "OpenDoor4 ⊔ ClosedDoor4", "", tino::driver::PlanPolicy::strong);
  REQUIRE_MESSAGE(whether.plans.size() == 1, whether.compiled->diagnostics().render());
  CHECK(whether.plans[0].plan.strong);
  CHECK(whether.plans[0].plan.expected_cost == doctest::Approx(2));
  CHECK(whether.plans[0].plan.goal_name == "Know_OpenDoor4_or_ClosedDoor4");
}

TEST_CASE("the robot soccer player has a strong plan") {
  auto p = plan_for("kb/robocup.kb", "Score", "", tino::driver::PlanPolicy::strong);
  REQUIRE_MESSAGE(p.plans.size() == 1, p.compiled->diagnostics().render());
  CHECK(p.plans[0].plan.strong);
  CHECK(p.plans[0].plan.root.action == "SenseGoalie");
}
