// The family structure the typed FOND encoding is built on (fond/families.hpp,
// fond/typed_layout.hpp), read back from the AST the front end gives.

#include <doctest/doctest.h>

#include "fond_test_support.hpp"
#include "fond/families.hpp"

using tino::test::Compiled;
using tino::test::contains;

TEST_CASE("fond families: names are read back as instances of their templates") {
  Compiled c = tino::test::compile(R"(
concept Corridor1, Corridor5, Room, Hall;
for A, B in (1, 5), (5, 1) {
  moving FollowC${A}ToC$B = FollowCorridor(Corridor$A, Corridor$B);
  Corridor$A ↦ ∃ₖ FollowC${A}ToC$B ⊓ ∀FollowC${A}ToC$B.Corridor$B;
}
for X in 10, 11 {
  Room$X ≤ Room;
}
for Y in 1 {
  disjoint Room1$Y, Hall;
}
init Corridor1;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  const tino::fond::FamilyInstances families(c->ast(), c->sources());
  CHECK_FALSE(families.empty());
  const auto* follow = families.instance("FollowC1ToC5");
  REQUIRE(follow);
  CHECK(follow->schema == "FollowC$ToC$");
  CHECK(follow->arguments == std::vector<std::string>{"1", "5"});
  const auto* corridor = families.instance("Corridor5");
  REQUIRE(corridor);
  CHECK(corridor->schema == "Corridor$");
  CHECK(corridor->arguments == std::vector<std::string>{"5"});
  CHECK(families.instance("Room10")->schema == "Room$");
  // Room11 is both Room$X with X = 11 and Room1$Y with Y = 1: two templates
  // disagree, so it is no instance (and stays a 0-ary fluent).
  CHECK(families.instance("Room11") == nullptr);
  CHECK(families.instance("Hall") == nullptr);
  CHECK(families.instance("Room") == nullptr);
  // The action's row: the expansion that declared it.
  const auto& model = c->model();
  for (const auto& action : model.actions) {
    if (action.name != "FollowC5ToC1") continue;
    CHECK(families.bindings(action.loc) == tino::fond::FamilyBindings{{"A", "5"}, {"B", "1"}});
  }
}

TEST_CASE("fond typed: office.kb's door sensing is one schema over its rows, deterministic byte for byte") {
  Compiled c = tino::test::compile_file("kb/office.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  const tino::fond::FamilyInstances families(c->ast(), c->sources());
  auto emit = [&] {
    auto& reasoner = c->reasoner();
    const auto goal = c->resolve_goal("<test>", "Room12");
    REQUIRE(goal);
    tino::fond::FondOptions options{"kb/office.kb", "Room12", "Corridor1"};
    options.families = &families;
    return tino::fond::emit_fond_pddl(reasoner, reasoner.store().get(reasoner.normalize(*c->model().init)),
                                      {reasoner.normalize(goal->front())}, "office", options);
  };
  const tino::fond::FondPddl first = emit();
  CHECK(first.typed);
  CHECK(contains(first.domain, "(:requirements :strips :typing"));
  CHECK(contains(first.domain, "(k-OpenDoor_ ?x1 - "));
  CHECK(contains(first.domain, "(:action SenseOpenDoor_-when-CloseToDoor_\n    :parameters (?D - "));
  CHECK(contains(first.domain, "(:action EnterD_\n"));
  CHECK(contains(first.problem, "(k-Corridor_ Corridor-1)"));
  const tino::fond::FondPddl second = emit();
  CHECK(first.domain == second.domain);
  CHECK(first.problem == second.problem);
}
