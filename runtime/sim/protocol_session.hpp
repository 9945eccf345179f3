#pragma once
// The server side of the protocol on one byte stream: the sync phases, OPEN
// and CLOSE, command decoding (never trusting a malformed packet), SIPs once
// open, and the watchdog. It knows the robot only as a RobotBackend.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "pioneer/byte_stream.hpp"
#include "pioneer/command.hpp"
#include "pioneer/packet.hpp"
#include "pioneer/rate_limited_log.hpp"
#include "pioneer/sip.hpp"
#include "sim/simulation.hpp"

namespace tino::sim {

enum class ServerPhase { sync0, sync1, sync2, ready, open };

// Decodes a client's bytes into the phase machine's actions; free of I/O so
// that the fuzzer and the tests drive it directly.
class ServerProtocol {
 public:
  struct Counters {
    std::uint64_t commands = 0, unknown_ids = 0, malformed = 0;
  };
  ServerProtocol(RobotBackend& robot, pioneer::RateLimitedLog& log) : robot_(robot), log_(log) {}
  // Returns the packets to send back (sync echoes, the identity).
  std::vector<pioneer::Packet> receive(std::span<const std::uint8_t> bytes);
  ServerPhase phase() const { return phase_; }
  bool open() const { return phase_ == ServerPhase::open; }
  const Counters& counters() const { return counters_; }
  const pioneer::FaultCounters& framing() const { return decoder_.counters(); }
  // SIM_STAT 2: a SIMSTAT packet before each SIP, until SIM_STAT 0.
  bool sim_stat_each_cycle() const { return sim_stat_each_cycle_; }
  // SIM_EXIT: the client asked the simulator to end, as MobileSim does.
  bool exit_requested() const { return exit_requested_; }
  std::function<void(const pioneer::DecodedCommand&)> on_command;  // after the robot saw it

 private:
  void handle(const pioneer::Packet& packet, std::vector<pioneer::Packet>& replies);
  RobotBackend& robot_;
  pioneer::RateLimitedLog& log_;
  pioneer::PacketDecoder decoder_;
  ServerPhase phase_ = ServerPhase::sync0;
  Counters counters_;
  bool sim_stat_each_cycle_ = false;
  bool exit_requested_ = false;
};

class ProtocolSession : public std::enable_shared_from_this<ProtocolSession> {
 public:
  ProtocolSession(std::shared_ptr<pioneer::ByteStream> stream, RobotBackend& robot, pioneer::RateLimitedLog& log,
                  std::string peer);
  void start();
  // Called once per SIP cycle with the cycle's SIP (null if none was made).
  void cycle(const std::vector<std::uint8_t>* sip_bytes, bool muted, std::chrono::milliseconds watchdog);
  void close();
  bool closed() const { return closed_; }
  bool open() const { return protocol_.open(); }
  ServerProtocol& protocol() { return protocol_; }
  const std::string& peer() const { return peer_; }

 private:
  void read();
  std::shared_ptr<pioneer::ByteStream> stream_;
  std::shared_ptr<pioneer::WriteQueue> writer_;
  RobotBackend& robot_;
  pioneer::RateLimitedLog& log_;
  ServerProtocol protocol_;
  std::string peer_;
  std::array<std::uint8_t, 512> buffer_{};
  std::chrono::steady_clock::time_point last_heard_ = std::chrono::steady_clock::now();
  bool watchdog_fired_ = false;
  bool closed_ = false;
};

}  // namespace tino::sim
