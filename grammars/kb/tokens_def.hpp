#pragma once
// Tokens of the KB language, shared by the concept-expression and statement
// translation units: names, keywords, operators in their ASCII and Unicode
// spellings, numbers, and the `locate` directive that gives AST nodes their
// source range. Every Unicode operator is a UTF-8 byte-string literal; no
// X3 character classifier is used (see skipper.hpp for why).

#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <fmt/format.h>
#include <type_traits>

#include "grammars/kb/ast_adapted.hpp"
#include "grammars/kb/kb_grammar.hpp"

namespace tino::grammar::rules {

using x3::_attr;
using x3::_val;
using x3::lexeme;
using x3::lit;
using x3::raw;

// locate[p]: parses p and sets the location of the rule's value (the node
// the enclosing rule produces) to the bytes p consumed.
template <typename Subject>
struct locate_directive : x3::unary_parser<Subject, locate_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, locate_directive<Subject>>;
  static bool const is_pass_through_unary = true;
  static bool const handles_container = Subject::handles_container;

  constexpr locate_directive(Subject const& subject) : base_type(subject) {}

  template <typename Iterator, typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext& rcontext,
             Attribute& attr) const {
    x3::skip_over(first, last, context);
    Iterator const start = first;
    if (!this->subject.parse(first, last, context, rcontext, attr)) return false;
    if constexpr (std::is_base_of_v<ast::Node, std::remove_cv_t<RContext>>) {
      rcontext.loc = x3::get<parse_state_tag>(context).loc(start, first);
    }
    return true;
  }
};

struct locate_gen {
  template <typename Subject>
  constexpr locate_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};
constexpr auto locate = locate_gen{};

// nesting_guard[p]: counts how deeply concept expressions (or families)
// nest and stops with a syntax error beyond a limit, so that hostile input
// such as 100,000 `(` cannot exhaust the stack.
constexpr int max_nesting = 100;
template <typename Subject>
struct nesting_guard_directive : x3::unary_parser<Subject, nesting_guard_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, nesting_guard_directive<Subject>>;
  static bool const is_pass_through_unary = true;
  static bool const handles_container = Subject::handles_container;

  constexpr nesting_guard_directive(Subject const& subject) : base_type(subject) {}

  template <typename Iterator, typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext& rcontext,
             Attribute& attr) const {
    ParseState& state = x3::get<parse_state_tag>(context);
    if (state.nesting >= max_nesting) {
      x3::skip_over(first, last, context);
      boost::throw_exception(x3::expectation_failure<Iterator>(first, "!this nests too deeply (more than 100 levels)"));
    }
    struct Leave {
      int& nesting;
      ~Leave() { --nesting; }
    } leave{++state.nesting};
    return this->subject.parse(first, last, context, rcontext, attr);
  }
};

struct nesting_guard_gen {
  template <typename Subject>
  constexpr nesting_guard_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};
constexpr auto nesting_guard = nesting_guard_gen{};

// named(name, p): p under a name a user understands, for "expected <name>".
struct named_id;
template <typename Attribute = x3::unused_type, typename Parser>
auto named(char const* name, Parser const& parser) {
  return x3::rule<named_id, Attribute>{name} = x3::as_parser(parser);
}

}  // namespace tino::grammar::rules

