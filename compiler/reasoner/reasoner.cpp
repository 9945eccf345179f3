#include "reasoner/reasoner.hpp"

#include <algorithm>

namespace tino::reasoner {

namespace {

template <typename T>
bool sorted_contains(const std::vector<T>& v, const T& x) {
  return std::binary_search(v.begin(), v.end(), x);
}

template <typename T>
bool sorted_insert(std::vector<T>& v, const T& x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it != v.end() && *it == x) return false;
  v.insert(it, x);
  return true;
}

template <typename T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Sorts ALL entries by role and conjoins the fillers of equal roles.
template <typename Conjoin>
void merge_alls_by_role(std::vector<std::pair<RoleId, NfId>>& alls, Conjoin conjoin) {
  std::stable_sort(alls.begin(), alls.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::pair<RoleId, NfId>> merged;
  for (const auto& [role, filler] : alls) {
    if (!merged.empty() && merged.back().first == role) {
      merged.back().second = conjoin(merged.back().second, filler);
    } else {
      merged.emplace_back(role, filler);
    }
  }
  alls = std::move(merged);
}
}  // namespace

const ClosureTrace::Atom* ClosureTrace::find_atom(ConceptId c) const {
  auto it = std::find_if(atoms.begin(), atoms.end(), [c](const Atom& a) { return a.concept_id == c; });
  return it == atoms.end() ? nullptr : &*it;
}

const ClosureTrace::Kappa* ClosureTrace::find_kappa(RoleId role) const {
  auto it = std::find_if(kappas.begin(), kappas.end(), [role](const Kappa& k) { return k.role == role; });
  return it == kappas.end() ? nullptr : &*it;
}

// One closure computation: a worklist over newly known concepts. Each
// closure owns its containers, so closures may nest (normalising an ALL
// filler while closing a state). With a trace it also records why each part
// is there: `origin_` is what is being applied. Tracing is a template
// parameter, so that the closures planning runs are the untraced code exactly.
template <bool Traced>
class Reasoner::Closure {
 public:
  Closure(Reasoner& reasoner, bool with_rules, Knowledge* knowledge, ClosureTrace* trace)
      : r_(reasoner), with_rules_(with_rules), knowledge_(knowledge), trace_(trace) {}

  NormalForm run(const NormalForm& seed) {
    for (const auto& [role, filler] : seed.alls) merge_all(role, filler);
    for (const auto& fill : seed.fills) add_fill(fill);
    for (ConceptId c : seed.atoms) add_atom(c);
    recheck_structural();
    while (!worklist_.empty() || structure_changed_) {
      while (!worklist_.empty()) {
        ConceptId c = worklist_.back();
        worklist_.pop_back();
        if constexpr (Traced) origin_ = {Origin::Kind::told, c};
        apply(r_.told(c).parts);
        for (std::uint32_t d : r_.definitions_by_atom_[c]) try_definition(d);
        if (with_rules_) {
          for (std::uint32_t rule : r_.rules_by_atom_[c]) try_rule(rule);
        }
      }
      if (structure_changed_) recheck_structural();
    }
    if (with_rules_) fire_epistemic_rules();
    return std::move(nf_);
  }

 private:
  void add_atom(ConceptId c) {
    if (!sorted_insert(nf_.atoms, c)) return;
    worklist_.push_back(c);
    if constexpr (Traced) trace_->atoms.push_back({c, origin_});
    if (knowledge_ && !knowledge_->clash) {
      for (ConceptId other : r_.disjoint_with_[c]) {
        if (nf_.contains(other)) {
          knowledge_->clash = Clash{std::min(c, other), std::max(c, other)};
          break;
        }
      }
    }
  }

  void add_fill(const std::pair<RoleId, IndividualId>& fill) {
    if (sorted_insert(nf_.fills, fill)) structure_changed_ = true;
  }

