#include "stereo/frame_source.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/printf.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <stdexcept>

#include "stereo/stream_frame_source.hpp"

namespace tino::stereo {
namespace {
double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

FileFrameSource::FileFrameSource(std::vector<Pair> pairs) : pairs_(std::move(pairs)) {}

FileFrameSource FileFrameSource::from_patterns(const std::string& left_pattern,
                                               const std::string& right_pattern, int first,
                                               int last) {
  std::vector<Pair> pairs;
  for (int i = first; i <= last; ++i) {
    Pair p{fmt::sprintf(left_pattern, i), fmt::sprintf(right_pattern, i)};
    if (std::filesystem::exists(p.left) && std::filesystem::exists(p.right)) pairs.push_back(p);
  }
  return FileFrameSource(std::move(pairs));
}

std::optional<StereoFrame> FileFrameSource::next() {
  while (next_ < pairs_.size()) {
    const auto& p = pairs_[next_++];
    StereoFrame f{cv::imread(p.left, cv::IMREAD_GRAYSCALE), cv::imread(p.right, cv::IMREAD_GRAYSCALE),
                  static_cast<double>(next_ - 1)};
    if (!f.left.empty() && !f.right.empty()) return f;
  }
  return std::nullopt;
}

std::string FileFrameSource::describe() const {
  return fmt::format("{} stereo image pairs from files", pairs_.size());
}

struct VideoCaptureFrameSource::Devices {
  cv::VideoCapture left, right;
  bool side_by_side = false;
  std::string name;
};

VideoCaptureFrameSource::VideoCaptureFrameSource(int left_device, int right_device)
    : devices_(std::make_unique<Devices>()) {
  devices_->name = fmt::format("V4L2 cameras {} and {}", left_device, right_device);
  if (!devices_->left.open(left_device, cv::CAP_V4L2))
    throw std::runtime_error(fmt::format("cannot open camera {} (V4L2)", left_device));
  if (!devices_->right.open(right_device, cv::CAP_V4L2))
    throw std::runtime_error(fmt::format("cannot open camera {} (V4L2)", right_device));
}

VideoCaptureFrameSource::VideoCaptureFrameSource(int device) : devices_(std::make_unique<Devices>()) {
  devices_->side_by_side = true;
  devices_->name = fmt::format("V4L2 side-by-side camera {}", device);
  if (!devices_->left.open(device, cv::CAP_V4L2))
    throw std::runtime_error(fmt::format("cannot open camera {} (V4L2)", device));
}

VideoCaptureFrameSource::~VideoCaptureFrameSource() = default;

std::optional<StereoFrame> VideoCaptureFrameSource::next() {
  StereoFrame f;
  if (devices_->side_by_side) {
    cv::Mat both;
    if (!devices_->left.read(both) || both.empty() || both.cols < 2) return std::nullopt;
    const int half = both.cols / 2;
    f.left = both(cv::Rect(0, 0, half, both.rows)).clone();
    f.right = both(cv::Rect(half, 0, half, both.rows)).clone();
  } else {
    // grab both first so that the two exposures are as close in time as the driver allows
    if (!devices_->left.grab() || !devices_->right.grab()) return std::nullopt;
    if (!devices_->left.retrieve(f.left) || !devices_->right.retrieve(f.right)) return std::nullopt;
  }
  f.timestamp_s = now_s();
  return f;
}

std::string VideoCaptureFrameSource::describe() const { return devices_->name; }

CallbackFrameSource::CallbackFrameSource(std::function<std::optional<StereoFrame>()> produce,
                                         std::string name)
    : produce_(std::move(produce)), name_(std::move(name)) {
  if (!produce_) throw std::invalid_argument("callback frame source needs a function");
}

namespace {
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}
int to_int(const std::string& s, const std::string& spec) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(fmt::format("frame source '{}': '{}' is not an integer", spec, s));
}
}  // namespace

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec) {
  if (spec.rfind("tcp:", 0) == 0) {
    auto options = parse_stream_spec(spec);
    if (!options) throw std::invalid_argument(fmt::format("frame source '{}': expected tcp:<host>:<port>", spec));
    return std::make_unique<StreamFrameSource>(std::move(*options));
  }
  const auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument(fmt::format(
        "frame source '{}': expected files:<left>,<right> | v4l2:<l>,<r> | v4l2-sbs:<i> | tcp:<host>:<port>", spec));
  const std::string kind = spec.substr(0, colon);
  const auto args = split(spec.substr(colon + 1), ',');
  if (kind == "files" && (args.size() == 2 || args.size() == 4)) {
    const int first = args.size() == 4 ? to_int(args[2], spec) : 0;
    const int last = args.size() == 4 ? to_int(args[3], spec) : 999;
    return std::make_unique<FileFrameSource>(
        FileFrameSource::from_patterns(args[0], args[1], first, last));
  }
  if (kind == "v4l2" && args.size() == 2)
    return std::make_unique<VideoCaptureFrameSource>(to_int(args[0], spec), to_int(args[1], spec));
  if (kind == "v4l2-sbs" && args.size() == 1)
    return std::make_unique<VideoCaptureFrameSource>(to_int(args[0], spec));
  throw std::invalid_argument(fmt::format("frame source '{}': unknown kind or wrong arguments", spec));
}

}  // namespace tino::stereo
