// tinoc --emit fond-pddl (compiler/fond): the emitted FOND problem, run by an
// independent interpreter (pddl_interpreter.hpp), has exactly the state space
// of tinoc's planner: its beliefs, an FOE state with what the branch has
// observed (planner/planner.hpp). With the world's facts recorded, a PDDL
// state is no longer an FOE state alone: the FOE (the knowledge) is its
// projection onto the (k-...) fluents, and the (fact-...) fluents are the
// observations, closed under the consistent worlds.

#include <doctest/doctest.h>

#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

#include "fond_test_support.hpp"
#include "generator/office_building.hpp"
#include "pddl_interpreter.hpp"
#include "planner/world_model.hpp"

using tino::test::Compiled;
using tino::test::contains;
using tino::test::fond::Emitted;
using tino::test::fond::emit;
using tino::test::fond::lower;
namespace pddl = tino::test::pddl;

namespace {

struct Comparison {
  std::size_t foe_states = 0, foe_states_believed = 0, beliefs = 0, pddl_states = 0, pddl_edges = 0;
};

// The beliefs reachable from init, by a breadth-first search over the FOE
// written here from semantics.md section 3 (not the planner's search): a
// sensing edge whose proposition the observations decide is taken only the
// way they decide it; otherwise both, each observing its value. A belief is
// named by the FOE state's concepts and the decided literals of the
// propositions the PDDL records (`recorded`).
struct BeliefSpace {
  std::map<std::string, std::size_t> names;             // name -> index
  std::set<std::tuple<std::string, std::string, std::string>> edges;  // (from, label, to)
  std::set<tino::foe::StateId> foe_states;
  std::vector<std::string> goal_names;
};

BeliefSpace explore_beliefs(Compiled& c, const Emitted& e, tino::foe::Foe& foe,
                            const std::vector<tino::planner::PropositionId>& recorded, const std::set<std::string>& exported) {
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  tino::planner::WorldModel worlds(reasoner);
  auto decided = [&](tino::planner::PropositionId p, const tino::planner::Observations& observed) -> std::optional<bool> {
    double p_true = worlds.probability_true(p, observed);
    if (p_true >= 1 - 1e-9) return true;
    if (p_true <= 1e-9) return false;
    return std::nullopt;
  };
  auto name_of = [&](tino::foe::StateId s, const tino::planner::Observations& observed) {
    std::set<std::string> names;
    for (auto atom : reasoner.store().get(foe.state(s).knowledge.description).atoms) names.insert("k-" + lower(model.concept_name(atom)));
    for (auto p : recorded) {
      if (auto value = decided(p, observed)) names.insert("fact-" + lower(model.concept_name(*value ? worlds.concept_of(p) : worlds.negation_of(p))));
    }
    std::string text;
    for (const auto& n : names) text += n + " ";
    return text;
  };
  BeliefSpace out;
  std::vector<std::pair<tino::foe::StateId, tino::planner::Observations>> queue{{0, {}}};
  out.names.emplace(name_of(0, {}), 0);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    auto [s, observed] = queue[i];
    const std::string from = name_of(s, observed);
    out.foe_states.insert(s);
    bool goal = false;
    for (auto g : e.goals) goal = goal || reasoner.knows(foe.state(s).knowledge, g);
    if (goal) out.goal_names.push_back(from);
    for (const auto& edge : foe.state(s).edges) {
      const auto& role = model.roles[edge.role];
      const auto& action = model.actions[*role.action];
      std::string label = lower(action.name);
      if (!exported.count(label)) continue;  // sensing the export leaves out (irrelevant to the goal)
      tino::planner::Observations next = observed;
      if (role.polarity != tino::kb::Polarity::none) {
        const bool value = role.polarity == tino::kb::Polarity::positive;
        label += value ? "+" : "-";
        auto p = *worlds.proposition_of(action.proposition);
        auto known = decided(p, observed);
        if (known && *known != value) continue;  // the world answers the other way
        if (!known) {
          next.emplace_back(p, value);
          std::sort(next.begin(), next.end());
        }
      }
      const std::string to = name_of(edge.target, next);
      out.edges.emplace(from, label, to);
      if (out.names.emplace(to, out.names.size()).second) queue.emplace_back(edge.target, std::move(next));
    }
  }
  return out;
}

