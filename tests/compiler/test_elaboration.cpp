// Elaboration: name resolution and the KB-level diagnostics, each checked
// for its exact message and position.

#include <doctest/doctest.h>

#include "compile_helpers.hpp"

using tino::test::compile;
using tino::test::contains;

TEST_CASE("a KB with every kind of statement elaborates into the model") {
  auto c = compile(R"(
concept Corridor, Room;
Corridor1 ≤ Corridor;
CloseToDoor4 ≤ Corridor1;
Room12 ≤ Room;
disjoint Corridor, Room;
moving FollowC1ToD4 = FollowCorridor(Corridor1, Door4) cost 2;
moving EnterD4 = EnterDoor(Door4);
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4 = SenseDoor(Door4) prior 0.7;
Corridor1 ↦ ∃ₖ FollowC1ToD4 ⊓ ∀FollowC1ToD4.CloseToDoor4;
CloseToDoor4 ⊓ OpenDoor4 ↦ ∃ₖ EnterD4 ⊓ ∀EnterD4.Room12;
sense SenseOpenDoor4 when CloseToDoor4;
persist OpenDoor4 through moving;
init Corridor1;
goal Room12;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  const tino::kb::Model& m = c->model();
  CHECK(m.concepts.size() == 7);  // Corridor, Room, Corridor1, CloseToDoor4, Room12, OpenDoor4, ClosedDoor4
  const auto& sense = m.actions[m.action_by_name.at("SenseOpenDoor4")];
  CHECK(sense.kind == tino::kb::ActionKind::sensing);
  CHECK(m.concept_name(sense.proposition) == "OpenDoor4");
  CHECK(m.concept_name(sense.negation) == "ClosedDoor4");
  CHECK(sense.prior == doctest::Approx(0.7));
  CHECK(m.roles[sense.role].name == "SenseOpenDoor4+");
  CHECK(m.roles[sense.negative_role].name == "SenseOpenDoor4-");
  const auto& follow = m.actions[m.action_by_name.at("FollowC1ToD4")];
  CHECK(follow.cost == 2.0);
  REQUIRE(follow.binding);
  CHECK(follow.binding->behavior == "FollowCorridor");
  CHECK(follow.binding->artifacts == std::vector<std::string>{"Corridor1", "Door4"});
  // 2 user rules, 2 from `sense`, 2 sensing effects.
  CHECK(m.rules.size() == 6);
  REQUIRE(m.persistences.size() == 1);
  CHECK(m.persistences[0].all_moving);
  // S and not-S are complementary and disjoint.
  CHECK(m.concepts[sense.proposition].complement == sense.negation);
  CHECK(m.goals.size() == 1);
  CHECK(m.goals[0].text == "Room12");
}

TEST_CASE("unknown names are reported with a did-you-mean") {
  auto c = compile("concept Corridor1;\nmoving Go;\nCoridor1 ↦ ∃ₖ Go;\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: unknown concept `Coridor1`\n  --> test.kb:3:1\n"));
  CHECK(contains(c.diagnostics, "= help: did you mean `Corridor1`?"));

  auto action = compile("concept A;\nmoving FollowC1ToC5;\nA ↦ ∃ₖ FollowC1ToC6;\n");
  CHECK(contains(action.diagnostics, "error: unknown action or role `FollowC1ToC6`\n  --> test.kb:3:8\n"));
  CHECK(contains(action.diagnostics, "did you mean `FollowC1ToC5`?"));
}

TEST_CASE("duplicate definitions point at both places") {
  auto c = compile("concept Room;\nRoom12 ≤ Room;\nRoom12 ≤ Room;\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: duplicate definition of concept `Room12`\n  --> test.kb:3:1\n"));
  CHECK(contains(c.diagnostics, "note: first defined here\n  --> test.kb:2:1\n  |\n2 | Room12 ≤ Room;\n  | ^^^^^^\n"));
}

TEST_CASE("a cycle in the TBox names every concept on it") {
  auto c = compile("A ≤ B;\nB ≤ C;\nC ≤ A;\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: cycle in the TBox: `A` uses `B` uses `C` uses `A`"));
  CHECK(contains(c.diagnostics, "note: `B` is defined here\n  --> test.kb:2:1\n"));
  CHECK(contains(c.diagnostics, "note: `C` is defined here\n  --> test.kb:3:1\n"));
}

