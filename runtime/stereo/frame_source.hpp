#pragma once
// Where stereo frames come from, behind one interface chosen at start-up:
// image files, a camera through OpenCV's VideoCapture (V4L2), or any producer
// given as a function (the simulator's camera plugs in there).
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tino::stereo {

struct StereoFrame {
  cv::Mat left, right;  ///< as delivered (grey or colour); the range sensor converts
  double timestamp_s = 0.0;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame, or nullopt at the end of the stream / on a camera failure.
  virtual std::optional<StereoFrame> next() = 0;
  virtual std::string describe() const = 0;
  /// Why the last next() gave nothing ("" at a plain end of the stream).
  virtual std::string error() const { return {}; }
};

/// Pairs of image files, played once in order.
class FileFrameSource final : public FrameSource {
 public:
  struct Pair {
    std::string left, right;
  };
  explicit FileFrameSource(std::vector<Pair> pairs);
  /// printf-style patterns ("left%02d.png") expanded from first to last index;
  /// indices whose files do not both exist are skipped.
  static FileFrameSource from_patterns(const std::string& left_pattern,
                                       const std::string& right_pattern, int first, int last);
  std::optional<StereoFrame> next() override;
  std::string describe() const override;
  std::size_t size() const { return pairs_.size(); }

 private:
  std::vector<Pair> pairs_;
  std::size_t next_ = 0;
};

/// Two V4L2 devices, or one device delivering side-by-side frames (STH-V1 style heads).
class VideoCaptureFrameSource final : public FrameSource {
 public:
  /// Throws std::runtime_error when a device cannot be opened.
  VideoCaptureFrameSource(int left_device, int right_device);
  explicit VideoCaptureFrameSource(int side_by_side_device);
  ~VideoCaptureFrameSource() override;
  std::optional<StereoFrame> next() override;
  std::string describe() const override;

 private:
  struct Devices;
  std::unique_ptr<Devices> devices_;
};

/// Frames from a function, e.g. the simulator's rendered camera.
class CallbackFrameSource final : public FrameSource {
 public:
  CallbackFrameSource(std::function<std::optional<StereoFrame>()> produce, std::string name);
  std::optional<StereoFrame> next() override { return produce_(); }
  std::string describe() const override { return name_; }

 private:
  std::function<std::optional<StereoFrame>()> produce_;
  std::string name_;
};

/// Start-up choice from one string:
///   "files:<left pattern>,<right pattern>[,first,last]"   (default 0..999)
///   "v4l2:<left index>,<right index>"   "v4l2-sbs:<index>"
///   "tcp:<host>:<port>"   (tino-sim's camera stream, stream_frame_source.hpp)
/// Throws std::invalid_argument on a malformed spec (the simulator source is made in code).
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec);

}  // namespace tino::stereo
