// What a FOND planner gets from tinoc --emit fond-pddl, without the planner:
// - the PDDL stays inside the subset PRP's translator accepts (prp_subset.hpp);
// - a strong-cyclic policy found on it by a small FOND solver (fond_solver.hpp),
//   run in every consistent world with the world's facts fixed, succeeds with
//   exactly the probability of tinoc's plan (semantics.md section 3), and is
//   strong exactly when tinoc's plan is.

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "driver/planning.hpp"
#include "fond_solver.hpp"
#include "fond_test_support.hpp"
#include "generator/office_building.hpp"
#include "pddl_interpreter.hpp"
#include "planner/world_model.hpp"
#include "pddl_grounder.hpp"
#include "prp_subset.hpp"

using tino::test::Compiled;
using tino::test::contains;
using tino::test::fond::lower;
namespace pddl = tino::test::pddl;

namespace {

struct Planned {
  tino::driver::PlannedGoal plan;
  tino::fond::FondPddl pddl;
};

// tinoc's plan for `goal` (from `from`, else the KB's init) and the export of the same problem.
Planned plan_and_emit(Compiled& c, const std::string& goal, const std::string& from, bool skip_irrelevant_sensing = true,
                      const tino::fond::FamilyInstances* families = nullptr) {
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto goal_expr = c->resolve_goal("<test>", goal);
  REQUIRE(goal_expr);
  tino::driver::GoalRequest request{"", *goal_expr, std::nullopt, goal, from};
  if (!from.empty()) {
    request.from = c->resolve_expression("<test>", from);
    REQUIRE(request.from);
  }
  tino::driver::PlanningStage stage(c->session(), c->extension(1'000'000), "test", "test.kb");
  auto plans = stage.run({request}, c->model().init, tino::driver::PlanPolicy::weak);
  REQUIRE_MESSAGE(plans.size() == 1, c->diagnostics().render());
  Planned out{std::move(plans.front()), {}};
  out.pddl = tino::fond::emit_fond_pddl(c->reasoner(), out.plan.init, out.plan.goals, "test",
                                        {"test.kb", goal, from, 20'000, skip_irrelevant_sensing, families});
  return out;
}

struct PolicyOutcome {
  double success = 0;
  bool strong_cyclic = false;
  std::size_t states = 0, worlds = 0;
};

// The solver's policy run in every consistent world of the KB's sensed
// propositions: a drawn outcome is the one whose newly known or recorded
// literals are true in the world.
PolicyOutcome run_in_every_world(Compiled& c, const tino::fond::FondPddl& out) {
  const auto& model = c->model();
  pddl::Problem problem = pddl::load(out.domain, out.problem);
  pddl::StateSpace space = pddl::explore(problem);
  pddl::Policy policy = pddl::solve_strong_cyclic(problem, space);

  tino::planner::WorldModel worlds(c->reasoner());
  // The predicates that say something of the world: (k-S), (fact-S) and their negations.
  struct Literal {
    tino::planner::PropositionId proposition;
    bool value;
  };
  std::vector<std::optional<Literal>> says(problem.predicates.size());
  std::vector<tino::planner::PropositionId> all;
  for (tino::planner::PropositionId p = 0; p < worlds.size(); ++p) {
    all.push_back(p);
    for (bool value : {true, false}) {
      std::string name = lower(model.concept_name(value ? worlds.concept_of(p) : worlds.negation_of(p)));
      for (const char* prefix : {"k-", "fact-"}) {
        if (auto it = problem.predicate_index.find(std::string(prefix) + name); it != problem.predicate_index.end()) says[it->second] = Literal{p, value};
      }
    }
  }
  PolicyOutcome result;
  result.states = space.states.size();
  result.strong_cyclic = policy.avoids_dead_ends;
  for (const auto& [world, probability] : worlds.consistent_worlds(all)) {
    std::vector<bool> value(worlds.size());
    for (const auto& [p, v] : world) value[p] = v;
    auto agrees = [&](std::uint32_t from, std::uint32_t to) {
      for (std::size_t i = 0; i < says.size(); ++i) {
        if (says[i] && space.states[to][i] && !space.states[from][i] && value[says[i]->proposition] != says[i]->value) return false;
      }
      return true;
    };
    pddl::Run run = pddl::run_policy(problem, space, policy, agrees);
    if (run.success) result.success += probability;
    ++result.worlds;
  }
  return result;
}

void check_policy(Compiled& c, const std::string& goal, const std::string& from = "", bool skip_irrelevant_sensing = true) {
  CAPTURE(goal);
  CAPTURE(from);
  Planned planned = plan_and_emit(c, goal, from, skip_irrelevant_sensing);
  PolicyOutcome outcome = run_in_every_world(c, planned.pddl);
  MESSAGE(goal, (from.empty() ? std::string() : " from " + from), ": tinoc ", planned.plan.plan.success_probability,
          ", FOND policy ", outcome.success, " over ", outcome.worlds, " worlds (", outcome.states, " PDDL states)");
  CHECK(outcome.success == doctest::Approx(planned.plan.plan.success_probability).epsilon(1e-9));
  CHECK(outcome.strong_cyclic == planned.plan.plan.strong);
}

// The states a PDDL problem reaches, each as the set of its true atoms, and
// its edges between them: what two encodings must share to be the same
// problem.
struct Reached {
  std::set<std::vector<std::string>> states;
  std::set<std::pair<std::vector<std::string>, std::vector<std::string>>> edges;
};

Reached reached(const std::string& domain, const std::string& problem) {
  pddl::Problem loaded = pddl::load(domain, problem);
  pddl::StateSpace space = pddl::explore(loaded);
  auto atoms = [&](const pddl::State& state) {  // by name: the two encodings declare them in other orders
    std::vector<std::string> names = loaded.true_atoms(state);
    std::sort(names.begin(), names.end());
    return names;
  };
  Reached out;
  for (const pddl::State& state : space.states) out.states.insert(atoms(state));
  for (const pddl::Edge& edge : space.edges) out.edges.insert({atoms(space.states[edge.from]), atoms(space.states[edge.to])});
  return out;
}

// The typed export of `goal`, grounded, against the 0-ary export of the
// same problem: the same states and edges atom for atom, PRP's subset, and
// a policy with tinoc's success probability. Returns how many schemas the
// typed export has.
std::size_t check_typed(Compiled& c, const std::string& goal, const std::string& from = "") {
  CAPTURE(goal);
  CAPTURE(from);
  const tino::fond::FamilyInstances families(c->ast(), c->sources());
  Planned typed = plan_and_emit(c, goal, from, true, &families);
  Planned plain = plan_and_emit(c, goal, from, true);
  REQUIRE(typed.pddl.typed);
  CHECK_FALSE(plain.pddl.typed);
  CHECK(typed.pddl.fluents == plain.pddl.fluents);
  CHECK(typed.pddl.actions == plain.pddl.actions);
  CHECK(typed.pddl.action_schemas < plain.pddl.action_schemas);
  for (const std::string& problem : pddl::prp_subset_violations(typed.pddl.domain, typed.pddl.problem)) FAIL_CHECK(problem);
  const pddl::GroundedText grounded = pddl::ground_typed(typed.pddl.domain, typed.pddl.problem);
  CHECK(grounded.schemas > 0);
  const Reached from_typed = reached(grounded.domain, grounded.problem);
  const Reached from_plain = reached(plain.pddl.domain, plain.pddl.problem);
  CHECK(from_typed.states.size() == from_plain.states.size());
  if (from_typed.states != from_plain.states) {
    std::string typed_only, plain_only;
    for (const auto& state : from_typed.states) {
      if (!from_plain.states.count(state)) typed_only += fmt::format("{{{}}} ", fmt::join(state, " "));
    }
    for (const auto& state : from_plain.states) {
      if (!from_typed.states.count(state)) plain_only += fmt::format("{{{}}} ", fmt::join(state, " "));
    }
    FAIL_CHECK("states differ: typed only " << typed_only.substr(0, 600) << "\nplain only " << plain_only.substr(0, 600));
  }
  CHECK(from_typed.edges == from_plain.edges);
  tino::fond::FondPddl as_ground = typed.pddl;
  as_ground.domain = grounded.domain;
  as_ground.problem = grounded.problem;
  const PolicyOutcome outcome = run_in_every_world(c, as_ground);
  MESSAGE(goal, ": typed, ", grounded.schemas, " schemas for ", grounded.instances, " ground actions; tinoc ",
          typed.plan.plan.success_probability, ", FOND policy ", outcome.success, " over ", outcome.worlds, " worlds");
  CHECK(outcome.success == doctest::Approx(typed.plan.plan.success_probability).epsilon(1e-9));
  CHECK(outcome.strong_cyclic == typed.plan.plan.strong);
  return grounded.schemas;
}

}  // namespace

TEST_CASE("fond-pddl typed: where families allow it, grounded it is the 0-ary export, with tinoc's probability") {
  Compiled office = tino::test::compile_file("kb/office.kb");
  check_typed(office, "Room12");
  check_typed(office, "Room13", "Room12");
  check_typed(office, "Room10 ⊔ Room13");
  Compiled mail = tino::test::compile_file("kb/mail.kb");
  check_typed(mail, "PkgRoom12", "Corridor1 ⊓ PkgRoom10");
  Compiled surveillance = tino::test::compile_file("kb/surveillance.kb");
  check_typed(surveillance, "Corridor1 ⊓ LightRoom10Off", "Corridor1");
}

TEST_CASE("fond-pddl typed: a KB without families keeps the 0-ary export") {
  auto check_untyped = [](Compiled& c, const std::string& goal) {
    CAPTURE(goal);
    const tino::fond::FamilyInstances families(c->ast(), c->sources());
    CHECK(families.empty());
    Planned planned = plan_and_emit(c, goal, "", true, &families);
    CHECK_FALSE(planned.pddl.typed);
    CHECK_FALSE(contains(planned.pddl.domain, ":typing"));
    CHECK(planned.pddl.domain == plan_and_emit(c, goal, "").pddl.domain);
  };
  Compiled robocup = tino::test::compile_file("kb/robocup.kb");
  check_untyped(robocup, "Score");
  // The generated buildings spell every room out, without `for`.
  Compiled building = tino::test::compile(tino::bench::office_building_kb({2, tino::bench::KnowledgeMode::forgotten, false}), "building.kb");
  check_untyped(building, "GoalRoom");
}

TEST_CASE("fond-pddl policies: the thesis's office, Room12 (3/4) and Room13 from Room12 (3/8)") {
  Compiled c = tino::test::compile_file("kb/office.kb");
  check_policy(c, "Room12");
  check_policy(c, "Room13", "Room12");
  check_policy(c, "Room10 ⊔ Room13");  // a goal action per alternative
  // With every sensing action kept, too: sensing what the goal cannot depend on changes nothing.
  check_policy(c, "Room12", "", false);
  check_policy(c, "Room13", "Room12", false);
}

TEST_CASE("fond-pddl policies: the mail robot (3/8), surveillance, robocup, Fig. 6.4") {
  Compiled mail = tino::test::compile_file("kb/mail.kb");
  check_policy(mail, "PkgRoom12", "Corridor1 ⊓ PkgRoom10");
  Compiled surveillance = tino::test::compile_file("kb/surveillance.kb");
  for (const auto& [goal, from] : std::vector<std::pair<std::string, std::string>>{
           {"Room11", "Room10"}, {"Room13", "Room12"}, {"Corridor1 ⊓ LightRoom10Off", "Corridor1"},
           {"Corridor1 ⊓ LightRoom12Off", "Corridor1"}}) {
    check_policy(surveillance, goal, from);
  }
  Compiled robocup = tino::test::compile_file("kb/robocup.kb");
  check_policy(robocup, "Score");
  Compiled two_doors = tino::test::compile_file("kb/two-doors.kb");
  check_policy(two_doors, "Room12");
  Compiled one_open = tino::test::compile_file("kb/two-doors-one-open.kb");
  check_policy(one_open, "Room12");  // strong: the policy never reaches a dead end
}

TEST_CASE("fond-pddl policies: facts implied by two observations made at different times") {
  // One of three doors is open. Door knowledge is forgotten on the way, so
  // after finding A and B closed the robot does not *know* that C is open,
  // but it is a fact of the world: the record says so, sensing C is then
  // deterministic, and the policy is strong as tinoc's plan is. Without the
  // record's closure, C's draw would have a dead-end outcome.
  const char* text = R"(
concept Corridor, Room;
disjoint Corridor, Room;
Hall ≤ Corridor;
AtA ≤ Hall;
AtB ≤ Hall;
AtC ≤ Hall;
disjoint AtA, AtB, AtC;
Goal ≤ Room;
for D in A, B, C {
  moving GoTo$D = GoTo(Door$D);
  Hall ↦ ∃ₖ GoTo$D ⊓ ∀GoTo$D.At$D;
  moving Enter$D = Enter(Door$D);
  sensing Sense$D senses Open$D / Closed$D = SenseDoor(Door$D);
  At$D ⊓ Open$D ↦ ∃ₖ Enter$D ⊓ ∀Enter$D.Goal;
  sense Sense$D when At$D;
}
⊤ ⊑ OpenA ⊔ OpenB ⊔ OpenC;
init Hall;
goal Goal;
)";
  Compiled c = tino::test::compile(text, "three-doors.kb");
  Planned planned = plan_and_emit(c, "Goal", "");
  CHECK(planned.plan.plan.strong);
  CHECK(contains(planned.pddl.domain, "(when (fact-ClosedA) (fact-OpenC))"));
  CHECK(contains(planned.pddl.domain, "(:action SenseC-recall-OpenC"));
  check_policy(c, "Goal");
}

TEST_CASE("fond-pddl policies: generated buildings, door knowledge forgotten and persisting") {
  for (auto mode : {tino::bench::KnowledgeMode::forgotten, tino::bench::KnowledgeMode::persistent}) {
    for (bool one_open : {false, true}) {
      CAPTURE(static_cast<int>(mode));
      CAPTURE(one_open);
      Compiled c = tino::test::compile(tino::bench::office_building_kb({2, mode, one_open}), "building.kb");
      check_policy(c, "GoalRoom");
    }
  }
}

TEST_CASE("fond-pddl: every thesis KB and the buildings stay inside PRP's translator's subset") {
  auto check_subset = [](Compiled& c, const std::string& goal, const std::string& from) {
    CAPTURE(goal);
    Planned planned = plan_and_emit(c, goal, from);
    std::vector<std::string> problems = pddl::prp_subset_violations(planned.pddl.domain, planned.pddl.problem);
    for (const std::string& problem : problems) FAIL_CHECK(problem);
    CHECK_FALSE(contains(planned.pddl.domain, "(or "));
  };
  Compiled office = tino::test::compile_file("kb/office.kb");
  check_subset(office, "Room12", "");
  check_subset(office, "Room10 ⊔ Room13", "");
  Compiled mail = tino::test::compile_file("kb/mail.kb");
  check_subset(mail, "PkgRoom12", "Corridor1 ⊓ PkgRoom10");
  Compiled surveillance = tino::test::compile_file("kb/surveillance.kb");
  check_subset(surveillance, "Corridor1 ⊓ LightRoom10Off", "Corridor1");
  for (const char* path : {"kb/robocup.kb", "kb/two-doors.kb", "kb/two-doors-one-open.kb"}) {
    Compiled c = tino::test::compile_file(path);
    check_subset(c, lower(path).find("robocup") != std::string::npos ? "Score" : "Room12", "");
  }
  for (auto mode : {tino::bench::KnowledgeMode::forgotten, tino::bench::KnowledgeMode::persistent}) {
    Compiled c = tino::test::compile(tino::bench::office_building_kb({20, mode, true}), "building.kb");
    check_subset(c, "GoalRoom", "");
  }
}

TEST_CASE("fond-pddl: the subset check finds what PRP's translator refuses") {
  const char* domain = R"(
(define (domain d) (:requirements :strips :non-deterministic :disjunctive-preconditions)
  (:predicates (p) (q))
  (:derived (q) (p))
  (:action a :parameters () :precondition (or (p) (q)) :effect (and (p) (increase (total-cost) 1.5)))
  (:action a :parameters () :precondition (and) :effect (oneof (p) (oneof (q) (p)))))
)";
  const char* problem = "(define (problem x) (:domain d) (:init) (:goal (or (p) (q))))";
  std::vector<std::string> problems = pddl::prp_subset_violations(domain, problem);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  CAPTURE(all);
  CHECK(contains(all, "requirement :disjunctive-preconditions"));
  CHECK(contains(all, "a derived predicate"));
  CHECK(contains(all, "a precondition: not a conjunction of literals"));
  CHECK(contains(all, "two actions named a"));
  CHECK(contains(all, "oneof inside an outcome"));
  CHECK(contains(all, "(increase (total-cost) <integer>)"));
  CHECK(contains(all, "goal part (or (p) (q)) is not an atom"));
}

