// Provenance (explain/): every atom of every state of the thesis's FOEs has a
// well-founded derivation that matches the KB's rules, tracing does not
// change what a state knows, and executability agrees with the FOE's edges.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "compiler/compile_helpers.hpp"
#include "explain/derivation.hpp"
#include "explain/render.hpp"
#include "explain/replay.hpp"

namespace {

using namespace tino;
using explain::Derivation;
using Kind = explain::Derivation::Kind;

std::set<kb::ConceptId> as_set(const std::vector<kb::ConceptId>& v) { return {v.begin(), v.end()}; }

std::set<kb::ConceptId> premise_concepts(const Derivation& d) {
  std::set<kb::ConceptId> out;
  for (const Derivation& p : d.premises) out.insert(p.concept_id);
  return out;
}

// Checks one derivation step against the KB and the replayed states, and
// its premises recursively; counts the steps of each kind. Failures are
// collected as text (the FOEs have millions of steps: one doctest assertion
// each would be most of the test's time).
struct StepChecker {
  const explain::Replay& replay;
  std::map<Kind, int>& kinds;
  std::vector<std::string>& failures;

  void expect(bool condition, const Derivation& d, const char* what) {
    if (condition || failures.size() > 20) return;
    const kb::Model& model = replay.reasoner().model();
    failures.push_back(fmt::format("{} in state {} (kind {}): {}", model.concept_name(d.concept_id), d.state,
                                   static_cast<int>(d.kind), what));
  }

  void check(const Derivation& d) {
    const kb::Model& model = replay.reasoner().model();
    const auto& states = replay.states();
    ++kinds[d.kind];
    if (d.state >= states.size()) return expect(false, d, "state out of range");
    expect(states[d.state].knows(replay.reasoner(), d.concept_id), d, "not known in its state");
    switch (d.kind) {
      case Kind::initial:
        expect(d.state == 0, d, "initial outside init");
        break;
      case Kind::told: {
        if (!d.source_concept || d.premises.size() != 1) return expect(false, d, "told without one source");
        const auto& told = model.told[*d.source_concept].atoms;
        expect(d.premises.front().concept_id == *d.source_concept, d, "told premise is not its source");
        expect(std::count(told.begin(), told.end(), d.concept_id) == 1, d, "source's told parents do not name it");
        break;
      }
      case Kind::definition:
        expect(model.concepts[d.concept_id].kind == kb::ConceptKind::defined, d, "definition of a primitive");
        expect(premise_concepts(d) == as_set(model.told[d.concept_id].atoms), d, "premises are not the definition");
        break;
      case Kind::rule: {
        if (!d.rule) return expect(false, d, "rule without a rule");
        const kb::Rule& rule = model.rules[*d.rule];
        expect(premise_concepts(d) == as_set(rule.lhs.atoms), d, "premises are not the rule's condition");
        expect(std::count(rule.rhs.atoms.begin(), rule.rhs.atoms.end(), d.concept_id) == 1, d, "the rule does not conclude it");
        break;
      }
      case Kind::effect:
      case Kind::sensed: {
        if (!d.role || d.state == 0) return expect(false, d, "effect without an action");
        expect(states[d.state].via == d.role, d, "not the action taken into the state");
        expect(d.kind != Kind::sensed || model.roles[*d.role].polarity != kb::Polarity::none, d, "sensed by a moving action");
        if (d.rule) {
          const kb::Rule& rule = model.rules[*d.rule];
          expect(std::any_of(rule.rhs.alls.begin(), rule.rhs.alls.end(), [&](const kb::All& all) { return all.role == *d.role; }), d,
                 "the rule has no ∀ on the action");
          expect(premise_concepts(d) == as_set(rule.lhs.atoms), d, "premises are not the rule's condition");
        }
        for (const Derivation& p : d.premises) expect(p.state == d.state - 1, p, "effect premise not in the state before");
        break;
      }
      case Kind::kept:
        expect(d.since < d.state && d.kept_through.size() == d.state - d.since, d, "kept through the wrong actions");
        if (d.premises.size() != 1) return expect(false, d, "kept without its origin");
        expect(d.premises.front().state == d.since && d.premises.front().kind != Kind::kept, d, "kept origin is wrong");
        break;
      case Kind::carried:
        expect(false, d, "an atom with no derivation");
        break;
      case Kind::repeated:
        expect(d.premises.empty(), d, "a repeated step with premises");
        break;
    }
    for (const Derivation& p : d.premises) {
      if (d.kind != Kind::effect && d.kind != Kind::sensed && d.kind != Kind::kept) expect(p.state == d.state, p, "premise in another state");
      check(p);
    }
  }
};

// For each state of the whole FOE: replays its path, checks that it reaches
// the FOE's state, and checks every atom's derivation.
std::map<Kind, int> check_every_state(const std::string& path, std::map<Kind, int>& kinds) {
  auto c = test::compile_file(path);
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, foe::Foe::default_max_states));
  std::vector<std::string> failures;
  std::size_t steps = 0;
  for (foe::StateId id = 0; id < c->foe().size(); ++id) {
    CAPTURE(id);
    explain::Replay replay(c->reasoner(), *c->model().init);
    const std::vector<kb::RoleId> roles = c->foe().path_to(id);
    REQUIRE(replay.follow(roles) == roles.size());
    REQUIRE(replay.last().knowledge.description == c->foe().state(id).knowledge.description);
    REQUIRE(replay.last().knowledge.executable == c->foe().state(id).knowledge.executable);
    StepChecker checker{replay, kinds, failures};
    for (kb::ConceptId atom : c->reasoner().store().get(c->foe().state(id).knowledge.description).atoms) {
      checker.check(explain::derive(replay, replay.states().size() - 1, atom));
      ++steps;
    }
  }
  CHECK_MESSAGE(failures.empty(), fmt::format("{}", fmt::join(failures, "\n")));
  CHECK(steps > 0);
  return kinds;
}

}  // namespace

