#pragma once
// The description-logic reasoner: CLASSIC-like reasoning over the KB model
// (semantics.md section 1).
//
// - Concept expressions are normalised into hash-consed normal forms
//   (normal_form.hpp): named concepts closed under the TBox (told parents,
//   recognised definitions), ALL restrictions merged per role, FILLS.
// - Subsumption is structural on normal forms, which is complete for this
//   language (conjunction, ALL, FILLS, named concepts, disjoint primitives).
// - A state of the FOE is a named individual: its knowledge is the closure of
//   what it was seeded with under the TBox and the procedural rules, fired to
//   a fixpoint; rules that test `notₖ` fire last, on the finished state, and
//   conclude only `∃ₖ`/`∀` over actions. Rules are indexed by the concepts
//   their left sides need, so a state never scans every rule.
//
// A Reasoner is single-threaded (it memoises and interns as it goes).

#include <optional>
#include <string>
#include <vector>

#include "kb/model.hpp"
#include "reasoner/normal_form.hpp"
#include "reasoner/relevance.hpp"

namespace tino::reasoner {

struct Clash {
  ConceptId first = 0;
  ConceptId second = 0;
};

// What one state (individual) is known to be, once closed.
struct Knowledge {
  NfId description = NormalFormStore::top;  // atoms, ALL and FILLS; the state's identity
  std::vector<RoleId> executable;            // roles R with ∃ₖ R concluded, in role order
  std::optional<Clash> clash;
};

// Why one part of a closure is there: the first derivation that put it
// there, so that every premise became known before it (explain/ builds
// derivation trees from these).
struct Origin {
  enum class Kind : std::uint8_t {
    seed,        // given: the initial state's description, or what an action's POST carried in
    told,        // `source` (a concept) is known, and its told parents or definition include it
    definition,  // `source` (a defined concept) was recognised: its definition holds
    rule,        // the KB's rule model().rules[source] fired
  };
  Kind kind = Kind::seed;
  std::uint32_t source = 0;
};

// What a traced closure (Reasoner::close_state_traced) records. Planning
// never traces: provenance is recomputed for the states a user asks about.
struct ClosureTrace {
  struct Atom {
    ConceptId concept_id;
    Origin origin;
  };
  struct AllPart {  // one contribution to the ALL restriction on a role
    RoleId role;
    NfId filler;
    Origin origin;
  };
  struct Kappa {
    RoleId role;
    Origin origin;
  };
  std::vector<Atom> atoms;  // in the order they became known
  std::vector<AllPart> alls;
  std::vector<Kappa> kappas;  // the first rule that made each role executable

  const Atom* find_atom(ConceptId c) const;
  const Kappa* find_kappa(RoleId role) const;
};

// One rule `⊤ ↦ ∀R.C` over an action R (every sensing outcome has one).
struct UnconditionalEffect {
  std::uint32_t rule;  // index into model().rules
  NfId filler;
};

struct ReasonerStats {
  std::size_t concepts = 0;
  std::size_t rules = 0;               // after expansion of the short forms
  std::size_t implicit_frame_axioms = 0;  // `persist` declarations, counted as the axioms they stand for
  std::size_t normal_forms = 0;
};

class Reasoner {
 public:
  explicit Reasoner(const kb::Model& model);
  Reasoner(const Reasoner&) = delete;
  Reasoner& operator=(const Reasoner&) = delete;

  const kb::Model& model() const { return model_; }
  NormalFormStore& store() { return store_; }
  const NormalFormStore& store() const { return store_; }

  // TBox reasoning --------------------------------------------------------------
  // The normal form of an expression without hooks, closed under the TBox.
  NfId normalize(const kb::Expr& expr);
  // Does `specific` ⊑ `general` follow from the TBox?
  bool subsumes(const kb::Expr& general, const kb::Expr& specific);
  bool subsumes(NfId general, NfId specific) const;
  // Is an individual described by `individual` a known instance of `description`?
  bool satisfies(const NormalForm& individual, NfId description) const;
  // Every named concept that subsumes `c` (not `c` itself), sorted.
  const std::vector<ConceptId>& subsumers(ConceptId c);
  // The direct parents of `c` in the classified hierarchy.
  std::vector<ConceptId> parents(ConceptId c);
  // Of `atoms` (a state's closure), those no other one of them is more specific than.
  std::vector<ConceptId> most_specific(const std::vector<ConceptId>& atoms);
  std::optional<Clash> incoherent(ConceptId c);

