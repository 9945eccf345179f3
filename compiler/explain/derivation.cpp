#include "explain/derivation.hpp"

#include <algorithm>
#include <set>

namespace tino::explain {

namespace {

using Kind = Derivation::Kind;

class Deriver {
 public:
  explicit Deriver(const Replay& replay) : replay_(replay), model_(replay.reasoner().model()) {}

  Derivation derive(std::size_t state, ConceptId c) {
    Derivation d;
    d.concept_id = c;
    d.state = state;
    if (!shown_.insert({state, c}).second) {
      d.kind = Kind::repeated;
      return d;
    }
    const TracedState& s = replay_.states()[state];
    const reasoner::ClosureTrace::Atom* atom = s.trace.find_atom(c);
    if (atom == nullptr) {
      d.kind = Kind::carried;
      return d;
    }
    switch (atom->origin.kind) {
      case reasoner::Origin::Kind::seed:
        from_seed(d);
        break;
      case reasoner::Origin::Kind::told:
        d.kind = Kind::told;
        d.source_concept = atom->origin.source;
        d.premises.push_back(derive(state, atom->origin.source));
        break;
      case reasoner::Origin::Kind::definition:
        d.kind = Kind::definition;
        for (ConceptId a : model_.told[c].atoms) d.premises.push_back(derive(state, a));
        break;
      case reasoner::Origin::Kind::rule:
        d.kind = Kind::rule;
        d.rule = atom->origin.source;
        add_condition(d, state, *d.rule);
        break;
    }
    return d;
  }

  // The atoms of a rule's condition, each derived in `state`, and its notₖ tests.
  void add_condition(Derivation& d, std::size_t state, std::uint32_t rule) {
    const kb::Expr& lhs = model_.rules[rule].lhs;
    for (ConceptId a : lhs.atoms) d.premises.push_back(derive(state, a));
    d.not_known = lhs.not_known;
  }

 private:
  void from_seed(Derivation& d) {
    const TracedState& s = replay_.states()[d.state];
    const SeedOrigin* origin = s.seed_origin(d.concept_id);
    if (origin == nullptr || d.state == 0) {
      d.kind = d.state == 0 ? Kind::initial : Kind::carried;
      return;
    }
    switch (origin->kind) {
      case SeedOrigin::Kind::initial:
        d.kind = Kind::initial;
        return;
      case SeedOrigin::Kind::carried:
        d.kind = Kind::carried;
        return;
      case SeedOrigin::Kind::kept_by_sensing:
      case SeedOrigin::Kind::persisted:
        kept(d);
        return;
      case SeedOrigin::Kind::effect:
        break;
    }
    d.role = s.via;
    const std::size_t before = d.state - 1;
    if (origin->unconditional_rule) {
      d.rule = origin->unconditional_rule;
      d.kind = model_.rules[*d.rule].origin == kb::RuleOrigin::sensing_effect ? Kind::sensed : Kind::effect;
      return;
    }
    d.kind = Kind::effect;
    if (origin->all_origin.kind == reasoner::Origin::Kind::rule) {
      d.rule = origin->all_origin.source;
      add_condition(d, before, *d.rule);
    } else if (origin->all_origin.kind == reasoner::Origin::Kind::told) {
      d.source_concept = origin->all_origin.source;
      d.premises.push_back(derive(before, *d.source_concept));
    }
  }

  // Walks back while the atom was only kept, to the state that derived it.
  void kept(Derivation& d) {
    d.kind = Kind::kept;
    std::size_t k = d.state;
    while (k > 0) {
      const TracedState& s = replay_.states()[k];
      const reasoner::ClosureTrace::Atom* atom = s.trace.find_atom(d.concept_id);
      if (atom == nullptr || atom->origin.kind != reasoner::Origin::Kind::seed) break;
      const SeedOrigin* origin = s.seed_origin(d.concept_id);
      if (origin == nullptr ||
          (origin->kind != SeedOrigin::Kind::persisted && origin->kind != SeedOrigin::Kind::kept_by_sensing)) {
        break;
      }
      d.kept_through.push_back(*s.via);
      if (origin->persistence && !d.persistence) d.persistence = origin->persistence;
      --k;
    }
    std::reverse(d.kept_through.begin(), d.kept_through.end());
    d.since = k;
    d.premises.push_back(derive(k, d.concept_id));
  }

