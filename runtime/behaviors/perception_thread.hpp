#pragma once
// A stereo head on a thread of its own, for a robot program on a live link:
// StereoPerception::update() blocks until a frame comes, and the control
// cycle (100 ms of robot time, 5 ms of wall time at 20x) must never wait on
// one. The thread ranges frame after frame and publishes each percept; the
// controller takes up the newest at the start of each cycle (begin_cycle),
// and every behavior of that cycle reads it. A camera that fails ends the
// thread with its fault published: the stereo behaviors then fail with that
// reason; nothing else changes for the robot.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "behaviors/stereo_perception.hpp"

namespace tino::behaviors {

class PerceptionThread final : public StereoHead {
 public:
  // Throws std::invalid_argument for an unusable calibration (before any thread starts).
  PerceptionThread(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration);
  // Stops the thread; a frame being read is waited for (the source's own
  // timeout at most: a stream source gives up after 2 s without a frame).
  ~PerceptionThread() override;
  PerceptionThread(const PerceptionThread&) = delete;
  PerceptionThread& operator=(const PerceptionThread&) = delete;

  // Takes up the newest percept, if one came since the last cycle; its
  // range line counts as robot cycle `robot_cycle`'s.
  void begin_cycle(std::uint64_t robot_cycle) override;

  std::uint64_t scan_cycle() const override { return taken_.reading ? cycle_ : 0; }
  std::string fault() const override { return taken_.fault; }
  DoorwayLook look_through(Local jamb_a, Local jamb_b) const override {
    return behaviors::look_through(taken_, jamb_a, jamb_b);
  }
  std::optional<double> brightness() const override { return taken_.brightness; }
  LightSeen light_seen() const override { return taken_.light; }
  const std::vector<Local>& range_points() const override { return taken_.points; }
  // The range line the current cycle reads (robot frame, metres), if any.
  const std::optional<stereo::RangeReading>& reading() const { return taken_.reading; }

  // Frames ranged by the thread so far, and the range lines the control
  // cycle took up (fewer: a line superseded before a cycle began is skipped).
  std::uint64_t frames_ranged() const { return ranged_; }
  std::uint64_t lines_taken() const { return lines_taken_; }

 private:
  void run(const std::stop_token& stop);

  StereoPerception perception_;  // the thread's alone
  std::mutex mutex_;             // guards published_ and published_count_
  StereoPercept published_;
  std::uint64_t published_count_ = 0;
  std::atomic<std::uint64_t> ranged_{0};
  // The control cycle's side.
  StereoPercept taken_;
  std::uint64_t taken_count_ = 0;  // published_count_ when last taken up
  std::uint64_t lines_taken_ = 0;
  std::uint64_t cycle_ = 0;
  std::jthread thread_;  // last: it starts once everything it reads is built
};

}  // namespace tino::behaviors
