#include "driver/planning.hpp"

#include <fmt/format.h>

#include <chrono>
#include <deque>
#include <map>

#include "explain/replay.hpp"
#include "explain/report.hpp"
#include "plan/probability.hpp"
#include "planner/conditional_plan.hpp"
#include "planner/planner.hpp"

namespace tino::driver {

PlanningStage::PlanningStage(pipeline::Session& session, pipeline::Extension& extension, std::string kb_name,
                             std::string kb_path)
    : session_(session), extension_(extension), kb_name_(std::move(kb_name)), kb_path_(std::move(kb_path)) {}

std::vector<PlannedGoal> PlanningStage::run(std::vector<GoalRequest> requests, const std::optional<kb::Expr>& default_init,
                                            PlanPolicy policy) {
  pipeline::PhaseTimer timer(session_, "plan");
  std::vector<PlannedGoal> planned;
  worlds_ = std::make_unique<planner::WorldModel>(extension_.reasoner());
  if (worlds_->error()) {
    session_.diagnostics().error(*worlds_->error());
    return planned;
  }
  std::map<std::string, int> seen_names;
  for (GoalRequest& request : requests) {
    const std::optional<kb::Expr>& init = request.from ? request.from : default_init;
    if (!init) {
      session_.diagnostics().error(
          fmt::format("goal `{}` has no initial state: the KB has no `init`; give one with --init or --task FROM:GOAL",
                      request.goal_text));
      continue;
    }
    if (request.name.empty()) request.name = derive_name(request, *init);
    // Activities are named after their goals: repeated names get a suffix.
    if (int count = ++seen_names[request.name]; count > 1) request.name += fmt::format("_{}", count);
    if (auto result = plan_one(request, *init, policy)) planned.push_back(std::move(*result));
  }
  return planned;
}

// The thesis names an activity after what the goal adds to the initial
// state: COND_PLAN_FOR_LightRoom10Off for Corridor1 ⊓ LightRoom10Off from
// Corridor1. A disjunctive goal keeps its structure:
// Know_Lab_or_Store_and_OpenDoor5 for Lab ⊔ (Store ⊓ OpenDoor5).
std::string PlanningStage::derive_name(const GoalRequest& request, const kb::Expr& init) {
  reasoner::Reasoner& reasoner = extension_.reasoner();
  const reasoner::NormalForm& initial = reasoner.store().get(reasoner.normalize(init));
  const kb::Model& model = extension_.model();
  auto name_of = [&](const kb::Expr& alternative, std::string_view separator) {
    std::vector<std::string> added, all;
    for (kb::ConceptId c : alternative.atoms) {
      all.push_back(model.concept_name(c));
      if (!initial.contains(c)) added.push_back(model.concept_name(c));
    }
    if (all.empty()) all.push_back("Goal");
    return fmt::format("{}", fmt::join(added.empty() ? all : added, separator));
  };
  if (request.goal.size() == 1) return name_of(request.goal.front(), "_");
  std::vector<std::string> alternatives;
  for (const kb::Expr& alternative : request.goal) alternatives.push_back(name_of(alternative, "_and_"));
  return fmt::format("Know_{}", fmt::join(alternatives, "_or_"));
}

std::optional<PlannedGoal> PlanningStage::plan_one(const GoalRequest& request, const kb::Expr& init, PlanPolicy policy) {
  auto start = std::chrono::steady_clock::now();
  reasoner::Reasoner& reasoner = extension_.reasoner();
  DiagnosticEngine& diagnostics = session_.diagnostics();
  planner::PlanRequest plan_request;
  plan_request.kb_name = kb_name_;
  plan_request.kb_path = kb_path_;
  plan_request.goal_name = request.name;
  plan_request.goal_text = request.goal_text;
  plan_request.init_text = request.from ? request.from_text : kb::to_string(extension_.model(), init);
  for (const kb::Expr& alternative : request.goal) plan_request.goals.push_back(reasoner.normalize(alternative));
  plan_request.init = reasoner.store().get(reasoner.normalize(init));

  // Goals from the same initial state share the run's FOE: it does not
  // depend on the goal, and each search builds only what it reaches.
  foe::Foe& foe = extension_.from(session_, init);
  planner::Planner search(foe, plan_request.goals, *worlds_);
  planner::Value value;
  std::optional<planner::PlanTree> tree = foe.problem() ? std::nullopt : search.plan(0, value);
  if (!tree) {
    // The FOE stopped: a clash or the state limit.
    if (foe.problem()) pipeline::report_foe_problem(foe, init, session_.sources(), diagnostics);
    return std::nullopt;
  }
  if (value.success <= 0) {
    explain_no_plan(request, init, foe, plan_request.goals);
    return std::nullopt;
  }

  PlannedGoal planned;
  planned.plan = planner::to_conditional_plan(*tree, plan_request, foe);
  planned.goals = plan_request.goals;
  planned.init = plan_request.init;
  if (auto problem = planner::validate(planned.plan, plan_request, reasoner, *worlds_)) {
    diagnostics.error(fmt::format("internal: the plan for `{}` fails validation: {}", request.goal_text, *problem))
        .with_category(ErrorCategory::internal);
    return std::nullopt;
  }
  // The search's own figures and the validation's must agree.
  if (std::abs(planned.plan.success_probability - value.success) > 1e-6 ||
      std::abs(planned.plan.expected_cost - value.expected_cost) > 1e-6) {
    Diagnostic& d = diagnostics.error(fmt::format("internal: for `{}` the search promised success {} and cost {}, validation found {} and {}",
                                  request.goal_text, value.success, value.expected_cost,
                                  planned.plan.success_probability, planned.plan.expected_cost));
    d.category = ErrorCategory::internal;
    for (const plan::WorldOutcome& row : planned.plan.worlds) {
      d.note(fmt::format("{}: {} at cost {}", planner::describe_world(row.world), row.success ? "success" : "FAIL", row.cost));
    }
    d.note("plan: " + plan_outline(planned.plan.root));
    return std::nullopt;
  }
  planned.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const planner::PlannerStats stats = search.stats();
  planned.beliefs = stats.beliefs;
  planned.foe_states = stats.foe_states;
  planned.sensed_propositions = stats.sensed_propositions;
  planned.irrelevant_propositions = stats.irrelevant_propositions;

  if (!planned.plan.strong) {
    std::string probability = plan::probability_text(planned.plan.success_probability);
    if (policy == PlanPolicy::strong) {
      Diagnostic& d = diagnostics.error(fmt::format("no strong plan for `{}`: the best plan succeeds with probability {}",
                                                    request.goal_text, probability));
      d.category = ErrorCategory::no_plan;
      for (const plan::World& world : planner::failure_conditions(planned.plan)) {
        d.note(fmt::format("it fails when {}", planner::describe_world(world)));
      }
      d.help("drop --strong to accept the weak plan");
      return std::nullopt;
    }
    if (policy == PlanPolicy::best) {
      Diagnostic& d = diagnostics.warning(fmt::format("the plan for `{}` is weak: it succeeds with probability {}",
                                                      request.goal_text, probability));
      for (const plan::World& world : planner::failure_conditions(planned.plan)) {
        d.note(fmt::format("it fails when {}", planner::describe_world(world)));
      }
    }
  }
  return planned;
}

// Says which part of the goal is never known, and where the parts that are
// known can be reached (the whole FOE from this initial state is built).
void PlanningStage::explain_no_plan(const GoalRequest& request, const kb::Expr& init, foe::Foe& foe,
                                    const std::vector<reasoner::NfId>& goals) {
  DiagnosticEngine& diagnostics = session_.diagnostics();
  const kb::Model& model = extension_.model();
  Diagnostic& d = diagnostics.error(fmt::format("no plan reaches `{}`", request.goal_text), request.goal.front().loc);
  d.category = ErrorCategory::no_plan;
  if (!foe.build_all()) {
    d.note("the FOE from this initial state could not be built completely");
    return;
  }
  reasoner::Reasoner& reasoner = foe.reasoner();
  std::vector<kb::ConceptId> wanted;
  for (reasoner::NfId goal : goals) {
    const auto& atoms = reasoner.store().get(goal).atoms;
    wanted.insert(wanted.end(), atoms.begin(), atoms.end());
  }
  for (kb::ConceptId c : wanted) {
    std::vector<std::string> knowing;
    for (foe::StateId id = 0; id < foe.size(); ++id) {
      if (reasoner.store().get(foe.state(id).knowledge.description).contains(c)) knowing.push_back(foe::Foe::state_name(id));
    }
    if (knowing.empty()) {
      d.note(fmt::format("`{}` is known in no state reachable from the initial state", model.concept_name(c)));
    } else {
      if (knowing.size() > 5) knowing.resize(5), knowing.push_back("...");
      d.note(fmt::format("`{}` is known in {}", model.concept_name(c), fmt::join(knowing, ", ")));
    }
  }
  d.note(fmt::format("no reachable state knows all of the goal ({} states explored)", foe.size()));
  explain_closest_state(d, request, init, foe);
}

// The reachable state nearest to the goal: the most of one alternative's
// concepts known, then the fewest actions from init; and, for each concept
// it lacks, what could conclude it and what the state lacks for that.
void PlanningStage::explain_closest_state(Diagnostic& d, const GoalRequest& request, const kb::Expr& init, foe::Foe& foe) {
  const kb::Model& model = extension_.model();
  reasoner::Reasoner& reasoner = foe.reasoner();
  // Breadth first: the fewest actions from init, and the path there.
  std::vector<std::optional<std::pair<foe::StateId, kb::RoleId>>> reached_from(foe.size());
  std::vector<foe::StateId> order{0};
  std::vector<bool> seen(foe.size(), false);
  seen[0] = true;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const foe::Edge& edge : foe.state(order[i]).edges) {
      if (seen[edge.target]) continue;
      seen[edge.target] = true;
      reached_from[edge.target] = std::pair{order[i], edge.role};
      order.push_back(edge.target);
    }
  }
  std::size_t best_known = 0;
  foe::StateId best_state = 0;
  const kb::Expr* best_alternative = &request.goal.front();
  for (foe::StateId id : order) {  // nearest first, so that ties keep the nearest
    const reasoner::NormalForm& known = reasoner.store().get(foe.state(id).knowledge.description);
    for (const kb::Expr& alternative : request.goal) {
      auto count = static_cast<std::size_t>(std::count_if(alternative.atoms.begin(), alternative.atoms.end(),
                                                          [&](kb::ConceptId c) { return known.contains(c); }));
      if (count > best_known) best_known = count, best_state = id, best_alternative = &alternative;
    }
  }
  std::vector<kb::RoleId> path;
  for (foe::StateId at = best_state; reached_from[at]; at = reached_from[at]->first) path.push_back(reached_from[at]->second);
  std::reverse(path.begin(), path.end());
  explain::Replay replay(reasoner, init);
  if (replay.follow(path) != path.size()) return;  // cannot happen: the path is made of FOE edges
  std::vector<std::string> names;
  for (const explain::TracedState& state : replay.states()) {
    auto id = foe.find(state.knowledge.description);
    names.push_back(id ? foe::Foe::state_name(*id) : std::string("?"));
  }
  std::vector<std::string> roles, known, missing;
  for (kb::RoleId role : path) roles.push_back(model.role_name(role));
  const explain::TracedState& closest = replay.last();
  for (kb::ConceptId c : best_alternative->atoms) {
    (closest.knows(reasoner, c) ? known : missing).push_back(fmt::format("`{}`", model.concept_name(c)));
  }
  if (best_known == 0) {
    d.note("no reachable state knows any concept of the goal");
  } else {
    d.note(fmt::format("the closest state is {} ({}): it knows {} but not {}", names.back(),
                       path.empty() ? std::string("the initial state") : fmt::format("from init by {}", fmt::join(roles, ", ")),
                       fmt::join(known, ", "), fmt::join(missing, ", ")));
  }
  const explain::Renderer renderer(model, session_.sources(), names, init.loc);
  for (kb::ConceptId c : best_alternative->atoms) {
    if (!closest.knows(reasoner, c)) explain::explain_absence(d, replay, renderer, replay.states().size() - 1, c, 3);
  }
}

