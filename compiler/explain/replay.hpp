#pragma once
// A path of actions from the initial state, replayed with traced closures
// (reasoner::ClosureTrace), so that every atom of every state on it has the
// reason it is there. The planner's FOE keeps no provenance: a state's
// closure is recomputed here, for the path a user asks about, by the same
// reasoner, and checked to be the state the FOE has.

#include <optional>
#include <vector>

#include "reasoner/reasoner.hpp"

namespace tino::explain {

using kb::ConceptId;
using kb::RoleId;

// Why an atom of a state's seed (what POST carried in) is there.
struct SeedOrigin {
  enum class Kind : std::uint8_t {
    initial,          // asserted by the initial state
    kept_by_sensing,  // known before a sensing action (everything is kept: Γ_FR)
    persisted,        // known before a moving action, and a `persist` keeps it
    effect,           // the ALL restriction on the action that the previous state knew
    carried,          // part of a nested ALL the previous state carried in (no rule of its own)
  };
  Kind kind = Kind::initial;
  // effect: why the previous state knew the ALL restriction that gave it.
  reasoner::Origin all_origin;
  // effect of a rule `⊤ ↦ ∀R.C` (a sensing outcome, or an unconditional effect).
  std::optional<std::uint32_t> unconditional_rule;
  std::optional<std::uint32_t> persistence;  // persisted: index into model().persistences
};

struct TracedState {
  reasoner::Knowledge knowledge;
  reasoner::ClosureTrace trace;
  std::optional<RoleId> via;  // the role from the previous state; none for the initial state
  std::vector<std::pair<ConceptId, SeedOrigin>> seed_origins;

  const SeedOrigin* seed_origin(ConceptId c) const;
  bool knows(const reasoner::Reasoner& reasoner, ConceptId c) const;
};

class Replay {
 public:
  // The initial state, described by `init` (the KB's init, or --init).
  Replay(reasoner::Reasoner& reasoner, const kb::Expr& init);

  // Takes `role` from the last state. False, with nothing changed, when the
  // last state cannot take it (its precondition did not fire, or a sensing
  // action's proposition is known already) or has a clash.
  bool step(RoleId role);
  // Replays every role of `path`; the number of roles taken.
  std::size_t follow(const std::vector<RoleId>& path);

  const std::vector<TracedState>& states() const { return states_; }
  const TracedState& last() const { return states_.back(); }
  reasoner::Reasoner& reasoner() const { return reasoner_; }
  // Whether state `state` (an index into states()) can take `role` as an FOE edge.
  bool can_take(std::size_t state, RoleId role) const;

 private:
  TracedState close(reasoner::NormalForm seed, std::vector<std::pair<ConceptId, SeedOrigin>> origins,
                    std::vector<ConceptId> primary, std::optional<RoleId> via);
  std::pair<SeedOrigin, bool> origin_of_effect(const TracedState& before, RoleId role, ConceptId c) const;

  reasoner::Reasoner& reasoner_;
  std::vector<TracedState> states_;
};

}  // namespace tino::explain
