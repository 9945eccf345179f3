#pragma once
// Iterator and context types every rule of the KB grammar is instantiated
// for. The context carries the skipper and the ParseState (file, source
// manager, diagnostics), so that semantic handlers can set locations and
// report syntax errors with file:line:column.

#include <boost/spirit/home/x3/core/skip_over.hpp>
#include <boost/spirit/home/x3/support/context.hpp>

#include "grammars/kb/parse_state.hpp"
#include "grammars/kb/skipper.hpp"

namespace tino::grammar {

namespace x3 = boost::spirit::x3;

using iterator_type = char const*;

using phrase_context_type = x3::context<x3::skipper_tag, skipper_parser const, x3::unused_type>;
using context_type = x3::context<parse_state_tag, ParseState, phrase_context_type>;

}  // namespace tino::grammar
