#include "replan/replanner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "geometry/geometry.hpp"
#include "plan/probability.hpp"
#include "replan/onboard_planner.hpp"

namespace tino::replan {

namespace {

// `FollowC1ToD4; SenseOpenDoor4? (EnterD4; SUCCESS) : (FAIL)`
std::string outline(const plan::Step& step) {
  switch (step.kind) {
    case plan::Step::Kind::success: return "SUCCESS";
    case plan::Step::Kind::fail: return "FAIL";
    case plan::Step::Kind::action: return step.action + "; " + outline(step.next.front());
    case plan::Step::Kind::sense:
      return fmt::format("{}? ({}) : ({})", step.action, outline(step.next[0]), outline(step.next[1]));
  }
  return "";
}

activity::Action action_of(const plan::Step& step) {
  return {step.action, {step.binding.behavior, step.binding.artifacts}, step.cost};
}

}  // namespace

Replanner::Replanner(const std::string& knowledge_json, const map::Map& map)
    : planner_(std::make_unique<OnBoardPlanner>(knowledge_json)), knowledge_(map, planner_->place_concepts(map)) {
  print = [](const std::string& line) { std::fputs((line + "\n").c_str(), stdout); };
  knowledge_.on_change = [this](const std::string& description) { print(fmt::format("{}knows {}", time_prefix(), description)); };
}

Replanner::~Replanner() = default;

bool Replanner::has_task(const std::string& activity) const { return planner_->task(activity) != nullptr; }

std::string Replanner::time_prefix() const { return fmt::format("{:6.1f} s  ", geometry::cycles_to_seconds(cycle_)); }

void Replanner::observe_pose(map::Point pose, std::uint64_t cycle) {
  cycle_ = cycle;
  knowledge_.update_pose(pose);
}

activity::Activity Replanner::run(std::string activity) {
  const Task task = *planner_->task(activity);
  Replan current = planner_->plan_task(task);
  std::string why_replan;  // empty for the first plan
  for (;;) {
    if (!why_replan.empty()) {
      ++replans_;
      current = planner_->plan(task.goal, knowledge_.places(), knowledge_.observations(), excluded_);
      current.from = knowledge_.describe();  // the most specific places, for people
    }
    if (!current.plan) {
      stop_reason_ = fmt::format("{}no plan reaches {} from {}", why_replan.empty() ? "" : why_replan + "; ", task.goal,
                                 current.from);
      print(fmt::format("{}stop: {}", time_prefix(), stop_reason_));
      co_await activity::fail();
    }
    print(fmt::format("{}{} from {}: success probability {}, expected cost {:.4g} ({:.2f} ms): {}", time_prefix(),
                      why_replan.empty() ? "plan" : "replan", current.from, plan::probability_text(current.success),
                      current.expected_cost, current.milliseconds, outline(current.plan->root)));
    why_replan.clear();
    const plan::Step* step = &current.plan->root;
    knowledge_.expect(planner_->places_known(step->state));
    while (why_replan.empty()) {
      if (step->kind == plan::Step::Kind::success) co_return;
      if (step->kind == plan::Step::Kind::fail) {
        why_replan = "the plan fails where the robot is";
        break;
      }
      const activity::Action action = action_of(*step);
      if (step->kind == plan::Step::Kind::sense) {
        const bool value = co_await activity::sense(action, step->proposition);
        knowledge_.observe(planner_->sensed_literal(step->proposition, value));
        step = &step->next[value ? 0 : 1];
        continue;
      }
      last_failure_.clear();
      // Where the plan has the robot start the action (the KA state has no
      // pose before the first cycle), and where the KA state has it.
      std::vector<std::string> before = planner_->places_known(step->state);
      for (const std::string& place : knowledge_.places())
        if (std::find(before.begin(), before.end(), place) == before.end()) before.push_back(place);
      const activity::Outcome outcome = co_await activity::start(action);
      if (!activity::succeeded(outcome)) {
        // Not again from where it failed; what its precondition needed and the
        // robot had observed is now known false.
        for (const std::string& place : before) excluded_.push_back({place, step->action});
        std::vector<std::string> revised;
        for (knowledge::Literal literal : planner_->precondition_literals(step->action)) {
          if (knowledge_.observed(literal.proposition) != literal.value) continue;
          literal.value = !literal.value;
          knowledge_.observe(literal);
          revised.push_back(literal.name());
        }
        why_replan = fmt::format("{} failed: {}", step->action, last_failure_.empty() ? std::string(activity::to_string(outcome)) : last_failure_);
        if (!revised.empty()) why_replan += fmt::format("; now known {}", fmt::join(revised, " ⊓ "));
        knowledge_.forget_expectation();
        break;
      }
      step = &step->next.front();
      knowledge_.expect(planner_->places_known(step->state));
      if (!knowledge_.at_expected_places()) {
        why_replan = fmt::format("after {} the robot is not in {}", action.name,
                                 fmt::join(planner_->places_known(step->state), " ⊓ "));
        knowledge_.forget_expectation();
      }
    }
    print(fmt::format("{}{}", time_prefix(), why_replan));
  }
}

}  // namespace tino::replan
