#include "behaviors/standard_vocabulary.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "behaviors/detect_light.hpp"
#include "behaviors/gripper.hpp"
#include "behaviors/sense_door_stereo.hpp"

namespace tino::behaviors {

namespace {

using Kind = ArtifactKind;
using Arguments = std::vector<Argument>;

std::unique_ptr<executor::RunningBehavior> follow_corridor(const BehaviorContext& c, const Arguments& a) {
  const map::Map& map = c.map();
  const map::Corridor& corridor = corridor_named(map, a[0].name);
  const map::Point target = a[1].kind == Kind::door ? door_approach(map, corridor, door_named(map, a[1].name))
                                                    : junction(corridor, corridor_named(map, a[1].name));
  return std::make_unique<FollowCorridor>(c.lps, c.blender, c.tuning, corridor, target, a[1].name);
}

std::unique_ptr<executor::RunningBehavior> pass_door(const BehaviorContext& c, const Arguments& a, bool entering) {
  const DoorPassage passage = door_passage(c.map(), door_named(c.map(), a[0].name), c.tuning.door_depth_mm);
  return std::make_unique<PassDoor>(c.lps, c.blender, c.tuning, passage, entering);
}

std::unique_ptr<executor::RunningBehavior> sense_door(const BehaviorContext& c, const Arguments& a) {
  const DoorPassage passage = door_passage(c.map(), door_named(c.map(), a[0].name), c.tuning.sense_standoff_mm);
  return std::make_unique<SenseDoor>(c.lps, c.blender, c.tuning, passage);
}

}  // namespace

void register_standard_behaviors(Vocabulary& vocabulary) {
  const Parameter door{"door", {Kind::door}};
  vocabulary.add({"AvoidObstacles", {}, false, "keep clear of what the sonars see, alongside another behavior"},
                 [](const BehaviorContext& c, const Arguments&) { return std::make_unique<AvoidObstacles>(c.blender); });
  vocabulary.add({"EnterDoor", {door}, false, "go through the door from its corridor side into its room"},
                 [](const BehaviorContext& c, const Arguments& a) { return pass_door(c, a, true); });
  vocabulary.add({"ExitDoor", {door}, false, "go through the door from its room into its corridor"},
                 [](const BehaviorContext& c, const Arguments& a) { return pass_door(c, a, false); });
  vocabulary.add({"FollowCorridor",
                  {{"corridor", {Kind::corridor}}, {"to", {Kind::door, Kind::corridor}}},
                  false,
                  "follow the corridor to the approach point of one of its doors or to its junction with another corridor"},
                 follow_corridor);
  vocabulary.add({"GoTo", {{"place", {Kind::place, Kind::door}}}, false, "go to the centre of a room or corridor, or to a door's gap"},
                 [](const BehaviorContext& c, const Arguments& a) {
                   return std::make_unique<GoTo>(c.lps, c.blender, c.tuning, place_point(c.map(), a[0].name), a[0].name);
                 });
  vocabulary.add({"DetectLight", {{"room", {Kind::room}}}, true, "in the room, tell whether its light is on (by the camera when the robot has one, else the photocell)"},
                 [](const BehaviorContext& c, const Arguments& a) {
                   return std::make_unique<DetectLight>(c.lps, c.blender, room_named(c.map(), a[0].name),
                                                        DetectLightTuning{}, c.stereo);
                 });
  vocabulary.add({"PickUp", {}, false, "pick up the package lying in the robot's room"},
                 [](const BehaviorContext& c, const Arguments&) { return std::make_unique<PickUp>(c.lps, c.gripper); });
  vocabulary.add({"PutDown", {}, false, "put the package the robot holds down in its room"},
                 [](const BehaviorContext& c, const Arguments&) { return std::make_unique<PutDown>(c.lps, c.gripper); });
  vocabulary.add({"SenseDoor", {door}, true,
                  "from the door's corridor or room: in front of the door, tell whether it is open (sonar)"},
                 sense_door);
  vocabulary.add({"SenseOpenDoor", {door}, true, "the same as SenseDoor, under the thesis's name"}, sense_door);
  vocabulary.add({"SenseDoorStereo", {door}, true, "tell whether the door is open from the stereo range line through its gap"},
                 [](const BehaviorContext& c, const Arguments& a) {
                   return std::make_unique<SenseDoorStereo>(c.lps, c.blender, c.stereo, door_named(c.map(), a[0].name));
                 });
}

const Vocabulary& standard_vocabulary() {
  static const Vocabulary standard = [] {
    Vocabulary vocabulary("standard");
    register_standard_behaviors(vocabulary);
    return vocabulary;
  }();
  return standard;
}

}  // namespace tino::behaviors
