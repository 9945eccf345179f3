#pragma once
// Concept expressions: a conjunction of terms (⊤, names, ∀R.C, ∃R.{a},
// ∃ₖ R, notₖ S, parenthesized conjunctions). ∀R.C binds tighter than ⊓:
// its filler is one term, so `∀R.A ⊓ B` is `(∀R.A) ⊓ B`. Parenthesized
// conjunctions are flattened into the enclosing one, so after parsing a
// Term never holds a Conjunction.

#include <algorithm>

#include "grammars/kb/tokens_def.hpp"

namespace tino::grammar::rules {

struct term_id;
struct terms_id;
struct top_id;
struct fills_id;
struct kappa_id;
struct notknown_id;
struct all_id;
struct filler_id;
struct parenthesized_id;

x3::rule<term_id, ast::Term> const term = "a concept expression after `{prev}`";
x3::rule<terms_id, std::vector<ast::Term>> const terms = "a concept expression after `{prev}`";
x3::rule<top_id, ast::Top> const top = "`⊤`";
x3::rule<fills_id, ast::Fills> const fills = "`∃R.{a}`";
x3::rule<kappa_id, ast::Kappa> const kappa = "`∃ₖ R`";
x3::rule<notknown_id, ast::NotKnown> const notknown = "`notₖ S`";
x3::rule<all_id, ast::All> const all = "`∀R.C`";
x3::rule<filler_id, ast::Conjunction> const filler = "a concept expression after `.`";
x3::rule<parenthesized_id, ast::Conjunction> const parenthesized = "`(`";

auto const role_after = named<ast::RoleRef>("a role name after `{prev}`", role_ref);
auto const dot_after_role = named("`.` after the role name", lit('.'));

auto const flatten_terms = [](auto& context) {
  std::vector<ast::Term>& out = _val(context).terms;
  std::vector<ast::Term>& parsed = _attr(context);
  auto is_parenthesized = [](const ast::Term& t) {
    return boost::get<x3::forward_ast<ast::Conjunction>>(&t.get()) != nullptr;
  };
  if (out.empty() && std::none_of(parsed.begin(), parsed.end(), is_parenthesized)) {
    out = std::move(parsed);  // the usual case: nothing to flatten, the list is taken as it is
    return;
  }
  for (ast::Term& t : parsed) {
    if (auto* inner = boost::get<x3::forward_ast<ast::Conjunction>>(&t.get())) {
      for (ast::Term& u : inner->get().terms) out.push_back(std::move(u));
    } else {
      out.push_back(std::move(t));
    }
  }
};
auto const wrap_filler = [](auto& context) {
  ast::Term& t = _attr(context);
  if (auto* inner = boost::get<x3::forward_ast<ast::Conjunction>>(&t.get())) {
    _val(context).terms = std::move(inner->get().terms);
  } else {
    _val(context).terms.push_back(std::move(t));
  }
};
auto const set_kappa_action = [](auto& context) { _val(context).action = std::move(_attr(context)); };
auto const set_proposition = [](auto& context) { _val(context).proposition = std::move(_attr(context)); };

auto const concept_expression_def = locate[terms[flatten_terms]];
auto const terms_def = term >> *(and_op > term);
auto const term_def = nesting_guard[top | kappa | notknown | all | fills | parenthesized | concept_name];
auto const top_def = locate[top_op];
auto const fills_def = locate[fills_op > role_after > dot_after_role >
                              named("`{` before the individual name", lit('{')) >
                              named<ast::Identifier>("an individual name after `{`", identifier) >
                              named("`}` after the individual name", lit('}'))];
auto const kappa_def = locate[(kappa_op > role_after)[set_kappa_action]];
auto const notknown_def =
    locate[(notknown_op > named<ast::Identifier>("a sensed proposition after `{prev}`", identifier))[set_proposition]];
auto const all_def = locate[all_op > role_after > dot_after_role > filler];
auto const filler_def = locate[term[wrap_filler]];
auto const parenthesized_def = lit('(') > concept_expression > named("`)` closing the parenthesis", lit(')'));

// ---- goals ------------------------------------------------------------------------
//
// `Lab ⊔ (Store ⊓ OpenDoor5)`: `⊔` binds weaker than `⊓`, parentheses group
// either. A goal is reached when one alternative is known, and knowing a
// conjunction is knowing each part, so `A ⊓ (B ⊔ C)` is `(A ⊓ B) ⊔ (A ⊓ C)`:
// the rules build that disjunctive normal form as they parse.

struct goal_conjunction_id;
struct goal_factor_id;
struct goal_term_id;
x3::rule<goal_conjunction_id, std::vector<ast::Conjunction>> const goal_conjunction = "a goal after `{prev}`";
x3::rule<goal_factor_id, std::vector<ast::Conjunction>> const goal_factor = "a concept expression after `{prev}`";
x3::rule<goal_term_id, ast::Conjunction> const goal_term = "a concept expression after `{prev}`";

// More alternatives than this once `⊓` is distributed is a syntax error, not
// an exponential blow-up.
constexpr std::size_t max_goal_alternatives = 256;

auto const append_alternatives = [](auto& context) {
  for (ast::Conjunction& c : _attr(context)) _val(context).push_back(std::move(c));
  if (_val(context).size() > max_goal_alternatives) {
    boost::throw_exception(x3::expectation_failure<char const*>(
        x3::_where(context).begin(), "!this goal has more than 256 alternatives"));
  }
};
auto const conjoin_alternatives = [](auto& context) {
  std::vector<ast::Conjunction> product;
  for (const ast::Conjunction& left : _val(context)) {
    for (const ast::Conjunction& right : _attr(context)) {
      ast::Conjunction both = left;
      both.terms.insert(both.terms.end(), right.terms.begin(), right.terms.end());
      both.loc.begin = std::min(left.loc.begin, right.loc.begin);
      both.loc.end = std::max(left.loc.end, right.loc.end);
      product.push_back(std::move(both));
      if (product.size() > max_goal_alternatives) {
        boost::throw_exception(x3::expectation_failure<char const*>(
            x3::_where(context).begin(), "!this goal has more than 256 alternatives once `⊓` is distributed over `⊔`"));
      }
    }
  }
  _val(context) = std::move(product);
};
auto const one_alternative = [](auto& context) { _val(context).assign(1, std::move(_attr(context))); };
// A rule with semantic actions does not propagate attributes by itself: every
// branch of goal_factor sets its value explicitly.
auto const same_alternatives = [](auto& context) { _val(context) = std::move(_attr(context)); };
auto const push_term = [](auto& context) { _val(context).terms.push_back(std::move(_attr(context))); };

auto const goal_expression_def = goal_conjunction[append_alternatives] >> *(or_op > goal_conjunction[append_alternatives]);
auto const goal_conjunction_def = goal_factor[append_alternatives] >> *(and_op > goal_factor[conjoin_alternatives]);
// A parenthesis is a goal of its own; anything else is one term.
auto const goal_factor_def =
    nesting_guard[(lit('(') > goal_expression[same_alternatives] > named("`)` closing the parenthesis", lit(')'))) |
                  goal_term[one_alternative]];
auto const goal_term_def = locate[term[push_term]];

BOOST_SPIRIT_DEFINE(concept_expression, terms, term, top, fills, kappa, notknown, all, filler, parenthesized,
                    goal_expression, goal_conjunction, goal_factor, goal_term)

}  // namespace tino::grammar::rules