TEST_CASE("every atom of every state of the thesis KBs' FOEs has a derivation that matches the KB") {
  std::map<Kind, int> kinds;
  for (const char* kb : {"kb/office.kb", "kb/two-doors.kb", "kb/two-doors-one-open.kb", "kb/mail.kb", "kb/surveillance.kb"}) {
    CAPTURE(kb);
    check_every_state(kb, kinds);
  }
  // Together they go through each kind of step but definitions (none has one:
  // the test below covers them).
  for (Kind kind : {Kind::initial, Kind::told, Kind::rule, Kind::effect, Kind::sensed, Kind::kept}) {
    CAPTURE(static_cast<int>(kind));
    CHECK(kinds[kind] > 0);
  }
}

namespace {

const char* two_doors = R"(
concept Corridor1, Room;
Room12 ≤ Room;
CloseToDoor4 ≤ Corridor1;
Inside ≐ Room ⊓ OpenDoor4;
moving FollowC1ToD4;
moving EnterD4;
sensing SenseOpenDoor4 senses OpenDoor4 / ClosedDoor4;
Corridor1 ↦ ∃ₖ FollowC1ToD4 ⊓ ∀FollowC1ToD4.CloseToDoor4;
CloseToDoor4 ⊓ OpenDoor4 ↦ ∃ₖ EnterD4 ⊓ ∀EnterD4.Room12;
sense SenseOpenDoor4 when CloseToDoor4;
persist OpenDoor4 through moving;
init Corridor1;
)";

kb::RoleId role(test::Compiled& c, const char* name) { return *c->model().find_role(name); }
kb::ConceptId concept_named(test::Compiled& c, const char* name) { return *c->model().find_concept(name); }

}  // namespace

TEST_CASE("a defined concept after entering a room: definition, told parent, effect, sensing and persistence") {
  auto c = test::compile(two_doors);
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  explain::Replay replay(c->reasoner(), *c->model().init);
  REQUIRE(replay.follow({role(c, "FollowC1ToD4"), role(c, "SenseOpenDoor4+"), role(c, "EnterD4")}) == 3);
  const Derivation inside = explain::derive(replay, 3, concept_named(c, "Inside"));
  CHECK(inside.kind == Kind::definition);
  REQUIRE(inside.premises.size() == 2);
  const Derivation& room = inside.premises[0];
  CHECK(room.kind == Kind::told);
  REQUIRE(room.premises.size() == 1);
  const Derivation& room12 = room.premises[0];
  CHECK(room12.kind == Kind::effect);
  CHECK(room12.role == role(c, "EnterD4"));
  CHECK(c->model().rules[*room12.rule].loc.begin == std::string(two_doors).find("CloseToDoor4 ⊓ OpenDoor4 ↦"));
  const Derivation& open = inside.premises[1];
  CHECK(open.kind == Kind::kept);
  CHECK(open.since == 2);
  CHECK(open.persistence.has_value());
  REQUIRE(open.premises.size() == 1);
  // Explained once inside Room12's derivation already (its effect's condition in state 2).
  CHECK(open.premises[0].kind == Kind::repeated);

  const std::string tree = explain::Renderer(c->model(), c->sources(), {"init", "s1", "s2", "s3"}, c->model().init->loc)
                               .tree(inside);
  CHECK(tree.find("`Inside` in s3: its definition holds (test.kb:5:1)") == 0);
  CHECK(tree.find("sensed, the outcome `SenseOpenDoor4+` taken in s1") != std::string::npos);
  CHECK(tree.find("known since s2, kept through EnterD4 (by `persist`)") != std::string::npos);
}

