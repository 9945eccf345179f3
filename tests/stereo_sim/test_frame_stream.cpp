// The frame stream: its encoding, the decoder on whole, split and malformed
// input, and the stream end to end from a running tino-sim server to the
// pipeline's FrameSource, with the failures a robot must be told about.
#include <doctest/doctest.h>

#include <chrono>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "sim/camera_stream.hpp"
#include "sim/sim_server.hpp"
#include "sim_camera_support.hpp"
#include "stereo/frame_stream.hpp"
#include "stereo/stream_frame_source.hpp"

using namespace tino;

namespace {

stereo::StereoFrame pattern_frame(int width, int height, double time_s) {
  stereo::StereoFrame f;
  f.left = cv::Mat(height, width, CV_8U);
  f.right = cv::Mat(height, width, CV_8U);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      f.left.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(r * 7 + c);
      f.right.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(r + c * 3);
    }
  f.timestamp_s = time_s;
  return f;
}

bool same(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && cv::countNonZero(a != b) == 0; }

}  // namespace

TEST_CASE("frame stream: a frame survives encoding, and decoding byte by byte gives the same frames") {
  const auto a = pattern_frame(32, 16, 1.25), b = pattern_frame(40, 20, 1.35);
  auto bytes = stereo::encode_frame(a, 7);
  CHECK(bytes.size() == stereo::kFrameHeaderBytes + 2 * 32 * 16);
  CHECK(std::string(bytes.begin(), bytes.begin() + 4) == "TSF1");
  const auto second = stereo::encode_frame(b, 8);
  bytes.insert(bytes.end(), second.begin(), second.end());
  for (std::size_t chunk : {bytes.size(), std::size_t{1}, std::size_t{23}, std::size_t{1000}}) {
    CAPTURE(chunk);
    stereo::FrameStreamDecoder decoder;
    std::vector<stereo::StreamedFrame> frames;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
      decoder.feed({bytes.data() + at, std::min(chunk, bytes.size() - at)});
      while (auto f = decoder.pop()) frames.push_back(std::move(*f));
    }
    REQUIRE(frames.size() == 2);
    CHECK_FALSE(decoder.failed());
    CHECK(decoder.pending() == 0);
    CHECK(frames[0].sequence == 7);
    CHECK(frames[1].sequence == 8);
    CHECK(frames[0].frame.timestamp_s == doctest::Approx(1.25));
    CHECK(same(frames[0].frame.left, a.left));
    CHECK(same(frames[0].frame.right, a.right));
    CHECK(same(frames[1].frame.left, b.left));
    CHECK(same(frames[1].frame.right, b.right));
  }
}

TEST_CASE("frame stream: malformed input stops the decoder with the reason") {
  const auto good = stereo::encode_frame(pattern_frame(32, 16, 0), 0);
  auto refused = [](std::vector<std::uint8_t> bytes) {
    stereo::FrameStreamDecoder decoder;
    decoder.feed(bytes);
    while (decoder.pop()) {
    }
    return decoder.error();
  };
  auto with = [&](std::size_t at, std::uint8_t value) {
    auto b = good;
    b[at] = value;
    return b;
  };
  CHECK(refused(with(0, 'X')).find("not a frame stream") != std::string::npos);
  CHECK(refused(with(17, 0x20)).find("outside") != std::string::npos);      // width 8224
  CHECK(refused(with(18, 0)).find("outside") != std::string::npos);         // height 0
  CHECK(refused(with(20, 2)).find("unknown format 2") != std::string::npos);
  CHECK(refused(with(22, 1)).find("reserved") != std::string::npos);
  // A good frame, then garbage: the frame is delivered, then the stream stops.
  auto then_garbage = good;
  then_garbage.insert(then_garbage.end(), {'G', 'E', 'T', ' '});
  stereo::FrameStreamDecoder decoder;
  decoder.feed(then_garbage);
  CHECK(decoder.pop().has_value());
  CHECK_FALSE(decoder.pop().has_value());
  CHECK(decoder.error().find(fmt::format("offset {}", good.size())) != std::string::npos);
  // The encoder refuses what it cannot describe.
  stereo::StereoFrame colour = pattern_frame(32, 16, 0);
  colour.left = cv::Mat(16, 32, CV_8UC3);
  CHECK_THROWS_AS(stereo::encode_frame(colour, 0), std::invalid_argument);
}

