#pragma once
// Statements of the KB language, each ending with `;`, and statement lists
// that recover from syntax errors. Concept expressions come from
// concept_grammar.cpp through the declared `concept_expression` rule: call
// it only where the context is grammar::context_type (not inside named() or
// lexeme[]), or the link fails.
//
// Statement forms are tried in this order: the keyword statements (their
// keyword is reserved, so nothing else starts with it), then a rule
// (`C ↦ D`, the most frequent form, tried first so that its left side is
// parsed once), a disjunction (`C ⊑ A ⊔ B`, it needs `⊔`; before the
// specialization, which would stop at the `⊔`), a specialization (`A ≤ C`),
// a definition (`A ≐ C`), and last a catch-all that explains what is wrong
// with a concept expression that none of them accepted.

#include "grammars/kb/syntax_errors.hpp"
#include "grammars/kb/tokens_def.hpp"

namespace tino::grammar::rules {

auto const& conjunction = concept_expression;

auto const semicolon = named("`;` after the statement", lit(';'));

// Pushes the parsed value onto the enclosing rule's container value.
auto const push = [](auto& context) { _val(context).push_back(std::move(_attr(context))); };

// ---- name lists -----------------------------------------------------------------

struct concept_names_id;
struct disjoint_names_id;
struct role_names_id;
struct persisting_names_id;
struct variables_id;
x3::rule<concept_names_id, std::vector<ast::Identifier>> const concept_names = "a concept name after `{prev}`";
x3::rule<disjoint_names_id, std::vector<ast::Identifier>> const disjoint_names = "a concept name after `{prev}`";
x3::rule<role_names_id, std::vector<ast::Identifier>> const role_names = "a role name after `{prev}`";
x3::rule<persisting_names_id, std::vector<ast::Identifier>> const persisting_names =
    "a concept name after `{prev}`";
x3::rule<variables_id, std::vector<ast::Identifier>> const variables = "a variable name after `{prev}`";

auto const concept_after_comma = named<ast::Identifier>("a concept name after `,`", identifier);
auto const concept_names_def = identifier[push] > *(',' > concept_after_comma[push]);
auto const disjoint_names_def =
    identifier[push] > named("`,` and a second concept name (disjoint takes two or more)", lit(',')) >
    concept_after_comma[push] > *(',' > concept_after_comma[push]);
auto const role_names_def =
    identifier[push] > *(',' > named<ast::Identifier>("a role name after `,`", identifier)[push]);
// `through` and `in` are not reserved, but right after a `,` in these lists
// they are the list's forgotten end, not a name.
auto const persisting_names_def =
    identifier[push] >
    *(',' > named<ast::Identifier>("a concept name after `,`", !kw("through") >> identifier)[push]);
auto const variables_def =
    identifier[push] > *(',' > named<ast::Identifier>("a variable name after `,`", !kw("in") >> identifier)[push]);

// ---- declarations --------------------------------------------------------------

struct concept_decl_id;
struct disjoint_decl_id;
struct role_decl_id;
struct individual_decl_id;
x3::rule<concept_decl_id, ast::ConceptDecl> const concept_decl = "a concept declaration";
x3::rule<disjoint_decl_id, ast::Disjoint> const disjoint_decl = "a disjointness declaration";
x3::rule<role_decl_id, ast::RoleDecl> const role_decl = "a role declaration";
x3::rule<individual_decl_id, ast::IndividualDecl> const individual_decl = "an individual declaration";

auto const set_names = [](auto& context) { _val(context).names = std::move(_attr(context)); };
auto const concept_decl_def = locate[(kw("concept") > concept_names > semicolon)[set_names]];
auto const disjoint_decl_def = locate[(kw("disjoint") > disjoint_names > semicolon)[set_names]];
auto const role_decl_def = locate[(kw("role") > role_names > semicolon)[set_names]];
auto const individual_decl_def =
    locate[kw("individual") > named<ast::Identifier>("an individual name after `individual`", identifier) >
           -(':' > conjunction) > semicolon];

// ---- actions -------------------------------------------------------------------

struct arguments_id;
struct binding_id;
struct moving_decl_id;
struct sensing_decl_id;
struct probability_id;
x3::rule<arguments_id, std::vector<ast::Identifier>> const arguments = "an argument or `)` after `(`";
x3::rule<binding_id, ast::Binding> const binding = "a behavior name after `=`";
x3::rule<moving_decl_id, ast::MovingAction> const moving_decl = "a moving action";
x3::rule<sensing_decl_id, ast::SensingAction> const sensing_decl = "a sensing action";
x3::rule<probability_id, double> const probability = "a probability between 0 and 1 after `prior`";

auto const argument = named<ast::Identifier>("an argument after `,`", value);
auto const arguments_def =
    lit(')') | (value[push] > *(',' > argument[push]) > named("`)` after the arguments", lit(')')));
// The binding's option `timeout N unit` (colbert: the per-action timeout).
struct binding_timeout_id;
x3::rule<binding_timeout_id, ast::BindingTimeout> const binding_timeout = "a binding's timeout";
auto const binding_timeout_def =
    locate[kw("timeout") > named<double>("a number after `timeout`", number) >
           named<ast::Identifier>("a unit after the timeout's number (`s` or `ms`)", identifier)];
auto const binding_def =
    locate[identifier >> ((lit('(') > arguments) | x3::attr(std::vector<ast::Identifier>{})) >> -binding_timeout];
auto const cost = -(kw("cost") > named<double>("a number after `cost`", number));
auto const check_probability = [](auto& context) {
  _val(context) = _attr(context);
  x3::_pass(context) = _attr(context) >= 0.0 && _attr(context) <= 1.0;
};
auto const probability_def = number[check_probability];
auto const action_name = named<ast::Identifier>("an action name after `{prev}`", identifier);

auto const moving_decl_def = locate[kw("moving") > action_name > -('=' > binding) > cost > semicolon];
auto const sensing_decl_def =
    locate[kw("sensing") > action_name > named("`senses` after the sensing action's name", kw("senses")) >
           named<ast::Identifier>("the sensed proposition after `senses`", identifier) >
           named("`/` between the sensed proposition and its negation", lit('/')) >
           named<ast::Identifier>("the negation's concept name after `/`", identifier) > -('=' > binding) >
           cost > -(kw("prior") > probability) > semicolon];

// ---- rules and their short forms -----------------------------------------------

struct sense_rule_id;
struct persist_scope_id;
struct persist_decl_id;
x3::rule<sense_rule_id, ast::SenseRule> const sense_rule = "a sense rule";
x3::rule<persist_decl_id, ast::Persist> const persist_decl = "a persistence declaration";

auto const sense_rule_def = locate[kw("sense") > action_name >
                                   named("`when` after the sensing action's name", kw("when")) > conjunction >
                                   semicolon];

// What follows `through`: `moving`, `all`, or a list of actions.
struct PersistScope {
  ast::PersistScope scope = ast::PersistScope::listed;
  std::vector<ast::RoleRef> actions;
};
x3::rule<persist_scope_id, PersistScope> const persist_scope = "`moving`, `all` or action names after `through`";
auto const scope_moving = [](auto& context) { _val(context).scope = ast::PersistScope::all_moving; };
auto const scope_all = [](auto& context) { _val(context).scope = ast::PersistScope::all_actions; };
auto const add_action = [](auto& context) { _val(context).actions.push_back(std::move(_attr(context))); };
auto const persist_scope_def =
    kw("moving")[scope_moving] | kw("all")[scope_all] |
    (role_ref[add_action] > *(',' > named<ast::RoleRef>("an action name after `,`", role_ref)[add_action]));
auto const set_persisting = [](auto& context) { _val(context).concepts = std::move(_attr(context)); };
auto const set_scope = [](auto& context) {
  _val(context).scope = _attr(context).scope;
  _val(context).actions = std::move(_attr(context).actions);
};
auto const persist_decl_def =
    locate[kw("persist") > persisting_names[set_persisting] >
           named("`through` after the persisting concepts", kw("through")) > persist_scope[set_scope] >
           semicolon];

// ---- the initial state, goals, includes -------------------------------------------

struct init_decl_id;
struct goal_decl_id;
struct include_decl_id;
x3::rule<init_decl_id, ast::Init> const init_decl = "an initial state";
x3::rule<goal_decl_id, ast::Goal> const goal_decl = "a goal";
x3::rule<include_decl_id, ast::Include> const include_decl = "an include";

auto const set_description = [](auto& context) { _val(context).description = std::move(_attr(context)); };
auto const set_path = [](auto& context) { _val(context).path = std::move(_attr(context)); };
auto const init_decl_def = locate[(kw("init") > conjunction > semicolon)[set_description]];
// `goal Name: ...`: the name is recognised by the `:` after it.
struct goal_name_id;
x3::rule<goal_name_id, ast::Identifier> const goal_name = "a goal name";
auto const goal_name_def = identifier >> ':';
auto const goal_decl_def =
    locate[kw("goal") > -goal_name > goal_expression > -(kw("from") > conjunction) > semicolon];
auto const file_name = named<std::string>(
    "a file name in double quotes after `include`",
    lexeme['"' > *~x3::char_("\"\n") > named("`\"` closing the file name", lit('"'))]);
auto const include_decl_def = locate[(kw("include") > file_name > semicolon)[set_path]];

// ---- families ---------------------------------------------------------------------

struct row_id;
struct rows_id;
struct family_decl_id;
x3::rule<row_id, std::vector<ast::Identifier>> const row = "a value after `{prev}`";
x3::rule<rows_id, std::vector<std::vector<ast::Identifier>>> const rows = "a value after `in`";
x3::rule<family_decl_id, ast::Family> const family_decl = "a family";

auto const row_value = named<ast::Identifier>("a value after `{prev}`", value);
auto const row_def =
    (lit('(') > row_value[push] > *(',' > row_value[push]) > named("`)` closing the row", lit(')'))) |
    value[push];
auto const rows_def = row[push] > *(',' > row[push]);

struct statement_id;
x3::rule<statement_id, ast::Statement> const statement = "a statement";

// A list of statements up to the end of the text (top level) or up to the
// `}` that closes the family (in_family). After a syntax error the
// statement's on_error handler has reported it; the list then resumes at
// the recovery point, so that one run reports every syntax error.
struct statement_list_parser : x3::parser<statement_list_parser> {
  using attribute_type = std::vector<ast::Statement>;
  static bool const has_attribute = true;

