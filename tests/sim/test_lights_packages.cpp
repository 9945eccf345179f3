// Lights and packages in the simulated office: declared in the map, set and
// changed by the scenario, seen by the photocell on the analog input, moved
// by the gripper, and carried in the SIP's tail as ARIA's ArGripper reads it.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "pioneer/gripper.hpp"
#include "sim/recorder.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "support/office_map.hpp"

using namespace tino;
using namespace tino::sim;
using pioneer::GripperCommand;

namespace {

using tino::geometry::deg_to_rad;

using test::office_map;

Simulation at(geometry::Pose pose, Scenario scenario = {}) {
  SimulationOptions o;
  o.start = pose;
  return Simulation(World(office_map()), *pioneer::find_robot_params("pion1m"), std::move(scenario), o);
}

void run(Simulation& s, double seconds) {
  for (int i = 0; i < std::lround(seconds / geometry::kCycleS); ++i) s.advance_cycle();
}

void grip(Simulation& s, GripperCommand c) {
  s.command({static_cast<std::uint8_t>(pioneer::Command::gripper), static_cast<int>(c), {}});
}

pioneer::GripperSwitches switches(Simulation& s) { return pioneer::decode_gripper_switches(*s.sip().tail.analog_port); }

}  // namespace

TEST_CASE("kb/office.map declares a light in every room and a package in Room10") {
  const auto& m = office_map();
  CHECK(m.lights.size() == 4);
  for (const auto* room : {"Room10", "Room11", "Room12", "Room13"}) {
    CAPTURE(room);
    const auto* light = m.light_of(room);
    REQUIRE(light);
    CHECK_FALSE(light->on);
    CHECK(m.find_room(room)->contains(light->where));
  }
  REQUIRE(m.find_package("Package1"));
  CHECK(m.place_at(m.find_package("Package1")->where) == "Room10");
}

