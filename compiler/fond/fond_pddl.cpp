#include "fond/fond_pddl.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <iterator>
#include <set>
#include <utility>

#include "fond/fond_model.hpp"

namespace tino::fond {
namespace {

// PDDL names: letters, digits, '-' and '_', starting with a letter, compared
// without case. KB names are identifiers already; anything else is mapped,
// and names equal but for case get a suffix.
class Names {
 public:
  std::string make(std::string_view prefix, std::string_view name) {
    std::string base(prefix);
    for (char ch : name) base += std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' ? ch : '_';
    if (base.empty() || !std::isalpha(static_cast<unsigned char>(base.front()))) base = "a-" + base;
    std::string candidate = base;
    for (int suffix = 2; !used_.insert(lower(candidate)).second; ++suffix) candidate = fmt::format("{}-{}", base, suffix);
    return candidate;
  }

 private:
  static std::string lower(std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
  }
  std::set<std::string> used_;
};

// Comments stay ASCII (some planners' parsers read bytes in the C locale):
// the KB language's ASCII spellings replace its symbols.
std::string ascii(std::string_view text) {
  static const std::pair<std::string_view, std::string_view> spellings[] = {
      {"⊓", "and"}, {"⊔", "or"}, {"∀", "all "}, {"∃ₖ", "exists_K "}, {"∃", "exists "}, {"notₖ", "not_K "},
      {"⊤", "top"}, {"↦", "->"}, {"≤", "<="}, {"⊑", "<="}, {"≐", "=="}, {"⁺", "+"}, {"⁻", "-"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [symbol, spelling] : spellings) {
      if (text.substr(i, symbol.size()) == symbol) {
        out += spelling;
        i += symbol.size();
        replaced = true;
        break;
      }
    }
    if (replaced) continue;
    unsigned char ch = static_cast<unsigned char>(text[i++]);
    out += ch == '\n' ? ' ' : ch < 0x80 ? static_cast<char>(ch) : '?';
  }
  return out;
}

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
  Writer(reasoner::Reasoner& reasoner, const FondModel& fond, std::string_view problem_name, const FondOptions& options)
      : reasoner_(reasoner), model_(reasoner.model()), fond_(fond), options_(options) {
    problem_ = names_.make("", problem_name.empty() ? "problem" : problem_name);
    domain_ = names_.make("tino-", problem_);
    fluent_.resize(model_.concepts.size());
    for (ConceptId c : fond.fluents) fluent_[c] = names_.make("k-", model_.concept_name(c));
    fact_.resize(model_.concepts.size());
    for (ConceptId c : fond.facts.literals) fact_[c] = names_.make("fact-", model_.concept_name(c));
    for (const GroundAction& ground : fond.actions) action_names_.push_back(names_for(ground));
    consistent_ = names_.make("", "kb-consistent");
    if (fond.goal.size() > 1) {
      goal_reached_ = names_.make("", "goal-reached");
      for (std::size_t i = 0; i < fond.goal.size(); ++i) goal_actions_.push_back(names_.make("", fmt::format("achieve-goal-{}", i + 1)));
    }
    scale_ = cost_scale(model_, fond);
  }

  std::size_t action_count() const {
    std::size_t count = goal_actions_.size();
    for (const auto& names : action_names_) count += names.size() * (1 + names.front().recall.size());  // per guard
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
    fmt::format_to(o, "(define (domain {})\n  (:requirements {})\n  (:predicates\n", domain_, requirements());
    for (ConceptId c : fond_.fluents) fmt::format_to(o, "    ({})\n", fluent_[c]);
    for (ConceptId c : fond_.facts.literals) fmt::format_to(o, "    ({})\n", fact_[c]);
    if (!goal_reached_.empty()) fmt::format_to(o, "    ({})\n", goal_reached_);
    if (fond_.needs_consistency) fmt::format_to(o, "    ({})\n", consistent_);
    out += "  )\n  (:functions (total-cost) - number)\n";
    for (std::size_t i = 0; i < fond_.actions.size(); ++i) write_actions(out, fond_.actions[i], action_names_[i]);
    for (std::size_t i = 0; i < goal_actions_.size(); ++i) write_goal_action(out, i);
    out += ")\n";
    return out;
  }