TEST_CASE("fond solver: a strong-cyclic policy retries a fair coin, and enters a dead end only when unavoidable") {
  const char* domain = R"(
(define (domain d) (:requirements :strips :non-deterministic)
  (:predicates (start) (tried) (won) (lost))
  (:action flip :parameters () :precondition (start) :effect (oneof (and (won)) (and)))
  (:action gamble :parameters () :precondition (start) :effect (oneof (and (won)) (and (not (start)) (lost))))
  (:action quit :parameters () :precondition (start) :effect (and (not (start)) (lost))))
)";
  pddl::Problem p = pddl::load(domain, "(define (problem x) (:domain d) (:init (start)) (:goal (won)))");
  pddl::StateSpace space = pddl::explore(p);
  pddl::Policy policy = pddl::solve_strong_cyclic(p, space);
  REQUIRE(policy.solves_init);
  CHECK(p.actions[*policy.action[0]].name == "flip");  // gamble and quit may lose
  CHECK(policy.avoids_dead_ends);

  const char* risky = R"(
(define (domain d) (:requirements :strips :non-deterministic)
  (:predicates (start) (won) (lost))
  (:action gamble :parameters () :precondition (start) :effect (oneof (and (won)) (and (not (start)) (lost))))
  (:action quit :parameters () :precondition (start) :effect (and (not (start)) (lost))))
)";
  pddl::Problem q = pddl::load(risky, "(define (problem x) (:domain d) (:init (start)) (:goal (won)))");
  pddl::StateSpace risky_space = pddl::explore(q);
  pddl::Policy gamble = pddl::solve_strong_cyclic(q, risky_space);
  REQUIRE(gamble.solves_init);
  CHECK(q.actions[*gamble.action[0]].name == "gamble");  // quitting is a dead end by choice
  CHECK_FALSE(gamble.avoids_dead_ends);
}