  void merge_all(RoleId role, NfId filler) {
    if constexpr (Traced) trace_->alls.push_back({role, filler, origin_});
    auto it = std::lower_bound(nf_.alls.begin(), nf_.alls.end(), role,
                               [](const auto& entry, RoleId r) { return entry.first < r; });
    if (it != nf_.alls.end() && it->first == role) {
      NfId merged = r_.conjoin(it->second, filler);
      if (merged == it->second) return;
      it->second = merged;
    } else {
      nf_.alls.insert(it, {role, filler});
    }
    structure_changed_ = true;
  }

  void apply(const Conclusion& conclusion) {
    for (const auto& [role, filler] : conclusion.alls) merge_all(role, filler);
    for (const auto& fill : conclusion.fills) add_fill(fill);
    for (ConceptId c : conclusion.atoms) add_atom(c);
    if (knowledge_) {
      for (RoleId role : conclusion.kappas) {
        if (sorted_insert(knowledge_->executable, role)) {
          if constexpr (Traced) trace_->kappas.push_back({role, origin_});
        }
      }
    }
  }

  bool holds(const Condition& condition) const {
    for (ConceptId c : condition.atoms) {
      if (!nf_.contains(c)) return false;
    }
    for (ConceptId s : condition.not_known) {
      if (nf_.contains(s)) return false;
      if (auto complement = r_.model_.concepts[s].complement; complement && nf_.contains(*complement)) return false;
    }
    for (const auto& fill : condition.fills) {
      if (!sorted_contains(nf_.fills, fill)) return false;
    }
    for (const auto& [role, filler] : condition.alls) {
      if (filler == NormalFormStore::top) continue;
      auto known = nf_.all(role);
      if (!known || !r_.subsumes(filler, *known)) return false;
    }
    return true;
  }

  void try_definition(std::uint32_t d) {
    if (nf_.contains(r_.definition_concept_[d])) return;
    if (!holds(r_.definitions_[d].lhs)) return;
    if constexpr (Traced) origin_ = {Origin::Kind::definition, r_.definitions_[d].source};
    apply(r_.definitions_[d].rhs);
  }

  void try_rule(std::uint32_t rule) {
    if (sorted_contains(fired_, rule)) return;
    if (!holds(r_.rules_[rule].lhs)) return;
    sorted_insert(fired_, rule);
    if constexpr (Traced) origin_ = {Origin::Kind::rule, r_.rules_[rule].source};
    apply(r_.rules_[rule].rhs);
  }

  void recheck_structural() {
    structure_changed_ = false;
    for (std::uint32_t d : r_.structural_definitions_) try_definition(d);
    if (with_rules_) {
      for (std::uint32_t rule : r_.structural_rules_) try_rule(rule);
    }
  }

  // Rules that test notₖ see the finished state; they conclude only ∃ₖ and
  // ∀ over actions (elaboration checks it), which no other rule tests.
  void fire_epistemic_rules() {
    std::vector<std::uint32_t> candidates = r_.structural_epistemic_;
    for (ConceptId c : nf_.atoms) {
      const auto& triggered = r_.epistemic_by_atom_[c];
      candidates.insert(candidates.end(), triggered.begin(), triggered.end());
    }
    sort_unique(candidates);
    for (std::uint32_t rule : candidates) {
      if (!holds(r_.epistemic_rules_[rule].lhs)) continue;
      if constexpr (Traced) origin_ = {Origin::Kind::rule, r_.epistemic_rules_[rule].source};
      apply(r_.epistemic_rules_[rule].rhs);
    }
  }