  std::string problem() const {
    std::string out = header("problem");
    auto o = std::back_inserter(out);
    fmt::format_to(o, "(define (problem {})\n  (:domain {})\n  (:init\n", problem_, domain_);
    for (ConceptId c : fond_.init) fmt::format_to(o, "    ({})\n", fluent_[c]);
    for (ConceptId c : fond_.facts.initial) fmt::format_to(o, "    ({})\n", fact_[c]);
    if (fond_.needs_consistency) fmt::format_to(o, "    ({})\n", consistent_);
    out += "    (= (total-cost) 0)\n  )\n  (:goal ";
    // A `⊔` goal is reached by a goal action per alternative (PRP turns a
    // disjunctive goal into an axiom, which it refuses).
    std::vector<std::string> goal = goal_reached_.empty() ? literals(fond_.goal.front(), {})
                                                          : std::vector<std::string>{fmt::format("({})", goal_reached_)};
    if (fond_.needs_consistency) goal.insert(goal.begin(), fmt::format("({})", consistent_));
    out += conjoin(goal);
    out += ")\n  (:metric minimize (total-cost))\n)\n";
    return out;
  }

 private:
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
    std::string out = ":strips :non-deterministic";
    if (negative) out += " :negative-preconditions";
    return out + " :conditional-effects :action-costs";
  }

  std::vector<std::string> literals(const std::vector<ConceptId>& known, const std::vector<ConceptId>& not_known) const {
    std::vector<std::string> out;
    for (ConceptId c : known) out.push_back(fmt::format("({})", fluent_[c]));
    for (ConceptId c : not_known) out.push_back(fmt::format("(not ({}))", fluent_[c]));
    return out;
  }

  static std::string conjoin(const std::vector<std::string>& parts) {
    if (parts.size() == 1) return parts.front();
    return fmt::format("(and{}{})", parts.empty() ? "" : " ", fmt::join(parts, " "));
  }

  // PRP's translator splits an `(or ...)` precondition into operators of one
  // name and then refuses them: one action per guard instead, and per
  // recorded outcome of a sensing action.
  struct ActionNames {
    std::string draw;                 // the action (a sensing action: its nondeterministic draw)
    std::vector<std::string> recall;  // per outcome: the deterministic sensing of a recorded fact
  };

  std::vector<ActionNames> names_for(const GroundAction& ground) {
    const std::string& name = model_.actions[ground.action].name;
    std::vector<ActionNames> out;
    for (const Guard& guard : ground.enabled_when) {
      std::string base = name;
      if (ground.enabled_when.size() > 1) {
        std::vector<std::string> parts;
        for (ConceptId c : guard.known) parts.push_back(model_.concept_name(c));
        for (ConceptId c : guard.not_known) parts.push_back("unknown-" + model_.concept_name(c));
        base += parts.empty() ? std::string("-always") : fmt::format("-when-{}", fmt::join(parts, "-"));
      }
      ActionNames names{names_.make("", base), {}};
      for (const GroundAction::Recall& recall : ground.recalls) {
        names.recall.push_back(names_.make("", fmt::format("{}-recall-{}", base, model_.concept_name(recall.literal))));
      }
      out.push_back(std::move(names));
    }
    return out;
  }

  std::vector<std::string> precondition(const GroundAction& ground, const Guard& guard) const {
    std::vector<std::string> parts;
    if (fond_.needs_consistency) parts.push_back(fmt::format("({})", consistent_));
    std::vector<std::string> unknown = literals({}, ground.requires_unknown);
    parts.insert(parts.end(), unknown.begin(), unknown.end());
    std::vector<std::string> enabled = literals(guard.known, guard.not_known);
    parts.insert(parts.end(), enabled.begin(), enabled.end());
    return parts;
  }

  std::string fact(ConceptId c) const { return fmt::format("({})", fact_[c]); }

  // One outcome's effects, indented for the action they belong to; `records`
  // false for a recalled outcome (its facts are recorded already).
  std::string outcome(const Outcome& outcome, std::string_view indent, bool records) const {
    std::vector<std::string> effects;
    for (ConceptId c : outcome.deletes) effects.push_back(fmt::format("(not ({}))", fluent_[c]));
    for (const auto& [c, dnf] : outcome.adds) {
      for (const Term& term : dnf) {
        if (term.empty()) {
          effects.push_back(fmt::format("({})", fluent_[c]));
        } else {
          effects.push_back(fmt::format("(when {} ({}))", conjoin(literals(term, {})), fluent_[c]));
        }
      }
    }
    for (const Term& term : outcome.clash) {
      effects.push_back(term.empty() ? fmt::format("(not ({}))", consistent_)
                                     : fmt::format("(when {} (not ({})))", conjoin(literals(term, {})), consistent_));
    }
    if (records) {
      for (const auto& [c, dnf] : outcome.records) {
        for (const Term& term : dnf) {
          if (term.empty()) {
            effects.push_back(fact(c));
          } else {
            std::vector<std::string> condition;
            for (ConceptId t : term) condition.push_back(fact(t));
            effects.push_back(fmt::format("(when {} {})", conjoin(condition), fact(c)));
          }
        }
      }
    }
    return fmt::format("(and\n{0}  {1})", indent, fmt::join(effects, fmt::format("\n{}  ", indent)));
  }

