#pragma once
// Provenance in tinoc's error reports: why a clashing state knows each of
// the two disjoint concepts ("inconsistent because ..."), and why a state
// does not know a goal concept (the "no plan" error). Each reason is a note
// with its own snippet, pointing at the rule, effect or declaration.

#include <cstddef>
#include <string>
#include <vector>

#include "explain/render.hpp"
#include "frontend/diagnostics.hpp"

namespace tino::explain {

// Names for the states of a path when they are not FOE states: `init`,
// `the state after `R``, and `last_name` for the last one.
std::vector<std::string> path_state_names(const kb::Model& model, const Replay& replay, const std::string& last_name);

// Adds to `d`, for each concept of the clash in the last state of `replay`,
// the step that made it known and, one level down, why that step applied.
void explain_clash(Diagnostic& d, const Replay& replay, const Renderer& renderer, const reasoner::Clash& clash);

// Adds to `d` what could conclude `c` and what state `state` lacks for it
// (at most `limit` candidates).
void explain_absence(Diagnostic& d, const Replay& replay, const Renderer& renderer, std::size_t state, ConceptId c,
                     std::size_t limit);

}  // namespace tino::explain
