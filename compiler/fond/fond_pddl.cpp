#include "fond/fond_pddl.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "fond/fond_model.hpp"
#include "fond/pddl_text.hpp"
#include "fond/typed_layout.hpp"

namespace tino::fond {
namespace {

// FD-based planners (PRP among them) accept integer costs only: costs are
// scaled by the smallest power of ten that makes them all integers.
long long cost_scale(const kb::Model& model, const FondModel& fond) {
  for (long long scale = 1; scale <= 1'000'000; scale *= 10) {
    bool integral = true;
    for (const GroundAction& ground : fond.actions) {
      double scaled = model.actions[ground.action].cost * static_cast<double>(scale);
      integral = integral && std::abs(scaled - std::round(scaled)) < 1e-9;
    }
    if (integral) return scale;
  }
  return 1'000'000;
}

class Writer {
 public:
  // With `families`, the typed encoding: predicates over objects for the
  // concepts that are family instances and one action schema per family
  // whose members agree (typed() says whether any did).
  Writer(reasoner::Reasoner& reasoner, const FondModel& fond, std::string_view problem_name, const FondOptions& options,
         const FamilyInstances* families)
      : reasoner_(reasoner), model_(reasoner.model()), fond_(fond), options_(options), families_(families) {
    problem_ = names_.make("", problem_name.empty() ? "problem" : problem_name);
    domain_ = names_.make("tino-", problem_);
    if (families_) layout_ = make_typed_layout(model_, fond, *families_);
    name_predicates();
    name_actions();
    consistent_ = names_.make("", "kb-consistent");
    if (fond.goal.size() > 1) {
      goal_reached_ = names_.make("", "goal-reached");
      for (std::size_t i = 0; i < fond.goal.size(); ++i) goal_actions_.push_back(names_.make("", fmt::format("achieve-goal-{}", i + 1)));
    }
    scale_ = cost_scale(model_, fond);
  }

  bool typed() const { return lifted_groups_ > 0; }

  std::size_t action_count() const {
    std::size_t count = goal_actions_.size();
    for (const auto& names : action_names_) count += names.size() * (1 + names.front().recall.size());  // per guard
    return count;
  }

  // The (:action ...) blocks written: a lifted group's once.
  std::size_t schema_count() const {
    std::size_t count = goal_actions_.size();
    for (const Group& group : groups_) {
      const std::vector<ActionNames>& names = action_names_[group.members.front()];
      count += names.size() * (1 + names.front().recall.size());  // per guard
    }
    return count;
  }

  std::string domain() const {
    std::string out = header("domain");
    auto o = std::back_inserter(out);
    for (const GroundAction& ground : fond_.actions) {
      const kb::Action& action = model_.actions[ground.action];
      if (action.kind == kb::ActionKind::sensing) {
        fmt::format_to(o, "; {}: P({}) = {} (FOND planners ignore it)\n", action.name, model_.concept_name(action.proposition),
                       action.prior);
      }
    }
    fmt::format_to(o, "(define (domain {})\n  (:requirements {})\n", domain_, requirements());
    if (typed()) write_types_and_constants(out);
    out += "  (:predicates\n";
    if (typed()) {
      for (std::size_t p = 0; p < layout_->predicates.size(); ++p) {
        if (!k_predicate_[p].empty()) fmt::format_to(o, "    ({}{})\n", k_predicate_[p], typed_arguments(layout_->predicates[p].types));
        if (!fact_predicate_[p].empty()) fmt::format_to(o, "    ({}{})\n", fact_predicate_[p], typed_arguments(layout_->predicates[p].types));
      }
    }
    for (ConceptId c : fond_.fluents) {
      if (!fluent_[c].empty()) fmt::format_to(o, "    ({})\n", fluent_[c]);
    }
    for (ConceptId c : fond_.facts.literals) {
      if (!fact_[c].empty()) fmt::format_to(o, "    ({})\n", fact_[c]);
    }
    for (const Group& group : groups_) {
      if (group.lifted) fmt::format_to(o, "    ({}{})\n", group.family, typed_arguments(parameters(group).types));
    }
    if (!goal_reached_.empty()) fmt::format_to(o, "    ({})\n", goal_reached_);
    if (fond_.needs_consistency) fmt::format_to(o, "    ({})\n", consistent_);
    out += "  )\n  (:functions (total-cost) - number)\n";
    for (const Group& group : groups_) write_group(out, group);
    for (std::size_t i = 0; i < goal_actions_.size(); ++i) write_goal_action(out, i);
    out += ")\n";
    return out;
  }

