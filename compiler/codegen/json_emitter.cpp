// emit_plan_json: the plans as JSON for tools and for the checks over
// generated/ (schema in docs/activities.md). Keys keep insertion order
// (nlohmann::ordered_json), so the text is deterministic.
#include <nlohmann/json.hpp>

#include "codegen/emit.hpp"
#include "codegen/names.hpp"
#include "codegen/plan_walk.hpp"

namespace tino::codegen {

namespace {

using Json = nlohmann::ordered_json;

std::string_view kind_name(plan::Step::Kind kind) {
  switch (kind) {
    case plan::Step::Kind::action: return "action";
    case plan::Step::Kind::sense: return "sense";
    case plan::Step::Kind::success: return "success";
    case plan::Step::Kind::fail: return "fail";
  }
  return "fail";
}

Json branch_json(const plan::Step& first) {
  Json steps = Json::array();
  for (const plan::Step* step : branch_steps(first)) {
    Json node;
    node["kind"] = kind_name(step->kind);
    node["state"] = step->state;
    if (step->kind == plan::Step::Kind::action || step->kind == plan::Step::Kind::sense) {
      node["action"] = step->action;
      node["behavior"] = step->binding.behavior;
      node["artifacts"] = step->binding.artifacts;
      node["cost"] = step->cost;
      if (step->binding.timeout) node["timeout_ms"] = step->binding.timeout->count();
    }
    if (step->kind == plan::Step::Kind::sense) {
      node["proposition"] = step->proposition;
      node["negation"] = step->negation;
      node["if_true"] = branch_json(step->next[0]);
      node["if_false"] = branch_json(step->next[1]);
    }
    steps.push_back(std::move(node));
  }
  return steps;
}

}  // namespace

std::string emit_plan_json(const std::vector<plan::ConditionalPlan>& plans) {
  check_plans(plans);
  Json document;
  document["format"] = "tino-plans";
  document["version"] = 1;
  document["kb"] = {{"name", plans.front().kb_name}, {"path", plans.front().kb_path}};
  Json list = Json::array();
  for (const auto& plan : plans) {
    Json entry;
    entry["activity"] = activity_name(plan);
    entry["goal"] = plan.goal_name;
    entry["goal_text"] = plan.goal_text;
    entry["init_text"] = plan.init_text;
    entry["kind"] = plan.strong ? "strong" : "weak";
    entry["success_probability"] = plan.success_probability;
    entry["expected_cost"] = plan.expected_cost;
    entry["worst_case_cost"] = plan.worst_case_cost;
    entry["steps"] = branch_json(plan.root);
    Json worlds = Json::array();
    for (const auto& row : plan.worlds) {
      Json world = Json::object();
      for (const auto& [proposition, value] : row.world) world[proposition] = value;
      worlds.push_back({{"world", std::move(world)},
                        {"outcome", row.success ? "success" : "fail"},
                        {"cost", row.cost},
                        {"probability", row.probability}});
    }
    entry["worlds"] = std::move(worlds);
    list.push_back(std::move(entry));
  }
  document["plans"] = std::move(list);
  return document.dump(2) + "\n";
}

}  // namespace tino::codegen