TEST_CASE("light and package map errors name the line") {
  const std::string rooms = "2D-Map\nCairn: TinoRoom 0 0 0 \"\" ICON \"R\" 0 0 1000 1000\n";
  const auto error_of = [](const std::string& text) {
    try {
      map::parse_map(text, "bad.map");
    } catch (const map::MapError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of(rooms + "Cairn: TinoLight 500 500 0 \"\" ICON \"L\"\n") ==
        "bad.map:3: TinoLight \"L\" needs \"room=<room>\" in its description");
  CHECK(error_of(rooms + "Cairn: TinoLight 500 500 0 \"room=Q\" ICON \"L\"\n") ==
        "bad.map:3: light \"L\" is in `Q`, which is no TinoRoom of this map");
  CHECK(error_of(rooms + "Cairn: TinoLight 5000 500 0 \"room=R\" ICON \"L\"\n").find("outside its room") != std::string::npos);
  CHECK(error_of(rooms + "Cairn: TinoLight 500 500 0 \"room=R state=dim\" ICON \"L\"\n").find("not `dim`") !=
        std::string::npos);
  CHECK(error_of(rooms + "Cairn: TinoLight 500 500 0 \"room=R\" ICON \"L\"\nCairn: TinoLight 600 500 0 \"room=R\" ICON \"M\"\n") ==
        "bad.map:4: `R` has two lights, \"L\" and \"M\"");
  CHECK(error_of(rooms + "Cairn: TinoPackage 5000 5000 0 \"\" ICON \"P\"\n") ==
        "bad.map:3: package \"P\" at (5000, 5000) lies in no room or corridor");
  CHECK(error_of(rooms + "Cairn: TinoPackage 500 500 0 \"\" ICON \"R\"\n").find("defined twice") != std::string::npos);
}

TEST_CASE("scenario words for lights and packages, with clear refusals") {
  std::string error;
  CHECK(parse_light_setting("Room10=on", error)->on);
  CHECK_FALSE(parse_light_setting("Room10=dim", error));
  CHECK(error == "`Room10=dim`: a light is `on` or `off`, not `dim`");
  const auto change = parse_light_change("30:Room10=off", error);
  REQUIRE(change);
  CHECK(change->at_s == 30);
  CHECK_FALSE(parse_light_change("Room10=off", error));
  CHECK(parse_package_placement("Package1=Room12", error)->room == "Room12");
  CHECK_FALSE(parse_package_placement("Package1=", error));
  World world(office_map());
  Scenario bad;
  bad.lights = {{"Room99", true}};
  CHECK_THROWS_WITH(apply_initial(bad, world), "the map has no room `Room99` to light");
  bad = {};
  bad.packages = {{"Package2", "Corridor1"}};
  CHECK_THROWS_WITH(apply_initial(bad, world), "the map has no room `Corridor1` for package `Package2`");
}

TEST_CASE("the photocell sees a lit lamp of its own room when facing it, and the light changes on time") {
  Scenario scenario;
  scenario.lights = {{"Room12", true}};
  scenario.light_changes = {{2, {"Room12", false}}, {4, {"Room13", true}}};
  // Room12's lamp is at its centre (12500, 4500): stand west of it.
  auto facing = at({11000, 4500, 0}, scenario);
  auto away = at({11000, 4500, deg_to_rad(180)}, scenario);
  facing.advance_cycle();
  away.advance_cycle();
  CHECK(*facing.sip().tail.analog > 200);
  CHECK(*away.sip().tail.analog < 40);
  auto sideways = at({11000, 4500, deg_to_rad(60)}, scenario);
  sideways.advance_cycle();
  const int side = *sideways.sip().tail.analog;
  CHECK(side > 100);  // cos 60 deg of the lamp's light
  CHECK(side < 200);
  run(facing, 2);
  CHECK(*facing.sip().tail.analog < 40);  // switched off at 2 s
  CHECK_FALSE(facing.world().light_on("Room12"));
  run(facing, 2);
  CHECK(facing.world().light_on("Room13"));
  // A lamp lights its own room only: from the corridor the cell sees nothing.
  auto corridor = at({12450, 8000, -deg_to_rad(90)}, scenario);
  corridor.advance_cycle();
  CHECK(*corridor.sip().tail.analog < 40);
}

TEST_CASE("the gripper picks the package up in its room and puts it down where the robot stands") {
  auto s = at({9250, 11000, deg_to_rad(90)});  // in Room10, with Package1
  s.advance_cycle();
  auto sw = switches(s);
  CHECK_FALSE(sw.paddles_open);  // stored at power-on: paddles closed, lift up
  CHECK(sw.paddles_closed());
  CHECK(sw.lift_at_limit);
  CHECK_FALSE(sw.inner_beam);
  grip(s, GripperCommand::deploy);
  s.advance_cycle();
  CHECK(switches(s).lift_moving);
  CHECK(switches(s).paddles_moving);
  run(s, 2);
  sw = switches(s);
  CHECK(sw.paddles_open);
  CHECK(sw.lift_at_limit);
  CHECK_FALSE(sw.lift_moving);
  CHECK(sw.inner_beam);  // the package is between the open paddles
  grip(s, GripperCommand::grip_close);
  run(s, 1.5);
  sw = switches(s);
  CHECK(sw.paddles_closed());
  CHECK_FALSE(sw.paddles_moving);
  CHECK(sw.inner_beam);
  REQUIRE(s.gripper().held());
  CHECK(*s.gripper().held() == "Package1");
  CHECK(s.world().package_place("Package1") == "held");
  grip(s, GripperCommand::lift_up);
  run(s, 2);
  CHECK(switches(s).inner_beam);
  // Carry it to Room11 and let it go there.
  s.set_true_pose({13750, 11000, 90});
  grip(s, GripperCommand::deploy);
  run(s, 2);
  CHECK_FALSE(s.gripper().held());
  CHECK(s.world().package_place("Package1") == "Room11");
  // The same bits in both tail bytes ARIA may read them from.
  const auto tail = s.sip().tail;
  CHECK(tail.grip == tail.analog_port);
}

TEST_CASE("closing the gripper in a room without a package grasps nothing") {
  auto s = at({12500, 4500, 0});  // Room12: no package
  grip(s, GripperCommand::deploy);
  run(s, 2);
  CHECK_FALSE(switches(s).inner_beam);
  grip(s, GripperCommand::grip_close);
  run(s, 1.5);
  CHECK(switches(s).paddles_closed());
  CHECK_FALSE(switches(s).inner_beam);
  CHECK_FALSE(s.gripper().held());
  // Lowering an already closed gripper does not grasp either.
  auto room10 = at({9250, 11000, 0});
  grip(room10, GripperCommand::lift_down);
  grip(room10, GripperCommand::grip_close);
  run(room10, 2);
  CHECK_FALSE(room10.gripper().held());
}

TEST_CASE("the switch byte round-trips with ArGripper's bit meanings") {
  // ArGripper: bit 0 clear = paddles open, bit 1 clear = lift at a limit,
  // bits 2/3 set = outer/inner beam broken, bits 4/5 clear = paddle contact,
  // bits 6/7 set = lift/paddles moving.
  CHECK(pioneer::encode_gripper_switches({}) == 0x33);
  pioneer::GripperSwitches holding;
  holding.lift_at_limit = holding.inner_beam = holding.outer_beam = holding.left_paddle = holding.right_paddle = true;
  CHECK(pioneer::encode_gripper_switches(holding) == 0x0D);
  for (int bits = 0; bits < 256; ++bits)
    CHECK(pioneer::encode_gripper_switches(pioneer::decode_gripper_switches(static_cast<std::uint8_t>(bits))) == bits);
}

TEST_CASE("the run's picture shows each room's lamp, lit or not, and each package where it lies") {
  Scenario scenario;
  scenario.lights = {{"Room12", true}};
  scenario.packages = {{"Parcel", "Room13"}};
  auto s = at({9250, 11000, 0}, scenario);
  run(s, 1);
  const auto svg = render_svg(s.world(), s.recorder(), s.params().radius_mm);
  CHECK(svg.find("Room12 light on") != std::string::npos);
  CHECK(svg.find("Room10 light off") != std::string::npos);
  CHECK(svg.find(">Package1</text>") != std::string::npos);
  CHECK(svg.find(">Parcel</text>") != std::string::npos);
  s.command({static_cast<std::uint8_t>(pioneer::Command::gripper), static_cast<int>(GripperCommand::deploy), {}});
  run(s, 2);
  s.command({static_cast<std::uint8_t>(pioneer::Command::gripper), static_cast<int>(GripperCommand::grip_close), {}});
  run(s, 1.5);
  CHECK(render_svg(s.world(), s.recorder(), s.params().radius_mm).find(">Package1</text>") == std::string::npos);
}
