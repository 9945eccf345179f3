// The reasoner: subsumption, recognition of defined concepts, ALL and FILLS,
// disjointness clashes, rules fired to a fixpoint with notₖ last.

#include <doctest/doctest.h>

#include <set>

#include "compile_helpers.hpp"

using tino::test::compile;
using tino::test::contains;

using tino::test::follow;
using tino::test::known;

namespace {

// The names of the subsumers of a concept, sorted.
std::vector<std::string> subsumers(tino::test::Compiled& c, const std::string& name) {
  std::vector<std::string> names;
  for (auto id : c->reasoner().subsumers(*c->model().find_concept(name))) names.push_back(c->model().concept_name(id));
  std::sort(names.begin(), names.end());
  return names;
}

tino::kb::Expr expr(tino::test::Compiled& c, const std::string& text) {
  auto e = c->resolve_expression("<test>", text);
  REQUIRE_MESSAGE(e, c->diagnostics().render());
  return *e;
}

}  // namespace

TEST_CASE("subsumption follows told parents transitively") {
  auto c = compile("concept Corridor, Room;\nCorridor1 ≤ Corridor;\nCloseToDoor4 ≤ Corridor1;\n");
  REQUIRE(c.ok);
  CHECK(subsumers(c, "CloseToDoor4") == std::vector<std::string>{"Corridor", "Corridor1"});
  CHECK(c->reasoner().subsumes(expr(c, "Corridor"), expr(c, "CloseToDoor4")));
  CHECK_FALSE(c->reasoner().subsumes(expr(c, "CloseToDoor4"), expr(c, "Corridor")));
  CHECK_FALSE(c->reasoner().subsumes(expr(c, "Room"), expr(c, "CloseToDoor4")));
  CHECK(c->reasoner().subsumes(expr(c, "Corridor ⊓ Corridor1"), expr(c, "CloseToDoor4")));
  CHECK(c->reasoner().subsumes(expr(c, "⊤"), expr(c, "Room")));
}

TEST_CASE("a definition is recognised: the thesis's `Corridor1 ≐ Corridor` makes every corridor Corridor1") {
  // As printed in section 8.1.3; kb/office.kb writes `Corridor1 ≤ Corridor` instead.
  auto c = compile("concept Corridor;\nCorridor1 ≐ Corridor;\nCorridor5 ≤ Corridor;\n");
  REQUIRE(c.ok);
  CHECK(subsumers(c, "Corridor5") == std::vector<std::string>{"Corridor", "Corridor1"});
  // and the definition is necessary and sufficient: the two are equivalent.
  CHECK(c->reasoner().subsumes(expr(c, "Corridor1"), expr(c, "Corridor")));
  CHECK(c->reasoner().subsumes(expr(c, "Corridor"), expr(c, "Corridor1")));
}

