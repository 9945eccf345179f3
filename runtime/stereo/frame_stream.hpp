#pragma once
// The frame stream: how tino-sim's stereo head sends its images to a robot
// program, on its own loopback TCP port beside the Pioneer protocol
// (docs/stereo.md, "The simulator's camera"). One message per frame, all
// integers little-endian:
//
//   offset size  field
//        0    4  magic "TSF1"
//        4    4  sequence number (the frame's index since the stream began)
//        8    8  simulated time of the frame, microseconds
//       16    2  width, pixels
//       18    2  height, pixels
//       20    1  format: 1 = two 8-bit grey images, left then right, rows top down
//       21    3  zero
//       24  2wh  the left image, then the right one
//
// The decoder takes bytes as they come and hands out whole frames; anything
// that is not such a message stops it with a reason (a TCP stream cannot be
// trusted to resynchronise on image bytes).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "stereo/frame_source.hpp"

namespace tino::stereo {

inline constexpr std::size_t kFrameHeaderBytes = 24;
inline constexpr std::uint8_t kFormatGreyPair = 1;
inline constexpr int kMaxStreamWidth = 1280, kMaxStreamHeight = 960;

struct StreamedFrame {
  std::uint32_t sequence = 0;
  StereoFrame frame;  ///< grey CV_8U images, timestamp in seconds
};

/// One message. Throws std::invalid_argument unless both images are 8-bit grey
/// of one size within the limits.
std::vector<std::uint8_t> encode_frame(const StereoFrame& frame, std::uint32_t sequence);

class FrameStreamDecoder {
 public:
  /// Appends bytes; once failed, further bytes are ignored.
  void feed(std::span<const std::uint8_t> bytes);
  /// The next whole frame, if one has arrived.
  std::optional<StreamedFrame> pop();
  bool failed() const { return !error_.empty(); }
  /// Why the stream was refused ("" while it is good).
  const std::string& error() const { return error_; }
  /// Bytes of an incomplete message held.
  std::size_t pending() const { return buffer_.size() - offset_; }

 private:
  void check_header();
  std::vector<std::uint8_t> buffer_;
  std::size_t offset_ = 0;   // start of the next message in buffer_
  std::size_t consumed_ = 0; // bytes of whole messages before it, for messages
  std::string error_;
};

}  // namespace tino::stereo