  // States ------------------------------------------------------------------------
  // Closes a seed description under the TBox and every rule.
  Knowledge close_state(NormalForm seed);
  // The same closure, recording in `trace` why each part is there.
  Knowledge close_state_traced(NormalForm seed, ClosureTrace& trace);
  // POST(s, R) of Fig. 6.2: the seed of the R-successor of a state.
  NormalForm post(const Knowledge& state, RoleId role);
  bool knows(const Knowledge& state, NfId goal) const { return satisfies(store_.get(state.description), goal); }

  // What post() draws on, for explanations: the rules `⊤ ↦ ∀R.C` over `role`,
  // and whether knowing `c` persists through `role` (a `persist` declaration).
  const std::vector<UnconditionalEffect>& unconditional_effects(RoleId role) const {
    return unconditional_effect_sources_[role];
  }
  bool persists(ConceptId c, RoleId role) const;

  // Analysis ----------------------------------------------------------------------
  // The concepts that reaching one of `goals` from `initial` (a closed state
  // description) may depend on (relevance.hpp; implemented in relevance.cpp).
  Relevance relevance(const std::vector<NfId>& goals, NfId initial);

  ReasonerStats stats() const;

 private:
  struct Condition {
    std::vector<ConceptId> atoms;
    std::vector<std::pair<RoleId, NfId>> alls;
    std::vector<std::pair<RoleId, IndividualId>> fills;
    std::vector<ConceptId> not_known;
  };
  struct Conclusion {
    std::vector<ConceptId> atoms;
    std::vector<std::pair<RoleId, NfId>> alls;
    std::vector<std::pair<RoleId, IndividualId>> fills;
    std::vector<RoleId> kappas;
  };
  struct CompiledRule {
    Condition lhs;
    Conclusion rhs;
    std::uint32_t source = 0;  // the KB rule it compiles (a definition: its concept)
  };
  struct Told {
    bool ready = false;
    Conclusion parts;  // what knowing the concept adds
  };
  template <bool Traced>
  class Closure;

  std::vector<std::pair<RoleId, NfId>> normalized_alls(const kb::Expr& expr);
  Condition compile_condition(const kb::Expr& expr);
  Conclusion compile_conclusion(const kb::Expr& expr);
  const Told& told(ConceptId c);
  NfId conjoin(NfId a, NfId b);
  NormalForm close_description(const NormalForm& seed, bool with_rules, Knowledge* knowledge,
                               ClosureTrace* trace = nullptr);
  void index_rule(const CompiledRule& rule, std::uint32_t id, std::vector<std::vector<std::uint32_t>>& by_atom,
                  std::vector<std::uint32_t>& structural);

  const kb::Model& model_;
  NormalFormStore store_;
  std::vector<Told> told_;
  std::vector<std::vector<ConceptId>> disjoint_with_;
  std::vector<CompiledRule> definitions_;       // recognition: C ↦ A for A ≐ C
  std::vector<ConceptId> definition_concept_;
  std::vector<CompiledRule> rules_;             // rules without notₖ
  std::vector<CompiledRule> epistemic_rules_;   // rules with notₖ, fired last
  // Indexes: which definitions/rules may fire when a concept becomes known;
  // those whose condition also tests ALL/FILLS (or names no concept) are
  // re-checked whenever the ALL/FILLS part of the state changes.
  std::vector<std::vector<std::uint32_t>> definitions_by_atom_, rules_by_atom_, epistemic_by_atom_;
  std::vector<std::uint32_t> structural_definitions_, structural_rules_, structural_epistemic_;
  // Frame axioms kept implicit: which concepts persist through which roles.
  std::vector<std::uint8_t> persists_through_moving_, persists_through_all_;
  std::vector<std::vector<ConceptId>> persists_through_role_;
  std::size_t implicit_frame_axioms_ = 0;
  // ⊤ ↦ ∀R.C over an action R (every sensing action has two): what holds after
  // R whatever the state, merged per role and added in post(), so that states
  // do not each carry one ALL restriction per sensing action of the KB.
  std::vector<NfId> unconditional_effects_;
  std::vector<std::vector<UnconditionalEffect>> unconditional_effect_sources_;
  std::vector<std::optional<std::vector<ConceptId>>> subsumers_;
  std::unordered_map<std::uint64_t, NfId> conjoin_cache_;
};

}  // namespace tino::reasoner
