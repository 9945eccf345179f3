#include "planner/conditional_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace tino::planner {

namespace {

plan::Step to_step(const PlanTree& node, const kb::Model& model) {
  plan::Step step;
  step.state = node.state;
  switch (node.kind) {
    case PlanTree::Kind::success: step.kind = plan::Step::Kind::success; return step;
    case PlanTree::Kind::fail: step.kind = plan::Step::Kind::fail; return step;
    case PlanTree::Kind::action: step.kind = plan::Step::Kind::action; break;
    case PlanTree::Kind::sense: step.kind = plan::Step::Kind::sense; break;
  }
  const kb::Action& action = model.actions[node.action];
  step.action = action.name;
  step.cost = action.cost;
  if (action.binding) step.binding = {action.binding->behavior, action.binding->artifacts, action.binding->timeout};
  if (node.kind == PlanTree::Kind::sense) {
    step.proposition = model.concept_name(action.proposition);
    step.negation = model.concept_name(action.negation);
  }
  for (const PlanTree& next : node.next) step.next.push_back(to_step(next, model));
  return step;
}

void sensed_propositions(const plan::Step& step, std::set<std::string>& out) {
  if (step.kind == plan::Step::Kind::sense) out.insert(step.proposition);
  for (const plan::Step& next : step.next) sensed_propositions(next, out);
}

}  // namespace

plan::ConditionalPlan to_conditional_plan(const PlanTree& tree, const PlanRequest& request, foe::Foe& foe) {
  plan::ConditionalPlan result;
  result.kb_name = request.kb_name;
  result.kb_path = request.kb_path;
  result.goal_name = request.goal_name;
  result.goal_text = request.goal_text;
  result.init_text = request.init_text;
  result.root = to_step(tree, foe.reasoner().model());
  return result;
}

std::string describe_world(const plan::World& world) {
  std::vector<std::string> parts;
  for (const auto& [name, value] : world) parts.push_back(fmt::format("{} = {}", name, value ? "true" : "false"));
  return parts.empty() ? std::string("every world") : fmt::format("{}", fmt::join(parts, ", "));
}

namespace {

void collect_failures(const plan::Step& step, plan::World& sensed, std::vector<plan::World>& out) {
  switch (step.kind) {
    case plan::Step::Kind::success: return;
    case plan::Step::Kind::fail: out.push_back(sensed); return;
    case plan::Step::Kind::action: collect_failures(step.next.front(), sensed, out); return;
    case plan::Step::Kind::sense:
      for (bool value : {true, false}) {
        auto [it, added] = sensed.emplace(step.proposition, value);
        // Sensing a decided proposition again takes the branch it decided.
        if (added || it->second == value) collect_failures(step.next[value ? 0 : 1], sensed, out);
        if (added) sensed.erase(it);
      }
      return;
  }
}

bool agrees(const plan::World& condition, const plan::World& world) {
  return std::all_of(condition.begin(), condition.end(), [&](const auto& entry) {
    auto it = world.find(entry.first);
    return it != world.end() && it->second == entry.second;
  });
}

}  // namespace

std::vector<plan::World> failure_conditions(const plan::ConditionalPlan& plan) {
  plan::World sensed;
  std::vector<plan::World> leaves;
  collect_failures(plan.root, sensed, leaves);
  std::vector<plan::World> out;
  for (plan::World& condition : leaves) {
    bool reached = std::any_of(plan.worlds.begin(), plan.worlds.end(), [&](const plan::WorldOutcome& row) {
      return !row.success && agrees(condition, row.world);
    });
    if (reached && std::find(out.begin(), out.end(), condition) == out.end()) out.push_back(std::move(condition));
  }
  return out;
}

std::optional<std::string> validate(plan::ConditionalPlan& plan, const PlanRequest& request, reasoner::Reasoner& reasoner,
                                    const WorldModel& worlds) {
  const kb::Model& model = reasoner.model();
  std::set<std::string> sensed;
  sensed_propositions(plan.root, sensed);
  std::vector<PropositionId> props;
  for (const std::string& name : sensed) props.push_back(*worlds.proposition_of(*model.find_concept(name)));
  std::sort(props.begin(), props.end());

  plan.worlds.clear();
  std::optional<std::string> problem;
  for (const auto& [assignment, probability] : worlds.consistent_worlds(props)) {
    plan::World world;
    for (const auto& [p, value] : assignment) world[worlds.name(p)] = value;
    // Replay: the knowledge of the current state, rebuilt from init by the
    // reasoner at every step.
    reasoner::Knowledge state = reasoner.close_state(request.init);
    const plan::Step* step = &plan.root;
    double cost = 0;
    while (step->kind == plan::Step::Kind::action || step->kind == plan::Step::Kind::sense) {
      const kb::Action& action = model.actions[model.action_by_name.at(step->action)];
      bool executable = std::any_of(state.executable.begin(), state.executable.end(), [&](kb::RoleId r) {
        return r == action.role || r == action.negative_role;
      });
      if (!executable && !problem) {
        problem = fmt::format("`{}` is not executable where the plan runs it ({})", step->action, describe_world(world));
      }
      cost += step->cost;
      kb::RoleId role = action.role;
      const plan::Step* next = &step->next.front();
      if (step->kind == plan::Step::Kind::sense) {
        bool value = world.at(step->proposition);
        role = value ? action.role : action.negative_role;
        next = &step->next[value ? 0 : 1];
      }
      state = reasoner.close_state(reasoner.post(state, role));
      step = next;
    }
    bool success = step->kind == plan::Step::Kind::success;
    bool reached = std::any_of(request.goals.begin(), request.goals.end(),
                               [&](reasoner::NfId g) { return reasoner.knows(state, g); });
    if (success && !reached && !problem) {
      problem = fmt::format("the plan ends in SUCCESS where the goal is not known ({})", describe_world(world));
    }
    plan.worlds.push_back({std::move(world), success, cost, probability});
  }
  plan.success_probability = 0;
  plan.expected_cost = 0;
  plan.worst_case_cost = 0;
  for (const plan::WorldOutcome& row : plan.worlds) {
    if (row.success) plan.success_probability += row.probability;
    plan.expected_cost += row.probability * row.cost;
    plan.worst_case_cost = std::max(plan.worst_case_cost, row.cost);
  }
  plan.strong = !plan.worlds.empty() && std::all_of(plan.worlds.begin(), plan.worlds.end(),
                                                    [](const plan::WorldOutcome& row) { return row.success; });
  return problem;
}

}  // namespace tino::planner