  bool in_family = false;

  template <typename Iterator, typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext&, Attribute& out) const {
    ParseState& state = x3::get<parse_state_tag>(context);
    for (;;) {
      x3::skip_over(first, last, context);
      if (first == last) return true;
      if (*first == '}') {
        if (in_family) return true;
        report_stray_brace(state, first);
        ++first;
        continue;
      }
      std::size_t const errors_before = state.syntax_errors;
      // Parsed in place at the end of the list (a statement is a large
      // variant: not moved there afterwards), and taken back if it failed.
      Iterator it = first;
      if (statement.parse(it, last, context, x3::unused, out.emplace_back())) {
        first = it;
        continue;
      }
      out.pop_back();
      Iterator resume = first;
      if (state.syntax_errors == errors_before) {
        report_no_statement(state, first);
      } else if (state.last_error_where != nullptr && state.last_error_where > first) {
        resume = state.last_error_where;
      }
      Iterator next = recovery_point(resume, last);
      first = next > first ? next : first + 1;
    }
  }
};

auto const family_body = statement_list_parser{{}, true};
auto const family_decl_def = nesting_guard[locate[
    kw("for") > variables > named("`in` after the family's variables", kw("in")) > rows >
    named("`{` before the family's statements", lit('{')) > family_body >
    named("`}` closing the family", lit('}'))]];