  std::string problem() const {
    std::string out = header("problem");
    auto o = std::back_inserter(out);
    const Scope constants;
    fmt::format_to(o, "(define (problem {})\n  (:domain {})\n  (:init\n", problem_, domain_);
    for (ConceptId c : fond_.init) fmt::format_to(o, "    {}\n", known(c, constants));
    for (ConceptId c : fond_.facts.initial) fmt::format_to(o, "    {}\n", fact(c, constants));
    for (const Group& group : groups_) {
      if (!group.lifted) continue;
      for (std::size_t a : group.members) {
        const TypedLayout::Parameters& row = *layout_->parameters_of[a];
        std::string atom = "(" + group.family;
        for (std::size_t b = 0; b < row.bindings.size(); ++b) atom += " " + object(row.types[b], row.bindings[b].second);
        fmt::format_to(o, "    {})\n", atom);
      }
    }
    if (fond_.needs_consistency) fmt::format_to(o, "    ({})\n", consistent_);
    out += "    (= (total-cost) 0)\n  )\n  (:goal ";
    // A `⊔` goal is reached by a goal action per alternative (PRP turns a
    // disjunctive goal into an axiom, which it refuses).
    std::vector<std::string> goal = goal_reached_.empty() ? literals(fond_.goal.front(), {}, constants)
                                                          : std::vector<std::string>{fmt::format("({})", goal_reached_)};
    if (fond_.needs_consistency) goal.insert(goal.begin(), fmt::format("({})", consistent_));
    out += conjoin(goal);
    out += ")\n  (:metric minimize (total-cost))\n)\n";
    return out;
  }

 private:
  // PRP's translator splits an `(or ...)` precondition into operators of one
  // name and then refuses them: one action per guard instead, and per
  // recorded outcome of a sensing action.
  struct ActionNames {
    std::string draw;                 // the action (a sensing action: its nondeterministic draw)
    std::vector<std::string> recall;  // per outcome: the deterministic sensing of a recorded fact
  };

  // Actions written as one: a family's members whose text is the same with
  // their rows as parameters (lifted), or one action alone.
  struct Group {
    std::vector<std::size_t> members;  // indices into fond_.actions, in order
    bool lifted = false;
    std::string family;                // lifted: the static predicate listing the members' rows
  };

  const TypedLayout::Parameters& parameters(const Group& group) const { return *layout_->parameters_of[group.members.front()]; }
  Scope scope_of(const Group& group) const { return group.lifted ? Scope{&parameters(group)} : Scope{}; }

  // Predicate names: one per family template (k- and fact-) where the
  // layout has atoms, one 0-ary per other concept.
  void name_predicates() {
    fluent_.resize(model_.concepts.size());
    fact_.resize(model_.concepts.size());
    if (layout_) {
      k_predicate_.resize(layout_->predicates.size());
      fact_predicate_.resize(layout_->predicates.size());
      type_name_.resize(layout_->types.size());
      objects_.resize(layout_->types.size());
    }
    auto atom = [&](ConceptId c) -> const TypedLayout::Atom* { return layout_ && layout_->atom_of[c] ? &*layout_->atom_of[c] : nullptr; };
    for (ConceptId c : fond_.fluents) {
      if (const TypedLayout::Atom* a = atom(c)) {
        if (k_predicate_[a->predicate].empty()) k_predicate_[a->predicate] = names_.make("k-", schema_name(layout_->predicates[a->predicate].schema));
      } else {
        fluent_[c] = names_.make("k-", model_.concept_name(c));
      }
    }
    for (ConceptId c : fond_.facts.literals) {
      if (const TypedLayout::Atom* a = atom(c)) {
        if (fact_predicate_[a->predicate].empty()) fact_predicate_[a->predicate] = names_.make("fact-", schema_name(layout_->predicates[a->predicate].schema));
      } else {
        fact_[c] = names_.make("fact-", model_.concept_name(c));
      }
    }
    if (!layout_) return;
    for (std::size_t t = 0; t < layout_->types.size(); ++t) {
      type_name_[t] = names_.make("", layout_->types[t].name);
      for (const std::string& value : layout_->types[t].values) objects_[t].emplace(value, names_.make("", type_name_[t] + "-" + value));
    }
  }

