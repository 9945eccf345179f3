#include "robot/robot_program.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <variant>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "behaviors/perception_thread.hpp"
#include "behaviors/standard_vocabulary.hpp"
#include "geometry/geometry.hpp"
#include "pioneer/endpoint.hpp"
#include "pioneer/link.hpp"
#include "program/exit_code.hpp"
#include "program/interrupts.hpp"
#include "robot/controller.hpp"
#include "robot/link_runner.hpp"
#include "robot/pioneer_adapter.hpp"
#include "robot/robot_activities.hpp"
#include "replan/replanner.hpp"
#include "stereo/calibration_file.hpp"
#include "stereo/stream_frame_source.hpp"

namespace tino::robot {

namespace {

using program::ExitCode;

int fail(const RobotProgram& program, const std::string& message, ExitCode exit_code = ExitCode::usage) {
  fmt::print(stderr, "{}: error: {}\n", program.name, message);
  return program::code(exit_code);
}

// The standard vocabulary and every library's, each registered on its own so
// that a behavior two of them declare is refused with both names.
behaviors::Vocabulary robot_vocabulary(const RobotProgram& program) {
  behaviors::Vocabulary vocabulary(program.name);
  vocabulary.merge(behaviors::standard_vocabulary());
  for (const BehaviorLibrary& library : program.libraries) {
    behaviors::Vocabulary own(library.name);
    library.registration(own);
    vocabulary.merge(own);
  }
  return vocabulary;
}

// The stereo head: a FrameSource from `spec` and the head's calibration file.
// tino-sim's stream (tcp:) is read for its newest frame only.
std::unique_ptr<behaviors::PerceptionThread> open_camera(const std::string& spec, const std::string& calibration_file) {
  stereo::StereoCalibration calibration = stereo::read_calibration(calibration_file);
  std::unique_ptr<stereo::FrameSource> source;
  if (auto stream = stereo::parse_stream_spec(spec)) {
    stream->expected_width = calibration.image_width;
    stream->expected_height = calibration.image_height;
    stream->newest_only = true;
    source = std::make_unique<stereo::StreamFrameSource>(*stream);
  } else {
    source = stereo::open_frame_source(spec);
  }
  return std::make_unique<behaviors::PerceptionThread>(std::move(source), std::move(calibration));
}

std::optional<geometry::Pose> parse_pose(const std::string& text) {
  std::istringstream in(text);
  double x = 0, y = 0, th = 0;
  char c1 = 0, c2 = 0;
  if (!(in >> x >> c1 >> y >> c2 >> th) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof()) return std::nullopt;
  return geometry::Pose{x, y, geometry::deg_to_rad(th)};
}

}  // namespace

int run_robot_program(int argc, char** argv, const RobotProgram& program) {
  CLI::App app{program.name + ": run a generated activity on a Pioneer or tino-sim"};
  std::string robot_uri = "tcp:127.0.0.1:8101", map_file = program.default_map, activity_name, start_text;
  std::string camera_spec, camera_calibration;
  double max_time_s = 600, connect_timeout_s = 10, lost_timeout_s = 0.5;
  bool list = false, quiet = false, no_replan = false;
  app.add_option("-r,--robot", robot_uri, "serial:/dev/ttyS0[@baud] or tcp:host:port")->capture_default_str();
  auto* map_option = app.add_option("-m,--map", map_file, "the world map (2D-Map with Tino's corridors, rooms and doors)");
  if (!program.default_map.empty()) map_option->capture_default_str();
  app.add_option("-a,--activity", activity_name, "the activity to run: NAME (the first KB's that has it) or KB:NAME");
  app.add_option("--start", start_text, "the robot's map pose x,y,th_deg where its odometry reads zero (default: the map's RobotHome)");
  app.add_option("--max-time", max_time_s, "seconds of robot time before the run is stopped")->capture_default_str();
  app.add_option("--timeout", connect_timeout_s, "seconds to wait for the connection")->capture_default_str();
  app.add_option("--lost-timeout", lost_timeout_s, "seconds without a SIP before the link is lost and the robot stopped")
      ->capture_default_str();
  auto* camera_option = app.add_option("--camera", camera_spec,
                                       "the stereo head: tcp:HOST:PORT (tino-sim --camera-port), files:..., v4l2:L,R");
  app.add_option("--camera-calibration", camera_calibration, "the head's calibration file (tino_stereo_calib, tino-sim --camera-calibration)")
      ->needs(camera_option);
  app.add_flag("--list", list, "list the activities this program knows (as KB:NAME) and exit");
  app.add_flag("-q,--quiet", quiet, "print only the outcome");
  app.add_flag("--no-replan", no_replan, "run the generated plan as it is: no monitoring, no replanning");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? program::code(ExitCode::success) : program::code(ExitCode::usage);
  }

