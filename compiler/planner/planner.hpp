#pragma once
// Conditional plan extraction (semantics.md section 3).
//
// The planner searches beliefs: an FOE state together with what the branch
// has observed. (The FOE state may forget a sensed value after a moving
// action; the plan does not: a second sensing of it returns the first value.)
// From a belief, a plan is a cheapest deterministic path (moving actions,
// and sensing whose outcome is already decided) to either a goal state or a
// state where it senses an undecided proposition and splits. Every split
// decides one more proposition, so the recursion is finite; results are
// memoised per belief. A plan is compared by success probability, then
// expected cost, then worst-case cost, then declaration order (the first
// option found among equals is kept, and options are generated in
// declaration order).
//
// The FOE is expanded lazily: only the states the search reaches are built.
// Sensing actions whose proposition the goal cannot depend on (the reasoner's
// relevance analysis, relevance.hpp) are not tried: without that, every door
// of a building is a branch point and the search is exponential in them.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "foe/foe.hpp"
#include "planner/world_model.hpp"

namespace tino::planner {

struct Value {
  double success = 0;
  double expected_cost = 0;
  double worst_cost = 0;
};

// Is `a` a better plan value than `b`?
bool better(const Value& a, const Value& b);

struct PlanTree {
  enum class Kind { action, sense, success, fail };
  Kind kind = Kind::fail;
  kb::ActionId action = 0;
  foe::StateId state = 0;           // where the step starts
  std::vector<PlanTree> next;       // action: 1; sense: {true branch, false branch}
};

struct PlannerStats {
  std::size_t beliefs = 0;          // distinct (state, observations) solved
  std::size_t foe_states = 0;       // FOE states built by the end of the search
  std::size_t sensed_propositions = 0;    // ... of the KB's
  std::size_t irrelevant_propositions = 0;  // never sensed: the goal cannot depend on them
};

struct PlannerOptions {
  // Off only to check the analysis against the exhaustive search.
  bool skip_irrelevant_sensing = true;
  // Off: the FOE does not build the outcome states of the sensing the search
  // skips (about half the states of the benchmark's buildings). The FOE is
  // then the planner's own, not one to show or to plan other goals on.
  bool build_skipped_outcomes = true;
  // Actions never tried from a state that knows the description: on-board
  // replanning excludes an action where it failed (docs/replanning.md).
  std::vector<std::pair<reasoner::NfId, kb::ActionId>> excluded;
};

class Planner {
 public:
  // The goal is reached in a state that knows one of `goals` (a disjunction
  // of conjunctions: `OpenDoor4 ⊔ ClosedDoor4` is "know whether Door4 is open").
  Planner(foe::Foe& foe, std::vector<reasoner::NfId> goals, const WorldModel& worlds, PlannerOptions options = {});

  // The best plan from `start`, or nothing when the FOE failed (clash, state
  // limit: see foe.problem()).
  std::optional<PlanTree> plan(foe::StateId start, Value& value);
  // The same for a belief that has already observed `observed` (sorted):
  // the robot replanning with what it sensed on the way.
  std::optional<PlanTree> plan(foe::StateId start, Value& value, const Observations& observed);
  PlannerStats stats() const;
  // Why the relevance analysis did not apply (every sensing is tried), or empty.
  const std::string& relevance_not_analysed() const { return relevance_not_analysed_; }

 private:
  struct Decision {
    enum class Kind { fail, goal, sense } kind = Kind::fail;
    std::vector<foe::Edge> path;    // from the belief's state to where it decides
    kb::ActionId sensing = 0;
    PropositionId proposition = 0;
    foe::StateId positive = 0, negative = 0;
    Value value;
  };
  struct Key {
    foe::StateId state;
    Observations observed;
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const noexcept;
  };

  const Decision* solve(foe::StateId state, const Observations& observed);
  PlanTree build(foe::StateId state, const Observations& observed);

  foe::Foe& foe_;
  std::vector<reasoner::NfId> goals_;
  const WorldModel& worlds_;
  std::vector<std::optional<PropositionId>> proposition_of_concept_;
  std::vector<bool> relevant_proposition_;
  std::string relevance_not_analysed_;
  std::unordered_map<Key, Decision, KeyHash> memo_;
  bool failed_ = false;
  std::vector<std::pair<reasoner::NfId, kb::ActionId>> excluded_;
};

}  // namespace tino::planner
