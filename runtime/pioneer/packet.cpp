#include "pioneer/packet.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::pioneer {

std::uint16_t checksum(std::span<const std::uint8_t> bytes) {
  std::uint16_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < bytes.size(); i += 2)
    sum = static_cast<std::uint16_t>(sum + ((bytes[i] << 8) | bytes[i + 1]));
  if (i < bytes.size()) sum = static_cast<std::uint16_t>(sum ^ bytes[i]);
  return sum;
}

std::vector<std::uint8_t> frame(const Packet& packet) {
  if (packet.payload.size() > kMaxPayloadSize)
    throw std::length_error(fmt::format("packet payload of {} bytes exceeds the protocol's {}",
                                        packet.payload.size(), kMaxPayloadSize));
  std::vector<std::uint8_t> out;
  out.reserve(packet.payload.size() + 6);
  out.push_back(kHeader0);
  out.push_back(kHeader1);
  out.push_back(static_cast<std::uint8_t>(packet.payload.size() + 3));
  out.push_back(packet.id);
  out.insert(out.end(), packet.payload.begin(), packet.payload.end());
  const auto sum = checksum(std::span(out).subspan(3));
  out.push_back(static_cast<std::uint8_t>(sum >> 8));
  out.push_back(static_cast<std::uint8_t>(sum & 0xFF));
  return out;
}

std::string_view to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::bad_checksum: return "bad checksum";
    case FaultKind::truncated: return "truncated packet";
    case FaultKind::bad_length: return "bad length byte";
    case FaultKind::garbage: return "garbage bytes";
    case FaultKind::unknown_id: return "unknown packet id";
    case FaultKind::malformed: return "malformed packet";
  }
  return "fault";
}

void PacketDecoder::fault(FaultKind kind, std::string_view detail) {
  switch (kind) {
    case FaultKind::bad_checksum: ++counters_.bad_checksum; break;
    case FaultKind::truncated: ++counters_.truncated; break;
    case FaultKind::bad_length: ++counters_.bad_length; break;
    case FaultKind::garbage: break;  // counted per byte by the caller
    case FaultKind::unknown_id: ++counters_.unknown_id; break;
    case FaultKind::malformed: ++counters_.malformed; break;
  }
  if (on_fault_) on_fault_(kind, detail);
}

std::vector<Packet> PacketDecoder::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<Packet> packets;
  std::size_t pos = 0;
  while (true) {
    // Find the next header.
    std::size_t start = pos;
    while (start + 1 < buffer_.size() && !(buffer_[start] == kHeader0 && buffer_[start + 1] == kHeader1))
      ++start;
    if (start + 1 >= buffer_.size() && !(start < buffer_.size() && buffer_[start] == kHeader0))
      start = buffer_.size();  // no partial header at the end either
    if (start > pos) {
      counters_.garbage_bytes += start - pos;
      ++counters_.garbage_runs;
      fault(FaultKind::garbage, fmt::format("skipped {} byte(s) before a header", start - pos));
    }
    pos = start;
    if (buffer_.size() - pos < 3) break;  // need the length byte
    const std::size_t n = buffer_[pos + 2];
    if (n < 3 || n > kMaxPacketSize - 3) {
      fault(FaultKind::bad_length, fmt::format("length byte {} outside 3..{}", n, kMaxPacketSize - 3));
      pos += 2;  // resync after this header
      continue;
    }
    if (buffer_.size() - pos < 3 + n) break;  // wait for the rest
    const auto body = std::span(buffer_).subspan(pos + 3, n);
    const std::uint16_t want = static_cast<std::uint16_t>((body[n - 2] << 8) | body[n - 1]);
    const std::uint16_t got = checksum(body.first(n - 2));
    if (want != got) {
      // A header inside the claimed body means this packet lost its tail and
      // swallowed the start of the next one.
      bool inner_header = false;
      for (std::size_t i = 0; i + 1 < body.size(); ++i)
        if (body[i] == kHeader0 && body[i + 1] == kHeader1) { inner_header = true; break; }
      if (inner_header)
        fault(FaultKind::truncated, fmt::format("packet id 0x{:02X} cut short", body[0]));
      else
        fault(FaultKind::bad_checksum,
              fmt::format("packet id 0x{:02X}: checksum {:04X}, computed {:04X}", body[0], want, got));
      pos += 2;
      continue;
    }
    Packet p;
    p.id = body[0];
    p.payload.assign(body.begin() + 1, body.end() - 2);
    packets.push_back(std::move(p));
    ++counters_.packets;
    pos += 3 + n;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
  return packets;
}

void PayloadWriter::cstring(std::string_view s) {
  bytes_.insert(bytes_.end(), s.begin(), s.end());
  bytes_.push_back(0);
}

bool PayloadReader::u8(std::uint8_t& v) {
  if (remaining() < 1) return false;
  v = bytes_[pos_++];
  return true;
}
bool PayloadReader::u16(std::uint16_t& v) {
  if (remaining() < 2) return false;
  v = static_cast<std::uint16_t>(bytes_[pos_] | (bytes_[pos_ + 1] << 8));
  pos_ += 2;
  return true;
}
bool PayloadReader::s16(std::int16_t& v) {
  std::uint16_t u;
  if (!u16(u)) return false;
  v = static_cast<std::int16_t>(u);
  return true;
}
bool PayloadReader::s8(std::int8_t& v) {
  std::uint8_t u;
  if (!u8(u)) return false;
  v = static_cast<std::int8_t>(u);
  return true;
}
bool PayloadReader::u32(std::uint32_t& v) {
  std::uint16_t lo = 0, hi = 0;
  if (remaining() < 4) return false;
  u16(lo);
  u16(hi);
  v = static_cast<std::uint32_t>(lo) | (static_cast<std::uint32_t>(hi) << 16);
  return true;
}
bool PayloadReader::s32(std::int32_t& v) {
  std::uint32_t u;
  if (!u32(u)) return false;
  v = static_cast<std::int32_t>(u);
  return true;
}
bool PayloadReader::cstring(std::string& s) {
  if (remaining() == 0) return false;
  s.clear();
  while (pos_ < bytes_.size() && bytes_[pos_] != 0) s.push_back(static_cast<char>(bytes_[pos_++]));
  if (pos_ < bytes_.size()) ++pos_;  // the NUL
  return true;
}

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i) out += ' ';
    out += fmt::format("{:02X}", bytes[i]);
  }
  return out;
}

}  // namespace tino::pioneer
