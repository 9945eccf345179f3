#include "kb/elaborate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "kb/checks.hpp"
#include "kb/resolve.hpp"
#include "kb/timeout.hpp"

namespace tino::kb {
namespace {

// How many names and rules elaboration makes (upper bounds: a sensed
// proposition may be declared already), so that the model's lists and name
// tables (tens of MB for a large building) are allocated once instead of
// growing by doubling and rehashing.
struct Counts {
  std::size_t concepts = 0, roles = 0, actions = 0, individuals = 0, rules = 0;
};
struct Counter {
  using result_type = void;
  Counts& counts;
  void operator()(const ast::ConceptDecl& s) const { counts.concepts += s.names.size(); }
  void operator()(const ast::Specialization&) const { ++counts.concepts; }
  void operator()(const ast::Definition&) const { ++counts.concepts; }
  void operator()(const ast::RoleDecl& s) const { counts.roles += s.names.size(); }
  void operator()(const ast::IndividualDecl&) const { ++counts.individuals; }
  void operator()(const ast::MovingAction&) const { ++counts.actions, ++counts.roles; }
  void operator()(const ast::SensingAction&) const {
    // its proposition and negation, its two outcomes' roles and effects
    counts.concepts += 2, counts.roles += 2, counts.rules += 2, ++counts.actions;
  }
  void operator()(const ast::Rule&) const { ++counts.rules; }
  void operator()(const ast::SenseRule&) const { counts.rules += 2; }  // ∃ₖ of both outcomes
  void operator()(const ast::Disjunction& s) const { counts.rules += s.alternatives.size(); }
  template <typename Other>
  void operator()(const Other&) const {}
};

class Elaborator {
 public:
  explicit Elaborator(DiagnosticEngine& diagnostics) : diagnostics_(diagnostics) {}

