#include "kb/resolve.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tino::kb {
namespace {

std::string_view side_name(ExpressionResolver::Side side) {
  using Side = ExpressionResolver::Side;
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

}  // namespace

Expr ExpressionResolver::resolve(const ast::Conjunction& conjunction, Side side) {
  Expr expr;
  expr.loc = conjunction.loc;
  add_terms(expr, conjunction, side);
  normalize_order(expr);
  return expr;
}

void ExpressionResolver::normalize_order(Expr& expr) {
  auto sort_unique = [](auto& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  sort_unique(expr.atoms);
  sort_unique(expr.fills);
  sort_unique(expr.not_known);
  sort_unique(expr.kappas);
}

void ExpressionResolver::add_terms(Expr& expr, const ast::Conjunction& conjunction, Side side) {
  for (const ast::Term& term : conjunction.terms) {
    boost::apply_visitor([&](const auto& t) { add_term(expr, t, side); }, term);
  }
}

void ExpressionResolver::add_term(Expr&, const ast::Top&, Side) {}

void ExpressionResolver::add_term(Expr& expr, const ast::ConceptName& term, Side) {
  if (auto id = lookup_concept(term.name)) expr.atoms.push_back(*id);
}

void ExpressionResolver::add_term(Expr& expr, const ast::x3::forward_ast<ast::Conjunction>& term, Side side) {
  add_terms(expr, term.get(), side);
}

void ExpressionResolver::add_term(Expr& expr, const ast::x3::forward_ast<ast::All>& term, Side side) {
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

void ExpressionResolver::merge(Expr& into, const Expr& from) {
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

void ExpressionResolver::add_term(Expr& expr, const ast::Fills& term, Side) {
  auto roles = resolve_role(term.role, false);
  auto individual = lookup_individual(term.individual);
  if (!roles || !individual) return;
  if (model_.roles[roles->front()].is_action()) {
    diagnostics_.error(fmt::format("`∃{}.{{{}}}` over an action is not supported: actions make their successor states with `∃ₖ`",
                                   term.role.name.text, term.individual.text),
                       term.loc)
        .help(fmt::format("write `∃ₖ {}` and the action's effects with `∀`", term.role.name.text));
    return;
  }
  expr.fills.emplace_back(roles->front(), *individual);
}

void ExpressionResolver::add_term(Expr& expr, const ast::NotKnown& term, Side side) {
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

void ExpressionResolver::add_term(Expr& expr, const ast::Kappa& term, Side side) {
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
std::optional<std::vector<RoleId>> ExpressionResolver::resolve_role(const ast::RoleRef& ref, bool allow_both_outcomes) {
  std::string_view name = ref.name.text;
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

std::optional<ConceptId> ExpressionResolver::lookup_concept(const ast::Identifier& name) {
  if (auto id = model_.find_concept(name.text)) return id;
  unknown("concept", name, keys_of(model_.concept_by_name));
  return std::nullopt;
}

std::optional<ActionId> ExpressionResolver::lookup_action(const ast::Identifier& name) {
  if (auto it = model_.action_by_name.find(name.text); it != model_.action_by_name.end()) return it->second;
  unknown("action", name, keys_of(model_.action_by_name));
  return std::nullopt;
}

std::optional<IndividualId> ExpressionResolver::lookup_individual(const ast::Identifier& name) {
  if (auto it = model_.individual_by_name.find(name.text); it != model_.individual_by_name.end()) return it->second;
  unknown("individual", name, keys_of(model_.individual_by_name));
  return std::nullopt;
}

void ExpressionResolver::unknown(std::string_view what, const ast::Identifier& name, const std::vector<std::string>& candidates) {
  Diagnostic& d = diagnostics_.error(fmt::format("unknown {} `{}`", what, name.text), name.loc);
  if (auto close = closest_name(name.text, candidates)) {
    d.help(fmt::format("did you mean `{}`?", *close));
  }
}


}  // namespace tino::kb
