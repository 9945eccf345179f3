#include "kb/elaborate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "kb/checks.hpp"

namespace tino::kb {
namespace {

// Where an expression appears decides which constructs it may use.
enum class Side {
  rule_lhs,   // notₖ allowed; ∀ only over static roles
  rule_rhs,   // ∃ₖ allowed
  plain,      // TBox, init, goals, individuals: no hooks
};

std::string_view side_name(Side side) {
  switch (side) {
    case Side::rule_lhs: return "the left side of a rule";
    case Side::rule_rhs: return "the right side of a rule";
    case Side::plain: return "this expression";
  }
  return "";
}

template <typename Map>
std::vector<std::string> keys_of(const Map& map) {
  std::vector<std::string> keys;
  keys.reserve(map.size());
  for (const auto& [key, value] : map) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

class Elaborator {
 public:
  explicit Elaborator(DiagnosticEngine& diagnostics) : diagnostics_(diagnostics) {}

  std::optional<Model> run(const ast::KnowledgeBase& kb) {
    // Sensing actions declare their propositions only when nothing else does,
    // so they are declared after every other statement.
    for (const ast::Statement& statement : kb.statements) {
      if (!is_sensing_action(statement)) declare(statement);
    }
    for (const ast::Statement& statement : kb.statements) {
      if (is_sensing_action(statement)) declare(statement);
    }
    if (diagnostics_.has_errors()) return std::nullopt;
    model_.told.resize(model_.concepts.size());
    for (const ast::Statement& statement : kb.statements) define(statement);
    add_sensing_effects();
    if (diagnostics_.has_errors()) return std::nullopt;
    if (!check_tbox_acyclic(model_, diagnostics_)) return std::nullopt;
    warn_about_unusable_parts(model_, diagnostics_);
    return std::move(model_);
  }

  // Used for --goal/--init against a finished model.
  Elaborator(const Model& model, DiagnosticEngine& diagnostics) : diagnostics_(diagnostics), model_(model) {}
  std::optional<Expr> resolve_plain(const ast::Conjunction& expr) {
    Expr resolved = resolve(expr, Side::plain);
    if (diagnostics_.has_errors()) return std::nullopt;
    return resolved;
  }

 private:
  // ---- pass 1: declarations ------------------------------------------------

  static bool is_sensing_action(const ast::Statement& statement) {
    return boost::get<ast::SensingAction>(&statement) != nullptr;
  }

  void declare(const ast::Statement& statement) {
    boost::apply_visitor([this](const auto& s) { declare_statement(s); }, statement);
  }

  void declare_statement(const ast::ConceptDecl& s) {
    for (const auto& name : s.names) declare_concept(name, ConceptKind::primitive);
  }
  void declare_statement(const ast::Specialization& s) { declare_concept(s.name, ConceptKind::primitive); }
  void declare_statement(const ast::Definition& s) { declare_concept(s.name, ConceptKind::defined); }
  void declare_statement(const ast::RoleDecl& s) {
    for (const auto& name : s.names) declare_role(name.text, std::nullopt, Polarity::none, name.loc);
  }
  void declare_statement(const ast::IndividualDecl& s) {
    if (auto previous = model_.individual_by_name.find(s.name.text); previous != model_.individual_by_name.end()) {
      duplicate("individual", s.name, model_.individuals[previous->second].loc);
      return;
    }
    model_.individual_by_name.emplace(s.name.text, static_cast<IndividualId>(model_.individuals.size()));
    model_.individuals.push_back({s.name.text, s.name.loc});
  }
  void declare_statement(const ast::MovingAction& s) {
    Action action;
    action.kind = ActionKind::moving;
    if (!declare_action(s.name, s.binding, s.cost, action)) return;
    ActionId id = static_cast<ActionId>(model_.actions.size() - 1);
    model_.actions[id].role = declare_role(s.name.text, id, Polarity::none, s.name.loc);
  }
  void declare_statement(const ast::SensingAction& s) {
    Action action;
    action.kind = ActionKind::sensing;
    if (s.prior) {
      if (*s.prior <= 0.0 || *s.prior >= 1.0) {
        diagnostics_.error(fmt::format("the prior of `{}` must lie strictly between 0 and 1, not {}", s.name.text, *s.prior), s.loc);
      }
      action.prior = *s.prior;
    }
    if (!declare_action(s.name, s.binding, s.cost, action)) return;
    ActionId id = static_cast<ActionId>(model_.actions.size() - 1);
    ConceptId positive = sensed_concept(s.proposition, id);
    ConceptId negative = sensed_concept(s.negation, id);
    if (positive == negative) {
      diagnostics_.error(fmt::format("`{}` cannot stand for its own negation", s.proposition.text), s.negation.loc);
      return;
    }
    link_complements(positive, negative, s.negation.loc);
    Action& declared = model_.actions[id];
    declared.proposition = positive;
    declared.negation = negative;
    declared.role = declare_role(s.name.text + "+", id, Polarity::positive, s.name.loc);
    model_.actions[id].negative_role = declare_role(s.name.text + "-", id, Polarity::negative, s.name.loc);
  }
  template <typename Other>
  void declare_statement(const Other&) {}

  // A sensed proposition (or its negation) is a primitive concept; the sensing
  // action declares it unless the KB declared it already.
  ConceptId sensed_concept(const ast::Identifier& name, ActionId action) {
    auto it = model_.concept_by_name.find(name.text);
    ConceptId id;
    if (it == model_.concept_by_name.end()) {
      id = add_concept(name.text, ConceptKind::primitive, name.loc);
    } else {
      id = it->second;
      if (model_.concepts[id].kind == ConceptKind::defined) {
        diagnostics_.error(fmt::format("sensed proposition `{}` must be primitive, but it is defined", name.text), name.loc)
            .notes.push_back({"defined here", model_.concepts[id].loc});
      }
    }
    if (!model_.concepts[id].sensed_by) model_.concepts[id].sensed_by = action;
    return id;
  }

  void link_complements(ConceptId positive, ConceptId negative, SourceLoc loc) {
    // A second sensing action of the same proposition finds the pair linked.
    bool already_linked = model_.concepts[positive].complement == negative;
    auto link = [&](ConceptId a, ConceptId b) {
      auto& complement = model_.concepts[a].complement;
      if (complement && *complement != b) {
        diagnostics_.error(fmt::format("`{}` already has the negation `{}`, not `{}`", model_.concept_name(a),
                                       model_.concept_name(*complement), model_.concept_name(b)),
                           loc);
        return;
      }
      complement = b;
    };
    link(positive, negative);
    link(negative, positive);
    if (!already_linked) model_.disjoint_groups.push_back({std::min(positive, negative), std::max(positive, negative)});
  }

  bool declare_action(const ast::Identifier& name, const std::optional<ast::Binding>& binding,
                      const std::optional<double>& cost, Action& action) {
    if (auto previous = model_.action_by_name.find(name.text); previous != model_.action_by_name.end()) {
      duplicate("action", name, model_.actions[previous->second].loc);
      return false;
    }
    if (auto previous = model_.role_by_name.find(name.text); previous != model_.role_by_name.end()) {
      duplicate("role", name, model_.roles[previous->second].loc);
      return false;
    }
    action.name = name.text;
    action.loc = name.loc;
    if (binding) {
      Binding bound{binding->behavior.text, {}, binding->loc};
      for (const auto& argument : binding->arguments) bound.artifacts.push_back(argument.text);
      action.binding = std::move(bound);
    }
    if (cost) {
      if (*cost < 0.0) diagnostics_.error(fmt::format("the cost of `{}` must not be negative", name.text), name.loc);
      action.cost = *cost;
    }
    model_.action_by_name.emplace(name.text, static_cast<ActionId>(model_.actions.size()));
    model_.actions.push_back(std::move(action));
    return true;
  }

  RoleId declare_role(const std::string& name, std::optional<ActionId> action, Polarity polarity, SourceLoc loc) {
    if (auto previous = model_.role_by_name.find(name); previous != model_.role_by_name.end()) {
      duplicate("role", ast::Identifier{{loc}, name}, model_.roles[previous->second].loc);
      return previous->second;
    }
    RoleId id = static_cast<RoleId>(model_.roles.size());
    model_.role_by_name.emplace(name, id);
    model_.roles.push_back({name, action, polarity, loc});
    return id;
  }

  void declare_concept(const ast::Identifier& name, ConceptKind kind) {
    if (auto previous = model_.concept_by_name.find(name.text); previous != model_.concept_by_name.end()) {
      duplicate("concept", name, model_.concepts[previous->second].loc);
      return;
    }
    add_concept(name.text, kind, name.loc);
  }

  ConceptId add_concept(const std::string& name, ConceptKind kind, SourceLoc loc) {
    ConceptId id = static_cast<ConceptId>(model_.concepts.size());
    model_.concept_by_name.emplace(name, id);
    model_.concepts.push_back({name, kind, loc, std::nullopt, std::nullopt});
    return id;
  }

  void duplicate(std::string_view what, const ast::Identifier& name, SourceLoc first) {
    diagnostics_.error(fmt::format("duplicate definition of {} `{}`", what, name.text), name.loc)
        .notes.push_back({"first defined here", first});
  }

  // ---- pass 2: definitions, rules, assertions ------------------------------

  void define(const ast::Statement& statement) {
    boost::apply_visitor([this](const auto& s) { define_statement(s); }, statement);
  }

  void define_statement(const ast::Specialization& s) { define_told(s.name, s.parent); }
  void define_statement(const ast::Definition& s) { define_told(s.name, s.definition); }

  void define_told(const ast::Identifier& name, const ast::Conjunction& expr) {
    auto id = model_.find_concept(name.text);
    if (!id) return;  // reported in pass 1
    Expr resolved = resolve(expr, Side::plain);
    if (model_.concepts[*id].loc != name.loc) return;  // a duplicate; reported in pass 1
    model_.told[*id] = std::move(resolved);
  }

  void define_statement(const ast::Disjoint& s) {
    std::vector<ConceptId> group;
    for (const auto& name : s.names) {
      auto id = lookup_concept(name);
      if (!id) continue;
      if (model_.concepts[*id].kind == ConceptKind::defined) {
        diagnostics_.error(fmt::format("`disjoint` needs primitive concepts, but `{}` is defined", name.text), name.loc)
            .notes.push_back({"defined here", model_.concepts[*id].loc});
        continue;
      }
      group.push_back(*id);
    }
    std::sort(group.begin(), group.end());
    group.erase(std::unique(group.begin(), group.end()), group.end());
    if (group.size() >= 2) model_.disjoint_groups.push_back(std::move(group));
  }

  void define_statement(const ast::IndividualDecl& s) {
    if (!s.description) return;
    auto id = model_.individual_by_name.find(s.name.text);
    if (id == model_.individual_by_name.end()) return;
    model_.individual_descriptions.emplace_back(id->second, resolve(*s.description, Side::plain));
  }

  void define_statement(const ast::Rule& s) {
    Rule rule{resolve(s.lhs, Side::rule_lhs), resolve(s.rhs, Side::rule_rhs), s.loc, RuleOrigin::user};
    check_not_known_rule(rule);
    model_.rules.push_back(std::move(rule));
  }

  // A rule that tests notₖ S may only enable actions or say what holds after
  // them: if it concluded concepts of the state itself, what a state knows
  // would depend on the order in which rules fire (knowing more could make it
  // know less).
  void check_not_known_rule(const Rule& rule) {
    if (rule.lhs.not_known.empty()) return;
    bool changes_state = !rule.rhs.atoms.empty() || !rule.rhs.fills.empty() ||
                         std::any_of(rule.rhs.alls.begin(), rule.rhs.alls.end(),
                                     [&](const All& all) { return !model_.roles[all.role].is_action(); });
    if (changes_state) {
      diagnostics_.error("a rule that tests `notₖ` may only conclude `∃ₖ R` and `∀R.C` over actions", rule.loc)
          .notes.push_back({"help: its conclusions would make what a state knows depend on the order rules fire in", std::nullopt});
    }
  }

  void define_statement(const ast::SenseRule& s) {
    auto action = lookup_action(s.action);
    if (!action) return;
    const Action& sensing = model_.actions[*action];
    if (sensing.kind != ActionKind::sensing) {
      diagnostics_.error(fmt::format("`sense` needs a sensing action, but `{}` is a moving action", s.action.text), s.action.loc)
          .notes.push_back({"declared here", sensing.loc});
      return;
    }
    Expr condition = resolve(s.condition, Side::rule_lhs);
    condition.not_known.push_back(sensing.proposition);
    for (RoleId role : {sensing.role, sensing.negative_role}) {
      Expr rhs;
      rhs.kappas.push_back(role);
      rhs.loc = s.loc;
      model_.rules.push_back({condition, std::move(rhs), s.loc, RuleOrigin::sense_shorthand});
    }
  }

  void define_statement(const ast::Persist& s) {
    std::vector<RoleId> roles;
    for (const auto& ref : s.actions) {
      auto resolved = resolve_role(ref, /*allow_both_outcomes=*/true);
      if (!resolved) continue;
      for (RoleId role : *resolved) {
        if (!model_.roles[role].is_action()) {
          diagnostics_.error(fmt::format("`persist` needs actions, but `{}` is a static role", ref.name.text), ref.loc);
        } else {
          roles.push_back(role);
        }
      }
    }
    for (const auto& name : s.concepts) {
      auto id = lookup_concept(name);
      if (!id) continue;
      model_.persistences.push_back({*id, s.scope == ast::PersistScope::all_moving,
                                     s.scope == ast::PersistScope::all_actions, roles, name.loc});
    }
  }

  // C ⊑ A₁ ⊔ … ⊔ Aₙ becomes, for each i, C ⊓ not-A₁ ⊓ … (without i) ↦ Aᵢ
  // (6.4.2, footnote 3), which needs every not-Aⱼ to be a concept of the KB.
  void define_statement(const ast::Disjunction& s) {
    Expr condition = resolve(s.condition, Side::plain);
    std::vector<ConceptId> alternatives;
    std::vector<ConceptId> complements;
    for (const auto& alternative : s.alternatives) {
      auto id = lookup_concept(alternative.name);
      if (!id) continue;
      auto complement = model_.concepts[*id].complement;
      if (!complement) {
        diagnostics_.error(fmt::format("`{}` has no negation concept, so the disjunction cannot be expressed as rules",
                                       alternative.name.text),
                           alternative.loc)
            .notes.push_back({"help: only sensed propositions and their negations can appear in a disjunction", std::nullopt});
        continue;
      }
      alternatives.push_back(*id);
      complements.push_back(*complement);
    }
    if (alternatives.size() != s.alternatives.size()) return;
    for (std::size_t i = 0; i < alternatives.size(); ++i) {
      Rule rule;
      rule.lhs = condition;
      for (std::size_t j = 0; j < alternatives.size(); ++j) {
        if (j != i) rule.lhs.atoms.push_back(complements[j]);
      }
      rule.rhs.atoms.push_back(alternatives[i]);
      rule.loc = s.loc;
      rule.origin = RuleOrigin::disjunction;
      model_.rules.push_back(std::move(rule));
    }
  }

  void define_statement(const ast::Init& s) {
    if (model_.init) {
      diagnostics_.error("the initial state is described twice", s.loc)
          .notes.push_back({"first described here", model_.init->loc});
      return;
    }
    model_.init = resolve(s.description, Side::plain);
    model_.init->loc = s.loc;
    model_.init_text = to_string(model_, *model_.init);
  }

  void define_statement(const ast::Goal& s) {
    Goal goal;
    goal.name = s.name ? s.name->text : std::string();
    goal.goal = resolve(s.goal, Side::plain);
    goal.text = to_string(model_, goal.goal);
    if (s.from) {
      goal.from = resolve(*s.from, Side::plain);
      goal.from_text = to_string(model_, *goal.from);
    }
    goal.loc = s.loc;
    model_.goals.push_back(std::move(goal));
  }

  void define_statement(const ast::Include& s) {
    diagnostics_.error("internal: an include reached elaboration unexpanded", s.loc);
  }
  void define_statement(const ast::Family& s) {
    diagnostics_.error("internal: a family reached elaboration unexpanded", s.loc);
  }
  template <typename Other>
  void define_statement(const Other&) {}

  // Every sensing action R_S stands for R_S⁺ and R_S⁻ with ⊤ ↦ ∀R_S⁺.S and
  // ⊤ ↦ ∀R_S⁻.not-S (semantics.md 1): added once per action, whatever the KB wrote.
  void add_sensing_effects() {
    for (const Action& action : model_.actions) {
      if (action.kind != ActionKind::sensing) continue;
      for (auto [role, concept_id] : {std::pair{action.role, action.proposition}, std::pair{action.negative_role, action.negation}}) {
        Rule rule;
        All effect;
        effect.role = role;
        effect.filler.atoms.push_back(concept_id);
        rule.rhs.alls.push_back(std::move(effect));
        rule.loc = action.loc;
        rule.origin = RuleOrigin::sensing_effect;
        model_.rules.push_back(std::move(rule));
      }
    }
  }

  // ---- expressions -----------------------------------------------------------

  Expr resolve(const ast::Conjunction& conjunction, Side side) {
    Expr expr;
    expr.loc = conjunction.loc;
    add_terms(expr, conjunction, side);
    normalize_order(expr);
    return expr;
  }

  static void normalize_order(Expr& expr) {
    auto sort_unique = [](auto& v) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    sort_unique(expr.atoms);
    sort_unique(expr.fills);
    sort_unique(expr.not_known);
    sort_unique(expr.kappas);
  }

  void add_terms(Expr& expr, const ast::Conjunction& conjunction, Side side) {
    for (const ast::Term& term : conjunction.terms) {
      boost::apply_visitor([&](const auto& t) { add_term(expr, t, side); }, term);
    }
  }

  void add_term(Expr&, const ast::Top&, Side) {}

  void add_term(Expr& expr, const ast::ConceptName& term, Side) {
    if (auto id = lookup_concept(term.name)) expr.atoms.push_back(*id);
  }

  void add_term(Expr& expr, const ast::x3::forward_ast<ast::Conjunction>& term, Side side) {
    add_terms(expr, term.get(), side);
  }

  void add_term(Expr& expr, const ast::x3::forward_ast<ast::All>& term, Side side) {
    const ast::All& all = term.get();
    auto roles = resolve_role(all.role, /*allow_both_outcomes=*/false);
    if (!roles) return;
    RoleId role = roles->front();
    if (side == Side::rule_lhs && model_.roles[role].is_action()) {
      diagnostics_.error(fmt::format("`∀{}.…` over an action is allowed only on the right side of a rule", all.role.name.text),
                         all.loc);
      return;
    }
    // The filler may not use hooks: it describes another individual.
    All resolved{role, resolve(all.filler, Side::plain)};
    auto same_role = std::find_if(expr.alls.begin(), expr.alls.end(), [&](const All& a) { return a.role == role; });
    if (same_role == expr.alls.end()) {
      expr.alls.push_back(std::move(resolved));
    } else {  // ∀R.C ⊓ ∀R.D is ∀R.(C ⊓ D)
      merge(same_role->filler, resolved.filler);
    }
  }

  static void merge(Expr& into, const Expr& from) {
    into.atoms.insert(into.atoms.end(), from.atoms.begin(), from.atoms.end());
    into.fills.insert(into.fills.end(), from.fills.begin(), from.fills.end());
    for (const All& all : from.alls) {
      auto same = std::find_if(into.alls.begin(), into.alls.end(), [&](const All& a) { return a.role == all.role; });
      if (same == into.alls.end()) {
        into.alls.push_back(all);
      } else {
        merge(same->filler, all.filler);
      }
    }
    normalize_order(into);
  }

  void add_term(Expr& expr, const ast::Fills& term, Side) {
    auto roles = resolve_role(term.role, false);
    auto individual = lookup_individual(term.individual);
    if (!roles || !individual) return;
    if (model_.roles[roles->front()].is_action()) {
      diagnostics_.error(fmt::format("`∃{}.{{{}}}` over an action is not supported: actions make their successor states with `∃ₖ`",
                                     term.role.name.text, term.individual.text),
                         term.loc)
          .notes.push_back({"help: write `∃ₖ " + term.role.name.text + "` and the action's effects with `∀`", std::nullopt});
      return;
    }
    expr.fills.emplace_back(roles->front(), *individual);
  }

  void add_term(Expr& expr, const ast::NotKnown& term, Side side) {
    if (side != Side::rule_lhs) {
      diagnostics_.error(fmt::format("`notₖ` is allowed only on the left side of a rule, not in {}", side_name(side)), term.loc);
      return;
    }
    auto id = lookup_concept(term.proposition);
    if (!id) return;
    const Concept& concept_info = model_.concepts[*id];
    if (!concept_info.complement) {
      diagnostics_.error(fmt::format("`notₖ {}` needs a sensed proposition, but no sensing action senses `{}`",
                                     term.proposition.text, term.proposition.text),
                         term.loc);
      return;
    }
    expr.not_known.push_back(*id);
  }

  void add_term(Expr& expr, const ast::Kappa& term, Side side) {
    if (side != Side::rule_rhs) {
      diagnostics_.error(fmt::format("`∃ₖ` is allowed only on the right side of a rule, not in {}", side_name(side)), term.loc);
      return;
    }
    auto roles = resolve_role(term.action, false);
    if (!roles) return;
    if (!model_.roles[roles->front()].is_action()) {
      diagnostics_.error(fmt::format("`∃ₖ` needs an action, but `{}` is a static role", term.action.name.text), term.loc);
      return;
    }
    expr.kappas.push_back(roles->front());
  }

  // A role reference: a static role, a moving action, or a sensing action's
  // outcome `R+` / `R-`. With allow_both_outcomes, a bare sensing action
  // stands for both of its outcomes (persist ... through SenseOpenDoor4).
  std::optional<std::vector<RoleId>> resolve_role(const ast::RoleRef& ref, bool allow_both_outcomes) {
    const std::string& name = ref.name.text;
    if (auto action = model_.action_by_name.find(name); action != model_.action_by_name.end()) {
      const Action& a = model_.actions[action->second];
      if (a.kind == ActionKind::moving) {
        if (ref.polarity != ast::Polarity::none) {
          diagnostics_.error(fmt::format("`{}` is a moving action: it has no `+`/`-` outcomes", name), ref.loc);
          return std::nullopt;
        }
        return std::vector<RoleId>{a.role};
      }
      switch (ref.polarity) {
        case ast::Polarity::positive: return std::vector<RoleId>{a.role};
        case ast::Polarity::negative: return std::vector<RoleId>{a.negative_role};
        case ast::Polarity::none:
          if (allow_both_outcomes) return std::vector<RoleId>{a.role, a.negative_role};
          diagnostics_.error(fmt::format("sensing action `{}` has two outcomes: write `{}+` or `{}-`", name, name, name), ref.loc);
          return std::nullopt;
      }
    }
    if (auto role = model_.role_by_name.find(name); role != model_.role_by_name.end() && !model_.roles[role->second].is_action()) {
      if (ref.polarity != ast::Polarity::none) {
        diagnostics_.error(fmt::format("`{}` is a static role: it has no `+`/`-` outcomes", name), ref.loc);
        return std::nullopt;
      }
      return std::vector<RoleId>{role->second};
    }
    std::vector<std::string> candidates = keys_of(model_.action_by_name);
    for (const Role& role : model_.roles) {
      if (!role.is_action()) candidates.push_back(role.name);
    }
    unknown("action or role", ref.name, candidates);
    return std::nullopt;
  }

  std::optional<ConceptId> lookup_concept(const ast::Identifier& name) {
    if (auto id = model_.find_concept(name.text)) return id;
    unknown("concept", name, keys_of(model_.concept_by_name));
    return std::nullopt;
  }

  std::optional<ActionId> lookup_action(const ast::Identifier& name) {
    if (auto it = model_.action_by_name.find(name.text); it != model_.action_by_name.end()) return it->second;
    unknown("action", name, keys_of(model_.action_by_name));
    return std::nullopt;
  }

  std::optional<IndividualId> lookup_individual(const ast::Identifier& name) {
    if (auto it = model_.individual_by_name.find(name.text); it != model_.individual_by_name.end()) return it->second;
    unknown("individual", name, keys_of(model_.individual_by_name));
    return std::nullopt;
  }

  void unknown(std::string_view what, const ast::Identifier& name, const std::vector<std::string>& candidates) {
    Diagnostic& d = diagnostics_.error(fmt::format("unknown {} `{}`", what, name.text), name.loc);
    if (auto close = closest_name(name.text, candidates)) {
      d.notes.push_back({fmt::format("help: did you mean `{}`?", *close), std::nullopt});
    }
  }

  DiagnosticEngine& diagnostics_;
  Model model_;
};

}  // namespace

std::optional<Model> elaborate(const ast::KnowledgeBase& kb, DiagnosticEngine& diagnostics) {
  return Elaborator(diagnostics).run(kb);
}

std::optional<Expr> resolve_expression(const Model& model, const ast::Conjunction& expr, DiagnosticEngine& diagnostics) {
  return Elaborator(model, diagnostics).resolve_plain(expr);
}

}  // namespace tino::kb
