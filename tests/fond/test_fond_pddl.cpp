// tinoc --emit fond-pddl (compiler/fond): the emitted FOND problem, run by an
// independent interpreter (pddl_interpreter.hpp), has exactly the FOE's state
// space: same states (fluents = known concepts), same edges, same goal states.

#include <doctest/doctest.h>

#include <chrono>
#include <set>
#include <tuple>
#include <unordered_map>

#include "../compiler/compile_helpers.hpp"
#include "fond/fond_pddl.hpp"
#include "generator/office_building.hpp"
#include "pddl_interpreter.hpp"

using tino::test::Compiled;
using tino::test::contains;
namespace pddl = tino::test::pddl;

namespace {

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

struct Emitted {
  tino::fond::FondPddl pddl;
  std::vector<tino::reasoner::NfId> goals;
  tino::reasoner::NormalForm init;
};

Emitted emit(Compiled& c, const std::string& name = "test") {
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  REQUIRE(!model.goals.empty());
  // The last goal of the KB, from its own initial state if it has one.
  const auto& goal = model.goals.back();
  REQUIRE((goal.from || model.init));
  Emitted e;
  e.init = reasoner.store().get(reasoner.normalize(goal.from ? *goal.from : *model.init));
  e.goals.push_back(reasoner.normalize(goal.alternatives.front()));
  e.pddl = tino::fond::emit_fond_pddl(reasoner, e.init, e.goals, name, {"test.kb", "", "", 20'000});
  return e;
}

struct Comparison {
  std::size_t foe_states = 0, foe_edges = 0, pddl_states = 0, pddl_edges = 0;
};

// The FOE and the PDDL state space compared: every PDDL state's fluents
// (without kb-consistent) name the concepts of exactly one FOE state, that
// correspondence is a bijection, and it maps the labelled edges (action, and
// + / - for a sensing outcome) and the goal states of one onto the other.
Comparison compare_with_foe(Compiled& c, const Emitted& e) {
  auto& reasoner = c->reasoner();
  const auto& model = c->model();
  tino::foe::Foe foe(reasoner, e.init);
  REQUIRE(foe.build_all());

  pddl::Problem problem = pddl::load(e.pddl.domain, e.pddl.problem);
  pddl::StateSpace space = pddl::explore(problem);

  std::unordered_map<std::string, tino::foe::StateId> foe_by_text;
  std::vector<std::string> foe_texts;
  for (tino::foe::StateId id = 0; id < foe.size(); ++id) {
    std::set<std::string> names;
    for (auto atom : reasoner.store().get(foe.state(id).knowledge.description).atoms) {
      names.insert("k-" + lower(model.concept_name(atom)));
    }
    std::string text;
    for (const auto& n : names) text += n + " ";
    foe_texts.push_back(text);
    CHECK_MESSAGE(foe_by_text.emplace(text, id).second, "two FOE states know ", text);
  }
  const bool consistency = problem.predicate_index.count("kb-consistent") != 0;
  std::vector<tino::foe::StateId> image;  // PDDL state -> FOE state
  std::set<tino::foe::StateId> covered;
  for (std::uint32_t id = 0; id < space.states.size(); ++id) {
    std::set<std::string> names;
    for (const auto& atom : problem.true_atoms(space.states[id])) {
      if (atom != "kb-consistent") names.insert(atom);
    }
    std::string text;
    for (const auto& n : names) text += n + " ";
    if (consistency) CHECK(space.states[id][problem.predicate_index.at("kb-consistent")] == 1);
    auto it = foe_by_text.find(text);
    if (it == foe_by_text.end()) {
      FAIL_CHECK("a PDDL state the FOE does not have: ", text);
      return {foe.size(), foe.edge_count(), space.states.size(), space.edges.size()};
    }
    image.push_back(it->second);
    covered.insert(it->second);
    bool foe_goal = false;
    for (auto g : e.goals) foe_goal = foe_goal || reasoner.knows(foe.state(it->second).knowledge, g);
    CHECK_MESSAGE(problem.goal.holds(space.states[id]) == foe_goal, "goal differs in ", text);
  }
  CHECK(image.front() == 0);  // init is init
  CHECK(covered.size() == space.states.size());  // injective
  CHECK(space.states.size() == foe.size());      // and onto

  using LabelledEdge = std::tuple<tino::foe::StateId, std::string, tino::foe::StateId>;
  std::set<LabelledEdge> foe_edges, pddl_edges;
  for (tino::foe::StateId id = 0; id < foe.size(); ++id) {
    for (const auto& edge : foe.state(id).edges) {
      const auto& role = model.roles[edge.role];
      std::string label = lower(model.actions[*role.action].name);
      if (role.polarity == tino::kb::Polarity::positive) label += "+";
      if (role.polarity == tino::kb::Polarity::negative) label += "-";
      foe_edges.emplace(id, std::move(label), edge.target);
    }
  }
  for (const auto& edge : space.edges) {
    const auto& action = problem.actions[edge.action];
    std::string label = action.name;
    if (action.outcomes.size() == 2) label += edge.outcome == 0 ? "+" : "-";
    pddl_edges.emplace(image[edge.from], std::move(label), image[edge.to]);
  }
  CHECK(space.edges.size() == foe.edge_count());
  CHECK(pddl_edges.size() == space.edges.size());
  int shown = 0;
  for (const auto& [from, label, to] : foe_edges) {
    if (!pddl_edges.count({from, label, to}) && shown++ < 3) {
      FAIL_CHECK("an FOE edge the PDDL lacks: ", foe_texts[from], " -", label, "-> ", foe_texts[to]);
    }
  }
  CHECK(pddl_edges == foe_edges);
  return {foe.size(), foe.edge_count(), space.states.size(), space.edges.size()};
}

}  // namespace

TEST_CASE("fond-pddl: two-doors.kb has the FOE's 20 states and 36 edges") {
  Compiled c = tino::test::compile_file("kb/two-doors.kb");
  Emitted e = emit(c);
  Comparison r = compare_with_foe(c, e);
  CHECK(r.pddl_states == 20);
  CHECK(r.pddl_edges == 36);
  // Sensing is one nondeterministic action; door knowledge is kept by not deleting it.
  CHECK(contains(e.pddl.domain, "(oneof"));
  CHECK(contains(e.pddl.domain, "(:action SenseOpenDoor4"));
  CHECK(contains(e.pddl.problem, "(:goal (k-Room12))"));
  CHECK(contains(e.pddl.domain, "P(OpenDoor4) = 0.5"));
}

TEST_CASE("fond-pddl: two-doors-one-open.kb compiles the disjunction into the sensing outcomes") {
  Compiled c = tino::test::compile_file("kb/two-doors-one-open.kb");
  Emitted e = emit(c);
  compare_with_foe(c, e);
  // Sensing Door4 closed makes Door8 known open (⊤ ⊑ OpenDoor4 ⊔ OpenDoor8).
  CHECK(contains(e.pddl.domain, "(k-OpenDoor8)"));
}

TEST_CASE("fond-pddl: office.kb has the FOE's 424 states") {
  Compiled c = tino::test::compile_file("kb/office.kb");
  Emitted e = emit(c, "office");
  Comparison r = compare_with_foe(c, e);
  CHECK(r.pddl_states == 424);
  CHECK(contains(e.pddl.domain, "(define (domain tino-office)"));
}

namespace {

Comparison compare_building(int corridors, tino::bench::KnowledgeMode mode, bool one_open) {
  Compiled c = tino::test::compile(tino::bench::office_building_kb({corridors, mode, one_open}), "building.kb");
  Emitted e = emit(c, "building");
  Comparison r = compare_with_foe(c, e);
  MESSAGE("N=", corridors, " mode ", mode == tino::bench::KnowledgeMode::forgotten ? "(a)" : "(b)", std::string(one_open ? " one door open" : ""),
          ": ", r.pddl_states, " states, ", r.pddl_edges, " edges");
  return r;
}

}  // namespace

TEST_CASE("fond-pddl: generated building N=2, mode (a), door knowledge forgotten") {
  compare_building(2, tino::bench::KnowledgeMode::forgotten, false);
  compare_building(2, tino::bench::KnowledgeMode::forgotten, true);
}

TEST_CASE("fond-pddl: generated building N=2, mode (b), door knowledge persisting") {
  compare_building(2, tino::bench::KnowledgeMode::persistent, false);  // 82,377 states
}

TEST_CASE("fond-pddl: generated building N=1, mode (b), at least one goal door open") {
  compare_building(1, tino::bench::KnowledgeMode::persistent, true);
}

TEST_CASE("fond-pddl: robocup.kb, the mail robot (role-specific persistence), surveillance.kb") {
  for (const char* path : {"kb/robocup.kb", "kb/mail.kb", "kb/surveillance.kb"}) {
    CAPTURE(path);
    Compiled c = tino::test::compile_file(path);
    Emitted e = emit(c);
    compare_with_foe(c, e);
  }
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
  Comparison r = compare_with_foe(c, e);
  MESSAGE(r.pddl_states, " states, ", r.pddl_edges, " edges");
  CHECK(r.pddl_states > 5);
  CHECK(contains(e.pddl.domain, ":negative-preconditions"));
  CHECK(contains(e.pddl.domain, "(k-Hall)"));
}