  std::string describe_guard(const Guard& guard) const {
    std::vector<std::string> parts;
    for (ConceptId c : guard.known) parts.push_back(model_.concept_name(c));
    for (ConceptId c : guard.not_known) parts.push_back("not_K " + model_.concept_name(c));
    return parts.empty() ? std::string("top") : fmt::format("{}", fmt::join(parts, " and "));
  }

  void write_actions(std::string& out, const GroundAction& ground, const std::vector<ActionNames>& names) const {
    const kb::Action& action = model_.actions[ground.action];
    auto o = std::back_inserter(out);
    auto cost = static_cast<long long>(std::llround(action.cost * static_cast<double>(scale_)));
    for (std::size_t g = 0; g < ground.enabled_when.size(); ++g) {
      const Guard& guard = ground.enabled_when[g];
      std::vector<std::string> pre = precondition(ground, guard);
      if (ground.enabled_when.size() > 1) fmt::format_to(o, "  ; {} where {}\n", action.name, ascii(describe_guard(guard)));
      if (action.kind != kb::ActionKind::sensing) {
        std::string effect = outcome(ground.outcomes[0], "    ", false);
        effect.insert(effect.size() - 1, fmt::format("\n      (increase (total-cost) {})", cost));
        fmt::format_to(o, "  (:action {}\n    :parameters ()\n    :precondition {}\n    :effect {})\n", names[g].draw,
                       conjoin(pre), effect);
        continue;
      }
      std::vector<std::string> draw = pre;
      for (ConceptId literal : ground.recorded) draw.push_back(fmt::format("(not {})", fact(literal)));
      fmt::format_to(o,
                     "  (:action {}\n    :parameters ()\n    :precondition {}\n"
                     "    :effect (and (increase (total-cost) {})\n      (oneof\n        ; {}\n        {}\n        ; {}\n        {})))\n",
                     names[g].draw, conjoin(draw), cost, ascii(model_.role_name(ground.outcomes[0].role)),
                     outcome(ground.outcomes[0], "        ", true), ascii(model_.role_name(ground.outcomes[1].role)),
                     outcome(ground.outcomes[1], "        ", true));
      for (std::size_t r = 0; r < ground.recalls.size(); ++r) {
        const auto [k, literal] = ground.recalls[r];
        std::vector<std::string> recall = pre;
        recall.push_back(fact(literal));
        std::string effect = outcome(ground.outcomes[k], "    ", false);
        effect.insert(effect.size() - 1, fmt::format("\n      (increase (total-cost) {})", cost));
        fmt::format_to(o, "  ; {} when {} is a fact: deterministic\n  (:action {}\n    :parameters ()\n    :precondition {}\n    :effect {})\n",
                       ascii(model_.role_name(ground.outcomes[k].role)), model_.concept_name(literal), names[g].recall[r],
                       conjoin(recall), effect);
      }
    }
  }

  void write_goal_action(std::string& out, std::size_t i) const {
    std::vector<std::string> pre;
    if (fond_.needs_consistency) pre.push_back(fmt::format("({})", consistent_));
    std::vector<std::string> goal = literals(fond_.goal[i], {});
    pre.insert(pre.end(), goal.begin(), goal.end());
    fmt::format_to(std::back_inserter(out), "  ; the goal's alternative {}: {}\n  (:action {}\n    :parameters ()\n    :precondition {}\n    :effect ({}))\n",
                   i + 1, ascii(describe(fond_.goal[i])), goal_actions_[i], conjoin(pre), goal_reached_);
  }

  reasoner::Reasoner& reasoner_;
  const kb::Model& model_;
  const FondModel& fond_;
  const FondOptions& options_;
  Names names_;
  std::string problem_, domain_, consistent_, goal_reached_;
  std::vector<std::string> fluent_, fact_, goal_actions_;
  std::vector<std::vector<ActionNames>> action_names_;
  long long scale_ = 1;
};

}  // namespace

FondPddl emit_fond_pddl(reasoner::Reasoner& reasoner, const reasoner::NormalForm& init,
                        const std::vector<reasoner::NfId>& goal_disjuncts, std::string_view problem_name,
                        const FondOptions& options) {
  FondModel fond = compile_fond_model(reasoner, init, goal_disjuncts, {options.clash_check_states, options.skip_irrelevant_sensing});
  Writer writer(reasoner, fond, problem_name, options);
  return {writer.domain(), writer.problem(), fond.fluents.size() + fond.facts.literals.size(), writer.action_count()};
}

}  // namespace tino::fond
