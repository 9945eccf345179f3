// Instantiates the knowledge-base rule (see statement_grammar_def.hpp).
#include "kb/statement_grammar_def.hpp"

namespace tino::kb::grammar {
BOOST_SPIRIT_INSTANTIATE(knowledge_base_type, iterator_type, context_type)
}  // namespace tino::kb::grammar