  RobotActivities activities;
  std::optional<behaviors::Vocabulary> vocabulary;
  try {
    for (const KbActivities& kb : program.kbs) activities.add(kb.kb, kb.registry());
    vocabulary.emplace(robot_vocabulary(program));
  } catch (const std::invalid_argument& e) {
    return fail(program, e.what());
  }
  if (list) {
    for (const auto& name : activities.qualified_names()) fmt::print("{}\n", name);
    return program::code(ExitCode::success);
  }
  if (activity_name.empty())
    return fail(program, fmt::format("--activity is required (known: {})", fmt::join(activities.qualified_names(), ", ")));
  auto made = activities.make(activity_name);
  if (const auto* why = std::get_if<std::string>(&made)) return fail(program, *why);
  auto activity = std::move(std::get<activity::Activity>(made));
  if (!(max_time_s > 0)) return fail(program, "--max-time must be positive");
  if (!(lost_timeout_s > 0)) return fail(program, "--lost-timeout must be positive");
  if (map_file.empty()) return fail(program, "--map is required (this program has no default map)");

  map::Map map;
  try {
    map = map::load_map(map_file);
  } catch (const std::exception& e) {
    return fail(program, e.what());
  }
  geometry::Pose start = home_pose(map);
  if (!start_text.empty()) {
    const auto pose = parse_pose(start_text);
    if (!pose) return fail(program, fmt::format("--start `{}`: expected x,y,th_deg", start_text));
    start = *pose;
  }
  if (map.place_at(start.point()).empty())
    return fail(program, fmt::format("the start pose ({:.0f}, {:.0f}) is in no room or corridor of {}", start.x_mm, start.y_mm, map_file));

  // Monitoring and replanning on board (docs/replanning.md): the task's
  // activity is run by the replanner over the KB the program carries.
  std::unique_ptr<replan::Replanner> replanner;
  if (const auto resolved = activities.resolve(activity_name); resolved && !no_replan) {
    for (const KbActivities& kb : program.kbs) {
      if (kb.kb != resolved->first || !kb.knowledge) continue;
      try {
        replanner = std::make_unique<replan::Replanner>(kb.knowledge(), map);
      } catch (const std::exception& e) {
        return fail(program, fmt::format("the knowledge of KB {}: {}", kb.kb, e.what()));
      }
      if (!replanner->has_task(resolved->second)) {
        replanner.reset();
        break;
      }
      if (quiet) replanner->print = [](const std::string&) {};
      activity = replanner->run(resolved->second);
    }
  }