  // Groups the actions (lifting the families whose members agree) and names
  // what each group writes.
  void name_actions() {
    std::map<std::string, std::size_t> group_of_text;
    for (std::size_t a = 0; a < fond_.actions.size(); ++a) {
      const auto* row = layout_ ? &layout_->parameters_of[a] : nullptr;
      if (!row || !*row) {
        groups_.push_back({{a}, false, {}});
        continue;
      }
      // The member's text with its row as parameters, its names lifted.
      const Scope scope{&**row};
      std::string text;
      for (const auto& [variable, value] : (*row)->bindings) text += variable + " ";
      write_actions(text, fond_.actions[a], base_names(fond_.actions[a], scope), scope, {}, {});
      auto [it, inserted] = group_of_text.try_emplace(text, groups_.size());
      if (inserted) groups_.push_back({{a}, true, {}});
      else groups_[it->second].members.push_back(a);
    }
    // A family of one is written as the action it is.
    for (Group& group : groups_) group.lifted = group.lifted && group.members.size() > 1;
    action_names_.resize(fond_.actions.size());
    for (Group& group : groups_) {
      const Scope scope = scope_of(group);
      std::vector<ActionNames> names;
      for (ActionNames base : base_names(fond_.actions[group.members.front()], scope)) {
        ActionNames made{names_.make("", base.draw), {}};
        for (const std::string& recall : base.recall) made.recall.push_back(names_.make("", recall));
        names.push_back(std::move(made));
      }
      if (group.lifted) {
        ++lifted_groups_;
        group.family = names_.make("family-", schema_name(parameters(group).schema));
      }
      for (std::size_t a : group.members) action_names_[a] = names;
    }
  }

  std::vector<ActionNames> base_names(const GroundAction& ground, const Scope& scope) const {
    const std::string name = lifted_name(families_, model_.actions[ground.action].name, scope);
    std::vector<ActionNames> out;
    for (const Guard& guard : ground.enabled_when) {
      std::string base = name;
      if (ground.enabled_when.size() > 1) {
        std::vector<std::string> parts;
        for (ConceptId c : guard.known) parts.push_back(lifted_name(families_, model_.concept_name(c), scope));
        for (ConceptId c : guard.not_known) parts.push_back("unknown-" + lifted_name(families_, model_.concept_name(c), scope));
        base += parts.empty() ? std::string("-always") : fmt::format("-when-{}", fmt::join(parts, "-"));
      }
      ActionNames names{base, {}};
      for (const GroundAction::Recall& recall : ground.recalls) {
        names.recall.push_back(fmt::format("{}-recall-{}", base, lifted_name(families_, model_.concept_name(recall.literal), scope)));
      }
      out.push_back(std::move(names));
    }
    return out;
  }

  const std::string& object(std::size_t type, const std::string& value) const { return objects_[type].at(value); }

  std::string atom(const std::string& zero_ary, const std::vector<std::string>& predicates, ConceptId c, const Scope& scope) const {
    if (!layout_ || !layout_->atom_of[c]) return fmt::format("({})", zero_ary);
    const TypedLayout::Atom& a = *layout_->atom_of[c];
    std::string out = "(" + predicates[a.predicate];
    for (std::size_t j = 0; j < a.values.size(); ++j) {
      const std::string_view variable = scope.variable_of(a.values[j]);
      out += variable.empty() ? " " + object(layout_->predicates[a.predicate].types[j], a.values[j]) : fmt::format(" ?{}", variable);
    }
    return out + ")";
  }
  std::string known(ConceptId c, const Scope& scope) const { return atom(fluent_[c], k_predicate_, c, scope); }
  std::string fact(ConceptId c, const Scope& scope) const { return atom(fact_[c], fact_predicate_, c, scope); }

  std::string typed_arguments(const std::vector<std::size_t>& types) const {
    std::string out;
    for (std::size_t j = 0; j < types.size(); ++j) out += fmt::format(" ?x{} - {}", j + 1, type_name_[types[j]]);
    return out;
  }

  void write_types_and_constants(std::string& out) const {
    auto o = std::back_inserter(out);
    fmt::format_to(o, "  (:types {} - object)\n  (:constants\n", fmt::join(type_name_, " "));
    for (std::size_t t = 0; t < layout_->types.size(); ++t) {
      std::vector<std::string> names;
      for (const std::string& value : layout_->types[t].values) names.push_back(object(t, value));
      fmt::format_to(o, "    {} - {}\n", fmt::join(names, " "), type_name_[t]);
    }
    out += "  )\n";
  }

