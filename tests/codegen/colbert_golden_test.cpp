// The Colbert emitter on the thesis's plans (built by hand) reproduces the
// published listings of sections 8.1.4, 8.2 and 8.3, names normalised as the
// thesis abbreviates them.
#include <doctest/doctest.h>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/thesis_plans.hpp"

using namespace tino;

namespace {
std::string normal_colbert(const plan::ConditionalPlan& plan) {
  return codegen::normalise_colbert_listing(codegen::emit_colbert({plan}));
}
}  // namespace

TEST_CASE("COND_PLAN_FOR_Room12 matches section 8.1.4") {
  auto plan = testing::room12_from_corridor1();
  CHECK(normal_colbert(plan) == codegen::normalise_colbert_listing(testing::seed_room12_listing));
  // Our own spelling is the KB names in upper case.
  const auto ours = codegen::emit_colbert({plan});
  CHECK(ours.find("start FOLLOWC1TOD4;\n  start SENSEOPENDOOR4;\n  if (SENSEOPENDOOR4_T) {") != std::string::npos);
  // And the plan has the numbers semantics.md gives for it.
  CHECK(plan.success_probability == doctest::Approx(0.75));
  CHECK(plan.expected_cost == doctest::Approx(4.75));
}

TEST_CASE("COND_PLAN_FOR_Room13 matches section 8.2") {
  CHECK(normal_colbert(testing::room13_from_room12()) ==
        codegen::normalise_colbert_listing(testing::seed_room13_listing));
}

TEST_CASE("COND_PLAN_FOR_LightRoom10Off matches section 8.2") {
  CHECK(normal_colbert(testing::light_room10_off()) ==
        codegen::normalise_colbert_listing(testing::seed_light_room10_off_listing));
}

TEST_CASE("COND_PLAN_FOR_PkgRoom12 matches section 8.3") {
  CHECK(normal_colbert(testing::pkg_room12()) == codegen::normalise_colbert_listing(testing::seed_pkg_room12_listing));
}

TEST_CASE("a different plan does not match: the comparison can fail") {
  auto plan = testing::room12_from_corridor1();
  plan.root.next[0].next[1] = testing::failure();  // give up at once when Door4 is closed
  CHECK(normal_colbert(plan) != codegen::normalise_colbert_listing(testing::seed_room12_listing));
}
