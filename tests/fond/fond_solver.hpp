#pragma once
// A small FOND solver over the state space the interpreter explores
// (pddl_interpreter.hpp), and the run of its policy in one world.
//
// Strong-cyclic planning by the usual greatest fixpoint (Cimatti, Pistore,
// Roveri and Traverso 2003), with dead ends as a FOND planner that avoids
// them where it can (PRP) treats them: a dead end is a state from which no
// path reaches the goal; a policy may enter one only through an outcome it
// cannot avoid, and from every other state it reaches, the goal must stay
// reachable under the policy. Where no outcome leads to a dead end this is
// exactly a strong-cyclic policy.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "pddl_interpreter.hpp"

namespace tino::test::pddl {

// The outcomes of each applicable action, per state.
struct Choice {
  std::uint32_t action = 0;
  std::vector<std::uint32_t> targets;  // per outcome
};

struct Policy {
  std::vector<std::vector<Choice>> choices;          // per state
  std::vector<std::optional<std::uint32_t>> action;  // per state: the action to do
  std::vector<std::uint8_t> goal;                    // per state: the goal holds
  std::vector<std::uint8_t> dead_end;                // per state: no path reaches the goal
  bool solves_init = false;     // the policy is defined from init
  bool avoids_dead_ends = false;  // ... and never reaches a dead end: strong cyclic
};

Policy solve_strong_cyclic(const Problem& problem, const StateSpace& space);

struct Run {
  bool success = false;
  long long cost = 0;
  std::size_t steps = 0;
};

// Follows the policy from init. A nondeterministic action's outcome is the
// one `agrees` accepts (the world's answer); exactly one must. A run that
// reaches a state without a policy action, or comes back to a state (in a
// fixed world every step is then repeated forever), fails.
Run run_policy(const Problem& problem, const StateSpace& space, const Policy& policy,
               const std::function<bool(std::uint32_t from, std::uint32_t to)>& agrees);

}  // namespace tino::test::pddl
