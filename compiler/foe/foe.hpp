#pragma once
// The first-order extension (FOE) of a KB: the algorithm of the thesis's
// Fig. 6.2 (semantics.md section 2).
//
// States are named individuals: `init` (state 0), then one per new
// combination of known concepts. A state is expanded by creating, for every
// moving action whose precondition fires, the state built from POST(s, R), and
// for every sensing action whose precondition fires and whose proposition is
// not known, the two states of R⁺ and R⁻. A new state that knows exactly what
// an existing one knows is that state (states are identified by their
// interned normal form). Expansion is lazy, so that a planner can build only
// the part it needs; build_all() makes the whole FOE.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "reasoner/reasoner.hpp"

namespace tino::foe {

using StateId = std::uint32_t;
using kb::RoleId;

struct Edge {
  RoleId role = 0;
  StateId target = 0;
};

struct State {
  reasoner::Knowledge knowledge;
  std::vector<Edge> edges;        // valid once expanded, in role (declaration) order
  bool expanded = false;
  StateId parent = 0;             // the state it was first reached from (init: itself)
  RoleId via = 0;                 // ... and by which role
  std::uint32_t depth = 0;        // actions from init on that first path
};

// Why the FOE could not be built.
struct Problem {
  enum class Kind { clash, state_limit } kind = Kind::clash;
  std::vector<RoleId> path;       // from init to the clashing state (clash)
  reasoner::Clash clash;
  std::size_t limit = 0;          // state_limit
};

enum class ExpansionOrder { breadth_first, depth_first, random };

class Foe {
 public:
  static constexpr std::size_t default_max_states = 2'000'000;

  Foe(reasoner::Reasoner& reasoner, reasoner::NormalForm init_seed, std::size_t max_states = default_max_states);
  // An FOE read back from its JSON (foe_reader.hpp): the states as they were
  // saved, state 0 the initial state, each with a distinct description.
  Foe(reasoner::Reasoner& reasoner, std::vector<State> saved_states);

  const State& state(StateId id) const { return states_[id]; }
  std::size_t size() const { return states_.size(); }
  std::size_t edge_count() const { return edge_count_; }
  const std::optional<Problem>& problem() const { return problem_; }
  reasoner::Reasoner& reasoner() { return reasoner_; }

  // Creates the successors of `id` if it has none yet. False when the FOE
  // reached a clash or the state limit (see problem()).
  bool expand(StateId id);
  // Sensing actions (by action id) whose outcomes expand() does not build:
  // a planner that never tries them builds fewer states (PlannerOptions).
  // An FOE so restricted is the planner's, not the KB's whole FOE.
  void skip_outcomes_of(std::vector<bool> sensing_actions) { skipped_sensing_ = std::move(sensing_actions); }
  // Expands every state reachable from init. `seed` drives ExpansionOrder::random.
  bool build_all(ExpansionOrder order = ExpansionOrder::breadth_first, std::uint64_t seed = 0);
  // Every reachable state is built and expanded (build_all() succeeded).
  bool complete() const { return complete_; }

  // The state that knows exactly `description`, if it has been built.
  std::optional<StateId> find(reasoner::NfId description) const;
  // The roles on the first path found from init to `id`.
  std::vector<RoleId> path_to(StateId id) const;
  // "init" for state 0, "s<N>" otherwise.
  static std::string state_name(StateId id);

 private:
  // Finds or creates the state whose knowledge is the closure of `seed`.
  std::optional<StateId> intern_state(reasoner::NormalForm seed, StateId parent, RoleId via);

  reasoner::Reasoner& reasoner_;
  std::size_t max_states_;
  std::vector<State> states_;
  std::unordered_map<reasoner::NfId, StateId> by_description_;
  std::size_t edge_count_ = 0;
  std::optional<Problem> problem_;
  bool complete_ = false;
  std::vector<bool> skipped_sensing_;  // by action id; empty: none
};

}  // namespace tino::foe
