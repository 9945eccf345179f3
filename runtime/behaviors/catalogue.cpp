#include "behaviors/catalogue.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "behaviors/detect_light.hpp"

namespace tino::behaviors {

namespace {

void expect_artifacts(const activity::Behavior& behavior, std::size_t count, std::string_view what) {
  if (behavior.artifacts.size() != count)
    throw std::invalid_argument(fmt::format("{} takes {} ({} artifact{}), not {}", behavior.name, what, count,
                                            count == 1 ? "" : "s", describe(behavior)));
}

}  // namespace

Catalogue::Catalogue(const Lps& lps, FuzzyBlender& blender, BehaviorTuning tuning)
    : lps_(lps), blender_(blender), tuning_(tuning) {}

std::vector<std::string> Catalogue::names() {
  return {"AvoidObstacles", "DetectLight", "EnterDoor", "ExitDoor", "FollowCorridor", "GoTo",
          "PickUp", "PutDown", "SenseDoor", "SenseOpenDoor"};
}

std::unique_ptr<executor::RunningBehavior> Catalogue::make(const activity::BehaviorRequest& request) {
  const auto& behavior = request.behavior;
  const auto& name = behavior.name;
  const auto& map = lps_.map();
  const bool sensing = name == "SenseDoor" || name == "SenseOpenDoor" || name == "DetectLight";
  if (request.proposition && !sensing)
    throw std::invalid_argument(fmt::format("{} senses nothing (asked for `{}`)", describe(behavior), *request.proposition));

  if (name == "FollowCorridor") {
    expect_artifacts(behavior, 2, "a corridor and a door or corridor");
    const auto& corridor = corridor_named(map, behavior.artifacts[0]);
    const auto& to = behavior.artifacts[1];
    map::Point target;
    if (const auto* door = map.find_door(to))
      target = door_approach(map, corridor, *door);
    else if (const auto* next = map.find_corridor(to))
      target = junction(corridor, *next);
    else
      throw std::invalid_argument(fmt::format("{}: the map has no door or corridor named `{}`", describe(behavior), to));
    return std::make_unique<FollowCorridor>(lps_, blender_, tuning_, corridor, target, to);
  }
  if (name == "EnterDoor" || name == "ExitDoor") {
    expect_artifacts(behavior, 1, "a door");
    const auto passage = door_passage(map, door_named(map, behavior.artifacts[0]), tuning_.door_depth_mm);
    return std::make_unique<PassDoor>(lps_, blender_, tuning_, passage, name == "EnterDoor");
  }
  if (name == "DetectLight") {
    expect_artifacts(behavior, 1, "a room");
    const auto* room = map.find_room(behavior.artifacts[0]);
    if (!room) throw std::invalid_argument(fmt::format("{}: the map has no room named `{}`", describe(behavior), behavior.artifacts[0]));
    return std::make_unique<DetectLight>(lps_, blender_, *room);
  }
  if (name == "PickUp" || name == "PutDown") {
    expect_artifacts(behavior, 0, "nothing");
    if (name == "PickUp") return std::make_unique<PickUp>(lps_, gripper_);
    return std::make_unique<PutDown>(lps_, gripper_);
  }
  if (sensing) {
    expect_artifacts(behavior, 1, "a door");
    return std::make_unique<SenseDoor>(lps_, blender_, tuning_, door_named(map, behavior.artifacts[0]));
  }
  if (name == "GoTo") {
    expect_artifacts(behavior, 1, "a place");
    return std::make_unique<GoTo>(lps_, blender_, tuning_, place_point(map, behavior.artifacts[0]), behavior.artifacts[0]);
  }
  if (name == "AvoidObstacles") {
    expect_artifacts(behavior, 0, "nothing");
    return std::make_unique<AvoidObstacles>(blender_);
  }
  throw std::invalid_argument(fmt::format("no behavior named `{}` in the runtime's catalogue (known: {})", name,
                                          fmt::join(names(), ", ")));
}

}  // namespace tino::behaviors
