#include "fond/horn_model.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tino::fond {
namespace {

std::vector<ConceptId> sorted_unique(std::vector<ConceptId> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::string where(const kb::Model& model, const kb::Expr& expr) {
  return fmt::format("`{}`", kb::to_string(model, expr));
}

std::string text(const kb::Model& model, const kb::Rule& rule) {
  return fmt::format("`{} ↦ {}`", kb::to_string(model, rule.lhs), kb::to_string(model, rule.rhs));
}

}  // namespace

bool HornModel::persists(ConceptId c, RoleId moving_role) const {
  if (persists_through_moving[c]) return true;
  const auto& list = persists_through_role[moving_role];
  return std::binary_search(list.begin(), list.end(), c);
}

HornModel build_horn_model(reasoner::Reasoner& reasoner) {
  const kb::Model& model = reasoner.model();
  HornModel horn;
  const std::size_t n = model.concepts.size();
  horn.concept_count = n;
  horn.effects_by_role.resize(model.roles.size());
  horn.enablers_by_action.resize(model.actions.size());
  horn.disjoint_with.resize(n);
  horn.persists_through_moving.assign(n, 0);
  horn.persists_through_role.resize(model.roles.size());

  // The TBox: told parents (C ≤ D: C known ⇒ D known) and recognised
  // definitions (A ≐ D: D's concepts known ⇒ A known). A definition that
  // tests ALL or FILLS would be recognised from a state's non-concept parts.
  for (ConceptId c = 0; c < n; ++c) {
    const kb::Expr& told = model.told[c];
    if (!told.atoms.empty()) horn.rules.push_back({{c}, sorted_unique(told.atoms)});
    if (model.concepts[c].kind == kb::ConceptKind::defined) {
      if (!told.alls.empty() || !told.fills.empty()) {
        throw FondError(fmt::format("fond-pddl: the definition of `{}` tests ∀ or FILLS ({}), which has no propositional "
                                    "encoding over known concepts",
                                    model.concept_name(c), where(model, told)),
                        model.concepts[c].loc);
      }
      horn.rules.push_back({sorted_unique(told.atoms), {c}});
    }
  }

  for (const kb::Rule& rule : model.rules) {
    const kb::Expr& lhs = rule.lhs;
    const kb::Expr& rhs = rule.rhs;
    if (!lhs.alls.empty() || !lhs.fills.empty()) {
      throw FondError(fmt::format("fond-pddl: the rule {} tests ∀ or FILLS on its left side, which has no "
                                  "propositional encoding over known concepts",
                                  text(model, rule)),
                      rule.loc);
    }
    std::vector<ConceptId> known = sorted_unique(lhs.atoms);
    std::vector<ConceptId> not_known;
    for (ConceptId s : lhs.not_known) {
      not_known.push_back(s);
      if (auto complement = model.concepts[s].complement) not_known.push_back(*complement);
    }
    not_known = sorted_unique(not_known);
    if (!not_known.empty() && (!rhs.atoms.empty() || !rhs.alls.empty() || !rhs.fills.empty())) {
      // A ∀ concluded under notₖ survives sensing in the FOE (Γ_FR copies it)
      // although the rule no longer fires: state content beyond concepts.
      throw FondError(fmt::format("fond-pddl: the rule {} concludes more than ∃ₖ under notₖ; only `... ⊓ notₖ S ↦ ∃ₖ R` "
                                  "is supported",
                                  text(model, rule)),
                      rule.loc);
    }
    for (RoleId role : rhs.kappas) {
      const kb::Role& r = model.roles[role];
      auto id = static_cast<std::uint32_t>(horn.enablers.size());
      horn.enablers.push_back({known, not_known, role});
      horn.enablers_by_action[*r.action].push_back(id);
    }
    if (!rhs.atoms.empty()) horn.rules.push_back({known, sorted_unique(rhs.atoms)});
    for (const kb::All& all : rhs.alls) {
      // ∀ over a static role is part of the state's description, derived
      // from its concepts like the rule itself; only action roles move.
      if (!model.roles[all.role].is_action()) continue;
      if (!all.filler.alls.empty() || !all.filler.fills.empty()) {
        throw FondError(fmt::format("fond-pddl: the rule {} concludes ∀{}.{}: a filler with ∀ or FILLS makes the "
                                    "successor know more than concepts",
                                    text(model, rule), model.role_name(all.role), kb::to_string(model, all.filler)),
                        rule.loc);
      }
      const reasoner::NormalForm& filler = reasoner.store().get(reasoner.normalize(all.filler));
      horn.effects_by_role[all.role].push_back({known, filler.atoms});
    }
  }

  horn.rules_by_atom.resize(n);
  for (std::uint32_t r = 0; r < horn.rules.size(); ++r) {
    if (horn.rules[r].lhs.empty()) horn.unconditional_rules.push_back(r);
    for (ConceptId c : horn.rules[r].lhs) horn.rules_by_atom[c].push_back(r);
  }
  horn.enablers_by_atom.resize(n);
  for (std::uint32_t e = 0; e < horn.enablers.size(); ++e) {
    for (ConceptId c : horn.enablers[e].known) horn.enablers_by_atom[c].push_back(e);
  }

  for (const auto& group : model.disjoint_groups) {
    for (ConceptId a : group) {
      for (ConceptId b : group) {
        if (a != b) horn.disjoint_with[a].push_back(b);
      }
    }
  }
  for (auto& partners : horn.disjoint_with) partners = sorted_unique(std::move(partners));

  for (const kb::Persistence& p : model.persistences) {
    if (p.all_moving || p.all_actions) horn.persists_through_moving[p.concept_id] = 1;
    for (RoleId role : p.roles) horn.persists_through_role[role].push_back(p.concept_id);
  }
  for (auto& list : horn.persists_through_role) list = sorted_unique(std::move(list));
  return horn;
}

Reachability relaxed_reachability(const HornModel& horn, const kb::Model& model, const std::vector<ConceptId>& init,
                                  const std::vector<std::uint8_t>& left_out) {
  Reachability reach;
  reach.atom.assign(horn.concept_count, 0);
  reach.action.assign(model.actions.size(), 0);
  // Counters of the concepts each rule, enabler and effect still waits for.
  std::vector<std::uint32_t> rule_missing(horn.rules.size());
  for (std::size_t r = 0; r < horn.rules.size(); ++r) rule_missing[r] = static_cast<std::uint32_t>(horn.rules[r].lhs.size());
  std::vector<std::uint32_t> enabler_missing(horn.enablers.size());
  for (std::size_t e = 0; e < horn.enablers.size(); ++e) {
    enabler_missing[e] = static_cast<std::uint32_t>(horn.enablers[e].known.size());
  }
  struct EffectRef {
    RoleId role;
    std::uint32_t index;
  };
  std::vector<std::vector<EffectRef>> effects_by_atom(horn.concept_count);
  std::vector<std::vector<std::uint32_t>> effect_missing(horn.effects_by_role.size());
  for (RoleId role = 0; role < horn.effects_by_role.size(); ++role) {
    const auto& effects = horn.effects_by_role[role];
    effect_missing[role].resize(effects.size());
    for (std::uint32_t i = 0; i < effects.size(); ++i) {
      effect_missing[role][i] = static_cast<std::uint32_t>(effects[i].lhs.size());
      for (ConceptId c : effects[i].lhs) effects_by_atom[c].push_back({role, i});
    }
  }
  auto role_enabled = [&](RoleId role) { return reach.action[*model.roles[role].action] != 0; };

  std::vector<ConceptId> worklist;
  auto add = [&](ConceptId c) {
    if (!reach.atom[c]) {
      reach.atom[c] = 1;
      worklist.push_back(c);
    }
  };
  auto add_all = [&](const std::vector<ConceptId>& atoms) {
    for (ConceptId c : atoms) add(c);
  };
  auto enable = [&](RoleId role) {
    ActionId action = *model.roles[role].action;
    if (reach.action[action] || (!left_out.empty() && left_out[action])) return;
    reach.action[action] = 1;
    const kb::Action& a = model.actions[action];
    std::vector<RoleId> roles{a.role};
    if (a.kind == kb::ActionKind::sensing) roles.push_back(a.negative_role);
    for (RoleId r : roles) {
      for (std::uint32_t i = 0; i < horn.effects_by_role[r].size(); ++i) {
        if (effect_missing[r][i] == 0) add_all(horn.effects_by_role[r][i].filler);
      }
    }
  };

  for (std::uint32_t r : horn.unconditional_rules) add_all(horn.rules[r].rhs);
  for (std::uint32_t e = 0; e < horn.enablers.size(); ++e) {
    if (enabler_missing[e] == 0) enable(horn.enablers[e].role);
  }
  for (RoleId role = 0; role < horn.effects_by_role.size(); ++role) {
    for (std::uint32_t i = 0; i < horn.effects_by_role[role].size(); ++i) {
      if (effect_missing[role][i] == 0 && role_enabled(role)) add_all(horn.effects_by_role[role][i].filler);
    }
  }
  add_all(init);
  while (!worklist.empty()) {
    ConceptId c = worklist.back();
    worklist.pop_back();
    for (std::uint32_t r : horn.rules_by_atom[c]) {
      if (--rule_missing[r] == 0) add_all(horn.rules[r].rhs);
    }
    for (std::uint32_t e : horn.enablers_by_atom[c]) {
      if (--enabler_missing[e] == 0) enable(horn.enablers[e].role);
    }
    for (const EffectRef& ref : effects_by_atom[c]) {
      if (--effect_missing[ref.role][ref.index] == 0 && role_enabled(ref.role)) {
        add_all(horn.effects_by_role[ref.role][ref.index].filler);
      }
    }
  }
  return reach;
}

}  // namespace tino::fond
