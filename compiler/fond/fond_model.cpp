#include "fond/fond_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "foe/foe.hpp"
#include "fond/forgetting.hpp"
#include "planner/world_model.hpp"

namespace tino::fond {
namespace {

// The FOE explored breadth-first, so that a KB that tinoc refuses (a
// reachable state that clashes) is refused here too, with the same path.
void check_for_clash(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init, std::size_t limit, FondModel& out) {
  foe::Foe foe(reasoner, init, limit);
  bool complete = foe.build_all();
  out.clash_checked_states = foe.size();
  out.clash_check_complete = complete;
  if (complete || !foe.problem() || foe.problem()->kind != foe::Problem::Kind::clash) return;
  const kb::Model& model = reasoner.model();
  const foe::Problem& problem = *foe.problem();
  std::vector<std::string> path;
  for (RoleId role : problem.path) path.push_back(model.role_name(role));
  throw FondError(fmt::format("fond-pddl: the KB is inconsistent: a reachable state knows both `{}` and `{}`, which are "
                              "disjoint ({})",
                              model.concept_name(problem.clash.first), model.concept_name(problem.clash.second),
                              path.empty() ? std::string("in the initial state")
                                           : fmt::format("path from init: {}", fmt::join(path, ", "))));
}

// Drops guards that another guard implies (absorption); sorts.
std::vector<Guard> absorb(std::vector<Guard> guards) {
  std::sort(guards.begin(), guards.end());
  guards.erase(std::unique(guards.begin(), guards.end()), guards.end());
  auto weaker = [](const Guard& a, const Guard& b) {  // a holds whenever b does
    return std::includes(b.known.begin(), b.known.end(), a.known.begin(), a.known.end()) &&
           std::includes(b.not_known.begin(), b.not_known.end(), a.not_known.begin(), a.not_known.end());
  };
  std::vector<Guard> kept;
  for (std::size_t i = 0; i < guards.size(); ++i) {
    bool implied = false;
    for (std::size_t j = 0; j < guards.size() && !implied; ++j) {
      implied = j != i && weaker(guards[j], guards[i]);  // distinct after unique: never mutual
    }
    if (!implied) kept.push_back(guards[i]);
  }
  return kept;
}

// `base` (sorted, closed under the Horn rules) plus `extra`, closed.
std::vector<ConceptId> close_over(const HornModel& horn, std::vector<ConceptId> base, const std::vector<ConceptId>& extra) {
  // Small sets: a sorted vector, not a flag per concept (this runs per action).
  std::vector<ConceptId> worklist;
  auto add = [&](ConceptId c) {
    auto it = std::lower_bound(base.begin(), base.end(), c);
    if (it != base.end() && *it == c) return;
    base.insert(it, c);
    worklist.push_back(c);
  };
  auto known = [&](ConceptId c) { return std::binary_search(base.begin(), base.end(), c); };
  for (ConceptId c : extra) add(c);
  while (!worklist.empty()) {
    ConceptId c = worklist.back();
    worklist.pop_back();
    for (std::uint32_t r : horn.rules_by_atom[c]) {
      const HornRule& rule = horn.rules[r];
      if (std::all_of(rule.lhs.begin(), rule.lhs.end(), known)) {
        for (ConceptId d : rule.rhs) add(d);
      }
    }
  }
  return base;
}

// What the precondition of an action guarantees about the predecessor: the
// concepts every guard requires, closed (states are closed), and those it
// requires unknown.
struct Guaranteed {
  std::vector<ConceptId> known;
  std::vector<ConceptId> unknown;
};

Guaranteed guaranteed(const HornModel& horn, const GroundAction& ground) {
  std::vector<ConceptId> common = ground.enabled_when.front().known;
  std::vector<ConceptId> unknown = ground.enabled_when.front().not_known;
  for (const Guard& guard : ground.enabled_when) {
    std::vector<ConceptId> both, both_unknown;
    std::set_intersection(common.begin(), common.end(), guard.known.begin(), guard.known.end(), std::back_inserter(both));
    std::set_intersection(unknown.begin(), unknown.end(), guard.not_known.begin(), guard.not_known.end(),
                          std::back_inserter(both_unknown));
    common = std::move(both);
    unknown = std::move(both_unknown);
  }
  unknown.insert(unknown.end(), ground.requires_unknown.begin(), ground.requires_unknown.end());
  std::sort(unknown.begin(), unknown.end());
  std::vector<ConceptId> always;
  for (std::uint32_t r : horn.unconditional_rules) always.insert(always.end(), horn.rules[r].rhs.begin(), horn.rules[r].rhs.end());
  always.insert(always.end(), common.begin(), common.end());
  return {close_over(horn, {}, always), std::move(unknown)};
}

// Drops from each condition what the precondition guarantees, and the
// conditions no closed predecessor satisfying the precondition can meet:
// their closure knows a concept the precondition requires unknown, or two
// disjoint concepts.
Dnf simplify(const HornModel& horn, const Dnf& dnf, const Guaranteed& pre) {
  auto possible = [&](const Term& term) {
    std::vector<ConceptId> closed = close_over(horn, pre.known, term);
    for (ConceptId c : closed) {
      if (std::binary_search(pre.unknown.begin(), pre.unknown.end(), c)) return false;
      for (ConceptId other : horn.disjoint_with[c]) {
        if (std::binary_search(closed.begin(), closed.end(), other)) return false;
      }
    }
    return true;
  };
  Dnf out;
  for (const Term& term : dnf) {
    if (!term.empty() && !possible(term)) continue;
    Term rest;
    std::set_difference(term.begin(), term.end(), pre.known.begin(), pre.known.end(), std::back_inserter(rest));
    add_term(out, std::move(rest));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void simplify(const HornModel& horn, Additions& additions, const Guaranteed& pre) {
  for (auto& [c, dnf] : additions.added) dnf = simplify(horn, dnf, pre);
  std::erase_if(additions.added, [](const auto& entry) { return entry.second.empty(); });
  additions.clash = simplify(horn, additions.clash, pre);
}

std::vector<ConceptId> atoms_only(reasoner::Reasoner& reasoner, reasoner::NfId id, const std::string& what) {
  const reasoner::NormalForm& nf = reasoner.store().get(id);
  // The description must be what its concepts alone make it (TBox closure),
  // or the FOE state would know more than a set of fluents can say.
  kb::Expr atoms;
  atoms.atoms = nf.atoms;
  if (reasoner.normalize(atoms) != id) {
    throw FondError(fmt::format("fond-pddl: the {} uses ∀ or FILLS beyond its concepts; only conjunctions of concepts "
                                "can be encoded as fluents",
                                what));
  }
  return nf.atoms;
}

// The world's facts stay fixed: each sensing outcome records its literal and
// what that makes a fact (world_facts.hpp); a sensing action on a recorded
// proposition is recalled, not drawn again.
void record_world_facts(const kb::Model& model, const planner::WorldModel& worlds, const EffectCompiler& effects, FondModel& out) {
  std::vector<std::pair<ConceptId, ConceptId>> sensed;
  for (const GroundAction& ground : out.actions) {
    const kb::Action& action = model.actions[ground.action];
    if (action.kind == kb::ActionKind::sensing) sensed.emplace_back(action.proposition, action.negation);
  }
  out.facts = compile_fact_records(worlds, effects, model.concepts.size(), sensed);
  std::vector<std::uint8_t> recorded_otherwise(model.concepts.size(), 0);  // not (only) by sensing it
  for (ConceptId c : out.facts.initial) recorded_otherwise[c] = 1;
  for (const auto& list : out.facts.implied_by) {
    for (const auto& [c, dnf] : list) recorded_otherwise[c] = 1;
  }
  for (GroundAction& ground : out.actions) {
    const kb::Action& action = model.actions[ground.action];
    if (action.kind != kb::ActionKind::sensing || !out.facts.recorded(action.proposition)) continue;
    ground.recorded = {action.proposition, action.negation};
    for (std::size_t k = 0; k < ground.outcomes.size(); ++k) {
      Outcome& outcome = ground.outcomes[k];
      ConceptId literal = model.roles[outcome.role].polarity == kb::Polarity::positive ? action.proposition : action.negation;
      if (recorded_otherwise[literal] || !effects.globally_kept(literal)) ground.recalls.push_back({k, literal});
      outcome.records.push_back({literal, Dnf{Term{}}});
      const auto& implied = out.facts.implied_by[literal];
      outcome.records.insert(outcome.records.end(), implied.begin(), implied.end());
      std::sort(outcome.records.begin(), outcome.records.end());
    }
  }
}

// The sensing actions the planner does not try (planner.cpp): a proposition
// is relevant when the goal may depend on it or on one it is correlated with
// (one component of the world model).
std::vector<std::uint8_t> irrelevant_sensing(reasoner::Reasoner& reasoner, const planner::WorldModel& worlds,
                                             const std::vector<reasoner::NfId>& goals, reasoner::NfId initial) {
  const kb::Model& model = reasoner.model();
  reasoner::Relevance relevance = reasoner.relevance(goals, initial);
  std::vector<std::uint8_t> relevant_component(worlds.size(), 0);
  for (planner::PropositionId p = 0; p < worlds.size(); ++p) {
    if (relevance(worlds.concept_of(p)) || relevance(worlds.negation_of(p))) relevant_component[worlds.component_of(p)] = 1;
  }
  std::vector<std::uint8_t> left_out(model.actions.size(), 0);
  for (ActionId a = 0; a < model.actions.size(); ++a) {
    const kb::Action& action = model.actions[a];
    if (action.kind != kb::ActionKind::sensing) continue;
    left_out[a] = relevant_component[worlds.component_of(*worlds.proposition_of(action.proposition))] ? 0 : 1;
  }
  return left_out;
}

}  // namespace

FondModel compile_fond_model(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init,
                             const std::vector<reasoner::NfId>& goal_disjuncts, const FondModelOptions& options) {
  const kb::Model& model = reasoner.model();
  FondModel out;
  if (goal_disjuncts.empty()) throw FondError("fond-pddl: no goal");

  reasoner::Knowledge initial = reasoner.close_state(init);
  if (initial.clash) {
    throw FondError(fmt::format("fond-pddl: the KB is inconsistent: the initial state knows both `{}` and `{}`, which are "
                                "disjoint",
                                model.concept_name(initial.clash->first), model.concept_name(initial.clash->second)));
  }
  atoms_only(reasoner, reasoner.store().intern(init), "initial state");
  out.init = reasoner.store().get(initial.description).atoms;
  for (reasoner::NfId goal : goal_disjuncts) out.goal.push_back(atoms_only(reasoner, goal, "goal"));

  HornModel horn = build_horn_model(reasoner);
  check_for_clash(reasoner, init, options.clash_check_states, out);
  planner::WorldModel worlds(reasoner);
  if (worlds.error()) throw FondError(fmt::format("fond-pddl: {}", *worlds.error()));
  std::vector<std::uint8_t> left_out;
  if (options.skip_irrelevant_sensing) {
    left_out = irrelevant_sensing(reasoner, worlds, goal_disjuncts, initial.description);
    out.irrelevant_sensing = static_cast<std::size_t>(std::count(left_out.begin(), left_out.end(), 1));
  }
  Reachability reach = relaxed_reachability(horn, model, out.init, left_out);
  EffectCompiler effects(horn, model, reach);
  std::vector<std::vector<ConceptId>> known_before = known_when_applicable(horn, model, reach, effects, out.init);

  for (ConceptId c = 0; c < horn.concept_count; ++c) {
    if (reach.atom[c]) out.fluents.push_back(c);
  }
  for (const auto& conjunction : out.goal) out.fluents.insert(out.fluents.end(), conjunction.begin(), conjunction.end());
  std::sort(out.fluents.begin(), out.fluents.end());
  out.fluents.erase(std::unique(out.fluents.begin(), out.fluents.end()), out.fluents.end());

  for (ActionId a = 0; a < model.actions.size(); ++a) {
    if (!reach.action[a]) continue;
    const kb::Action& action = model.actions[a];
    GroundAction ground;
    ground.action = a;
    const bool sensing = action.kind == kb::ActionKind::sensing;
    if (sensing) ground.requires_unknown = {std::min(action.proposition, action.negation), std::max(action.proposition, action.negation)};
    for (std::uint32_t e : horn.enablers_by_action[a]) {
      const Enabler& enabler = horn.enablers[e];
      auto reachable = [&](ConceptId c) { return reach.atom[c] != 0; };
      if (!std::all_of(enabler.known.begin(), enabler.known.end(), reachable)) continue;
      Guard guard{enabler.known, {}};
      for (ConceptId c : enabler.not_known) {
        // Implied by the sensing action's own precondition, or vacuous.
        if (!std::binary_search(ground.requires_unknown.begin(), ground.requires_unknown.end(), c) && reach.atom[c]) {
          guard.not_known.push_back(c);
        }
      }
      ground.enabled_when.push_back(std::move(guard));
    }
    ground.enabled_when = absorb(std::move(ground.enabled_when));
    if (ground.enabled_when.empty()) continue;  // never executable
    const Guaranteed pre = guaranteed(horn, ground);

    if (sensing) {
      for (RoleId role : {action.role, action.negative_role}) {
        Additions additions = effects.sensing(role, action.proposition, action.negation);
        simplify(horn, additions, pre);
        ground.outcomes.push_back({role, {}, std::move(additions.added), std::move(additions.clash), {}});
      }
    } else {
      Additions additions = effects.moving(action.role);
      simplify(horn, additions, pre);
      Outcome outcome{action.role, {}, std::move(additions.added), std::move(additions.clash), {}};
      for (ConceptId c : known_before[a]) {
        if (horn.persists(c, action.role)) continue;
        auto added = std::lower_bound(outcome.adds.begin(), outcome.adds.end(), c,
                                      [](const auto& entry, ConceptId x) { return entry.first < x; });
        if (added != outcome.adds.end() && added->first == c && is_always(added->second)) continue;
        outcome.deletes.push_back(c);
      }
      ground.outcomes.push_back(std::move(outcome));
    }
    for (const Outcome& outcome : ground.outcomes) out.needs_consistency = out.needs_consistency || !outcome.clash.empty();
    out.actions.push_back(std::move(ground));
  }
  record_world_facts(model, worlds, effects, out);
  return out;
}

}  // namespace tino::fond
