#pragma once
// The grounded FOND problem, before it is spelled as PDDL: which concepts are
// fluents, and for each action its precondition and its outcomes (one for a
// moving action, two for a sensing action), each a set of deletes and
// conditional adds over the predecessor's fluents.

#include <optional>
#include <string>
#include <vector>

#include "fond/effects.hpp"
#include "fond/horn_model.hpp"
#include "fond/world_facts.hpp"

namespace tino::fond {

// A conjunction in a precondition: these concepts known, those not known.
struct Guard {
  std::vector<ConceptId> known;
  std::vector<ConceptId> not_known;
  friend bool operator==(const Guard&, const Guard&) = default;
  friend auto operator<=>(const Guard&, const Guard&) = default;
};

struct Outcome {
  RoleId role = 0;
  std::vector<ConceptId> deletes;                // unconditional, sorted
  std::vector<std::pair<ConceptId, Dnf>> adds;   // sorted by concept
  Dnf clash;                                     // makes (kb-consistent) false
  // Sensing: the (fact-C) records it adds, conditions over (fact-...) before:
  // the sensed literal and what it makes a fact. Empty without a record.
  std::vector<std::pair<ConceptId, Dnf>> records;
};

struct GroundAction {
  ActionId action = 0;
  std::vector<ConceptId> requires_unknown;  // sensing: S and not-S are not known
  std::vector<Guard> enabled_when;          // disjunction; one empty guard: always
  std::vector<Outcome> outcomes;
  // Sensing whose proposition has a record: the draw is allowed while neither
  // literal is a fact; a recall is a deterministic action for one outcome,
  // allowed when the record holds its literal. A literal that persists through
  // every action and that only its own sensing records is known whenever it
  // is a fact: it needs no recall.
  std::vector<ConceptId> recorded;  // the proposition's two literals, or empty
  struct Recall {
    std::size_t outcome = 0;
    ConceptId literal = 0;
  };
  std::vector<Recall> recalls;
};

struct FondModel {
  std::vector<ConceptId> fluents;            // sorted
  std::vector<ConceptId> init;               // the initial state's closed knowledge, sorted
  std::vector<std::vector<ConceptId>> goal;  // disjunction of conjunctions
  std::vector<GroundAction> actions;         // declaration order
  FactRecords facts;                         // the world's facts learnt so far
  bool needs_consistency = false;            // some outcome may clash
  std::size_t clash_checked_states = 0;      // FOE states explored for a clash
  bool clash_check_complete = false;         // ... and they were all of them
  std::size_t irrelevant_sensing = 0;        // sensing actions left out: the goal cannot depend on them
};

struct FondModelOptions {
  std::size_t clash_check_states = 20'000;
  bool skip_irrelevant_sensing = true;
};

// Compiles the knowledge-level model from `init` (a seed, closed here) to the
// goal disjuncts. Throws FondError for a KB whose FOE clashes within the first
// `clash_check_states` states, or that uses constructs with no propositional
// encoding. With `skip_irrelevant_sensing`, sensing actions whose proposition
// the goal cannot depend on are left out, as tinoc's planner leaves them out
// (planner.hpp): their outcomes cannot change what a policy achieves, and
// each would double the states a FOND planner explores.
FondModel compile_fond_model(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init,
                             const std::vector<reasoner::NfId>& goal_disjuncts, const FondModelOptions& options);

}  // namespace tino::fond