  std::optional<Model> run(const ast::KnowledgeBase& kb) {
    reserve(count_what_is_declared(kb));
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


 private:
  // ---- pass 1: declarations ------------------------------------------------

  static Counts count_what_is_declared(const ast::KnowledgeBase& kb) {
    Counts counts;
    Counter counter{counts};
    for (const ast::Statement& statement : kb.statements) boost::apply_visitor(counter, statement);
    return counts;
  }

  void reserve(const Counts& counts) {
    model_.concepts.reserve(counts.concepts);
    model_.concept_by_name.reserve(counts.concepts);
    model_.roles.reserve(counts.roles);
    model_.role_by_name.reserve(counts.roles);
    model_.actions.reserve(counts.actions);
    model_.action_by_name.reserve(counts.actions);
    model_.individuals.reserve(counts.individuals);
    model_.individual_by_name.reserve(counts.individuals);
    model_.rules.reserve(counts.rules);
  }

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
    model_.individuals.push_back({std::string(s.name.text), s.name.loc});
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
    declared.role = declare_role(fmt::format("{}+", s.name.text), id, Polarity::positive, s.name.loc);
    model_.actions[id].negative_role = declare_role(fmt::format("{}-", s.name.text), id, Polarity::negative, s.name.loc);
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
            .note("defined here", model_.concepts[id].loc);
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
    action.name = std::string(name.text);
    action.loc = name.loc;
    if (binding) {
      Binding bound{std::string(binding->behavior.text), {}, binding->loc, std::nullopt};
      for (const auto& argument : binding->arguments) bound.artifacts.emplace_back(argument.text);
      if (binding->timeout) bound.timeout = binding_timeout(*binding->timeout, diagnostics_);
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

  RoleId declare_role(std::string_view name, std::optional<ActionId> action, Polarity polarity, SourceLoc loc) {
    if (auto previous = model_.role_by_name.find(name); previous != model_.role_by_name.end()) {
      duplicate("role", ast::Identifier{{loc}, name}, model_.roles[previous->second].loc);
      return previous->second;
    }
    RoleId id = static_cast<RoleId>(model_.roles.size());
    model_.role_by_name.emplace(name, id);
    model_.roles.push_back({std::string(name), action, polarity, loc});
    return id;
  }

  void declare_concept(const ast::Identifier& name, ConceptKind kind) {
    if (auto previous = model_.concept_by_name.find(name.text); previous != model_.concept_by_name.end()) {
      duplicate("concept", name, model_.concepts[previous->second].loc);
      return;
    }
    add_concept(name.text, kind, name.loc);
  }

  ConceptId add_concept(std::string_view name, ConceptKind kind, SourceLoc loc) {
    ConceptId id = static_cast<ConceptId>(model_.concepts.size());
    model_.concept_by_name.emplace(name, id);
    model_.concepts.push_back({std::string(name), kind, loc, std::nullopt, std::nullopt});
    return id;
  }

  void duplicate(std::string_view what, const ast::Identifier& name, SourceLoc first) {
    diagnostics_.error(fmt::format("duplicate definition of {} `{}`", what, name.text), name.loc)
        .note("first defined here", first);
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
    Expr resolved = resolver_.resolve(expr, ExpressionResolver::Side::plain);
    if (model_.concepts[*id].loc != name.loc) return;  // a duplicate; reported in pass 1
    model_.told[*id] = std::move(resolved);
  }

  void define_statement(const ast::Disjoint& s) {
    std::vector<ConceptId> group;
    for (const auto& name : s.names) {
      auto id = resolver_.lookup_concept(name);
      if (!id) continue;
      if (model_.concepts[*id].kind == ConceptKind::defined) {
        diagnostics_.error(fmt::format("`disjoint` needs primitive concepts, but `{}` is defined", name.text), name.loc)
            .note("defined here", model_.concepts[*id].loc);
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
    model_.individual_descriptions.emplace_back(id->second, resolver_.resolve(*s.description, ExpressionResolver::Side::plain));
  }

  void define_statement(const ast::Rule& s) {
    Rule rule{resolver_.resolve(s.lhs, ExpressionResolver::Side::rule_lhs), resolver_.resolve(s.rhs, ExpressionResolver::Side::rule_rhs), s.loc, RuleOrigin::user};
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
          .help("its conclusions would make what a state knows depend on the order rules fire in");
    }
  }

  void define_statement(const ast::SenseRule& s) {
    auto action = resolver_.lookup_action(s.action);
    if (!action) return;
    const Action& sensing = model_.actions[*action];
    if (sensing.kind != ActionKind::sensing) {
      diagnostics_.error(fmt::format("`sense` needs a sensing action, but `{}` is a moving action", s.action.text), s.action.loc)
          .note("declared here", sensing.loc);
      return;
    }
    Expr condition = resolver_.resolve(s.condition, ExpressionResolver::Side::rule_lhs);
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
      auto resolved = resolver_.resolve_role(ref, /*allow_both_outcomes=*/true);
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
      auto id = resolver_.lookup_concept(name);
      if (!id) continue;
      model_.persistences.push_back({*id, s.scope == ast::PersistScope::all_moving,
                                     s.scope == ast::PersistScope::all_actions, roles, name.loc});
    }
  }

  // C ⊑ A₁ ⊔ … ⊔ Aₙ becomes, for each i, C ⊓ not-A₁ ⊓ … (without i) ↦ Aᵢ
  // (6.4.2, footnote 3), which needs every not-Aⱼ to be a concept of the KB.
  void define_statement(const ast::Disjunction& s) {
    Expr condition = resolver_.resolve(s.condition, ExpressionResolver::Side::plain);
    std::vector<ConceptId> alternatives;
    std::vector<ConceptId> complements;
    for (const auto& alternative : s.alternatives) {
      auto id = resolver_.lookup_concept(alternative.name);
      if (!id) continue;
      auto complement = model_.concepts[*id].complement;
      if (!complement) {
        diagnostics_.error(fmt::format("`{}` has no negation concept, so the disjunction cannot be expressed as rules",
                                       alternative.name.text),
                           alternative.loc)
            .help("only sensed propositions and their negations can appear in a disjunction");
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
          .note("first described here", model_.init->loc);
      return;
    }
    model_.init = resolver_.resolve(s.description, ExpressionResolver::Side::plain);
    model_.init->loc = s.loc;
    model_.init_text = to_string(model_, *model_.init);
  }

  void define_statement(const ast::Goal& s) {
    Goal goal;
    goal.name = s.name ? std::string(s.name->text) : std::string();
    for (const ast::Conjunction& alternative : s.alternatives) {
      goal.alternatives.push_back(resolver_.resolve(alternative, ExpressionResolver::Side::plain));
    }
    goal.text = to_string(model_, goal.alternatives);
    if (s.from) {
      goal.from = resolver_.resolve(*s.from, ExpressionResolver::Side::plain);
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

  DiagnosticEngine& diagnostics_;
  Model model_;
  ExpressionResolver resolver_{model_, diagnostics_};  // reads the names declared in pass 1
};

}  // namespace

std::optional<Model> elaborate(const ast::KnowledgeBase& kb, DiagnosticEngine& diagnostics) {
  return Elaborator(diagnostics).run(kb);
}

std::optional<Expr> resolve_expression(const Model& model, const ast::Conjunction& expr, DiagnosticEngine& diagnostics) {
  std::size_t errors = diagnostics.error_count();
  Expr resolved = ExpressionResolver(model, diagnostics).resolve(expr, ExpressionResolver::Side::plain);
  if (diagnostics.error_count() > errors) return std::nullopt;
  return resolved;
}

}  // namespace tino::kb