TEST_CASE("executability agrees with the FOE's edges, and says what a blocked action lacks") {
  auto c = test::compile_file("kb/office.kb");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  REQUIRE(c->make_foe(std::nullopt, true, foe::Foe::default_max_states));
  const kb::Model& model = c->model();
  for (foe::StateId id = 0; id < c->foe().size(); ++id) {
    explain::Replay replay(c->reasoner(), *model.init);
    replay.follow(c->foe().path_to(id));
    const std::size_t last = replay.states().size() - 1;
    for (kb::ActionId a = 0; a < model.actions.size(); ++a) {
      const explain::Executability e = explain::executability(replay, last, a);
      const auto& edges = c->foe().state(id).edges;
      const bool edge = std::any_of(edges.begin(), edges.end(), [&](const foe::Edge& x) { return model.roles[x.role].action == a; });
      CAPTURE(id);
      CAPTURE(model.actions[a].name);
      CHECK(e.executable == edge);
      if (!e.rule) {
        CHECK_FALSE(e.executable);
        // Every blocked rule lacks something the state really does not know.
        for (const explain::Blocked& b : e.blocked) {
          for (kb::ConceptId missing : b.missing) CHECK_FALSE(replay.last().knows(c->reasoner(), missing));
          for (kb::ConceptId known : b.known_not_known) {
            auto complement = model.concepts[known].complement;
            CHECK((replay.last().knows(c->reasoner(), known) || (complement && replay.last().knows(c->reasoner(), *complement))));
          }
        }
      }
    }
  }
}

TEST_CASE("a concept no state knows: what could conclude it, and what is missing") {
  auto c = test::compile(two_doors);
  REQUIRE(c.ok);
  explain::Replay replay(c->reasoner(), *c->model().init);
  REQUIRE(replay.follow({role(c, "FollowC1ToD4")}) == 1);
  const auto candidates = explain::absence(replay, 1, concept_named(c, "Inside"));
  REQUIRE(candidates.size() == 1);
  CHECK(candidates[0].kind == explain::Blocked::Kind::definition);
  CHECK(as_set(candidates[0].missing) == std::set{concept_named(c, "Room"), concept_named(c, "OpenDoor4")});
  const auto room12 = explain::absence(replay, 1, concept_named(c, "Room12"));
  REQUIRE(room12.size() == 1);
  CHECK(room12[0].kind == explain::Blocked::Kind::effect);
  CHECK(room12[0].role == role(c, "EnterD4"));
}

TEST_CASE("a replay stops at an action the state cannot take, and at a sensed proposition") {
  auto c = test::compile(two_doors);
  REQUIRE(c.ok);
  explain::Replay replay(c->reasoner(), *c->model().init);
  CHECK(replay.follow({role(c, "EnterD4")}) == 0);
  CHECK(replay.follow({role(c, "FollowC1ToD4"), role(c, "SenseOpenDoor4-"), role(c, "SenseOpenDoor4+")}) == 2);
  CHECK(replay.states().size() == 3);
}

TEST_CASE("a clash has a derivation for each of its two concepts") {
  auto c = test::compile(R"(
concept Corridor1, Dark, Room;
Room12 ≤ Room;
disjoint Dark, Room;
moving Enter;
Corridor1 ↦ ∃ₖ Enter ⊓ ∀Enter.Room12;
Corridor1 ↦ ∀Enter.Dark;
init Corridor1;
)");
  REQUIRE_MESSAGE(c.ok, c.diagnostics);
  explain::Replay replay(c->reasoner(), *c->model().init);
  REQUIRE(replay.follow({role(c, "Enter")}) == 1);
  REQUIRE(replay.last().knowledge.clash);
  const auto both = explain::derive(replay, 1, {concept_named(c, "Dark"), concept_named(c, "Room")});
  CHECK(both[0].kind == Kind::effect);
  CHECK(both[1].kind == Kind::told);
  CHECK(both[1].premises.at(0).kind == Kind::effect);
  // Corridor1 explains both effects: once, then `repeated`.
  CHECK(both[0].premises.at(0).kind == Kind::initial);
  CHECK(both[1].premises.at(0).premises.at(0).kind == Kind::repeated);
}

TEST_CASE("tracing a closure does not change what the state knows") {
  auto c = test::compile_file("kb/office.kb");
  REQUIRE(c.ok);
  REQUIRE(c->make_foe(std::nullopt, true, foe::Foe::default_max_states));
  for (foe::StateId id = 0; id < c->foe().size(); ++id) {
    const auto& state = c->foe().state(id).knowledge;
    reasoner::ClosureTrace trace;
    const reasoner::Knowledge traced = c->reasoner().close_state_traced(c->reasoner().store().get(state.description), trace);
    CHECK(traced.description == state.description);
    CHECK(traced.executable == state.executable);
    CHECK(trace.atoms.size() == c->reasoner().store().get(state.description).atoms.size());
  }
}
