// Instantiates the knowledge-base rule (see statement_grammar_def.hpp).
#include "grammars/kb/statement_grammar_def.hpp"

namespace tino::grammar::rules {
BOOST_SPIRIT_INSTANTIATE(knowledge_base_type, iterator_type, context_type)
}  // namespace tino::grammar::rules
