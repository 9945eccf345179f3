#include "sim/protocol_session.hpp"

#include <fmt/format.h>

#include "pioneer/gripper.hpp"
#include "pioneer/simulator_packets.hpp"

namespace tino::sim {

using pioneer::Command;

std::vector<pioneer::Packet> ServerProtocol::receive(std::span<const std::uint8_t> bytes) {
  std::vector<pioneer::Packet> replies;
  for (const auto& packet : decoder_.feed(bytes)) handle(packet, replies);
  return replies;
}

void ServerProtocol::handle(const pioneer::Packet& packet, std::vector<pioneer::Packet>& replies) {
  // Sync phases: IDs 0, 1, 2 are SYNC0..2; anything unexpected starts over.
  switch (phase_) {
    case ServerPhase::sync0:
    case ServerPhase::sync1:
    case ServerPhase::sync2: {
      const std::uint8_t expected = phase_ == ServerPhase::sync0 ? 0 : phase_ == ServerPhase::sync1 ? 1 : 2;
      if (packet.id != expected) {
        phase_ = ServerPhase::sync0;
        if (packet.id != 0) return;
      }
      if (packet.id == 0) {
        replies.push_back(pioneer::make_sync(0));
        phase_ = ServerPhase::sync1;
      } else if (packet.id == 1) {
        replies.push_back(pioneer::make_sync(1));
        phase_ = ServerPhase::sync2;
      } else {
        replies.push_back(pioneer::encode_identity(robot_.identity()));
        phase_ = ServerPhase::ready;
      }
      return;
    }
    case ServerPhase::ready:
    case ServerPhase::open: break;
  }
  if (!pioneer::is_known_command(packet.id)) {
    ++counters_.unknown_ids;
    log_.log("unknown", fmt::format("ignoring unknown command {}", packet.id));
    return;
  }
  if (packet.id == static_cast<std::uint8_t>(Command::sim_set_pose)) {
    // Not a standard argument: a type byte 0 and three 4-byte ints (ArSimUtil).
    const auto pose = pioneer::decode_sim_set_pose(packet);
    if (!pose) {
      ++counters_.malformed;
      log_.log("malformed", fmt::format("ignoring SIM_SET_POSE with {} payload bytes {}: expected a 0 byte and "
                                        "three 4-byte ints", packet.payload.size(), pioneer::hex(packet.payload)));
      return;
    }
    ++counters_.commands;
    robot_.set_true_pose(*pose);
    if (on_command) on_command({packet.id, {}, {}});
    return;
  }
  auto decoded = pioneer::decode_command(packet);
  if (!decoded.command) {
    ++counters_.malformed;
    log_.log("malformed", fmt::format("ignoring a malformed packet: {}", decoded.error));
    return;
  }
  ++counters_.commands;
  const auto& cmd = *decoded.command;
  switch (static_cast<Command>(cmd.id)) {
    case Command::pulse: break;
    case Command::open: phase_ = ServerPhase::open; break;
    case Command::close:
      robot_.halt();
      phase_ = ServerPhase::sync0;
      break;
    case Command::config: replies.push_back(pioneer::encode_config(robot_.config())); break;
    case Command::sim_stat: {
      // None or 1: one packet; 2: one before every SIP; 0: no more.
      const int how = cmd.integer.value_or(1);
      sim_stat_each_cycle_ = how == 2;
      if (how == 1 || how == 2) replies.push_back(pioneer::encode_sim_stat(robot_.sim_stat()));
      break;
    }
    case Command::gripper_request:
      // A General-IO gripper: ARIA learns the type from this one packet and
      // then reads the switches from every SIP.
      if (cmd.integer.value_or(0) > 0)
        replies.push_back(pioneer::encode_gripper_packet(pioneer::kGripperTypeGeneralIo, robot_.gripper_switches(), 10));
      break;
    case Command::batteryinfo:
      break;  // a Pioneer without smart batteries does not answer either
    case Command::sim_exit:
      // MobileSim ends on it, and ARIA's scripts rely on that to stop a run.
      exit_requested_ = true;
      log_.always("SIM_EXIT: the client asked the simulator to end");
      break;
    default: robot_.command(cmd); break;
  }
  if (on_command) on_command(cmd);
}

ProtocolSession::ProtocolSession(std::shared_ptr<pioneer::ByteStream> stream, RobotBackend& robot,
                                 pioneer::RateLimitedLog& log, std::string peer)
    : stream_(std::move(stream)), robot_(robot), log_(log), protocol_(robot, log), peer_(std::move(peer)) {}

void ProtocolSession::start() {
  writer_ = std::make_shared<pioneer::WriteQueue>(stream_, [weak = weak_from_this()](const boost::system::error_code& ec) {
    if (auto self = weak.lock()) {
      if (self->closed_) return;  // the writes a client that left did not read
      self->log_.always(fmt::format("{}: write failed: {}", self->peer_, ec.message()));
      self->close();
    }
  });
  read();
}

void ProtocolSession::read() {
  stream_->async_read_some(boost::asio::buffer(buffer_), [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
    if (self->closed_) return;
    if (ec) {
      // ARIA's clients end with a reset rather than a FIN: an ordinary goodbye too.
      if (ec != boost::asio::error::eof && ec != boost::asio::error::operation_aborted &&
          ec != boost::asio::error::connection_reset)
        self->log_.always(fmt::format("{}: read failed: {}", self->peer_, ec.message()));
      else
        self->log_.always(fmt::format("{}: client disconnected", self->peer_));
      self->close();
      return;
    }
    self->last_heard_ = std::chrono::steady_clock::now();
    self->watchdog_fired_ = false;
    for (const auto& reply : self->protocol_.receive(std::span(self->buffer_.data(), n)))
      self->writer_->send(pioneer::frame(reply));
    self->read();
  });
}

void ProtocolSession::cycle(const std::vector<std::uint8_t>* sip_bytes, bool muted, std::chrono::milliseconds watchdog) {
  if (closed_) return;
  if (protocol_.open() && std::chrono::steady_clock::now() - last_heard_ > watchdog && !watchdog_fired_) {
    // A real robot stops its motors after 2 s of silence.
    watchdog_fired_ = true;
    robot_.halt();
    log_.always(fmt::format("{}: no packet from the client for {} ms: motors stopped", peer_, watchdog.count()));
  }
  if (muted || !sip_bytes || !protocol_.open()) return;
  // A client that cannot keep up must not make us buffer without bound.
  if (writer_->pending() > 50) return;
  if (protocol_.sim_stat_each_cycle()) writer_->send(pioneer::frame(pioneer::encode_sim_stat(robot_.sim_stat())));
  writer_->send(*sip_bytes);
}

void ProtocolSession::close() {
  if (closed_) return;
  closed_ = true;
  robot_.halt();
  stream_->close();
}

}  // namespace tino::sim
