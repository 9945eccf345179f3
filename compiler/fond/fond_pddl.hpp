#pragma once
// `tinoc --emit fond-pddl`: the knowledge-level model of a KB (its FOE,
// semantics.md section 2) as a FOND PDDL domain and problem, so that other
// planners (PRP, MyND, FOND-SAT, Paladinus) can be run on the same problem.
// docs/fond-pddl.md describes the encoding.
//
// - One fluent (k-C) per concept C the robot can know: "the robot knows C",
//   and one (fact-C) per sensed literal whose value can be forgotten: "C is a
//   fact of this world, observed or implied by observations", never deleted
//   (the world stays fixed, semantics.md section 3).
// - A moving action is applicable when its ∃ₖ precondition is known (one
//   PDDL action per rule that enables it); it deletes what it forgets and
//   adds (conditionally) the closure of what its ∀R.C parts and the
//   persisting concepts give.
// - A sensing action, per `sense ... when` guard, is applicable while
//   neither S nor not-S is known; it is `(oneof <S known> <not-S known>)`
//   while S is not a fact, and a deterministic recall of the fact once it is.
// - A `⊔` goal is a goal action per alternative and the goal (goal-reached).
// - The static closure (TBox, Horn rules, ⊔ rules) is compiled into the
//   effects: no derived predicates, no disjunction anywhere (PRP's subset).
// - Costs: `:action-costs`; priors appear in comments only.
// - Typed where the KB's families allow it (FondOptions::families): a
//   family's concepts are one predicate over objects, and its actions, when
//   their text is the same once their rows are parameters, one schema over a
//   static predicate that lists the rows (typed_layout.hpp).
// The output is deterministic byte for byte.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fond/families.hpp"
#include "fond/horn_model.hpp"  // FondError
#include "reasoner/reasoner.hpp"

namespace tino::fond {

struct FondPddl {
  std::string domain;
  std::string problem;
  std::size_t fluents = 0;         // ground: (k-Room Room-12) counts once per object
  std::size_t actions = 0;         // ground
  std::size_t action_schemas = 0;  // (:action ...) blocks written: `actions` unless typed
  bool typed = false;              // some family was written as one schema
};

struct FondOptions {
  std::string kb_name;    // named in the header comment (e.g. "kb/office.kb")
  std::string goal_text;  // the goal as the user wrote it; derived from the goal when empty
  std::string init_text;  // likewise
  // The FOE is explored this far (breadth-first) to refuse a KB with a
  // reachable clash, as tinoc does; beyond it, a clashing state is a dead end
  // of the PDDL model (the (kb-consistent) fluent).
  std::size_t clash_check_states = 20'000;
  // Leave out sensing actions whose proposition the goal cannot depend on, as
  // tinoc's planner does (off: the whole FOE, for tests that compare with it).
  bool skip_irrelevant_sensing = true;
  // The KB's families (from its AST): with them, the typed encoding where a
  // family's members agree; without (or when none agree), the 0-ary one.
  const FamilyInstances* families = nullptr;
};

// Throws FondError (a clear, user-facing message) for a KB whose FOE clashes
// or that uses constructs with no propositional encoding.
// `init` is the initial state's seed (reasoner.normalize of the init
// expression, as the planner gets it); `goal_disjuncts` the normalised goal
// alternatives (reached when one is known); `problem_name` names the problem
// and, prefixed with `tino-`, the domain (made a valid PDDL name).
FondPddl emit_fond_pddl(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init,
                        const std::vector<reasoner::NfId>& goal_disjuncts, std::string_view problem_name,
                        const FondOptions& options = {});

}  // namespace tino::fond
