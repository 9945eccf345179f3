// The behavior vocabulary: the standard one's manifest is the committed
// standard.vocabulary.json (what tinoc embeds), the office KB's bindings
// resolve against the map, and every other request is refused with its reason.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <numbers>

#include <nlohmann/json.hpp>

#include "behaviors/register_behaviors.hpp"
#include "behaviors/standard_vocabulary.hpp"
#include "geometry/geometry.hpp"
#include "robot/pioneer_adapter.hpp"

using namespace tino;
using namespace tino::behaviors;

namespace {

const map::Map& office() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

activity::BehaviorRequest request(std::string name, std::vector<std::string> artifacts) {
  activity::BehaviorRequest r;
  r.behavior = {std::move(name), std::move(artifacts)};
  return r;
}

std::string refusal(const Vocabulary& vocabulary, const activity::BehaviorRequest& r) {
  try {
    vocabulary.check(r, office());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

struct Robot {
  Lps lps{office(), robot::body_of(*pioneer::find_robot_params("pion1m")), geometry::Pose{15000, 8000, std::numbers::pi}};
  FuzzyBlender blender;
  GripperChannel gripper;
};

// A user's behavior, registered the way a user's library does.
class Wait final : public executor::RunningBehavior {
 public:
  executor::Tick step() override {
    executor::Tick tick;
    tick.progress = executor::Progress::succeeded;
    return tick;
  }
};

}  // namespace

TINO_REGISTER_BEHAVIORS(test_lab, vocabulary) {
  vocabulary.add({"Wait", {{"where", {ArtifactKind::place}}}, false, "stand still"},
                 [](const BehaviorContext&, const std::vector<Argument>&) { return std::make_unique<Wait>(); });
  vocabulary.add({"Say", {{"word", {ArtifactKind::none}}}, false, "say a word"},
                 [](const BehaviorContext&, const std::vector<Argument>&) { return std::make_unique<Wait>(); });
}

TEST_CASE("vocabulary: the standard vocabulary's manifest is the committed standard.vocabulary.json") {
  std::ifstream in(TINO_SOURCE_DIR "/runtime/behaviors/standard.vocabulary.json");
  REQUIRE(in);
  const auto committed = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  const auto written = nlohmann::json::parse(standard_vocabulary().manifest());
  CHECK(written == committed);
  CHECK(written["tino_vocabulary"] == 1);
  CHECK(written["name"] == "standard");
}

TEST_CASE("vocabulary: the office KB's bindings resolve against the map and make running behaviors") {
  const Vocabulary& vocabulary = standard_vocabulary();
  Robot robot;
  const BehaviorTuning tuning;
  const BehaviorContext context{robot.lps, robot.blender, robot.gripper, tuning};
  CHECK(vocabulary.make(request("FollowCorridor", {"Corridor1", "Door4"}), context));
  CHECK(vocabulary.make(request("FollowCorridor", {"Corridor1", "Corridor5"}), context));
  CHECK(vocabulary.make(request("EnterDoor", {"Door8"}), context));
  CHECK(vocabulary.make(request("ExitDoor", {"Door6"}), context));
  auto light = request("DetectLight", {"Room12"});
  light.proposition = "LightRoom12On";
  CHECK(vocabulary.make(light, context));
  CHECK(vocabulary.make(request("PickUp", {}), context));
  CHECK(vocabulary.make(request("PutDown", {}), context));
  auto light_at_door = request("DetectLight", {"Door4"});
  light_at_door.proposition = "LightRoom12On";
  CHECK_THROWS_AS(vocabulary.make(light_at_door, context), std::invalid_argument);
  CHECK(vocabulary.make(request("GoTo", {"Room13"}), context));
  CHECK(vocabulary.make(request("GoTo", {"Corridor7"}), context));
  CHECK(vocabulary.make(request("GoTo", {"Door2"}), context));
  CHECK(vocabulary.make(request("AvoidObstacles", {}), context));
  auto sensing = request("SenseDoor", {"Door4"});
  sensing.proposition = "OpenDoor4";
  CHECK(vocabulary.make(sensing, context));

  const auto arguments = vocabulary.check(request("FollowCorridor", {"Corridor1", "Door4"}), office());
  REQUIRE(arguments.size() == 2);
  CHECK(arguments[0].kind == ArtifactKind::corridor);
  CHECK(arguments[1].kind == ArtifactKind::door);
  CHECK(vocabulary.check(request("GoTo", {"Room13"}), office())[0].kind == ArtifactKind::place);
}

TEST_CASE("vocabulary: unknown names, wrong arity, missing artifacts and wrong kinds are refused with the reason") {
  const Vocabulary& vocabulary = standard_vocabulary();
  CHECK(refusal(vocabulary, request("Fly", {})) ==
        "no behavior named `Fly` in the vocabulary (known: AvoidObstacles, DetectLight, EnterDoor, ExitDoor, "
        "FollowCorridor, GoTo, PickUp, PutDown, SenseDoor, SenseDoorStereo, SenseOpenDoor)");
  CHECK(refusal(vocabulary, request("EnterDoor", {})) == "EnterDoor(door: a door) takes 1 artifact, not EnterDoor()");
  CHECK(refusal(vocabulary, request("AvoidObstacles", {"Door4"})) ==
        "AvoidObstacles() takes 0 artifacts, not AvoidObstacles(Door4)");
  CHECK(refusal(vocabulary, request("FollowCorridor", {"Corridor1", "Room12"})) ==
        "FollowCorridor(Corridor1, Room12): `Room12` is a room in the map, but `to` takes a door or a corridor");
  CHECK(refusal(vocabulary, request("FollowCorridor", {"Corridor1", "Corridor1x"})) ==
        "FollowCorridor(Corridor1, Corridor1x): the map has no door or corridor named `Corridor1x`");
  CHECK(refusal(vocabulary, request("FollowCorridor", {"Door4", "Door4"})) ==
        "FollowCorridor(Door4, Door4): `Door4` is a door in the map, but `corridor` takes a corridor");
  CHECK(refusal(vocabulary, request("EnterDoor", {"Door99"})) == "EnterDoor(Door99): the map has no door named `Door99`");
  CHECK(refusal(vocabulary, request("GoTo", {"Nowhere"})) ==
        "GoTo(Nowhere): the map has no room or corridor or door named `Nowhere`");
  auto not_sensing = request("EnterDoor", {"Door4"});
  not_sensing.proposition = "OpenDoor4";
  CHECK(refusal(vocabulary, not_sensing) == "EnterDoor(Door4) senses nothing (asked for `OpenDoor4`)");

  // What only the behavior can tell: Door8 is not on Corridor1.
  Robot robot;
  const BehaviorTuning tuning;
  CHECK_THROWS_AS(vocabulary.make(request("FollowCorridor", {"Corridor1", "Door8"}), {robot.lps, robot.blender, robot.gripper, tuning}),
                  std::invalid_argument);
}

TEST_CASE("vocabulary: a user's library adds behaviors, a name registered twice or a bad declaration is refused") {
  Vocabulary lab("test_lab");
  tino_register_behaviors_test_lab(lab);
  CHECK(lab.names() == std::vector<std::string>{"Say", "Wait"});
  CHECK(refusal(lab, request("Say", {"Hello"})) == "accepted");  // a plain word, not looked up in the map
  CHECK(refusal(lab, request("Wait", {"Door4"})) == "Wait(Door4): `Door4` is a door in the map, but `where` takes a place");

  Vocabulary robot("robot");
  robot.merge(standard_vocabulary());
  robot.merge(lab);
  CHECK(robot.find("Wait"));
  CHECK(robot.find("FollowCorridor"));
  CHECK_THROWS_WITH_AS(robot.merge(lab), "behavior `Say` is registered twice (by the test_lab vocabulary and by the test_lab vocabulary)",
                       std::invalid_argument);
  auto factory = [](const BehaviorContext&, const std::vector<Argument>&) { return std::make_unique<Wait>(); };
  Vocabulary clash("clash");
  clash.add({"GoTo", {}, false, "another GoTo"}, factory);
  CHECK_THROWS_WITH_AS(clash.merge(standard_vocabulary()),
                       "behavior `GoTo` is registered twice (by the clash vocabulary and by the standard vocabulary)",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(clash.add({"Bad Name", {}, false, ""}, factory), "`Bad Name` is not a behavior name (letters, digits, _)",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(clash.add({"Empty", {{"x", {}}}, false, ""}, factory), "parameter `x` of `Empty` accepts no kind of artifact",
                       std::invalid_argument);
  CHECK_THROWS_AS(clash.add({"NoFactory", {}, false, ""}, {}), std::invalid_argument);

  const auto manifest = nlohmann::json::parse(lab.manifest());
  CHECK(manifest["name"] == "test_lab");
  REQUIRE(manifest["behaviors"].size() == 2);
  CHECK(manifest["behaviors"][1] == nlohmann::json::parse(
                                        R"({"name": "Wait", "parameters": [{"name": "where", "kinds": ["place"]}],
                                            "senses": false, "description": "stand still"})"));
  CHECK(artifact_kind_named("place") == ArtifactKind::place);
  CHECK_FALSE(artifact_kind_named("hall"));
}
