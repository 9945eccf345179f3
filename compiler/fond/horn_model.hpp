#pragma once
// The propositional view of a KB that the FOND compilation works on.
//
// A state of the FOE is what the robot knows; for the KBs this compilation
// accepts, that is determined by the named concepts it knows (the ALL and
// FILLS parts of a state are then functions of its concepts, see
// docs/fond-pddl.md). Here the KB becomes:
// - Horn rules between known concepts: told parents, recognised definitions,
//   the KB's rules' concept conclusions (the ⊔ rules among them);
// - enablers: "these concepts known (and these propositions not known) make
//   role R executable" (the ∃ₖ parts);
// - role effects: "these concepts known make C known after R" (the ∀R.C parts);
// - disjointness and persistence.
// Constructs whose meaning is not a function of known concepts are refused.

#include <cstdint>
#include <optional>
#include <string>
#include <stdexcept>
#include <vector>

#include "reasoner/reasoner.hpp"

namespace tino::fond {

using kb::ActionId;
using kb::ConceptId;
using kb::RoleId;

// An error the emitter reports instead of emitting (a clash, an unsupported construct).
// `loc`, when set, is the KB statement at fault (for the driver's diagnostic).
class FondError : public std::runtime_error {
 public:
  explicit FondError(const std::string& message, std::optional<SourceLoc> where = std::nullopt)
      : std::runtime_error(message), loc(where) {}
  std::optional<SourceLoc> loc;
};

struct HornRule {
  std::vector<ConceptId> lhs;  // sorted, unique; empty: holds in every state
  std::vector<ConceptId> rhs;
};

struct Enabler {
  std::vector<ConceptId> known;      // sorted, unique
  std::vector<ConceptId> not_known;  // notₖ S: neither S nor not-S known (both listed), sorted
  RoleId role = 0;
};

struct RoleEffect {
  std::vector<ConceptId> lhs;     // sorted, unique; empty: unconditional
  std::vector<ConceptId> filler;  // the ∀R filler's concepts, closed under the TBox
};

struct HornModel {
  std::size_t concept_count = 0;
  std::vector<HornRule> rules;
  std::vector<std::vector<std::uint32_t>> rules_by_atom;  // rules whose lhs names the concept
  std::vector<std::uint32_t> unconditional_rules;          // empty lhs
  std::vector<Enabler> enablers;
  std::vector<std::vector<std::uint32_t>> enablers_by_action;
  std::vector<std::vector<std::uint32_t>> enablers_by_atom;  // by `known` atoms
  std::vector<std::vector<RoleEffect>> effects_by_role;
  std::vector<std::vector<ConceptId>> disjoint_with;       // sorted
  std::vector<std::uint8_t> persists_through_moving;       // `persist C through moving/all`
  std::vector<std::vector<ConceptId>> persists_through_role;  // sorted, per role

  bool persists(ConceptId c, RoleId moving_role) const;
};

// Throws FondError naming the first construct that has no propositional meaning.
HornModel build_horn_model(reasoner::Reasoner& reasoner);

// What a relaxed exploration (nothing forgotten, notₖ assumed to hold, both
// outcomes of every sensing action) reaches from the initial concepts: a
// superset of what any reachable state knows and of the actions it can do.
struct Reachability {
  std::vector<std::uint8_t> atom;    // per concept
  std::vector<std::uint8_t> action;  // per action
};

// `left_out` (per action, may be empty) marks actions the export omits.
Reachability relaxed_reachability(const HornModel& horn, const kb::Model& model, const std::vector<ConceptId>& init,
                                  const std::vector<std::uint8_t>& left_out = {});

}  // namespace tino::fond