namespace {

// tino-sim's server with the camera on an ephemeral port, as tino-sim's main wires it.
struct SimWithCamera {
  explicit SimWithCamera(sim::StereoHeadGeometry head = {})
      : camera(head, camera_options()),
        server(test::office_at({12450, 8000, -std::numbers::pi / 2}), server_options()) {
    camera.start();
    server.start();
  }
  static sim::CameraStreamOptions camera_options() {
    sim::CameraStreamOptions o;
    o.port = 0;
    o.log = [](std::string_view) {};
    return o;
  }
  sim::ServerOptions server_options() {
    sim::ServerOptions o;
    o.port = -1;  // no robot client needed: the camera renders every cycle
    o.speed = 10;
    o.log = [](std::string_view) {};
    o.on_cycle = [this](const sim::Simulation& s) { camera.on_cycle(s); };
    return o;
  }
  stereo::StreamSourceOptions source(int width = 320, int height = 120) const {
    stereo::StreamSourceOptions o;
    o.port = camera.port();
    o.timeout = std::chrono::milliseconds(1000);
    o.expected_width = width;
    o.expected_height = height;
    return o;
  }
  sim::CameraStream camera;
  sim::SimServer server;
};

}  // namespace

TEST_CASE("camera stream end to end: tino-sim's frames reach the FrameSource at the SIP rate, in order") {
  SimWithCamera sim_camera;
  auto source = stereo::open_frame_source(fmt::format("tcp:127.0.0.1:{}", sim_camera.camera.port()));
  CHECK(source->describe() == fmt::format("tcp:127.0.0.1:{}", sim_camera.camera.port()));
  std::vector<double> times;
  for (int i = 0; i < 20; ++i) {
    auto frame = source->next();
    REQUIRE_MESSAGE(frame, source->error());
    CHECK(frame->left.size() == cv::Size(320, 120));
    CHECK(frame->left.type() == CV_8U);
    times.push_back(frame->timestamp_s);
  }
  // One frame per SIP cycle of simulated time (none missed by a fast reader).
  for (std::size_t i = 1; i < times.size(); ++i) CHECK(times[i] - times[i - 1] == doctest::Approx(0.1).epsilon(0.01));
  auto& stream = dynamic_cast<stereo::StreamFrameSource&>(*source);
  CHECK(stream.frames_missed() == 0);
}

TEST_CASE("camera stream failures are reported: no simulator, a camera that stops, the wrong image size") {
  {
    stereo::StreamSourceOptions nobody;
    nobody.port = 1;  // nothing listens there
    stereo::StreamFrameSource source(nobody);
    CHECK_FALSE(source.next().has_value());
    CHECK(source.error().find("cannot connect") != std::string::npos);
  }
  SimWithCamera sim_camera;
  {
    stereo::StreamFrameSource source(sim_camera.source());
    REQUIRE(source.next().has_value());
    sim_camera.camera.set_paused(true);
    // Frames already sent may still come; then nothing.
    std::optional<stereo::StereoFrame> frame;
    for (int i = 0; i < 10 && (frame = source.next()); ++i) {
    }
    CHECK_FALSE(frame.has_value());
    CHECK(source.error().find("the camera stopped") != std::string::npos);
    sim_camera.camera.set_paused(false);
  }
  {
    stereo::StreamFrameSource source(sim_camera.source(320, 240));
    CHECK_FALSE(source.next().has_value());
    CHECK(source.error().find("is 320x120, the calibration expects 320x240") != std::string::npos);
  }
  CHECK_THROWS_AS(stereo::open_frame_source("tcp:127.0.0.1"), std::invalid_argument);
  CHECK_THROWS_AS(stereo::open_frame_source("tcp:127.0.0.1:99999"), std::invalid_argument);
}
