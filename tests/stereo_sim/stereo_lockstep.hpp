#pragma once
// A robot with a stereo head in lock-step with the simulator: its camera is
// tino-sim's rendered head (in process, one pair per SIP), its controller
// the one tino-robot runs.
#include <memory>
#include <optional>
#include <string>

#include "activity/activity.hpp"
#include "behaviors/stereo_perception.hpp"
#include "mission/lockstep.hpp"
#include "robot/controller.hpp"
#include "robot/pioneer_adapter.hpp"
#include "sim_camera_support.hpp"

namespace tino::test {

inline activity::Activity sense(activity::Behavior behavior, std::string proposition, bool& result) {
  result = co_await activity::sense(behavior, proposition);
}

struct Sensed {
  activity::Outcome outcome = activity::Outcome::stopped;
  bool open = false;  // the truth value sensed (open, on)
  std::string why;
  std::uint64_t cycles = 0;
};

// The robot senses `artifact` with `behavior`, its stereo head fed by `source`
// (null: a robot without one).
inline Sensed run(sim::Simulation& simulation, const std::string& behavior, const std::string& artifact,
           std::unique_ptr<stereo::FrameSource> source, const sim::StereoHeadGeometry& head = {}) {
  test::LockStep lockstep(simulation);
  Sensed result;
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry&, const std::string& why) {
    if (!why.empty()) result.why = why;
  };
  const auto start = simulation.truth().pose;
  robot::Controller controller(test::office(), robot::body_of(simulation.params()), start, hooks);
  std::optional<behaviors::StereoPerception> perception;
  if (source) {
    perception.emplace(std::move(source), sim::true_calibration(head));
    controller.attach_stereo(&*perception);
  }
  controller.start(sense(activity::Behavior{behavior, {artifact}}, "Sensed", result.open));
  while (controller.running() && result.cycles < 300) {
    const auto& state = lockstep.advance();
    if (perception) perception->update(state.cycle);
    lockstep.command(controller.cycle(state));
    ++result.cycles;
  }
  lockstep.command({});
  result.outcome = controller.executor().outcome();
  return result;
}

inline std::unique_ptr<stereo::FrameSource> camera_of(sim::Simulation& simulation, const sim::StereoHeadGeometry& head = {}) {
  auto camera = std::make_shared<sim::StereoCamera>(head);
  return std::make_unique<stereo::CallbackFrameSource>(
      [&simulation, camera]() -> std::optional<stereo::StereoFrame> {
        return camera->render(simulation.world(), simulation.truth().pose, simulation.time_s());
      },
      "tino-sim's stereo head, in process");
}

}  // namespace tino::test