  const Replay& replay_;
  const kb::Model& model_;
  std::set<std::pair<std::size_t, ConceptId>> shown_;
};

// What `state` lacks for `condition` (a rule's or a definition's left side).
Blocked lacking(const Replay& replay, std::size_t state, const kb::Expr& condition) {
  const reasoner::Reasoner& reasoner = replay.reasoner();
  const TracedState& s = replay.states()[state];
  Blocked b;
  for (ConceptId a : condition.atoms) {
    if (!s.knows(reasoner, a)) b.missing.push_back(a);
  }
  const kb::Model& model = reasoner.model();
  for (ConceptId n : condition.not_known) {
    auto complement = model.concepts[n].complement;
    if (s.knows(reasoner, n) || (complement && s.knows(reasoner, *complement))) b.known_not_known.push_back(n);
  }
  b.other_parts = b.missing.empty() && b.known_not_known.empty();
  return b;
}

bool mentions(const std::vector<RoleId>& roles, RoleId role) { return std::find(roles.begin(), roles.end(), role) != roles.end(); }

}  // namespace

Derivation derive(const Replay& replay, std::size_t state, ConceptId c) { return Deriver(replay).derive(state, c); }

std::vector<Derivation> derive(const Replay& replay, std::size_t state, const std::vector<ConceptId>& concepts) {
  Deriver deriver(replay);
  std::vector<Derivation> out;
  for (ConceptId c : concepts) out.push_back(deriver.derive(state, c));
  return out;
}

Executability executability(const Replay& replay, std::size_t state, kb::ActionId action_id) {
  const kb::Model& model = replay.reasoner().model();
  const kb::Action& action = model.actions[action_id];
  const TracedState& s = replay.states()[state];
  Executability e;
  e.role = action.role;
  e.executable = replay.can_take(state, action.role);
  const bool sensing = action.kind == kb::ActionKind::sensing;
  if (sensing) {
    e.already_known = s.knows(replay.reasoner(), action.proposition) || s.knows(replay.reasoner(), action.negation);
  }
  const reasoner::ClosureTrace::Kappa* kappa = s.trace.find_kappa(action.role);
  if (kappa == nullptr && sensing) kappa = s.trace.find_kappa(action.negative_role);
  if (kappa != nullptr && kappa->origin.kind == reasoner::Origin::Kind::rule) {
    e.rule = kappa->origin.source;
    Derivation holder;
    Deriver deriver(replay);
    deriver.add_condition(holder, state, *e.rule);
    e.premises = std::move(holder.premises);
    e.not_known = std::move(holder.not_known);
    return e;
  }
  for (std::uint32_t i = 0; i < model.rules.size(); ++i) {
    const kb::Rule& rule = model.rules[i];
    if (!mentions(rule.rhs.kappas, action.role) && !(sensing && mentions(rule.rhs.kappas, action.negative_role))) continue;
    Blocked b = lacking(replay, state, rule.lhs);
    b.kind = Blocked::Kind::rule;
    b.rule = i;
    // `sense ... when` makes one rule per outcome, from one statement: one reason.
    const bool repeats = std::any_of(e.blocked.begin(), e.blocked.end(), [&](const Blocked& other) {
      return model.rules[*other.rule].loc == rule.loc && other.missing == b.missing && other.known_not_known == b.known_not_known;
    });
    if (!repeats) e.blocked.push_back(std::move(b));
  }
  return e;
}

std::vector<Blocked> absence(const Replay& replay, std::size_t state, ConceptId c) {
  const kb::Model& model = replay.reasoner().model();
  std::vector<Blocked> out;
  auto has = [](const std::vector<ConceptId>& atoms, ConceptId x) { return std::find(atoms.begin(), atoms.end(), x) != atoms.end(); };
  if (model.concepts[c].kind == kb::ConceptKind::defined) {
    Blocked b = lacking(replay, state, model.told[c]);
    b.kind = Blocked::Kind::definition;
    b.concept_id = c;
    out.push_back(std::move(b));
  }
  for (ConceptId x = 0; x < model.concepts.size(); ++x) {
    if (x == c || model.concepts[x].kind == kb::ConceptKind::defined || !has(model.told[x].atoms, c)) continue;
    Blocked b;
    b.kind = Blocked::Kind::told;
    b.concept_id = x;
    b.missing = {x};
    out.push_back(std::move(b));
  }
  for (std::uint32_t i = 0; i < model.rules.size(); ++i) {
    const kb::Rule& rule = model.rules[i];
    if (has(rule.rhs.atoms, c)) {
      Blocked b = lacking(replay, state, rule.lhs);
      b.kind = Blocked::Kind::rule;
      b.rule = i;
      out.push_back(std::move(b));
    }
    for (const kb::All& all : rule.rhs.alls) {
      if (!model.roles[all.role].is_action() || !has(all.filler.atoms, c)) continue;
      Blocked b;
      b.kind = Blocked::Kind::effect;
      b.rule = i;
      b.role = all.role;
      b.missing = rule.lhs.atoms;  // what the state before the action must know
      out.push_back(std::move(b));
    }
  }
  return out;
}

}  // namespace tino::explain