  // A conjunction by its most specific concepts, as the FOE's DOT labels.
  std::string describe(const std::vector<ConceptId>& conjunction) const {
    std::vector<std::string> names;
    for (ConceptId c : reasoner_.most_specific(conjunction)) names.push_back(model_.concept_name(c));
    return names.empty() ? std::string("top") : fmt::format("{}", fmt::join(names, " and "));
  }

  std::string header(std::string_view part) const {
    std::string goal = options_.goal_text;
    if (goal.empty()) {
      std::vector<std::string> alternatives;
      for (const auto& conjunction : fond_.goal) alternatives.push_back(describe(conjunction));
      goal = fmt::format("{}", fmt::join(alternatives, " or "));
    }
    std::vector<std::string> init_names;
    for (ConceptId c : fond_.init) init_names.push_back(model_.concept_name(c));
    std::string out = fmt::format(
        "; FOND PDDL {} generated by tinoc --emit fond-pddl: the knowledge-level model (FOE) of a KB.\n"
        "; KB: {}\n; goal: {}\n; init: {}\n; initial knowledge (closed): {}\n"
        "; (k-C) means \"the robot knows C\"; (fact-C) \"C is a fact of this world, observed or implied by\n"
        "; observations\": never deleted, so that sensing it again is deterministic (the world stays fixed).\n"
        "; A sensing action is one oneof with two outcomes while its proposition is not a fact.\n"
        "; {} fluents, {} actions; action costs{}.\n",
        part, ascii(options_.kb_name.empty() ? "(unnamed)" : options_.kb_name), ascii(goal),
        ascii(options_.init_text.empty() ? describe(fond_.init) : options_.init_text),
        fmt::join(init_names, ", "), fond_.fluents.size() + fond_.facts.literals.size(), action_count(),
        scale_ == 1 ? std::string(" as in the KB") : fmt::format(" are the KB's times {}", scale_));
    if (typed()) {
      out += fmt::format("; Typed: a family's concepts are one predicate over objects ((k-Room_ Room-12) is Room12), and\n"
                         "; a family's actions whose text differs only in their row are one schema over a static\n"
                         "; (family-...) that lists the rows: {} such schemas, {} action blocks in all.\n",
                         lifted_groups_, schema_count());
    }
    if (fond_.irrelevant_sensing > 0) {
      out += fmt::format("; {} sensing action(s) left out: the goal cannot depend on what they sense (tinoc's planner "
                         "does not try them either).\n",
                         fond_.irrelevant_sensing);
    }
    if (fond_.clash_check_complete) {
      out += fmt::format("; the whole FOE ({} states) was checked: no reachable state clashes.\n", fond_.clash_checked_states);
    } else {
      out += fmt::format("; the first {} FOE states were checked for clashes; beyond them a clashing state makes "
                         "(kb-consistent) false, a dead end.\n",
                         fond_.clash_checked_states);
    }
    return out;
  }

  std::string requirements() const {
    bool negative = !fond_.facts.literals.empty();
    for (const GroundAction& ground : fond_.actions) {
      negative = negative || !ground.requires_unknown.empty();
      for (const Guard& guard : ground.enabled_when) negative = negative || !guard.not_known.empty();
    }
    std::string out = typed() ? ":strips :typing :non-deterministic" : ":strips :non-deterministic";
    if (negative) out += " :negative-preconditions";
    return out + " :conditional-effects :action-costs";
  }

  std::vector<std::string> literals(const std::vector<ConceptId>& known_concepts, const std::vector<ConceptId>& not_known,
                                    const Scope& scope) const {
    std::vector<std::string> out;
    for (ConceptId c : known_concepts) out.push_back(known(c, scope));
    for (ConceptId c : not_known) out.push_back(fmt::format("(not {})", known(c, scope)));
    return out;
  }

  std::vector<std::string> precondition(const GroundAction& ground, const Guard& guard, const Scope& scope) const {
    std::vector<std::string> parts;
    if (fond_.needs_consistency) parts.push_back(fmt::format("({})", consistent_));
    std::vector<std::string> unknown = literals({}, ground.requires_unknown, scope);
    parts.insert(parts.end(), unknown.begin(), unknown.end());
    std::vector<std::string> enabled = literals(guard.known, guard.not_known, scope);
    parts.insert(parts.end(), enabled.begin(), enabled.end());
    return parts;
  }

