// tino-robot as a user runs it: diagnostics and exit codes for bad input, the
// office plan on an in-process tino-sim (sped up) in two door worlds, and
// another KB's plan picked by `kb:NAME`.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "map/map.hpp"
#include "sim/sim_server.hpp"
#include "program/exit_code.hpp"
#include "support/run_command.hpp"

using namespace tino;

namespace {

const std::string kRobot = TINO_BINARY_DIR "/runtime/robot/tino-robot";

using Result = tino::test::CommandResult;

Result run(const std::string& arguments) { return tino::test::run_command(kRobot + " " + arguments); }

bool has(const Result& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

std::unique_ptr<sim::SimServer> simulator(bool door4, bool door8) {
  sim::Scenario scenario;
  scenario.doors = {{"Door4", door4}, {"Door8", door8}};
  sim::ServerOptions server;
  server.port = 0;
  server.speed = 20;
  server.log = [](std::string_view) {};
  auto s = std::make_unique<sim::SimServer>(
      sim::Simulation(sim::World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")), *pioneer::find_robot_params("pion1m"),
                      scenario, {}),
      server);
  s->start();
  return s;
}

}  // namespace

TEST_CASE("tino-robot: bad arguments, an unknown activity, a bad map: exit code 2, no robot: 4, each with a diagnostic") {
  auto r = run("--no-such-option");
  CHECK(r.code == 2);
  r = run("--activity COND_PLAN_FOR_Room99");
  CHECK(r.code == 2);
  CHECK(has(r, "tino-robot: error: no activity named `COND_PLAN_FOR_Room99` (known: office:COND_PLAN_FOR_Room12, "
               "office:COND_PLAN_FOR_Room13, two-doors:COND_PLAN_FOR_Room12, two-doors-one-open:COND_PLAN_FOR_Room12, "
               "mail:COND_PLAN_FOR_PkgRoom12, surveillance:COND_PLAN_FOR_LightRoom10Off"));
  r = run("--activity robocup:COND_PLAN_FOR_Goal");
  CHECK(r.code == 2);
  CHECK(has(r, "tino-robot: error: no KB named `robocup` (known: office, two-doors, two-doors-one-open, mail, surveillance)"));
  r = run("--activity two-doors:COND_PLAN_FOR_Room13");
  CHECK(r.code == 2);
  CHECK(has(r, "no activity named `two-doors:COND_PLAN_FOR_Room13`"));
  r = run("");
  CHECK(r.code == 2);
  CHECK(has(r, "--activity is required"));
  r = run("--activity COND_PLAN_FOR_Room12 --map /nonexistent/office.map");
  CHECK(r.code == 2);
  CHECK(has(r, "/nonexistent/office.map"));
  r = run("--activity COND_PLAN_FOR_Room12 --start 1,2");
  CHECK(r.code == 2);
  CHECK(has(r, "--start `1,2`: expected x,y,th_deg"));
  r = run("--activity COND_PLAN_FOR_Room12 --start 20000,20000,0");
  CHECK(r.code == 2);
  CHECK(has(r, "is in no room or corridor"));
  r = run("--activity COND_PLAN_FOR_Room12 --robot tcp:127.0.0.1:1 --timeout 2");
  CHECK(r.code == program::code(program::ExitCode::no_connection));
  CHECK(has(r, "tino-robot: error: no connection to tcp:127.0.0.1:1"));
  r = run("--activity COND_PLAN_FOR_Room12 --robot bogus:thing --timeout 2");
  CHECK(r.code == 2);
  CHECK(has(r, "`bogus:thing`: expected serial:<device>[@baud] or tcp:<host>:<port>"));
  r = run("--activity COND_PLAN_FOR_Room12 --lost-timeout 0");
  CHECK(r.code == 2);
  CHECK(has(r, "--lost-timeout must be positive"));
  r = run("--list");
  CHECK(r.code == 0);
  CHECK(r.output ==
        "office:COND_PLAN_FOR_Room12\noffice:COND_PLAN_FOR_Room13\ntwo-doors:COND_PLAN_FOR_Room12\n"
        "two-doors-one-open:COND_PLAN_FOR_Room12\nmail:COND_PLAN_FOR_PkgRoom12\n"
        "surveillance:COND_PLAN_FOR_LightRoom10Off\nsurveillance:COND_PLAN_FOR_LightRoom11Off\n"
        "surveillance:COND_PLAN_FOR_LightRoom12Off\nsurveillance:COND_PLAN_FOR_LightRoom13Off\n"
        "surveillance:COND_PLAN_FOR_Room10\nsurveillance:COND_PLAN_FOR_Room11\nsurveillance:COND_PLAN_FOR_Room12\n"
        "surveillance:COND_PLAN_FOR_Room13\n");
}

TEST_CASE("tino-robot: the office plan into Room12 through Door4 on tino-sim") {
  auto sim = simulator(true, false);
  const auto r = run("--robot tcp:127.0.0.1:" + std::to_string(sim->port()) + " --map kb/office.map --activity COND_PLAN_FOR_Room12");
  MESSAGE(r.output);
  CHECK(r.code == 0);
  CHECK(has(r, "robot: tino-sim (Pioneer pion1m), 7 sonars"));
  CHECK(has(r, "start FollowC1ToD4 [FollowCorridor(Corridor1, Door4)]"));
  CHECK(has(r, "end   SenseOpenDoor4 [SenseDoor(Door4)] OpenDoor4=true"));
  CHECK(has(r, "start EnterD4 [EnterDoor(Door4)]"));
  CHECK(has(r, "COND_PLAN_FOR_Room12 succeeded after"));
  CHECK(has(r, "in Room12\n"));
  const auto pose = sim->snapshot().truth.pose;
  CHECK(map::load_map(TINO_SOURCE_DIR "/kb/office.map").find_room("Room12")->contains({pose.x_mm, pose.y_mm}));
}

TEST_CASE("tino-robot: both doors closed - the plan fails and the exit code is 1") {
  auto sim = simulator(false, false);
  const auto r = run("--robot tcp:127.0.0.1:" + std::to_string(sim->port()) + " --activity COND_PLAN_FOR_Room12 --quiet");
  MESSAGE(r.output);
  CHECK(r.code == 1);
  CHECK(has(r, "COND_PLAN_FOR_Room12 failed after"));
  CHECK_FALSE(has(r, "start "));
}

TEST_CASE("tino-robot: another KB's plan by kb:NAME - two-doors-one-open's strong plan takes Door8 when Door4 is closed") {
  auto sim = simulator(false, true);
  const auto r = run("--robot tcp:127.0.0.1:" + std::to_string(sim->port()) +
                     " --activity two-doors-one-open:COND_PLAN_FOR_Room12");
  MESSAGE(r.output);
  CHECK(r.code == 0);
  CHECK(has(r, "end   SenseOpenDoor4 [SenseDoor(Door4)] OpenDoor4=false"));
  CHECK(has(r, "start EnterD8 [EnterDoor(Door8)]"));
  CHECK(has(r, "two-doors-one-open:COND_PLAN_FOR_Room12 succeeded after"));
  const auto pose = sim->snapshot().truth.pose;
  CHECK(map::load_map(TINO_SOURCE_DIR "/kb/office.map").find_room("Room12")->contains({pose.x_mm, pose.y_mm}));
}
