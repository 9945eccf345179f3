#include "behaviors/perception_thread.hpp"

namespace tino::behaviors {

PerceptionThread::PerceptionThread(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration)
    : perception_(std::move(source), std::move(calibration)),
      thread_([this](const std::stop_token& stop) { run(stop); }) {}

PerceptionThread::~PerceptionThread() {
  thread_.request_stop();
  thread_.join();
}

void PerceptionThread::run(const std::stop_token& stop) {
  while (!stop.stop_requested()) {
    const bool ranged = perception_.update(0);  // the cycle is stamped when the control cycle takes it up
    if (ranged) ++ranged_;
    {
      const std::scoped_lock lock(mutex_);
      published_ = perception_.percept();
      ++published_count_;
    }
    if (!ranged) return;  // the fault is published and stays
  }
}

void PerceptionThread::begin_cycle(std::uint64_t robot_cycle) {
  const std::scoped_lock lock(mutex_);
  if (published_count_ == taken_count_) return;
  const bool new_line = published_.fault.empty();
  taken_ = std::move(published_);
  taken_count_ = published_count_;
  if (!new_line) return;
  cycle_ = robot_cycle;
  ++lines_taken_;
}

}  // namespace tino::behaviors