  // One outcome's effects, indented for the action they belong to; `records`
  // false for a recalled outcome (its facts are recorded already).
  std::string outcome(const Outcome& outcome, std::string_view indent, bool records, const Scope& scope) const {
    std::vector<std::string> effects;
    for (ConceptId c : outcome.deletes) effects.push_back(fmt::format("(not {})", known(c, scope)));
    for (const auto& [c, dnf] : outcome.adds) {
      for (const Term& term : dnf) {
        if (term.empty()) {
          effects.push_back(known(c, scope));
        } else {
          effects.push_back(fmt::format("(when {} {})", conjoin(literals(term, {}, scope)), known(c, scope)));
        }
      }
    }
    for (const Term& term : outcome.clash) {
      effects.push_back(term.empty() ? fmt::format("(not ({}))", consistent_)
                                     : fmt::format("(when {} (not ({})))", conjoin(literals(term, {}, scope)), consistent_));
    }
    if (records) {
      for (const auto& [c, dnf] : outcome.records) {
        for (const Term& term : dnf) {
          if (term.empty()) {
            effects.push_back(fact(c, scope));
          } else {
            std::vector<std::string> condition;
            for (ConceptId t : term) condition.push_back(fact(t, scope));
            effects.push_back(fmt::format("(when {} {})", conjoin(condition), fact(c, scope)));
          }
        }
      }
    }
    return fmt::format("(and\n{0}  {1})", indent, fmt::join(effects, fmt::format("\n{}  ", indent)));
  }

  std::string describe_guard(const Guard& guard, const Scope& scope) const {
    std::vector<std::string> parts;
    for (ConceptId c : guard.known) parts.push_back(comment_name(families_, model_.concept_name(c), scope));
    for (ConceptId c : guard.not_known) parts.push_back("not_K " + comment_name(families_, model_.concept_name(c), scope));
    return parts.empty() ? std::string("top") : fmt::format("{}", fmt::join(parts, " and "));
  }

  void write_group(std::string& out, const Group& group) const {
    const std::size_t first = group.members.front();
    if (!group.lifted) {
      write_actions(out, fond_.actions[first], action_names_[first], {}, {}, {});
      return;
    }
    const TypedLayout::Parameters& row = parameters(group);
    std::vector<std::string> declared, variables, members;
    for (std::size_t b = 0; b < row.bindings.size(); ++b) {
      declared.push_back(fmt::format("?{} - {}", row.bindings[b].first, type_name_[row.types[b]]));
      variables.push_back("?" + row.bindings[b].first);
    }
    for (std::size_t a : group.members) members.push_back(model_.actions[fond_.actions[a].action].name);
    fmt::format_to(std::back_inserter(out), "  ; {} for each row of ({}): {}\n", comment_name(families_, model_.actions[fond_.actions[first].action].name, scope_of(group)),
                   group.family, ascii(fmt::format("{}", fmt::join(members, ", "))));
    write_actions(out, fond_.actions[first], action_names_[first], scope_of(group), fmt::format("{}", fmt::join(declared, " ")),
                  fmt::format("({} {})", group.family, fmt::join(variables, " ")));
  }

