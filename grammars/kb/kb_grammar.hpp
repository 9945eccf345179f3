#pragma once
// The KB grammar's public rules: a concept expression (a conjunction), a
// goal (conjunctions joined by `⊔`, as the alternatives of its disjunctive
// normal form), and a whole knowledge base (a list of statements, with recovery after syntax
// errors). Both are instantiated once, in concept_grammar.cpp and
// statement_grammar.cpp, for grammar::iterator_type and grammar::context_type. The grammar lives in
// tino::grammar (its rules in tino::grammar::rules), apart from tino::kb, the
// KB model that elaboration makes (compiler/kb).

#include <boost/spirit/home/x3.hpp>
#include <vector>

#include "frontend/ast.hpp"
#include "grammars/kb/config.hpp"

namespace tino::grammar {

namespace rules {

struct concept_expression_id;
struct goal_expression_id;
struct knowledge_base_id;

using concept_expression_type = x3::rule<concept_expression_id, ast::Conjunction>;
using goal_expression_type = x3::rule<goal_expression_id, std::vector<ast::Conjunction>>;
using knowledge_base_type = x3::rule<knowledge_base_id, std::vector<ast::Statement>>;

// The name is what a user reads in "expected a concept expression after `↦`".
concept_expression_type const concept_expression = "a concept expression after `{prev}`";
goal_expression_type const goal_expression = "a goal after `{prev}`";
knowledge_base_type const knowledge_base = "a statement";

BOOST_SPIRIT_DECLARE(concept_expression_type, goal_expression_type, knowledge_base_type)

}  // namespace rules
}  // namespace tino::grammar