  Reasoner& r_;
  bool with_rules_;
  Knowledge* knowledge_;
  ClosureTrace* trace_;
  Origin origin_;  // what is being applied (kept only when tracing)
  NormalForm nf_;
  std::vector<ConceptId> worklist_;
  std::vector<std::uint32_t> fired_;
  bool structure_changed_ = false;
};

Reasoner::Reasoner(const kb::Model& model) : model_(model) {
  const std::size_t n = model.concepts.size();
  told_.resize(n);
  subsumers_.resize(n);
  disjoint_with_.resize(n);
  definitions_by_atom_.resize(n);
  rules_by_atom_.resize(n);
  epistemic_by_atom_.resize(n);
  for (const auto& group : model.disjoint_groups) {
    for (ConceptId a : group) {
      for (ConceptId b : group) {
        if (a != b) disjoint_with_[a].push_back(b);
      }
    }
  }
  for (auto& partners : disjoint_with_) sort_unique(partners);

  // Definitions A ≐ C are recognised: C ↦ A. An ALL filler inside a
  // definition is normalised with the definitions known so far, so repeat
  // until the compiled conditions no longer change (at most the TBox depth).
  std::vector<ConceptId> defined;
  for (ConceptId c = 0; c < n; ++c) {
    if (model.concepts[c].kind == kb::ConceptKind::defined) defined.push_back(c);
  }
  for (std::size_t pass = 0; pass <= defined.size(); ++pass) {
    std::vector<CompiledRule> compiled;
    for (ConceptId c : defined) compiled.push_back({compile_condition(model.told[c]), Conclusion{{c}, {}, {}, {}}, c});
    bool stable = pass > 0 && std::equal(compiled.begin(), compiled.end(), definitions_.begin(), definitions_.end(),
                                         [](const CompiledRule& a, const CompiledRule& b) { return a.lhs.alls == b.lhs.alls; });
    definitions_ = std::move(compiled);
    definition_concept_ = defined;
    for (auto& list : definitions_by_atom_) list.clear();
    structural_definitions_.clear();
    for (std::uint32_t d = 0; d < definitions_.size(); ++d) {
      index_rule(definitions_[d], d, definitions_by_atom_, structural_definitions_);
    }
    // Clear memoised closures made with the previous definitions.
    for (auto& t : told_) t.ready = false;
    conjoin_cache_.clear();
    if (stable || defined.empty()) break;
  }

  rules_.reserve(model.rules.size());  // tens of MB for a large building: allocated once
  unconditional_effects_.assign(model.roles.size(), NormalFormStore::top);
  unconditional_effect_sources_.resize(model.roles.size());
  for (std::uint32_t index = 0; index < model.rules.size(); ++index) {
    const kb::Rule& rule = model.rules[index];
    CompiledRule compiled{compile_condition(rule.lhs), compile_conclusion(rule.rhs), index};
    const Condition& lhs = compiled.lhs;
    if (lhs.atoms.empty() && lhs.alls.empty() && lhs.fills.empty() && lhs.not_known.empty()) {
      auto& alls = compiled.rhs.alls;
      for (const auto& [role, filler] : alls) {
        if (!model.roles[role].is_action()) continue;
        unconditional_effects_[role] = conjoin(unconditional_effects_[role], filler);
        unconditional_effect_sources_[role].push_back({index, filler});
      }
      std::erase_if(alls, [&](const auto& entry) { return model.roles[entry.first].is_action(); });
      const Conclusion& rest = compiled.rhs;
      if (rest.atoms.empty() && rest.alls.empty() && rest.fills.empty() && rest.kappas.empty()) continue;
    }
    if (compiled.lhs.not_known.empty()) {
      index_rule(compiled, static_cast<std::uint32_t>(rules_.size()), rules_by_atom_, structural_rules_);
      rules_.push_back(std::move(compiled));
    } else {
      index_rule(compiled, static_cast<std::uint32_t>(epistemic_rules_.size()), epistemic_by_atom_, structural_epistemic_);
      epistemic_rules_.push_back(std::move(compiled));
    }
  }

  persists_through_moving_.assign(n, 0);
  persists_through_all_.assign(n, 0);
  persists_through_role_.resize(model.roles.size());
  std::size_t moving_roles = 0;
  std::size_t action_roles = 0;
  for (const kb::Role& role : model.roles) {
    if (role.is_action()) ++action_roles;
    if (role.is_action() && role.polarity == kb::Polarity::none) ++moving_roles;
  }
  for (const kb::Persistence& p : model.persistences) {
    if (p.all_actions) {
      persists_through_all_[p.concept_id] = 1;
      implicit_frame_axioms_ += action_roles;
    } else if (p.all_moving) {
      persists_through_moving_[p.concept_id] = 1;
      implicit_frame_axioms_ += moving_roles;
    }
    for (RoleId role : p.roles) sorted_insert(persists_through_role_[role], p.concept_id);
    implicit_frame_axioms_ += p.roles.size();
  }
}

void Reasoner::index_rule(const CompiledRule& rule, std::uint32_t id, std::vector<std::vector<std::uint32_t>>& by_atom,
                          std::vector<std::uint32_t>& structural) {
  // Indexed under every concept its condition needs: it is checked whenever
  // one of them becomes known, and fires once all of them are.
  for (ConceptId c : rule.lhs.atoms) by_atom[c].push_back(id);
  if (rule.lhs.atoms.empty() || !rule.lhs.alls.empty() || !rule.lhs.fills.empty()) structural.push_back(id);
}

std::vector<std::pair<RoleId, NfId>> Reasoner::normalized_alls(const kb::Expr& expr) {
  // Elaboration has merged the ALL restrictions of one role already.
  std::vector<std::pair<RoleId, NfId>> alls;
  for (const kb::All& all : expr.alls) alls.emplace_back(all.role, normalize(all.filler));
  std::sort(alls.begin(), alls.end());
  return alls;
}

Reasoner::Condition Reasoner::compile_condition(const kb::Expr& expr) {
  return {expr.atoms, normalized_alls(expr), expr.fills, expr.not_known};
}

Reasoner::Conclusion Reasoner::compile_conclusion(const kb::Expr& expr) {
  return {expr.atoms, normalized_alls(expr), expr.fills, expr.kappas};
}

const Reasoner::Told& Reasoner::told(ConceptId c) {
  if (!told_[c].ready) {
    Conclusion parts = compile_conclusion(model_.told[c]);
    told_[c] = {true, std::move(parts)};
  }
  return told_[c];
}

NormalForm Reasoner::close_description(const NormalForm& seed, bool with_rules, Knowledge* knowledge,
                                       ClosureTrace* trace) {
  if (trace != nullptr) return Closure<true>(*this, with_rules, knowledge, trace).run(seed);
  return Closure<false>(*this, with_rules, knowledge, nullptr).run(seed);
}

NfId Reasoner::normalize(const kb::Expr& expr) {
  NormalForm seed;
  seed.atoms = expr.atoms;
  sort_unique(seed.atoms);
  for (const kb::All& all : expr.alls) seed.alls.emplace_back(all.role, normalize(all.filler));
  merge_alls_by_role(seed.alls, [this](NfId x, NfId y) { return conjoin(x, y); });
  seed.fills = expr.fills;
  sort_unique(seed.fills);
  return store_.intern(close_description(seed, false, nullptr));
}


NfId Reasoner::conjoin(NfId a, NfId b) {
  if (a == b || b == NormalFormStore::top) return a;
  if (a == NormalFormStore::top) return b;
  std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
  if (auto it = conjoin_cache_.find(key); it != conjoin_cache_.end()) return it->second;
  NormalForm seed = store_.get(a);
  const NormalForm& other = store_.get(b);
  seed.atoms.insert(seed.atoms.end(), other.atoms.begin(), other.atoms.end());
  sort_unique(seed.atoms);
  seed.fills.insert(seed.fills.end(), other.fills.begin(), other.fills.end());
  sort_unique(seed.fills);
  seed.alls.insert(seed.alls.end(), other.alls.begin(), other.alls.end());
  merge_alls_by_role(seed.alls, [this](NfId x, NfId y) { return conjoin(x, y); });
  NfId result = store_.intern(close_description(seed, false, nullptr));
  conjoin_cache_.emplace(key, result);
  return result;
}

bool Reasoner::satisfies(const NormalForm& individual, NfId description) const {
  const NormalForm& d = store_.get(description);
  if (!std::includes(individual.atoms.begin(), individual.atoms.end(), d.atoms.begin(), d.atoms.end())) return false;
  if (!std::includes(individual.fills.begin(), individual.fills.end(), d.fills.begin(), d.fills.end())) return false;
  for (const auto& [role, filler] : d.alls) {
    if (filler == NormalFormStore::top) continue;
    auto known = individual.all(role);
    if (!known || !subsumes(filler, *known)) return false;
  }
  return true;
}

bool Reasoner::subsumes(NfId general, NfId specific) const {
  return general == specific || satisfies(store_.get(specific), general);
}

bool Reasoner::subsumes(const kb::Expr& general, const kb::Expr& specific) {
  NfId g = normalize(general);
  NfId s = normalize(specific);
  return subsumes(g, s);
}

const std::vector<ConceptId>& Reasoner::subsumers(ConceptId c) {
  if (!subsumers_[c]) {
    NormalForm closed = close_description(NormalForm{{c}, {}, {}}, false, nullptr);
    std::erase(closed.atoms, c);
    subsumers_[c] = std::move(closed.atoms);
  }
  return *subsumers_[c];
}

std::vector<ConceptId> Reasoner::most_specific(const std::vector<ConceptId>& atoms) {
  std::vector<ConceptId> result;
  for (ConceptId a : atoms) {
    bool strictly_below_another = std::any_of(atoms.begin(), atoms.end(), [&](ConceptId b) {
      return b != a && sorted_contains(subsumers(b), a) && !sorted_contains(subsumers(a), b);
    });
    if (!strictly_below_another) result.push_back(a);
  }
  return result;
}

std::vector<ConceptId> Reasoner::parents(ConceptId c) { return most_specific(std::vector<ConceptId>(subsumers(c))); }

std::optional<Clash> Reasoner::incoherent(ConceptId c) {
  Knowledge knowledge;
  close_description(NormalForm{{c}, {}, {}}, false, &knowledge);
  return knowledge.clash;
}

Knowledge Reasoner::close_state(NormalForm seed) {
  Knowledge knowledge;
  NormalForm closed = close_description(seed, true, &knowledge);
  knowledge.description = store_.intern(std::move(closed));
  return knowledge;
}

Knowledge Reasoner::close_state_traced(NormalForm seed, ClosureTrace& trace) {
  Knowledge knowledge;
  NormalForm closed = close_description(seed, true, &knowledge, &trace);
  knowledge.description = store_.intern(std::move(closed));
  return knowledge;
}

bool Reasoner::persists(ConceptId c, RoleId role) const {
  if (persists_through_all_[c]) return true;
  if (model_.roles[role].polarity == kb::Polarity::none && persists_through_moving_[c]) return true;
  return sorted_contains(persists_through_role_[role], c);
}

NormalForm Reasoner::post(const Knowledge& state, RoleId role) {
  const NormalForm& known = store_.get(state.description);
  const kb::Role& r = model_.roles[role];
  NormalForm seed;
  if (r.polarity != kb::Polarity::none) {
    seed = known;  // Γ_FR: everything known before sensing is known after it
  } else {
    for (ConceptId c : known.atoms) {
      if (persists_through_moving_[c] || persists_through_all_[c] || sorted_contains(persists_through_role_[role], c)) {
        seed.atoms.push_back(c);
      }
    }
  }
  for (std::optional<NfId> effect : {known.all(role), std::optional<NfId>(unconditional_effects_[role])}) {
    if (!effect || *effect == NormalFormStore::top) continue;
    const NormalForm& e = store_.get(*effect);
    seed.atoms.insert(seed.atoms.end(), e.atoms.begin(), e.atoms.end());
    seed.fills.insert(seed.fills.end(), e.fills.begin(), e.fills.end());
    for (const auto& entry : e.alls) seed.alls.push_back(entry);
  }
  sort_unique(seed.atoms);
  sort_unique(seed.fills);
  // The effect and the copied knowledge may both restrict the same role.
  merge_alls_by_role(seed.alls, [this](NfId x, NfId y) { return conjoin(x, y); });
  return seed;
}

ReasonerStats Reasoner::stats() const {
  return {model_.concepts.size(), model_.rules.size(), implicit_frame_axioms_, store_.size()};
}

}  // namespace tino::reasoner