  // The PDDL actions of one KB action (per guard, and its recalls); a lifted
  // group's with its parameters and the static atom that lists its rows.
  void write_actions(std::string& out, const GroundAction& ground, const std::vector<ActionNames>& names, const Scope& scope,
                     const std::string& parameters, const std::string& member_of) const {
    const kb::Action& action = model_.actions[ground.action];
    auto o = std::back_inserter(out);
    auto cost = static_cast<long long>(std::llround(action.cost * static_cast<double>(scale_)));
    const std::string action_name = comment_name(families_, action.name, scope);
    for (std::size_t g = 0; g < ground.enabled_when.size(); ++g) {
      const Guard& guard = ground.enabled_when[g];
      std::vector<std::string> pre = precondition(ground, guard, scope);
      if (!member_of.empty()) pre.insert(pre.begin(), member_of);
      if (ground.enabled_when.size() > 1) fmt::format_to(o, "  ; {} where {}\n", action_name, ascii(describe_guard(guard, scope)));
      if (action.kind != kb::ActionKind::sensing) {
        std::string effect = outcome(ground.outcomes[0], "    ", false, scope);
        effect.insert(effect.size() - 1, fmt::format("\n      (increase (total-cost) {})", cost));
        fmt::format_to(o, "  (:action {}\n    :parameters ({})\n    :precondition {}\n    :effect {})\n", names[g].draw,
                       parameters, conjoin(pre), effect);
        continue;
      }
      std::vector<std::string> draw = pre;
      for (ConceptId literal : ground.recorded) draw.push_back(fmt::format("(not {})", fact(literal, scope)));
      fmt::format_to(o,
                     "  (:action {}\n    :parameters ({})\n    :precondition {}\n"
                     "    :effect (and (increase (total-cost) {})\n      (oneof\n        ; {}\n        {}\n        ; {}\n        {})))\n",
                     names[g].draw, parameters, conjoin(draw), cost, ascii(comment_name(families_, model_.role_name(ground.outcomes[0].role), scope)),
                     outcome(ground.outcomes[0], "        ", true, scope), ascii(comment_name(families_, model_.role_name(ground.outcomes[1].role), scope)),
                     outcome(ground.outcomes[1], "        ", true, scope));
      for (std::size_t r = 0; r < ground.recalls.size(); ++r) {
        const auto [k, literal] = ground.recalls[r];
        std::vector<std::string> recall = pre;
        recall.push_back(fact(literal, scope));
        std::string effect = outcome(ground.outcomes[k], "    ", false, scope);
        effect.insert(effect.size() - 1, fmt::format("\n      (increase (total-cost) {})", cost));
        fmt::format_to(o, "  ; {} when {} is a fact: deterministic\n  (:action {}\n    :parameters ({})\n    :precondition {}\n    :effect {})\n",
                       ascii(comment_name(families_, model_.role_name(ground.outcomes[k].role), scope)),
                       comment_name(families_, model_.concept_name(literal), scope), names[g].recall[r], parameters, conjoin(recall), effect);
      }
    }
  }

  void write_goal_action(std::string& out, std::size_t i) const {
    std::vector<std::string> pre;
    if (fond_.needs_consistency) pre.push_back(fmt::format("({})", consistent_));
    std::vector<std::string> goal = literals(fond_.goal[i], {}, Scope{});
    pre.insert(pre.end(), goal.begin(), goal.end());
    fmt::format_to(std::back_inserter(out), "  ; the goal's alternative {}: {}\n  (:action {}\n    :parameters ()\n    :precondition {}\n    :effect ({}))\n",
                   i + 1, ascii(describe(fond_.goal[i])), goal_actions_[i], conjoin(pre), goal_reached_);
  }

  reasoner::Reasoner& reasoner_;
  const kb::Model& model_;
  const FondModel& fond_;
  const FondOptions& options_;
  const FamilyInstances* families_;
  std::optional<TypedLayout> layout_;
  PddlNames names_;
  std::string problem_, domain_, consistent_, goal_reached_;
  std::vector<std::string> fluent_, fact_, goal_actions_;
  std::vector<std::string> k_predicate_, fact_predicate_, type_name_;  // by layout predicate / type
  std::vector<std::map<std::string, std::string>> objects_;            // by type: value -> object
  std::vector<Group> groups_;                                          // in the order of their first member
  std::size_t lifted_groups_ = 0;
  std::vector<std::vector<ActionNames>> action_names_;                 // by index into fond_.actions
  long long scale_ = 1;
};

}  // namespace

FondPddl emit_fond_pddl(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init,
                        const std::vector<reasoner::NfId>& goal_disjuncts, std::string_view problem_name,
                        const FondOptions& options) {
  FondModel fond = compile_fond_model(reasoner, init, goal_disjuncts, {options.clash_check_states, options.skip_irrelevant_sensing});
  const std::size_t fluents = fond.fluents.size() + fond.facts.literals.size();
  if (options.families && !options.families->empty()) {
    FondModel widened = fond;
    widen_family_deletes(widened, make_typed_layout(reasoner.model(), widened, *options.families), reasoner.model(), reasoner);
    Writer typed(reasoner, widened, problem_name, options, options.families);
    if (typed.typed()) return {typed.domain(), typed.problem(), fluents, typed.action_count(), typed.schema_count(), true};
  }
  // The 0-ary encoding: a KB without families, or whose families' members
  // differ in more than their rows.
  Writer writer(reasoner, fond, problem_name, options, nullptr);
  return {writer.domain(), writer.problem(), fluents, writer.action_count(), writer.action_count(), false};
}

}  // namespace tino::fond
