// `--camera` of a robot program, as a user runs it: a tino_add_robot program
// (tino-stereo-robot, the office KB with doors sensed by SenseDoorStereo) on
// an in-process tino-sim whose stereo head streams beside the protocol; the
// camera's calibration written the way `tino-sim --camera-calibration` writes
// it. A camera that stops fails SenseDoorStereo with the camera's reason, and
// the program ends with its exit code, never a crash; bad camera options are
// usage errors.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "map/map.hpp"
#include "program/exit_code.hpp"
#include "sim/camera_stream.hpp"
#include "sim/sim_server.hpp"
#include "stereo/calibration_file.hpp"
#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/office_map.hpp"

using namespace tino;

namespace {

const std::string kRobot = TINO_BINARY_DIR "/tests/mission/tino-stereo-robot";

bool has(const test::CommandResult& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

// tino-sim with its camera, as `tino-sim --camera-port 0 --speed 20` runs it.
struct SimWithCamera {
  std::unique_ptr<sim::CameraStream> camera;
  std::unique_ptr<sim::SimServer> server;
  std::string calibration;  // the head's calibration file

  explicit SimWithCamera(bool door4, double speed = 20) {
    const sim::StereoHeadGeometry head{};
    sim::CameraStreamOptions camera_options;
    camera_options.port = 0;
    camera_options.log = [](std::string_view) {};
    camera = std::make_unique<sim::CameraStream>(head, camera_options);
    camera->start();
    sim::Scenario scenario;
    scenario.doors = {{"Door4", door4}, {"Door8", false}};
    sim::ServerOptions options;
    options.port = 0;
    options.speed = speed;
    options.log = [](std::string_view) {};
    options.on_cycle = [this](const sim::Simulation& s) { camera->on_cycle(s); };
    server = std::make_unique<sim::SimServer>(
        sim::Simulation(sim::World(test::office_map()), *pioneer::find_robot_params("pion1m"),
                        scenario, {}),
        options);
    server->start();
    calibration = (test::fresh_directory("tino-robot-camera-", door4 ? "open" : "closed") / "head.json").string();
    stereo::write_calibration(calibration, sim::true_calibration(head));
  }
  ~SimWithCamera() {
    server->stop();
    camera->stop();
  }
  std::string arguments() const {
    return " --robot tcp:127.0.0.1:" + std::to_string(server->port()) + " --camera tcp:127.0.0.1:" +
           std::to_string(camera->port()) + " --camera-calibration " + calibration;
  }
};

}  // namespace

TEST_CASE("robot program --camera: Room12 with Door4 sensed open by stereo, the camera on its own thread") {
  SimWithCamera sim(true);
  const auto r = test::run_command(kRobot + sim.arguments() + " --activity COND_PLAN_FOR_Room12");
  MESSAGE(r.output);
  CHECK(r.code == 0);
  CHECK(has(r, "end   SenseOpenDoor4 [SenseDoorStereo(Door4)] OpenDoor4=true"));
  CHECK(has(r, "COND_PLAN_FOR_Room12 succeeded after"));
  CHECK(has(r, "camera: "));
  CHECK_FALSE(has(r, "the camera stopped"));
  const auto pose = sim.server->snapshot().truth.pose;
  CHECK(test::office_map().find_room("Room12")->contains({pose.x_mm, pose.y_mm}));
}

TEST_CASE("robot program --camera: a camera that stops fails SenseDoorStereo with its reason, and the run ends cleanly") {
  // At 4x: the stream's 2 s of wall time without a frame pass before the
  // robot reaches Door4 (9 s of robot time); at 20x the behavior's own 15 s
  // would end first ("no range line in 15 s").
  SimWithCamera sim(true, 4);
  sim.camera->set_paused(true);  // connected, but no frame ever comes
  const auto r = test::run_command(kRobot + sim.arguments() + " --activity COND_PLAN_FOR_Room12 --no-replan");
  MESSAGE(r.output);
  CHECK(r.code == program::code(program::ExitCode::failed));
  CHECK(has(r, "SenseOpenDoor4 [SenseDoorStereo(Door4)] (failed)"));
  CHECK(has(r, "no frame for 2000 ms: the camera stopped"));
  CHECK(has(r, "COND_PLAN_FOR_Room12 failed after"));
}

TEST_CASE("robot program --camera: bad camera options are usage errors with a diagnostic") {
  auto r = test::run_command(kRobot + " --activity COND_PLAN_FOR_Room12 --camera tcp:127.0.0.1:1");
  CHECK(r.code == 2);
  CHECK(has(r, "tino-stereo-robot: error: --camera needs --camera-calibration FILE"));
  r = test::run_command(kRobot + " --activity COND_PLAN_FOR_Room12 --camera tcp:127.0.0.1:1 --camera-calibration /nonexistent/head.json");
  CHECK(r.code == 2);
  CHECK(has(r, "tino-stereo-robot: error: --camera tcp:127.0.0.1:1: "));
  CHECK(has(r, "/nonexistent/head.json"));
  r = test::run_command(kRobot + " --activity COND_PLAN_FOR_Room12 --camera-calibration head.json");
  CHECK(r.code == 2);
  r = test::run_command(kRobot + " --activity COND_PLAN_FOR_Room12 --camera bogus:0 --camera-calibration /nonexistent/head.json");
  CHECK(r.code == 2);
}