// The PDDL state space and the belief space compared: the same states
// (fluents = known concepts and recorded facts), the same labelled edges
// (KB action, + / - for a sensing outcome, whether drawn or recalled), the
// same goal states, and (kb-consistent) true throughout. States after a goal
// action (goal-reached) are the goal states again and are left out.
Comparison compare_with_beliefs(Compiled& c, const Emitted& e) {
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  tino::foe::Foe foe(reasoner, e.init);
  REQUIRE(foe.build_all());

  pddl::Problem problem = pddl::load(e.pddl.domain, e.pddl.problem);
  pddl::StateSpace space = pddl::explore(problem);

  // The propositions the PDDL records, from its (fact-...) predicates.
  tino::planner::WorldModel worlds(reasoner);
  std::vector<tino::planner::PropositionId> recorded;
  for (tino::planner::PropositionId p = 0; p < worlds.size(); ++p) {
    if (problem.predicate_index.count("fact-" + lower(model.concept_name(worlds.concept_of(p))))) recorded.push_back(p);
  }
  std::set<std::string> exported;  // the KB actions the PDDL runs
  for (const auto& action : problem.actions) exported.insert(action.name.substr(0, action.name.find('-')));
  BeliefSpace beliefs = explore_beliefs(c, e, foe, recorded, exported);

  const bool consistency = problem.predicate_index.count("kb-consistent") != 0;
  const auto goal_reached = problem.predicate_index.find("goal-reached");
  auto after_goal = [&](std::uint32_t s) { return goal_reached != problem.predicate_index.end() && space.states[s][goal_reached->second]; };
  std::vector<std::string> name(space.states.size());
  std::set<std::string> pddl_names;
  for (std::uint32_t id = 0; id < space.states.size(); ++id) {
    if (after_goal(id)) continue;
    std::set<std::string> names;
    for (const auto& atom : problem.true_atoms(space.states[id])) {
      if (atom != "kb-consistent") names.insert(atom);
    }
    for (const auto& n : names) name[id] += n + " ";
    if (consistency) CHECK(space.states[id][problem.predicate_index.at("kb-consistent")] == 1);
    if (!beliefs.names.count(name[id])) {
      FAIL_CHECK("a PDDL state that is no belief: ", name[id]);
      return {};
    }
    CHECK_MESSAGE(pddl_names.insert(name[id]).second, "two PDDL states named ", name[id]);
  }
  CHECK(beliefs.names.at(name.front()) == 0);  // init is init
  CHECK(pddl_names.size() == beliefs.names.size());  // onto

  std::set<std::string> goal_names(beliefs.goal_names.begin(), beliefs.goal_names.end());
  std::set<std::tuple<std::string, std::string, std::string>> pddl_edges;
  std::size_t edges = 0;
  for (const auto& edge : space.edges) {
    if (after_goal(edge.from)) continue;
    const std::string& action = problem.actions[edge.action].name;
    if (tino::test::fond::is_goal_action(action)) {
      CHECK_MESSAGE(goal_names.count(name[edge.from]), "a goal action where the goal is not known: ", name[edge.from]);
      continue;
    }
    ++edges;
    pddl_edges.emplace(name[edge.from], tino::test::fond::edge_label(model, action, edge.outcome), name[edge.to]);
  }
  for (std::uint32_t id = 0; id < space.states.size(); ++id) {
    if (after_goal(id)) continue;
    bool goal = problem.goal.holds(space.states[id]);
    if (goal_reached != problem.predicate_index.end()) {  // a goal action applies
      goal = false;
      for (const auto& action : problem.actions) {
        goal = goal || (tino::test::fond::is_goal_action(action.name) && action.precondition.holds(space.states[id]));
      }
    }
    CHECK_MESSAGE(goal == (goal_names.count(name[id]) == 1), "goal differs in ", name[id]);
  }
  int shown = 0;
  for (const auto& [from, label, to] : beliefs.edges) {
    if (!pddl_edges.count({from, label, to}) && shown++ < 3) FAIL_CHECK("a belief edge the PDDL lacks: ", from, " -", label, "-> ", to);
  }
  CHECK(pddl_edges == beliefs.edges);
  MESSAGE(foe.size(), " FOE states (", beliefs.foe_states.size(), " of them in some belief), ", beliefs.names.size(),
          " beliefs, ", pddl_names.size(), " PDDL states, ", edges, " PDDL edges");
  return {foe.size(), beliefs.foe_states.size(), beliefs.names.size(), pddl_names.size(), edges};
}

}  // namespace

TEST_CASE("fond-pddl: two-doors.kb, the FOE's 20 states with what has been observed") {
  Compiled c = tino::test::compile_file("kb/two-doors.kb");
  Emitted e = emit(c);
  Comparison r = compare_with_beliefs(c, e);
  CHECK(r.foe_states == 20);
  CHECK(r.foe_states_believed == 20);  // every knowledge state arises in a consistent world
  // Sensing is one nondeterministic action; door knowledge is kept by not deleting it.
  CHECK(contains(e.pddl.domain, "(oneof"));
  CHECK(contains(e.pddl.domain, "(:action SenseOpenDoor4"));
  CHECK(contains(e.pddl.problem, "(:goal (k-Room12))"));
  CHECK(contains(e.pddl.domain, "P(OpenDoor4) = 0.5"));
}

TEST_CASE("fond-pddl: two-doors-one-open.kb compiles the disjunction into the sensing outcomes") {
  Compiled c = tino::test::compile_file("kb/two-doors-one-open.kb");
  Emitted e = emit(c);
  compare_with_beliefs(c, e);
  // Sensing Door4 closed makes Door8 known open (⊤ ⊑ OpenDoor4 ⊔ OpenDoor8).
  CHECK(contains(e.pddl.domain, "(k-OpenDoor8)"));
}

