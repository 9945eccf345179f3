#pragma once
// `tinoc --explain STATE:TARGET` (explain/query.hpp has the syntax): why a
// state of the run's FOE knows a concept, why it does not, or why an action
// is or is not executable there. Runs after planning, on the FOE the run
// built, so that `s14` is the `s14` of the plan listing and the FOE DOT/JSON
// of the same command line; a state the run has not built yet is built the
// way the planner would have (by expanding the states on its path).

#include <optional>
#include <string>
#include <vector>

#include "pipeline/extension.hpp"
#include "pipeline/session.hpp"

namespace tino::driver {

// The explanations, one after the other, for standard output; errors (a bad
// query, an action a path cannot take) go to the session's diagnostics.
std::string explain_queries(pipeline::Session& session, pipeline::Extension& extension,
                            const std::vector<std::string>& queries, const kb::Expr& init);

}  // namespace tino::driver