  if (std::string why; !pioneer::parse_endpoint(robot_uri, why)) return fail(program, "--robot " + why);
  // The camera runs on its own thread (the control cycle never waits on a
  // frame); a camera that fails later fails the stereo behaviors, with its reason.
  std::unique_ptr<behaviors::PerceptionThread> camera;
  if (!camera_spec.empty()) {
    if (camera_calibration.empty()) return fail(program, "--camera needs --camera-calibration FILE (the head's calibration)");
    try {
      camera = open_camera(camera_spec, camera_calibration);
    } catch (const std::exception& e) {
      return fail(program, fmt::format("--camera {}: {}", camera_spec, e.what()));
    }
  }
  const program::Interrupts interrupts;
  pioneer::LinkOptions options;
  options.uri = robot_uri;
  options.lost_timeout = std::chrono::milliseconds(static_cast<long>(std::lround(lost_timeout_s * 1000)));
  pioneer::Link link(options);
  const auto status = link.connect_and_wait(std::chrono::milliseconds(static_cast<long>(connect_timeout_s * 1000)));
  if (status != pioneer::LinkStatus::connected)
    return fail(program,
                fmt::format("no connection to {}: {}", robot_uri,
                            link.last_error().empty() ? std::string(pioneer::to_string(status)) : link.last_error()),
                ExitCode::no_connection);
  if (interrupts.requested()) return program::code(ExitCode::interrupted);  // the link's destructor says goodbye
  const auto params = link.params();
  const auto identity = link.identity();
  if (!params) return fail(program, "the robot did not say what it is", ExitCode::no_connection);
  if (!quiet && identity)
    fmt::print("robot: {} ({} {}), {} sonars; map {}; start ({:.0f}, {:.0f}, {:.0f} deg) in {}\n", identity->name,
               identity->robot_class, identity->subclass, params->sonars.size(), map_file, start.x_mm, start.y_mm,
               geometry::rad_to_deg(start.th_rad), map.place_at(start.point()));

  executor::ExecutorHooks hooks;
  if (!quiet) {
    hooks.started = [](const activity::TraceEntry& entry) {
      fmt::print("{:6.1f} s  start {}{}\n", geometry::cycles_to_seconds(entry.started), entry.action.empty() ? "" : entry.action + " ",
                 entry.action.empty() ? describe(entry.behavior) : "[" + describe(entry.behavior) + "]");
    };
    hooks.ended = [](const activity::TraceEntry& entry, const std::string& why) {
      fmt::print("{:6.1f} s  end   {}{}\n", geometry::cycles_to_seconds(entry.ended), describe(entry), why.empty() ? "" : ": " + why);
    };
  }
  if (replanner) {
    hooks.ended = [print = std::move(hooks.ended), &replanner](const activity::TraceEntry& entry, const std::string& why) {
      replanner->behavior_ended(why);
      if (print) print(entry, why);
    };
  }
  Controller controller(map, *vocabulary, body_of(*params), start, hooks);
  if (camera) controller.attach_stereo(camera.get());
  if (replanner) {
    controller.on_localised = [&](const behaviors::Lps& lps) {
      replanner->observe_pose(lps.pose().point(), controller.executor().cycle() + 1);  // the cycle about to step
    };
  }
  RunLimits limits;
  limits.max_cycles = geometry::seconds_to_cycles(max_time_s);
  limits.max_wall = std::chrono::hours(24);
  RunReport report;
  try {
    report = run_on_link(link, controller, std::move(activity), limits, [&] { return interrupts.requested(); });
  } catch (const std::exception& e) {
    link.close();
    return fail(program, fmt::format("{} ended with an error: {}", activity_name, e.what()), ExitCode::failed);
  }

  const auto pose = controller.lps().pose();
  link.close();
  if (camera && !quiet)
    fmt::print("camera: {} range lines taken up in {} cycles{}\n", camera->lines_taken(), report.cycles,
               camera->fault().empty() ? "" : "; " + camera->fault());
  if (report.stop == StopReason::interrupted)
    fmt::print(stderr, "{}: signal {}: the robot is stopped, its motors disabled and the link closed\n", program.name,
               interrupts.signal());
  fmt::print("{} {} after {:.1f} s of robot time ({} cycles, {:.1f} s wall); localised at ({:.0f}, {:.0f}) in {}\n",
             activity_name, report.stopped_because.empty() ? std::string(to_string(report.outcome)) : "stopped: " + report.stopped_because,
             geometry::cycles_to_seconds(report.cycles), report.cycles, report.wall_s, pose.x_mm, pose.y_mm,
             map.place_at(pose.point()).empty() ? "no known place" : map.place_at(pose.point()));
  return program::code(exit_code_for(report));
}

}  // namespace tino::robot
