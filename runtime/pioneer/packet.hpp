#pragma once
// Framing of the Pioneer robot-server protocol (docs/pioneer-protocol.md):
// `FA FB | N | ID | payload | CK_hi CK_lo`. Shared by the link (client side)
// and tino-sim (server side); neither side's logic lives here.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tino::pioneer {

inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
inline constexpr std::size_t kMaxPacketSize = 200;                 // whole packet, header included
inline constexpr std::size_t kMaxPayloadSize = kMaxPacketSize - 6; // minus header, N, ID, checksum

struct Packet {
  std::uint8_t id = 0;
  std::vector<std::uint8_t> payload;
  friend bool operator==(const Packet&, const Packet&) = default;
};

// Sum of big-endian 16-bit pairs, keeping 16 bits; a leftover byte is XORed in.
std::uint16_t checksum(std::span<const std::uint8_t> bytes);

// The bytes on the wire; throws std::length_error past kMaxPayloadSize.
std::vector<std::uint8_t> frame(const Packet& packet);

// What a stream decoder counts instead of aborting (the field's bad adapters).
struct FaultCounters {
  std::uint64_t packets = 0;        // good packets delivered
  std::uint64_t bad_checksum = 0;
  std::uint64_t truncated = 0;      // a header inside a failed packet: its tail was lost
  std::uint64_t bad_length = 0;     // N outside 3..197
  std::uint64_t garbage_bytes = 0;  // bytes skipped while looking for FA FB
  std::uint64_t garbage_runs = 0;   // ...in this many separate runs
  std::uint64_t unknown_id = 0;     // counted by the packet's consumer, kept here for one report
  std::uint64_t malformed = 0;      // right framing, wrong content (consumer-side)
  std::uint64_t total_faults() const {
    return bad_checksum + truncated + bad_length + unknown_id + malformed + garbage_runs;
  }
};

enum class FaultKind { bad_checksum, truncated, bad_length, garbage, unknown_id, malformed };
std::string_view to_string(FaultKind kind);

// Incremental decoder: feed any chunk of bytes, get the complete packets.
// On any framing error it resynchronises at the next `FA FB` after the
// failed header, so one bad packet never costs the following good one.
class PacketDecoder {
 public:
  using FaultSink = std::function<void(FaultKind, std::string_view detail)>;

  void set_fault_sink(FaultSink sink) { on_fault_ = std::move(sink); }
  std::vector<Packet> feed(std::span<const std::uint8_t> bytes);
  const FaultCounters& counters() const { return counters_; }
  FaultCounters& counters() { return counters_; }
  void reset() { buffer_.clear(); }

 private:
  void fault(FaultKind kind, std::string_view detail);
  std::vector<std::uint8_t> buffer_;
  FaultCounters counters_;
  FaultSink on_fault_;
};

// Little-endian payload helpers (every integer in a payload is little-endian).
class PayloadWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { bytes_.push_back(static_cast<std::uint8_t>(v & 0xFF)); bytes_.push_back(static_cast<std::uint8_t>(v >> 8)); }
  void s16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void s8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
  void u32(std::uint32_t v) { u16(static_cast<std::uint16_t>(v & 0xFFFF)); u16(static_cast<std::uint16_t>(v >> 16)); }
  void s32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void cstring(std::string_view s);  // NUL-terminated, as the server sends strings
  std::vector<std::uint8_t> take() { return std::move(bytes_); }
 private:
  std::vector<std::uint8_t> bytes_;
};

class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool u8(std::uint8_t& v);
  bool u16(std::uint16_t& v);
  bool s16(std::int16_t& v);
  bool s8(std::int8_t& v);
  bool u32(std::uint32_t& v);
  bool s32(std::int32_t& v);
  bool cstring(std::string& s);  // up to NUL or the end
 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

std::string hex(std::span<const std::uint8_t> bytes);

}  // namespace tino::pioneer