TEST_CASE("recognition through ALL restrictions and FILLS") {
  auto c = compile(R"(
concept Room, Door, Open;
role exit, near;
individual Door4;
SafeRoom ≐ Room ⊓ ∀exit.Open;
NearDoor4 ≐ ∃near.{Door4};
LitRoom ≤ Room ⊓ ∀exit.(Open ⊓ Door);
DarkRoom ≤ Room ⊓ ∀exit.Door;
Spot ≤ ∃near.{Door4} ⊓ Room;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  CHECK(subsumers(c, "LitRoom") == std::vector<std::string>{"Room", "SafeRoom"});
  CHECK(subsumers(c, "DarkRoom") == std::vector<std::string>{"Room"});
  CHECK(subsumers(c, "Spot") == std::vector<std::string>{"NearDoor4", "Room"});
  CHECK(c->reasoner().subsumes(expr(c, "∀exit.Open"), expr(c, "∀exit.(Open ⊓ Door)")));
  CHECK_FALSE(c->reasoner().subsumes(expr(c, "∀exit.(Open ⊓ Door)"), expr(c, "∀exit.Open")));
  // ∀R.C ⊓ ∀R.D is ∀R.(C ⊓ D)
  CHECK(c->reasoner().subsumes(expr(c, "∀exit.(Open ⊓ Door)"), expr(c, "∀exit.Open ⊓ ∀exit.Door")));
}

TEST_CASE("a concept made of disjoint primitives is reported") {
  auto c = compile("concept A, B;\ndisjoint A, B;\nC ≤ A ⊓ B;\n");
  CHECK_FALSE(c.ok);
  CHECK(contains(c.diagnostics, "error: concept `C` can have no instance: it is both `A` and `B`, which are disjoint\n  --> test.kb:3:1"));
}

TEST_CASE("ALL restrictions propagate to the successor state, nested ones step by step") {
  auto c = compile(R"(
concept A, B, C;
moving Go;
A ↦ ∃ₖ Go ⊓ ∀Go.B ⊓ ∀Go.∀Go.C;
B ↦ ∃ₖ Go;
init A;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 100));
  CHECK(known(c, follow(c, {"Go"})) == std::set<std::string>{"B"});
  CHECK(known(c, follow(c, {"Go", "Go"})) == std::set<std::string>{"C"});
  // C is not A: the chain stops there (nothing enables Go in C).
  CHECK(c->foe().state(follow(c, {"Go", "Go"})).edges.empty());
}

TEST_CASE("rules fire to a fixpoint, and notₖ tests see the finished state") {
  // A ↦ Q and Q ↦ P make P known, so the sensing precondition (notₖ P) must
  // not fire even though it is indexed under A.
  auto c = compile(R"(
concept A, Q;
sensing S senses P / NotP;
A ⊓ notₖ P ↦ ∃ₖ S⁺;
A ↦ Q;
Q ↦ P;
init A;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 100));
  CHECK(known(c, 0) == std::set<std::string>{"A", "P", "Q"});
  CHECK(c->foe().state(0).edges.empty());
  CHECK(c->foe().size() == 1);
}

TEST_CASE("a clash in a reachable state is a KB error with its path") {
  auto d = compile(R"(
concept A, B, C;
disjoint B, C;
moving Go;
moving Break;
A ↦ ∃ₖ Go ⊓ ∀Go.B;
B ↦ ∃ₖ Break ⊓ ∀Break.B ⊓ ∀Break.C;
init A;
)");
  REQUIRE_MESSAGE(d.ok, d.diagnostics);
  CHECK_FALSE(d->make_foe(std::nullopt, true, 100));
  std::string text = d->diagnostics().render();
  CHECK(contains(text, "error: the KB is inconsistent: a reachable state knows both `B` and `C`, which are disjoint"));
  CHECK(contains(text, "= note: a shortest path from init (2 actions): Go, Break"));
}

TEST_CASE("sensing keeps what was known (Γ_FR), moving keeps only what persists") {
  auto c = compile(R"(
concept Here, There;
moving Go;
sensing S senses P / NotP;
sensing T senses Q / NotQ;
Here ↦ ∃ₖ Go ⊓ ∀Go.There;
sense S when Here;
sense T when Here;
persist P through Go;
init Here;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, 1000));
  CHECK(known(c, follow(c, {"S+", "T-"})) == std::set<std::string>{"Here", "NotQ", "P"});
  CHECK(known(c, follow(c, {"S+", "T-", "Go"})) == std::set<std::string>{"P", "There"});
  CHECK(known(c, follow(c, {"S-", "Go"})) == std::set<std::string>{"There"});
  // T after S gives the same state as S after T: states are merged.
  CHECK(follow(c, {"S+", "T+"}) == follow(c, {"T+", "S+"}));
}

TEST_CASE("the state limit stops the FOE with a clear message") {
  auto c = tino::test::compile_file("kb/office.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  CHECK_FALSE(c->make_foe(std::nullopt, true, 10));
  CHECK(contains(c->diagnostics().render(), "error: the FOE grew past 10 states; stopped"));
}
