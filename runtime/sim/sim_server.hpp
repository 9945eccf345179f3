#pragma once
// tino-sim as a component: a Simulation run on its own thread, served over
// TCP (127.0.0.1 unless told otherwise) and/or a pseudo-terminal, with time
// scaling. Tests embed it; tino-sim's main wraps it in a command line.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "geometry/geometry.hpp"
#include "pioneer/rate_limited_log.hpp"
#include "sim/simulation.hpp"

namespace tino::sim {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8101;           // 0: an ephemeral port (see SimServer::port); -1: no TCP
  bool pty = false;          // also serve on a pseudo-terminal
  std::string pty_link;      // optional symlink to the pty's slave path
  double speed = 1;          // simulated seconds per real second
  std::chrono::milliseconds watchdog{2000};  // real time, as a real robot's
  pioneer::LogSink log;      // default: stderr
  // Called on the simulation's thread after every cycle (the camera renders there).
  std::function<void(const Simulation&)> on_cycle;
};

struct SimSnapshot {
  double time_s = 0;
  std::uint64_t cycles = 0;
  DriveState truth;
  geometry::Pose odometry;
  std::vector<double> sonar_mm;
  bool client_open = false;
  std::size_t clients_waiting = 0;                 // TCP clients queued behind the driving one
  std::map<std::string, bool> lights;              // room -> on
  std::map<std::string, std::string> packages;     // package -> its room or corridor, or "held"
};

class SimServer {
 public:
  SimServer(Simulation simulation, ServerOptions options);
  ~SimServer();
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  // Binds and starts the thread; throws std::runtime_error on a bind or pty failure.
  void start();
  void stop();
  int port() const { return port_; }
  const std::string& pty_path() const { return pty_path_; }

  SimSnapshot snapshot() const;
  // While muted the server sends nothing (the radio went quiet one way);
  // it still hears and obeys commands.
  void set_muted(bool muted) { muted_ = muted; }
  std::vector<std::uint8_t> commands_received() const;
  std::uint64_t malformed_packets() const;  // framing faults + malformed + unknown, all sessions
  // A client sent SIM_EXIT: the program serving this robot should end.
  bool exit_requested() const { return exit_requested_; }
  // Runs `fn` on the simulation thread and waits for it.
  void with_simulation(const std::function<void(Simulation&)>& fn);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = -1;
  std::string pty_path_;
  std::atomic<bool> muted_{false};
  std::atomic<bool> exit_requested_{false};
};

}  // namespace tino::sim
