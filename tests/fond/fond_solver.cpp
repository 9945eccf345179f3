#include "fond_solver.hpp"

#include <stdexcept>
#include <string>

namespace tino::test::pddl {
namespace {

std::vector<std::vector<Choice>> choices_of(const StateSpace& space) {
  std::vector<std::vector<Choice>> out(space.states.size());
  for (const Edge& edge : space.edges) {  // grouped by state, then action (explore's order)
    auto& list = out[edge.from];
    if (list.empty() || list.back().action != edge.action || edge.outcome == 0) list.push_back({edge.action, {}});
    list.back().targets.push_back(edge.to);
  }
  return out;
}

}  // namespace

Policy solve_strong_cyclic(const Problem& problem, const StateSpace& space) {
  const std::size_t n = space.states.size();
  Policy policy;
  policy.choices = choices_of(space);
  const auto& choices = policy.choices;
  policy.goal.resize(n);
  for (std::size_t s = 0; s < n; ++s) policy.goal[s] = problem.goal.holds(space.states[s]) ? 1 : 0;

  // Backward reachability of the goal over every edge: the rest are dead ends.
  std::vector<std::vector<std::uint32_t>> predecessors(n);
  for (const Edge& edge : space.edges) predecessors[edge.to].push_back(edge.from);
  std::vector<std::uint8_t> alive(policy.goal);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (alive[s]) queue.push_back(s);
  }
  while (!queue.empty()) {
    std::uint32_t t = queue.back();
    queue.pop_back();
    for (std::uint32_t s : predecessors[t]) {
      if (!alive[s]) {
        alive[s] = 1;
        queue.push_back(s);
      }
    }
  }
  policy.dead_end.resize(n);
  for (std::size_t s = 0; s < n; ++s) policy.dead_end[s] = alive[s] ? 0 : 1;

  // Greatest fixpoint: the states from which the goal is reached by choices
  // whose every outcome stays among them (or is a dead end).
  std::vector<std::uint8_t> candidate = alive;
  while (true) {
    auto allowed = [&](const Choice& choice) {
      for (std::uint32_t t : choice.targets) {
        if (!candidate[t] && !policy.dead_end[t]) return false;
      }
      return true;
    };
    // Which (state, choice) pairs lead to each state, for the backward search.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> into(n);
    for (std::uint32_t s = 0; s < n; ++s) {
      if (!candidate[s] || policy.goal[s]) continue;
      for (std::uint32_t c = 0; c < choices[s].size(); ++c) {
        if (!allowed(choices[s][c])) continue;
        for (std::uint32_t t : choices[s][c].targets) into[t].emplace_back(s, c);
      }
    }
    // Breadth-first from the goal: a state is solved by the first allowed
    // choice with an outcome already solved (so the policy makes progress).
    std::vector<std::uint8_t> solved(n, 0);
    std::vector<std::optional<std::uint32_t>> chosen(n);
    std::vector<std::uint32_t> frontier;
    for (std::uint32_t s = 0; s < n; ++s) {
      if (candidate[s] && policy.goal[s]) {
        solved[s] = 1;
        frontier.push_back(s);
      }
    }
    for (std::size_t i = 0; i < frontier.size(); ++i) {
      for (const auto& [s, c] : into[frontier[i]]) {
        if (solved[s]) continue;
        solved[s] = 1;
        chosen[s] = choices[s][c].action;
        frontier.push_back(s);
      }
    }
    if (solved == candidate) {
      policy.action = std::move(chosen);
      break;
    }
    candidate = std::move(solved);
  }
  policy.solves_init = n > 0 && (policy.goal[0] || policy.action[0]);

  // Strong cyclic when no dead end is reachable under the policy.
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> stack{0};
  policy.avoids_dead_ends = policy.solves_init;
  seen[0] = 1;
  while (!stack.empty() && policy.avoids_dead_ends) {
    std::uint32_t s = stack.back();
    stack.pop_back();
    if (policy.goal[s]) continue;
    if (!policy.action[s]) {
      policy.avoids_dead_ends = false;
      break;
    }
    for (const auto& choice : choices[s]) {
      if (choice.action != *policy.action[s]) continue;
      for (std::uint32_t t : choice.targets) {
        if (!seen[t]) {
          seen[t] = 1;
          stack.push_back(t);
        }
      }
    }
  }
  return policy;
}

Run run_policy(const Problem& problem, const StateSpace& space, const Policy& policy,
               const std::function<bool(std::uint32_t from, std::uint32_t to)>& agrees) {
  Run run;
  std::vector<std::uint8_t> visited(space.states.size(), 0);
  std::uint32_t at = 0;
  while (true) {
    if (policy.goal[at]) {
      run.success = true;
      return run;
    }
    if (visited[at] || !policy.action[at]) return run;
    visited[at] = 1;
    const Action& action = problem.actions[*policy.action[at]];
    std::optional<std::uint32_t> next;
    for (const auto& choice : policy.choices[at]) {
      if (choice.action != *policy.action[at]) continue;
      for (std::size_t o = 0; o < choice.targets.size(); ++o) {
        if (choice.targets.size() > 1 && !agrees(at, choice.targets[o])) continue;
        if (next) throw std::runtime_error("two outcomes of " + action.name + " agree with the world");
        next = choice.targets[o];
        run.cost += action.outcomes[o].cost;
      }
    }
    if (!next) throw std::runtime_error("no outcome of " + action.name + " agrees with the world");
    ++run.steps;
    at = *next;
  }
}

}  // namespace tino::test::pddl
