#include "codegen/thesis_plans.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include <fmt/format.h>

namespace tino::testing {

namespace {

plan::Step action_step(std::string name, std::string behavior, std::vector<std::string> artifacts, plan::Step next) {
  plan::Step step;
  step.kind = plan::Step::Kind::action;
  step.action = std::move(name);
  step.binding = {std::move(behavior), std::move(artifacts)};
  step.cost = 1;
  step.next.push_back(std::move(next));
  return step;
}

plan::Step sense_step(std::string name, std::string behavior, std::vector<std::string> artifacts,
                      std::string proposition, std::string negation, plan::Step yes, plan::Step no) {
  plan::Step step;
  step.kind = plan::Step::Kind::sense;
  step.action = std::move(name);
  step.binding = {std::move(behavior), std::move(artifacts)};
  step.proposition = std::move(proposition);
  step.negation = std::move(negation);
  step.cost = 1;
  step.next.push_back(std::move(yes));
  step.next.push_back(std::move(no));
  return step;
}

plan::Step detect_light(int room, plan::Step if_on, plan::Step if_off) {
  return sense_step("DetectLight", "DetectLight", {}, fmt::format("LightRoom{}On", room),
                    fmt::format("LightRoom{}Off", room), std::move(if_on), std::move(if_off));
}

void number_states(plan::Step& step, std::uint32_t& next) {
  step.state = next++;
  for (auto& branch : step.next) number_states(branch, next);
}

void sensed_propositions(const plan::Step& step, std::set<std::string>& out) {
  if (step.kind == plan::Step::Kind::sense) out.insert(step.proposition);
  for (const auto& branch : step.next) sensed_propositions(branch, out);
}

// (success, cost) of the plan in one world.
std::pair<bool, double> evaluate(const plan::Step& root, const plan::World& world) {
  double cost = 0;
  const plan::Step* step = &root;
  for (;;) {
    switch (step->kind) {
      case plan::Step::Kind::success: return {true, cost};
      case plan::Step::Kind::fail: return {false, cost};
      case plan::Step::Kind::action:
        cost += step->cost;
        step = &step->next[0];
        break;
      case plan::Step::Kind::sense:
        cost += step->cost;
        step = &step->next[world.at(step->proposition) ? 0 : 1];
        break;
    }
  }
}

}  // namespace

plan::Step follow(int from_corridor, char to_kind, int to, plan::Step next) {
  const std::string target = to_kind == 'D' ? fmt::format("Door{}", to) : fmt::format("Corridor{}", to);
  return action_step(fmt::format("FollowC{}To{}{}", from_corridor, to_kind, to), "FollowCorridor",
                     {fmt::format("Corridor{}", from_corridor), target}, std::move(next));
}
plan::Step enter(int door, plan::Step next) {
  return action_step(fmt::format("EnterD{}", door), "EnterDoor", {fmt::format("Door{}", door)}, std::move(next));
}
plan::Step exit_door(int door, plan::Step next) {
  return action_step(fmt::format("ExitD{}", door), "ExitDoor", {fmt::format("Door{}", door)}, std::move(next));
}
plan::Step sense_door(int door, plan::Step if_open, plan::Step if_closed) {
  return sense_step(fmt::format("SenseOpenDoor{}", door), "SenseOpenDoor", {fmt::format("Door{}", door)},
                    fmt::format("OpenDoor{}", door), fmt::format("ClosedDoor{}", door), std::move(if_open),
                    std::move(if_closed));
}
plan::Step unbound(std::string action, plan::Step next) { return action_step(std::move(action), "", {}, std::move(next)); }
plan::Step success() {
  plan::Step step;
  step.kind = plan::Step::Kind::success;
  return step;
}
plan::Step failure() {
  plan::Step step;
  step.kind = plan::Step::Kind::fail;
  return step;
}

plan::ConditionalPlan finish_plan(std::string kb, std::string goal, std::string init, plan::Step root) {
  plan::ConditionalPlan plan;
  plan.kb_name = kb;
  plan.kb_path = fmt::format("kb/{}.kb", kb);
  plan.goal_name = goal;
  plan.goal_text = goal;
  plan.init_text = std::move(init);
  std::uint32_t next_state = 0;
  number_states(root, next_state);
  plan.root = std::move(root);

  std::set<std::string> sensed;
  sensed_propositions(plan.root, sensed);
  const std::vector<std::string> propositions(sensed.begin(), sensed.end());
  const double probability = 1.0 / static_cast<double>(1u << propositions.size());
  for (unsigned mask = 0; mask < (1u << propositions.size()); ++mask) {
    plan::WorldOutcome row;
    for (std::size_t i = 0; i < propositions.size(); ++i) row.world[propositions[i]] = ((mask >> i) & 1u) != 0;
    std::tie(row.success, row.cost) = evaluate(plan.root, row.world);
    row.probability = probability;
    plan.success_probability += row.success ? probability : 0;
    plan.expected_cost += probability * row.cost;
    plan.worst_case_cost = std::max(plan.worst_case_cost, row.cost);
    plan.worlds.push_back(std::move(row));
  }
  plan.strong = plan.success_probability == 1.0;
  return plan;
}

plan::ConditionalPlan room12_from_corridor1() {
  return finish_plan("office", "Room12", "Corridor1",
                     follow(1, 'D', 4,
                            sense_door(4, enter(4, success()),
                                       follow(1, 'C', 5,
                                              follow(5, 'C', 7,
                                                     follow(7, 'D', 8,
                                                            sense_door(8, enter(8, success()), failure())))))));
}

plan::ConditionalPlan room13_from_room12() {
  auto via_door6 = [] { return sense_door(6, enter(6, success()), failure()); };
  return finish_plan(
      "office", "Room13", "Room12",
      sense_door(4, exit_door(4, follow(1, 'C', 5, follow(5, 'D', 6, via_door6()))),
                 sense_door(8, exit_door(8, follow(7, 'C', 5, follow(5, 'D', 6, via_door6()))), failure())));
}

plan::ConditionalPlan light_room10_off() {
  return finish_plan("office", "LightRoom10Off", "Corridor1",
                     follow(1, 'D', 2,
                            sense_door(2, enter(2, detect_light(10, failure(), exit_door(2, success()))), failure())));
}

plan::ConditionalPlan pkg_room12() {
  auto deliver = [](int door) { return enter(door, unbound("PutDown", success())); };
  return finish_plan(
      "office", "PkgRoom12", "Corridor1 ⊓ PkgRoom10",
      follow(1, 'D', 2,
             sense_door(2,
                        enter(2, unbound("PickUp",
                                         exit_door(2, follow(1, 'D', 4,
                                                             sense_door(4, deliver(4),
                                                                        follow(1, 'C', 5,
                                                                               follow(5, 'C', 7,
                                                                                      follow(7, 'D', 8,
                                                                                             sense_door(8, deliver(8),
                                                                                                        failure()))))))))),
                        failure())));
}

std::vector<plan::ConditionalPlan> surveillance_plans() {
  std::vector<plan::ConditionalPlan> plans;
  auto at_door = [](int door) { return sense_door(door, enter(door, success()), failure()); };
  plans.push_back(finish_plan("surveillance", "Room11", "Room10",
                              sense_door(2, exit_door(2, follow(1, 'D', 3, at_door(3))), failure())));
  plans.push_back(finish_plan(
      "surveillance", "Room12", "Room11",
      sense_door(3,
                 exit_door(3, follow(1, 'D', 4,
                                     sense_door(4, enter(4, success()),
                                                follow(1, 'C', 5, follow(5, 'C', 7, follow(7, 'D', 8, at_door(8))))))),
                 failure())));
  auto room13 = room13_from_room12();
  room13.kb_name = "surveillance";
  room13.kb_path = "kb/surveillance.kb";
  plans.push_back(std::move(room13));
  plans.push_back(finish_plan("surveillance", "Room10", "Room13",
                              sense_door(6, exit_door(6, follow(5, 'C', 1, follow(1, 'D', 2, at_door(2)))), failure())));
  // Lights: from Corridor1 into the room, look, and back out to the corridor.
  auto check_light = [](int room, int door) {
    return sense_door(door, enter(door, detect_light(room, failure(), exit_door(door, success()))), failure());
  };
  plans.push_back(finish_plan("surveillance", "LightRoom10Off", "Corridor1", follow(1, 'D', 2, check_light(10, 2))));
  plans.push_back(finish_plan("surveillance", "LightRoom11Off", "Corridor1", follow(1, 'D', 3, check_light(11, 3))));
  plans.push_back(finish_plan("surveillance", "LightRoom12Off", "Corridor1", follow(1, 'D', 4, check_light(12, 4))));
  plans.push_back(finish_plan(
      "surveillance", "LightRoom13Off", "Corridor1",
      follow(1, 'C', 5,
             follow(5, 'D', 6,
                    sense_door(6,
                               enter(6, detect_light(13, failure(), exit_door(6, follow(5, 'C', 1, success())))),
                               failure())))));
  return plans;
}

const char* const seed_room12_listing = R"(act COND_PLAN_FOR_Room12()
{
  start FOLLOWC1D4;
  start SENSEPEND4;
  if (SENSEPEND4_T) {
    start ENTERD4;
  }
  else {
    start FOLLOWC1C5;
    start FOLLOWC5C7;
    start FOLLOWC7D8;
    start SENSEPEND8;
    if (SENSEPEND8_T) {
      start ENTERD8;
    }
    else {
      start FAIL;
    }
  }
}
)";