std::string plan_outline(const plan::Step& step) {
  switch (step.kind) {
    case plan::Step::Kind::success: return "SUCCESS";
    case plan::Step::Kind::fail: return "FAIL";
    case plan::Step::Kind::action: return step.action + "; " + plan_outline(step.next.front());
    case plan::Step::Kind::sense:
      return fmt::format("{}? ({}) : ({})", step.action, plan_outline(step.next[0]), plan_outline(step.next[1]));
  }
  return "";
}

std::string plan_summary(const PlannedGoal& planned) {
  const plan::ConditionalPlan& plan = planned.plan;
  std::string out = fmt::format("kind: {}\nsuccess probability: {}\n", plan.strong ? "strong" : "weak",
                                plan::probability_text(plan.success_probability));
  for (const plan::World& world : planner::failure_conditions(plan)) {
    out += fmt::format("fails when: {}\n", planner::describe_world(world));
  }
  out += fmt::format("expected cost: {:.4g}\nworst-case cost: {:.4g}\ntime: {:.3f} ms ({} beliefs, {} FOE states built",
                     plan.expected_cost, plan.worst_case_cost, planned.seconds * 1e3, planned.beliefs,
                     planned.foe_states);
  if (planned.irrelevant_propositions > 0) {
    out += fmt::format(", {} of {} sensed propositions irrelevant to the goal", planned.irrelevant_propositions,
                       planned.sensed_propositions);
  }
  out += ")\n";
  return out;
}

}  // namespace tino::driver
