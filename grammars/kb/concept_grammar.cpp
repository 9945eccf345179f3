// Instantiates the concept-expression and goal rules (see concept_grammar_def.hpp).
#include "kb/concept_grammar_def.hpp"

namespace tino::kb::grammar {
BOOST_SPIRIT_INSTANTIATE(concept_expression_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(goal_expression_type, iterator_type, context_type)
}  // namespace tino::kb::grammar
