#pragma once
// Derivation trees over a replayed path (replay.hpp): why a state knows a
// concept, why an action is or is not executable there, and why a concept
// is not known. These are data, rendered by render.hpp, so that tests
// assert their structure and the clash and no-plan reports reuse them.

#include <optional>
#include <vector>

#include "explain/replay.hpp"

namespace tino::explain {

// One step of a derivation: `concept_id` is known in state `state` (an index
// on the replayed path) because of `kind`; `premises` are why that applied.
struct Derivation {
  enum class Kind : std::uint8_t {
    initial,      // the initial state asserts it
    told,         // a told subsumption: `source_concept` ≤ ... names it
    definition,   // `concept_id` ≐ ...: its definition holds (premises: the definition's atoms)
    rule,         // the rule `rule` fired (premises: its left side's atoms)
    effect,       // an effect of the action `role`, taken from state - 1 (premises: why state - 1 knew ∀role.C)
    sensed,       // the outcome `role` of a sensing action (the rule `rule` is ⊤ ↦ ∀role.C)
    kept,         // known since state `since`, kept through `kept_through` (a persist, or sensing)
    carried,      // part of a nested ALL carried in from before
    repeated,     // already explained above in this tree
  };
  Kind kind = Kind::initial;
  ConceptId concept_id = 0;
  std::size_t state = 0;
  std::optional<std::uint32_t> rule;              // rule, effect (when a rule concluded the ALL), sensed
  std::optional<ConceptId> source_concept;        // told; effect when a told ∀ gave it
  std::optional<RoleId> role;                     // effect, sensed
  std::size_t since = 0;                          // kept
  std::vector<RoleId> kept_through;               // kept
  std::optional<std::uint32_t> persistence;       // kept through a moving action
  std::vector<ConceptId> not_known;               // rule: its notₖ tests, which held
  std::vector<Derivation> premises;
};

// Why state `state` of `replay` knows `c` (it must know it). Each
// (state, concept) is explained once; later uses are `repeated`.
Derivation derive(const Replay& replay, std::size_t state, ConceptId c);
// Several at once, sharing what was explained: a premise common to two is
// explained in the first and `repeated` in the second.
std::vector<Derivation> derive(const Replay& replay, std::size_t state, const std::vector<ConceptId>& concepts);

// A rule that could conclude something, and what the state lacks for it.
struct Blocked {
  enum class Kind : std::uint8_t { rule, definition, told, effect } kind = Kind::rule;
  std::optional<std::uint32_t> rule;        // rule, effect
  std::optional<ConceptId> concept_id;      // definition (the defined concept), told (the subsumee)
  std::optional<RoleId> role;               // effect: the action whose effect it is
  std::vector<ConceptId> missing;           // atoms of the condition the state does not know
  std::vector<ConceptId> known_not_known;   // notₖ S tests that fail: S (or not-S) is known
  bool other_parts = false;                 // only ALL/FILLS parts of the condition fail
};

struct Executability {
  RoleId role = 0;                   // the action's role (a sensing action's + role)
  bool executable = false;           // it is an edge of the FOE from this state
  bool already_known = false;        // sensing: its proposition is known, so it is not sensed again
  std::optional<std::uint32_t> rule;  // the rule whose ∃ₖ made it executable
  std::vector<Derivation> premises;   // why that rule's condition held
  std::vector<ConceptId> not_known;   // ... and its notₖ tests
  std::vector<Blocked> blocked;       // not executable: every rule concluding ∃ₖ, and what it lacks
};

Executability executability(const Replay& replay, std::size_t state, kb::ActionId action);

// Why state `state` does not know `c`: every derivation that could conclude
// it (rules, definitions, told subsumptions, action effects) and what it
// lacks. Effects are of actions taken elsewhere: `missing` is then what a
// state must know for the action to have that effect.
std::vector<Blocked> absence(const Replay& replay, std::size_t state, ConceptId c);

}  // namespace tino::explain
