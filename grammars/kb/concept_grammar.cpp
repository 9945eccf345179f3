// Instantiates the concept-expression and goal rules (see concept_grammar_def.hpp).
#include "grammars/kb/concept_grammar_def.hpp"

namespace tino::grammar::rules {
BOOST_SPIRIT_INSTANTIATE(concept_expression_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(goal_expression_type, iterator_type, context_type)
}  // namespace tino::grammar::rules
