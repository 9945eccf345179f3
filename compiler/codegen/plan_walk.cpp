#include "codegen/plan_walk.hpp"

#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "codegen/names.hpp"

namespace tino::codegen {

namespace {

std::string step_name(const plan::Step& step) {
  switch (step.kind) {
    case plan::Step::Kind::action: return fmt::format("action `{}`", step.action);
    case plan::Step::Kind::sense: return fmt::format("sensing action `{}`", step.action);
    case plan::Step::Kind::success: return "SUCCESS leaf";
    case plan::Step::Kind::fail: return "FAIL leaf";
  }
  return "step";
}

void check_tree(const plan::ConditionalPlan& plan, const plan::Step& first) {
  for (const plan::Step* step : branch_steps(first)) {
    auto bad = [&](const std::string& what) {
      return std::invalid_argument(fmt::format("plan for goal `{}`: {} {}", plan.goal_name, step_name(*step), what));
    };
    std::size_t expected = 0;
    switch (step->kind) {
      case plan::Step::Kind::action: expected = 1; break;
      case plan::Step::Kind::sense: expected = 2; break;
      case plan::Step::Kind::success:
      case plan::Step::Kind::fail: expected = 0; break;
    }
    if (step->next.size() != expected)
      throw bad(fmt::format("has {} successors, expected {}", step->next.size(), expected));
    if ((step->kind == plan::Step::Kind::action || step->kind == plan::Step::Kind::sense) && step->action.empty())
      throw bad("has no action name");
    if (step->kind == plan::Step::Kind::sense) {
      if (step->proposition.empty()) throw bad("senses no proposition");
      check_tree(plan, step->next[0]);
      check_tree(plan, step->next[1]);
    }
  }
}

}  // namespace

std::vector<const plan::Step*> branch_steps(const plan::Step& first) {
  std::vector<const plan::Step*> steps;
  const plan::Step* step = &first;
  for (;;) {
    steps.push_back(step);
    if (step->kind != plan::Step::Kind::action || step->next.size() != 1) return steps;
    step = &step->next.front();
  }
}

void check_plan(const plan::ConditionalPlan& plan) {
  if (plan.goal_name.empty()) throw std::invalid_argument("a plan has no goal name");
  check_tree(plan, plan.root);
}

std::string check_plans(const std::vector<plan::ConditionalPlan>& plans) {
  if (plans.empty()) throw std::invalid_argument("no plans to generate code for");
  std::set<std::string> names;
  for (const auto& plan : plans) {
    check_plan(plan);
    if (plan.kb_name != plans.front().kb_name)
      throw std::invalid_argument(fmt::format("plans of two KBs (`{}` and `{}`) cannot share one output",
                                              plans.front().kb_name, plan.kb_name));
    if (!names.insert(activity_name(plan)).second)
      throw std::invalid_argument(
          fmt::format("two plans are both named `{}`: give the goals distinct names", activity_name(plan)));
  }
  return plans.front().kb_name;
}

std::string one_line(const std::string& text) {
  std::string line;
  for (char c : text) line += (c == '\n' || c == '\r') ? ' ' : c;
  return line;
}

std::string describe_world(const plan::World& world) {
  std::string text;
  for (const auto& [proposition, value] : world) {
    if (!text.empty()) text += ", ";
    text += fmt::format("{} = {}", proposition, value);
  }
  return text.empty() ? "every world" : text;
}

}  // namespace tino::codegen