TEST_CASE("hooks are allowed only where the thesis puts them") {
  const std::string decls = "concept A;\nmoving Go;\nsensing S senses P / NotP;\n";
  auto init = compile(decls + "init notₖ P;\n");
  CHECK(contains(init.diagnostics, "error: `notₖ` is allowed only on the left side of a rule, not in this expression\n  --> test.kb:4:6\n"));
  auto kappa_left = compile(decls + "∃ₖ Go ↦ A;\n");
  CHECK(contains(kappa_left.diagnostics, "error: `∃ₖ` is allowed only on the right side of a rule, not in the left side of a rule\n  --> test.kb:4:1\n"));
  auto kappa_tbox = compile(decls + "B ≤ ∃ₖ Go;\n");
  CHECK(contains(kappa_tbox.diagnostics, "error: `∃ₖ` is allowed only on the right side of a rule, not in this expression"));
  auto not_sensed = compile(decls + "A ⊓ notₖ A ↦ ∃ₖ Go;\n");
  CHECK(contains(not_sensed.diagnostics, "error: `notₖ A` needs a sensed proposition, but no sensing action senses `A`"));
  auto concluding = compile(decls + "A ⊓ notₖ P ↦ NotP;\n");
  CHECK(contains(concluding.diagnostics, "error: a rule that tests `notₖ` may only conclude `∃ₖ R` and `∀R.C` over actions"));
  auto all_left = compile(decls + "∀Go.A ↦ ∃ₖ Go;\n");
  CHECK(contains(all_left.diagnostics, "error: `∀Go.…` over an action is allowed only on the right side of a rule"));
}

TEST_CASE("a sensing action's outcomes must be named where one is meant") {
  auto c = compile("concept A;\nsensing S senses P / NotP;\nA ↦ ∀S.P;\n");
  CHECK(contains(c.diagnostics, "error: sensing action `S` has two outcomes: write `S+` or `S-`\n  --> test.kb:3:6\n"));
  auto moving = compile("concept A;\nmoving Go;\nA ↦ ∀Go+.A;\n");
  CHECK(contains(moving.diagnostics, "error: `Go` is a moving action: it has no `+`/`-` outcomes"));
  auto sense_moving = compile("concept A;\nmoving Go;\nsense Go when A;\n");
  CHECK(contains(sense_moving.diagnostics, "error: `sense` needs a sensing action, but `Go` is a moving action"));
}

TEST_CASE("the disjunction becomes the footnote's rules") {
  auto c = compile("sensing S4 senses OpenDoor4 / ClosedDoor4;\nsensing S8 senses OpenDoor8 / ClosedDoor8;\n"
                   "⊤ ⊑ OpenDoor4 ⊔ OpenDoor8;\n");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  std::vector<std::string> rules;
  for (const auto& rule : c->model().rules) {
    if (rule.origin == tino::kb::RuleOrigin::disjunction) {
      rules.push_back(tino::kb::to_string(c->model(), rule.lhs) + " ↦ " + tino::kb::to_string(c->model(), rule.rhs));
    }
  }
  CHECK(rules == std::vector<std::string>{"ClosedDoor8 ↦ OpenDoor4", "ClosedDoor4 ↦ OpenDoor8"});

  auto bad = compile("concept A, B;\n⊤ ⊑ A ⊔ B;\n");
  CHECK(contains(bad.diagnostics, "error: `A` has no negation concept, so the disjunction cannot be expressed as rules"));
}

TEST_CASE("warnings: actions never executable, concepts never known") {
  auto c = compile("concept A, Lonely;\nmoving Go;\nmoving Idle;\nA ↦ ∃ₖ Go;\ninit A;\n");
  REQUIRE(c.ok);  // warnings only
  CHECK(contains(c.diagnostics, "warning: action `Idle` is never executable: no rule concludes `∃ₖ Idle`\n  --> test.kb:3:8\n"));
  CHECK(contains(c.diagnostics, "warning: concept `Lonely` can never be known: no assertion, rule or effect concludes it"));
  CHECK_FALSE(contains(c.diagnostics, "concept `A` can never"));
}

TEST_CASE("sensed propositions declared elsewhere are reused, in either order") {
  auto c = compile("sensing S senses Open / Closed;\nconcept DoorState;\nOpen ≤ DoorState;\n");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  CHECK(c->model().concepts[*c->model().find_concept("Open")].complement == c->model().find_concept("Closed"));
}

TEST_CASE("a prior outside (0, 1) is an error") {
  // The grammar refuses numbers outside [0, 1]; elaboration the two ends,
  // which would make a sensing action pointless.
  auto c = compile("sensing S senses P / NotP prior 1.5;\n");
  CHECK(contains(c.diagnostics, "error: expected a probability between 0 and 1 after `prior`"));
  auto one = compile("sensing S senses P / NotP prior 1;\n");
  CHECK(contains(one.diagnostics, "error: the prior of `S` must lie strictly between 0 and 1, not 1"));
}
