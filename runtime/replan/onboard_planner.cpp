#include "replan/onboard_planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "driver/compilation.hpp"
#include "planner/conditional_plan.hpp"
#include "planner/planner.hpp"
#include "planner/world_model.hpp"

namespace tino::replan {

namespace {

// Large enough for any building planned at build time; a replan that needs
// more states than this fails instead of starving the control cycle.
constexpr std::size_t max_states = 200'000;

}  // namespace

struct OnBoardPlanner::Impl {
  std::string kb_name;
  std::vector<Task> tasks;
  driver::Compilation compilation;
  std::unique_ptr<planner::WorldModel> worlds;
  foe::Foe* last_foe = nullptr;
  std::set<kb::ConceptId> place_ids;

  const kb::Model& model() const { return compilation.model(); }

  kb::ConceptId concept_named(const std::string& name) const {
    const auto id = model().find_concept(name);
    if (!id) throw std::invalid_argument(fmt::format("the KB {} has no concept `{}`", kb_name, name));
    return *id;
  }

  std::optional<kb::Expr> resolve(const std::string& origin, const std::string& text) {
    auto expr = compilation.resolve_expression(origin, text);
    return expr;
  }

  Replan search(const std::vector<kb::Expr>& goal, const kb::Expr& init, const std::string& from,
                const planner::Observations& observed, const std::vector<Exclusion>& excluded) {
    const auto start = std::chrono::steady_clock::now();
    reasoner::Reasoner& reasoner = compilation.reasoner();
    planner::PlanRequest request;
    request.kb_name = kb_name;
    request.goal_text = kb::to_string(model(), goal);
    request.init_text = from;
    for (const kb::Expr& alternative : goal) request.goals.push_back(reasoner.normalize(alternative));
    request.init = reasoner.store().get(reasoner.normalize(init));
    planner::PlannerOptions options;
    for (const Exclusion& exclusion : excluded) {
      kb::Expr place;
      place.atoms.push_back(concept_named(exclusion.place));
      const auto action = model().action_by_name.find(exclusion.action);
      if (action == model().action_by_name.end()) continue;
      options.excluded.emplace_back(reasoner.normalize(place), action->second);
    }
    foe::Foe& foe = compilation.foe_from(init, max_states);
    last_foe = &foe;
    planner::Planner planner(foe, request.goals, *worlds, options);
    planner::Value value;
    Replan result;
    result.from = from;
    std::optional<planner::PlanTree> tree = foe.problem() ? std::nullopt : planner.plan(0, value, observed);
    if (tree && value.success > 0) {
      result.plan = planner::to_conditional_plan(*tree, request, foe);
      result.success = value.success;
      result.expected_cost = value.expected_cost;
    }
    result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
};

OnBoardPlanner::OnBoardPlanner(const std::string& knowledge_json) : impl_(std::make_unique<Impl>()) {
  const nlohmann::json document = nlohmann::json::parse(knowledge_json, nullptr, false);
  if (document.is_discarded() || !document.is_object() || document.value("format", "") != "tino-knowledge" ||
      !document.contains("source") || !document.contains("tasks"))
    throw std::invalid_argument("the program's knowledge is not a tino-knowledge document");
  impl_->kb_name = document.value("kb", "kb");
  for (const auto& task : document.at("tasks"))
    impl_->tasks.push_back({task.value("activity", ""), task.value("goal", ""), task.value("init", "")});
  driver::Compilation& compilation = impl_->compilation;
  if (!compilation.parse_text(impl_->kb_name + ".kb (carried on board)", document.at("source").get<std::string>()) ||
      !compilation.elaborate() || !compilation.reason())
    throw std::invalid_argument(fmt::format("the KB {} the program carries does not compile", impl_->kb_name));
  impl_->worlds = std::make_unique<planner::WorldModel>(compilation.reasoner());
  if (impl_->worlds->error()) throw std::invalid_argument(*impl_->worlds->error());
}

OnBoardPlanner::~OnBoardPlanner() = default;

const std::vector<Task>& OnBoardPlanner::tasks() const { return impl_->tasks; }

const Task* OnBoardPlanner::task(const std::string& activity) const {
  const auto it = std::find_if(impl_->tasks.begin(), impl_->tasks.end(), [&](const Task& t) { return t.activity == activity; });
  return it == impl_->tasks.end() ? nullptr : &*it;
}

std::vector<knowledge::PlaceConcept> OnBoardPlanner::place_concepts(const map::Map& map) const {
  const kb::Model& model = impl_->model();
  std::vector<knowledge::PlaceConcept> places;
  auto known = [&](const std::string& name) {
    return std::any_of(places.begin(), places.end(), [&](const auto& p) { return p.name == name; });
  };
  for (const kb::Concept& c : model.concepts) {
    if (map.find_room(c.name) || map.find_corridor(c.name))
      places.push_back({c.name, knowledge::PlaceConcept::Kind::area, c.name, ""});
  }
  // Where a behavior leaves the robot: the concepts the action's effects give.
  for (const kb::Action& action : model.actions) {
    if (action.kind != kb::ActionKind::moving || !action.binding) continue;
    const kb::Binding& binding = *action.binding;
    std::string door, corridor;
    if (binding.behavior == "FollowCorridor" && binding.artifacts.size() == 2 && map.find_door(binding.artifacts[1])) {
      door = binding.artifacts[1];
      const map::Door& d = *map.find_door(door);
      if (d.joins[0] == binding.artifacts[0] || d.joins[1] == binding.artifacts[0]) corridor = binding.artifacts[0];
    } else if (binding.behavior == "GoTo" && binding.artifacts.size() == 1 && map.find_door(binding.artifacts[0])) {
      door = binding.artifacts[0];
    } else {
      continue;
    }
    for (const kb::Rule& rule : model.rules) {
      for (const kb::All& all : rule.rhs.alls) {
        if (all.role != action.role) continue;
        for (kb::ConceptId c : all.filler.atoms) {
          const std::string& name = model.concept_name(c);
          if (!known(name) && !model.concepts[c].sensed_by)
            places.push_back({name, knowledge::PlaceConcept::Kind::near_door, door, corridor});
        }
      }
    }
  }
  impl_->place_ids.clear();
  for (const auto& p : places) impl_->place_ids.insert(impl_->concept_named(p.name));
  return places;
}

Replan OnBoardPlanner::plan(const std::string& goal, const std::vector<std::string>& places,
                            const std::vector<knowledge::Literal>& observed, const std::vector<Exclusion>& excluded) {
  std::vector<std::string> names = places;
  for (const knowledge::Literal& literal : observed) names.push_back(literal.name());
  const std::string from = names.empty() ? "⊤" : fmt::format("{}", fmt::join(names, " ⊓ "));
  auto init = impl_->compilation.resolve_expression("<the robot's knowledge>", names.empty() ? "⊤" : from);
  auto goals = impl_->compilation.resolve_goal("<goal>", goal);
  if (!init || !goals) throw std::invalid_argument(fmt::format("cannot plan for {} from {}", goal, from));
  planner::Observations observations;
  for (const knowledge::Literal& literal : observed) {
    if (auto p = impl_->worlds->proposition_of(impl_->concept_named(literal.proposition)))
      observations.emplace_back(*p, literal.value);
  }
  std::sort(observations.begin(), observations.end());
  return impl_->search(*goals, *init, from, observations, excluded);
}

Replan OnBoardPlanner::plan_task(const Task& task) {
  auto init = impl_->compilation.resolve_expression("<init>", task.init);
  auto goals = impl_->compilation.resolve_goal("<goal>", task.goal);
  if (!init || !goals) throw std::invalid_argument(fmt::format("cannot plan {}", task.activity));
  return impl_->search(*goals, *init, task.init, {}, {});
}

std::vector<std::string> OnBoardPlanner::places_known(std::uint32_t state) const {
  std::vector<std::string> names;
  if (!impl_->last_foe || state >= impl_->last_foe->size()) return names;
  const reasoner::Reasoner& reasoner = impl_->compilation.reasoner();
  const auto& description = reasoner.store().get(impl_->last_foe->state(state).knowledge.description);
  for (kb::ConceptId c : description.atoms)
    if (impl_->place_ids.contains(c)) names.push_back(impl_->model().concept_name(c));
  return names;
}

std::vector<knowledge::Literal> OnBoardPlanner::precondition_literals(const std::string& action_name) const {
  const kb::Model& model = impl_->model();
  std::vector<knowledge::Literal> literals;
  const auto it = model.action_by_name.find(action_name);
  if (it == model.action_by_name.end()) return literals;
  const kb::Action& action = model.actions[it->second];
  for (const kb::Rule& rule : model.rules) {
    if (std::find(rule.rhs.kappas.begin(), rule.rhs.kappas.end(), action.role) == rule.rhs.kappas.end()) continue;
    for (kb::ConceptId c : rule.lhs.atoms) {
      if (!model.concepts[c].sensed_by) continue;
      const kb::Action& sensing = model.actions[*model.concepts[c].sensed_by];
      literals.push_back({model.concept_name(sensing.proposition), model.concept_name(sensing.negation), c == sensing.proposition});
    }
  }
  return literals;
}

knowledge::Literal OnBoardPlanner::sensed_literal(const std::string& proposition, bool value) const {
  const kb::Model& model = impl_->model();
  const kb::ConceptId c = impl_->concept_named(proposition);
  if (!model.concepts[c].sensed_by) throw std::invalid_argument(fmt::format("`{}` is sensed by no action", proposition));
  const kb::Action& sensing = model.actions[*model.concepts[c].sensed_by];
  return {model.concept_name(sensing.proposition), model.concept_name(sensing.negation), value};
}

}  // namespace tino::replan