// An expectation failure names what was expected by X3's what(); make the
// wrappers the grammar puts around named rules (semantic actions, locate,
// nesting_guard) report their subject's name instead of a type name.
namespace boost::spirit::x3 {
template <typename Subject, typename Action>
struct get_info<action<Subject, Action>> {
  using result_type = std::string;
  std::string operator()(action<Subject, Action> const& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<tino::grammar::rules::locate_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(tino::grammar::rules::locate_directive<Subject> const& p) const { return what(p.subject); }
};
template <typename Subject>
struct get_info<tino::grammar::rules::nesting_guard_directive<Subject>> {
  using result_type = std::string;
  std::string operator()(tino::grammar::rules::nesting_guard_directive<Subject> const& p) const {
    return what(p.subject);
  }
};
}  // namespace boost::spirit::x3

namespace tino::grammar::rules {

// ---- characters and words ---------------------------------------------------

auto const ident_start = x3::char_("A-Za-z_");
auto const ident_char = x3::char_("A-Za-z0-9_");
auto const digit = x3::char_("0-9");

inline auto kw(char const* word) { return lexeme[lit(word) >> !ident_char]; }

auto const reserved_word = kw("concept") | kw("disjoint") | kw("role") | kw("individual") | kw("moving") |
                           kw("sensing") | kw("sense") | kw("persist") | kw("init") | kw("goal") |
                           kw("include") | kw("for") | kw("and") | kw("or") | kw("all") | kw("forall") |
                           kw("exists") | kw("top") | kw("THING") | kw("kappa") | kw("notknown") |
                           kw("not_K") | kw("exists_K") | kw("E_K");

// `$X` or `${X}`: a reference to a family variable inside a name.
auto const variable_chars = ident_start >> *ident_char;
auto const variable_reference =
    lit('$') > named("a family variable name after `$`",
                     ('{' > named("a family variable name after `${`", variable_chars) >
                      named("`}` after the family variable name", lit('}'))) |
                         variable_chars);

auto const set_identifier = [](auto& context) {
  auto const& range = _attr(context);
  _val(context).text = std::string_view(range.begin(), static_cast<std::size_t>(range.end() - range.begin()));
};

struct identifier_id;
x3::rule<identifier_id, ast::Identifier> const identifier = "a name";
auto const identifier_def = locate[!reserved_word >> raw[lexeme[(ident_start | variable_reference) >>
                                                                 *(ident_char | variable_reference)]][set_identifier]];

// A value in a family row, or an argument of a behavior binding: a name or
// a digit string (`10`, `2a`), possibly with `$X` references.
struct value_id;
x3::rule<value_id, ast::Identifier> const value = "a value";
auto const value_def = locate[!reserved_word >> raw[lexeme[+(ident_char | variable_reference) >>
                                                           -('.' >> +digit)]][set_identifier]];

// A cost or a prior: a decimal number, with an optional exponent (`1e-3`).
// A number too large (or too small) for a double is reported here, at the
// number, rather than as "expected a number".
auto const set_number = [](auto& context) {
  auto const& range = _attr(context);
  double number = 0;
  auto result = std::from_chars(range.begin(), range.end(), number);
  if (result.ec == std::errc::result_out_of_range) {
    ParseState& state = x3::get<parse_state_tag>(context);
    std::string_view text(range.begin(), static_cast<std::size_t>(range.end() - range.begin()));
    std::string shown = text.size() > 24 ? fmt::format("{}…", text.substr(0, 20)) : std::string(text);
    state.diagnostics.error(fmt::format("the number `{}` is out of range ({} digits): costs and priors are "
                                        "ordinary decimals such as 2.5 or 1e-3", shown, text.size()),
                            state.loc(range.begin(), range.end()));
    number = 0;
  } else {
    x3::_pass(context) = result.ec == std::errc{};
  }
  _val(context) = number;
};
struct number_id;
x3::rule<number_id, double> const number = "a number";
auto const exponent = (lit('e') | lit('E')) >> -(lit('+') | lit('-')) >> +digit;
auto const number_def = raw[lexeme[+digit >> -('.' >> +digit) >> -exponent]][set_number];

// A role or action reference, with an optional sensing outcome right after
// the name: `SenseOpenDoor4+`, `SenseOpenDoor4⁻`. A `-` followed by `>` is
// the rule arrow, not an outcome.
auto const set_role_name = [](auto& context) { _val(context).name = std::move(_attr(context)); };
auto const set_positive = [](auto& context) { _val(context).polarity = ast::Polarity::positive; };
auto const set_negative = [](auto& context) { _val(context).polarity = ast::Polarity::negative; };
struct role_ref_id;
x3::rule<role_ref_id, ast::RoleRef> const role_ref = "a role name";
auto const role_ref_def =
    locate[lexeme[identifier[set_role_name] >>
                  -((lit("⁺") | '+')[set_positive] | (lit("⁻") | (lit('-') >> !lit('>')))[set_negative])]];

auto const set_concept_name = [](auto& context) { _val(context).name = std::move(_attr(context)); };
struct concept_name_id;
x3::rule<concept_name_id, ast::ConceptName> const concept_name = "a concept name";
auto const concept_name_def = locate[identifier[set_concept_name]];

BOOST_SPIRIT_DEFINE(identifier, value, number, role_ref, concept_name)

// ---- operators ----------------------------------------------------------------

auto const and_op = lit("⊓") | '&' | kw("and");
auto const or_op = lit("⊔") | (lit('|') >> !lit("->")) | kw("or");
auto const sub_op = lit("<=") | "≤" | "⊑";
auto const def_op = lit("==") | "≐";
auto const arrow = lit("↦") | "|->" | "->";
auto const top_op = lit("⊤") | kw("top") | kw("THING");
auto const all_op = lit("∀") | kw("forall") | kw("all");
auto const kappa_op = lit("∃ₖ") | lexeme[lit("∃_K") >> !ident_char] | kw("exists_K") | kw("E_K") | kw("kappa");
auto const fills_op = lit("∃") | kw("exists");
auto const notknown_op = lit("notₖ") | kw("not_K") | kw("notknown");

}  // namespace tino::grammar::rules
