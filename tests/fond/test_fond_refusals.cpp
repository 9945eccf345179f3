// tinoc --emit fond-pddl: what it refuses, determinism, the size of the
// output on the benchmark buildings, and the test interpreter's own semantics.

#include <doctest/doctest.h>

#include <chrono>

#include "../compiler/compile_helpers.hpp"
#include "fond/fond_pddl.hpp"
#include "generator/office_building.hpp"
#include "pddl_interpreter.hpp"

using tino::test::Compiled;
using tino::test::contains;
namespace pddl = tino::test::pddl;

namespace {

tino::fond::FondPddl emit_text(const std::string& text, std::size_t clash_check_states = 20'000) {
  Compiled c = tino::test::compile(text, "test.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  auto init = reasoner.store().get(reasoner.normalize(*model.init));
  std::vector<tino::reasoner::NfId> goals;
  for (const auto& goal : model.goals) goals.push_back(reasoner.normalize(goal.alternatives.front()));
  return tino::fond::emit_fond_pddl(reasoner, init, goals, "test", {"test.kb", "", "", clash_check_states});
}

tino::fond::FondPddl emit_text(const std::string& text, const std::string& goal_text, const std::string& init_text) {
  Compiled c = tino::test::compile(text, "test.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  auto init = reasoner.store().get(reasoner.normalize(*model.init));
  return tino::fond::emit_fond_pddl(reasoner, init, {reasoner.normalize(model.goals[0].alternatives.front())}, "test",
                                    {"test.kb", goal_text, init_text});
}

// Going to A and sensing P there makes the robot know B while it knows A:
// disjoint.
const char* clashing_kb = R"(
concept A, B, C;
disjoint A, B;
moving Go = Go();
C -> exists_K Go and all Go.A;
sensing SenseP senses P / NotP = Look();
sense SenseP when A;
P -> B;
init C;
goal B;
)";

}  // namespace

TEST_CASE("fond-pddl: a KB whose FOE clashes is refused with the path") {
  try {
    emit_text(clashing_kb);
    FAIL("no error");
  } catch (const tino::fond::FondError& error) {
    std::string message = error.what();
    CHECK(contains(message, "inconsistent"));
    CHECK(contains(message, "`A` and `B`"));
    CHECK(contains(message, "path from init: Go, SenseP+"));
  }
}

TEST_CASE("fond-pddl: a clash beyond the checked part of the FOE is a dead end") {
  // Checking no state at all: the clash must then be encoded in the PDDL.
  tino::fond::FondPddl out = emit_text(clashing_kb, 1);
  CHECK(contains(out.domain, "the first 1 FOE states were checked"));
  pddl::Problem problem = pddl::load(out.domain, out.problem);
  pddl::StateSpace space = pddl::explore(problem);
  const auto consistent = problem.predicate_index.at("kb-consistent");
  bool clashing_state = false;
  for (std::size_t s = 0; s < space.states.size(); ++s) {
    if (space.states[s][consistent]) continue;
    clashing_state = true;
    CHECK(!problem.goal.holds(space.states[s]));  // knows B, but is no goal
    for (const auto& edge : space.edges) CHECK(edge.from != s);  // and has no way out
  }
  CHECK(clashing_state);
}

TEST_CASE("fond-pddl: a disjunctive goal becomes a goal action per alternative and a goal fluent") {
  std::string kb = std::string(clashing_kb).replace(std::string(clashing_kb).find("P -> B;"), 7, "") + "goal NotP;\n";
  tino::fond::FondPddl out = emit_text(kb);
  CHECK(contains(out.problem, "(:goal (goal-reached))"));
  CHECK(contains(out.domain, "(:action achieve-goal-1\n    :parameters ()\n    :precondition (k-B)\n    :effect (goal-reached))"));
  CHECK(contains(out.domain, "(:action achieve-goal-2\n    :parameters ()\n    :precondition (k-NotP)"));
  CHECK_FALSE(contains(out.domain, ":disjunctive-preconditions"));
  CHECK_FALSE(contains(out.domain, "(or"));
}

TEST_CASE("fond-pddl: constructs without a propositional meaning are refused") {
  const char* nested = R"(
concept A, B;
moving Go = Go();
moving Back = Back();
A -> exists_K Go and all Go.(all Back.A);
B -> exists_K Back;
init A;
goal B;
)";
  Compiled c = tino::test::compile(nested, "test.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto& reasoner = c->reasoner();
  auto init = reasoner.store().get(reasoner.normalize(*c->model().init));
  CHECK_THROWS_WITH_AS(
      tino::fond::emit_fond_pddl(reasoner, init, {reasoner.normalize(c->model().goals[0].alternatives.front())}, "test"),
      doctest::Contains("a filler with ∀ or FILLS"), tino::fond::FondError);
}

TEST_CASE("fond-pddl: the output is deterministic byte for byte") {
  std::string kb = tino::bench::office_building_kb({5, tino::bench::KnowledgeMode::persistent, true});
  tino::fond::FondPddl first = emit_text(kb);
  tino::fond::FondPddl second = emit_text(kb);
  CHECK(first.domain == second.domain);
  CHECK(first.problem == second.problem);
  CHECK(contains(first.domain, "; KB: test.kb"));
  // Without the texts, the most specific concepts name goal and init.
  CHECK(contains(first.domain, "; goal: GoalRoom\n"));
  CHECK(contains(first.problem, "; init: Corridor1\n"));
  tino::fond::FondPddl named = emit_text(kb, "GoalRoom ⊔ Room1_1", "Corridor1");
  CHECK(contains(named.domain, "; goal: GoalRoom or Room1_1\n"));
}

TEST_CASE("fond-pddl: the output grows linearly with the building") {
  for (auto mode : {tino::bench::KnowledgeMode::forgotten, tino::bench::KnowledgeMode::persistent}) {
    CAPTURE(static_cast<int>(mode));
    std::size_t sizes[2] = {0, 0};
    int index = 0;
    for (int n : {20, 200}) {
      std::string kb = tino::bench::office_building_kb({n, mode, false});
      Compiled c = tino::test::compile(kb, "building.kb");
      REQUIRE(c.ok);
      auto& reasoner = c->reasoner();
      auto init = reasoner.store().get(reasoner.normalize(*c->model().init));
      auto start = std::chrono::steady_clock::now();
      tino::fond::FondPddl out = tino::fond::emit_fond_pddl(
          reasoner, init, {reasoner.normalize(c->model().goals[0].alternatives.front())}, "building", {"building.kb", "", "", 2'000});
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      sizes[index++] = out.domain.size() + out.problem.size();
      MESSAGE("N=", n, " mode ", static_cast<int>(mode), ": ", out.fluents, " fluents, ", out.actions, " actions, ",
              out.domain.size() + out.problem.size(), " bytes, ", ms, " ms");
    }
    // Ten times the corridors, not quite ten times the text: the goal room's part is fixed.
    double ratio = static_cast<double>(sizes[1]) / static_cast<double>(sizes[0]);
    CHECK(ratio > 7.0);
    CHECK(ratio < 12.0);
  }
}

TEST_CASE("fond-pddl interpreter: deletes before adds, conditions on the predecessor, oneof outcomes") {
  const char* domain = R"(
(define (domain d) (:requirements :strips :non-deterministic :conditional-effects)
  (:predicates (p) (q) (r))
  (:action a :parameters () :precondition (and)
    :effect (and (not (p)) (p) (when (p) (q)) (when (q) (not (r)))))
  (:action b :parameters () :precondition (or (q) (r))
    :effect (and (increase (total-cost) 2) (oneof (and (r)) (and (not (q)) (not (p)))))))
)";
  const char* problem = "(define (problem x) (:domain d) (:init (p) (r) (= (total-cost) 0)) (:goal (and (q) (not (r)))))";
  pddl::Problem p = pddl::load(domain, problem);
  REQUIRE(p.actions.size() == 2);
  pddl::State s = p.actions[0].outcomes[0].apply(p.init);  // p was true: q added; q was false: r kept
  CHECK(p.true_atoms(s) == std::vector<std::string>{"p", "q", "r"});
  CHECK(p.actions[1].outcomes.size() == 2);
  CHECK(p.actions[1].outcomes[0].cost == 2);
  pddl::State t = p.actions[0].outcomes[0].apply(s);  // now q held before: r deleted
  CHECK(p.true_atoms(t) == std::vector<std::string>{"p", "q"});
  CHECK(p.goal.holds(t));
  pddl::StateSpace space = pddl::explore(p);
  CHECK(space.states.size() >= 3);
}