// ---- statements made of concept expressions ------------------------------------------

struct alternatives_id;
struct disjunction_stmt_id;
struct specialization_stmt_id;
struct definition_stmt_id;
struct rule_stmt_id;
struct bad_left_side_id;
x3::rule<alternatives_id, std::vector<ast::ConceptName>> const alternatives = "a concept name after `{prev}`";
x3::rule<disjunction_stmt_id, ast::Disjunction> const disjunction_stmt = "a disjunction";
x3::rule<specialization_stmt_id, ast::Specialization> const specialization_stmt = "a specialization";
x3::rule<definition_stmt_id, ast::Definition> const definition_stmt = "a definition";
x3::rule<rule_stmt_id, ast::Rule> const rule_stmt = "a rule";
x3::rule<bad_left_side_id, ast::Rule> const bad_left_side = "a statement";

auto const alternatives_def =
    concept_name[push] > +(or_op > named<ast::ConceptName>("a concept name after `{prev}`", concept_name)[push]);
auto const disjunction_stmt_def =
    locate[(conjunction >> sub_op >> &(concept_name >> or_op)) > alternatives > semicolon];
auto const specialization_stmt_def = locate[(identifier >> sub_op) > conjunction > semicolon];
auto const definition_stmt_def = locate[(identifier >> def_op) > conjunction > semicolon];
auto const rule_stmt_def = locate[(conjunction >> arrow) > conjunction > semicolon];
auto const bad_left_side_def = x3::omit[
    conjunction >>
    ((&(sub_op | def_op) >
      named("!only a concept name can stand left of `{next}`; a rule `↦` takes any concept expression",
            x3::eps(false))) |
     (x3::eps > named("`↦`, `≤` or `≐` after the concept expression", x3::eps(false))))];

auto const statement_def = concept_decl | disjoint_decl | role_decl | individual_decl | moving_decl |
                           sensing_decl | sense_rule | persist_decl | init_decl | goal_decl | include_decl |
                           family_decl | rule_stmt | disjunction_stmt | specialization_stmt | definition_stmt |
                           bad_left_side;

struct statement_id {
  template <typename Iterator, typename Exception, typename Context>
  x3::error_handler_result on_error(Iterator&, Iterator const&, Exception const& failure,
                                    Context const& context) const {
    report_expected(x3::get<parse_state_tag>(context), failure.where(), failure.which());
    return x3::error_handler_result::fail;
  }
};

auto const knowledge_base_def = statement_list_parser{};

BOOST_SPIRIT_DEFINE(concept_names, disjoint_names, role_names, persisting_names, variables, concept_decl,
                    disjoint_decl, role_decl, individual_decl, arguments, binding_timeout, binding, probability, moving_decl,
                    sensing_decl, sense_rule, persist_scope, persist_decl, init_decl, goal_name, goal_decl, include_decl,
                    row, rows, family_decl, alternatives, disjunction_stmt, specialization_stmt,
                    definition_stmt, rule_stmt, bad_left_side, statement, knowledge_base)

}  // namespace tino::grammar::rules