TEST_CASE("fond-pddl: office.kb, the FOE's 424 states with what has been observed") {
  Compiled c = tino::test::compile_file("kb/office.kb");
  Emitted e = emit(c, "office");
  Comparison r = compare_with_beliefs(c, e);
  CHECK(r.foe_states == 424);
  // ClosedDoor knowledge is forgotten, the fact is not: more beliefs than knowledge states.
  CHECK(r.pddl_states > r.foe_states);
  CHECK(contains(e.pddl.domain, "(fact-ClosedDoor4)"));
  CHECK(contains(e.pddl.domain, "(define (domain tino-office)"));
}

namespace {

Comparison compare_building(int corridors, tino::bench::KnowledgeMode mode, bool one_open) {
  Compiled c = tino::test::compile(tino::bench::office_building_kb({corridors, mode, one_open}), "building.kb");
  Emitted e = emit(c, "building");
  Comparison r = compare_with_beliefs(c, e);
  MESSAGE("N=", corridors, " mode ", mode == tino::bench::KnowledgeMode::forgotten ? "(a)" : "(b)", std::string(one_open ? " one door open" : ""),
          ": ", r.pddl_states, " states, ", r.pddl_edges, " edges");
  return r;
}

}  // namespace

TEST_CASE("fond-pddl: generated building N=1, mode (a), door knowledge forgotten") {
  // Forgotten door knowledge is recorded as facts: at N = 2 the 53 FOE states
  // are 138,510 beliefs (each door's fact), too many for a quick test.
  compare_building(1, tino::bench::KnowledgeMode::forgotten, false);
  compare_building(1, tino::bench::KnowledgeMode::forgotten, true);
}

TEST_CASE("fond-pddl: generated building N=1, mode (b), door knowledge persisting") {
  // Knowing is recording here: no (fact-...) fluents, the beliefs are the FOE's
  // states (at N = 2, 82,377 of them: 20 s of a 2-core machine, left out).
  Comparison r = compare_building(1, tino::bench::KnowledgeMode::persistent, false);
  CHECK(r.pddl_states == r.foe_states);
  CHECK(r.pddl_states > 1'000);
}

TEST_CASE("fond-pddl: generated building N=1, mode (b), at least one goal door open") {
  compare_building(1, tino::bench::KnowledgeMode::persistent, true);
}

TEST_CASE("fond-pddl: robocup.kb, the mail robot (role-specific persistence), surveillance.kb") {
  for (const char* path : {"kb/robocup.kb", "kb/mail.kb"}) {
    CAPTURE(path);
    Compiled c = tino::test::compile_file(path);
    Emitted e = emit(c);
    compare_with_beliefs(c, e);
  }
  // With irrelevant sensing left out (every sensing kept: 28,575 beliefs, 90 s
  // under ASan): the belief search skips the same sensing actions.
  Compiled c = tino::test::compile_file("kb/surveillance.kb");
  Emitted e = emit(c, "test", true);
  Comparison r = compare_with_beliefs(c, e);
  CHECK(r.pddl_states < r.foe_states);
}

TEST_CASE("fond-pddl: definitions, ⊤ rules, notₖ on a moving action and rules joining kept and new knowledge") {
  // Hall is recognised from Corridor (an effect) and Lit (kept); Safe needs
  // Room (an effect) and Lit; Wait is enabled only while Open is unknown;
  // the disjunction makes Dark imply Open and Shut imply Lit.
  const char* text = R"(
concept Corridor, Room, Safe, Calm;
disjoint Corridor, Room;
moving Enter = Enter();
moving Leave = Leave();
moving Wait = Wait();
sensing SenseLight senses Lit / Dark = Look();
sensing SenseDoor senses Open / Shut = LookDoor();
Hall ≐ Corridor ⊓ Lit;
Corridor ↦ ∃ₖ Enter ⊓ ∀Enter.Room;
Room ⊓ Open ↦ ∃ₖ Leave ⊓ ∀Leave.Corridor;
Room ⊓ notₖ Open ↦ ∃ₖ Wait;
Room ↦ ∀Wait.Room;
Hall ↦ ∀Enter.Calm;
⊤ ↦ Calm;
sense SenseLight when Corridor;
sense SenseDoor when Room;
persist Lit, Dark, Open through moving;
Room ⊓ Lit ↦ Safe;
⊤ ⊑ Open ⊔ Lit;
init Corridor;
goal Safe;
)";
  Compiled c = tino::test::compile(text, "synthetic.kb");
  Emitted e = emit(c, "synthetic");
  Comparison r = compare_with_beliefs(c, e);
  MESSAGE(r.pddl_states, " states, ", r.pddl_edges, " edges");
  CHECK(r.pddl_states > 5);
  CHECK(contains(e.pddl.domain, ":negative-preconditions"));
  CHECK(contains(e.pddl.domain, "(k-Hall)"));
}
