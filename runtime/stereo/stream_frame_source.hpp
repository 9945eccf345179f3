#pragma once
// A FrameSource reading the frame stream (frame_stream.hpp) from TCP: the
// robot program's camera when it runs on tino-sim (`tcp:127.0.0.1:8201`).
// next() waits for the next whole frame; it returns nullopt, with error()
// saying why, when the simulator refuses the connection, closes it, stops
// sending for `timeout` (a camera that stopped), sends what is not a frame
// stream, or sends images of another size than the one expected.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "stereo/frame_source.hpp"
#include "stereo/frame_stream.hpp"

namespace tino::stereo {

struct StreamSourceOptions {
  std::string host = "127.0.0.1";
  int port = 8201;
  std::chrono::milliseconds timeout{2000};  ///< real time without a whole frame: the camera stopped
  int expected_width = 0, expected_height = 0;  ///< 0: any size
  /// next() returns the newest whole frame already received, skipping (and
  /// counting as missed) those it supersedes: a robot ranges the present, not
  /// a backlog the socket kept while it was busy.
  bool newest_only = false;
};

class StreamFrameSource final : public FrameSource {
 public:
  /// Connects at once; a failure is not thrown but kept: next() reports it.
  explicit StreamFrameSource(StreamSourceOptions options);
  ~StreamFrameSource() override;
  StreamFrameSource(const StreamFrameSource&) = delete;
  StreamFrameSource& operator=(const StreamFrameSource&) = delete;

  std::optional<StereoFrame> next() override;
  std::string describe() const override;
  std::string error() const override { return error_; }
  /// The sequence number of the last frame returned, and how many were skipped before it.
  std::uint32_t last_sequence() const { return last_sequence_; }
  std::uint64_t frames_missed() const { return missed_; }

 private:
  void fail(std::string why);
  void drain_received();  // feeds the decoder every byte already received (a close is left to next())
  StreamSourceOptions options_;
  int socket_ = -1;
  FrameStreamDecoder decoder_;
  std::string error_;
  std::optional<std::uint32_t> previous_;
  std::uint32_t last_sequence_ = 0;
  std::uint64_t missed_ = 0;
};

/// "tcp:HOST:PORT" -> options; nullopt when the text is not of that form.
std::optional<StreamSourceOptions> parse_stream_spec(const std::string& spec);

}  // namespace tino::stereo
