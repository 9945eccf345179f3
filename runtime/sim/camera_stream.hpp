#pragma once
// tino-sim's stereo head served beside the Pioneer protocol: a TCP port of
// its own (loopback unless told otherwise) on which every connected client
// receives one frame-stream message (stereo/frame_stream.hpp) per SIP cycle.
// A TCP stream rather than shared memory: the frames are small (77 kB a pair
// at 320x120, under 8 MB/s at 10x real time, nothing for loopback), it goes
// through the same event loop discipline as the protocol, a slow reader is
// visible (its frames are dropped and counted, the simulation never waits),
// it works across machines and containers, and the decoder is one function
// a fuzzer can drive. Rendering happens only while someone watches.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "pioneer/rate_limited_log.hpp"
#include "sim/simulation.hpp"
#include "sim/stereo_camera.hpp"

namespace tino::sim {

struct CameraStreamOptions {
  std::string host = "127.0.0.1";
  int port = 8201;                   // 0: an ephemeral port (see port())
  std::size_t max_queued_frames = 4; // per client; beyond it new frames are dropped for that client
  pioneer::LogSink log;              // default: stderr
};

class CameraStream {
 public:
  // Throws std::invalid_argument for an unusable head.
  CameraStream(StereoHeadGeometry head, CameraStreamOptions options);
  ~CameraStream();
  CameraStream(const CameraStream&) = delete;
  CameraStream& operator=(const CameraStream&) = delete;

  // Binds and starts the sending thread; throws std::runtime_error on a bind failure.
  void start();
  void stop();
  int port() const { return port_; }

  // Call on the simulation's thread after each cycle (SimServer's on_cycle):
  // renders the robot's view and queues it for every client, if there is one.
  void on_cycle(const Simulation& simulation);
  // Stops (or resumes) sending while the clients stay connected: a camera that hangs.
  void set_paused(bool paused) { paused_ = paused; }

  std::size_t clients() const { return clients_; }
  std::uint64_t frames_rendered() const { return rendered_; }
  std::uint64_t frames_dropped() const { return dropped_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = -1;
  std::atomic<std::size_t> clients_{0};
  std::atomic<std::uint64_t> rendered_{0}, dropped_{0};
  std::atomic<bool> paused_{false};
};

}  // namespace tino::sim