const char* const seed_room13_listing = R"(
act COND_PLAN_FOR_Room13()
{
  start SENSEPEND4;
  if (SENSEPEND4_T) {
    start EXITD4;
    start FOLLOWC1C5;
    start FOLLOWC5D6;
    start SENSEPEND6;
    if (SENSEPEND6_T) {
      start ENTERD6;
    }
    else {
      start FAIL;
    }
  }
  else {
    start SENSEPEND8;
    if (SENSEPEND8_T) {
      start EXITD8;
      start FOLLOWC7C5;
      start FOLLOWC5D6;
      start SENSEPEND6;
      if (SENSEPEND6_T) {
        start ENTERD6;
      }
      else {
        start FAIL;
      }
    }
    else {
      start FAIL;
    }
  }
}

)";

const char* const seed_light_room10_off_listing = R"(
act COND_PLAN_FOR_LightRoom100ff()
{
  start FOLLOWC1D2;
  start SENSEOPEN2;
  if (SENSEOPEN2_T) {
    start ENTERD2;
    start DETECTLIGHT;
    if (DETECTLIGHT_T) {
      start FAIL;
    }
    else {
      start EXITD2;
    }
  }
  else {
    start FAIL;
  }
}

)";

const char* const seed_pkg_room12_listing = R"(
act COND_PLAN_FOR_PkgRoom12()
{
  start FOLLOWC1D2;
  start SENSEOPEND2;
  if (SENSEOPEND2_T) {
    start ENTERD2;
    start PICKUP;
    start EXITD2;
    start FOLLOWC1D4;
    start SENSEOPEND4;
    if (SENSEOPEND4_T) {
      start ENTERD4;
      start PUTDOWN;
    }
    else {
      start FOLLOWC1C5;
      start FOLLOWC5C7;
      start FOLLOWC7D8;
      start SENSEOPEND8;
      if (SENSEOPEND8_T) {
        start ENTERD8;
        start PUTDOWN;
      }
      else {
        start FAIL;
      }
    }
  }
  else {
    start FAIL;
  }
}

)";

}  // namespace tino::testing
