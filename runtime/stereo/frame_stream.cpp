#include "stereo/frame_stream.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::stereo {
namespace {

constexpr std::uint8_t kMagic[4] = {'T', 'S', 'F', '1'};

void put(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

std::uint64_t get(const std::uint8_t* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return value;
}

}  // namespace

std::vector<std::uint8_t> encode_frame(const StereoFrame& frame, std::uint32_t sequence) {
  const cv::Mat& l = frame.left;
  const cv::Mat& r = frame.right;
  if (l.type() != CV_8UC1 || r.type() != CV_8UC1) throw std::invalid_argument("frame stream: images must be 8-bit grey");
  if (l.size() != r.size()) throw std::invalid_argument("frame stream: the two images differ in size");
  if (l.cols < 1 || l.rows < 1 || l.cols > kMaxStreamWidth || l.rows > kMaxStreamHeight)
    throw std::invalid_argument(fmt::format("frame stream: {}x{} is outside 1x1 to {}x{}", l.cols, l.rows,
                                            kMaxStreamWidth, kMaxStreamHeight));
  std::vector<std::uint8_t> out;
  out.reserve(kFrameHeaderBytes + 2 * l.total());
  out.insert(out.end(), std::begin(kMagic), std::end(kMagic));
  put(out, sequence, 4);
  put(out, static_cast<std::uint64_t>(std::llround(std::max(0.0, frame.timestamp_s) * 1e6)), 8);
  put(out, static_cast<std::uint64_t>(l.cols), 2);
  put(out, static_cast<std::uint64_t>(l.rows), 2);
  put(out, kFormatGreyPair, 1);
  put(out, 0, 3);
  for (const cv::Mat* image : {&l, &r})
    for (int row = 0; row < image->rows; ++row) {
      const std::uint8_t* p = image->ptr<std::uint8_t>(row);
      out.insert(out.end(), p, p + image->cols);
    }
  return out;
}

void FrameStreamDecoder::feed(std::span<const std::uint8_t> bytes) {
  if (failed()) return;
  // Drop what was handed out before growing the buffer.
  if (offset_ > 0 && offset_ == buffer_.size()) {
    buffer_.clear();
    offset_ = 0;
  } else if (offset_ > (1u << 20)) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  check_header();
}

void FrameStreamDecoder::check_header() {
  const std::size_t have = buffer_.size() - offset_;
  const std::uint8_t* p = buffer_.data() + offset_;
  const std::size_t at = consumed_;
  // Refuse as soon as the bytes seen so far cannot start a message.
  for (std::size_t i = 0; i < std::min<std::size_t>(have, 4); ++i)
    if (p[i] != kMagic[i]) {
      error_ = fmt::format("not a frame stream: byte {} of the message at offset {} is 0x{:02x}, not '{}' of \"TSF1\"", i,
                           at, p[i], static_cast<char>(kMagic[i]));
      return;
    }
  if (have < kFrameHeaderBytes) return;
  const auto width = static_cast<int>(get(p + 16, 2)), height = static_cast<int>(get(p + 18, 2));
  if (width < 1 || height < 1 || width > kMaxStreamWidth || height > kMaxStreamHeight) {
    error_ = fmt::format("frame at offset {}: size {}x{} is outside 1x1 to {}x{}", at, width, height, kMaxStreamWidth,
                         kMaxStreamHeight);
    return;
  }
  if (p[20] != kFormatGreyPair) {
    error_ = fmt::format("frame at offset {}: unknown format {} (1 = a grey pair)", at, p[20]);
    return;
  }
  if (p[21] != 0 || p[22] != 0 || p[23] != 0) error_ = fmt::format("frame at offset {}: reserved bytes are not zero", at);
}

std::optional<StreamedFrame> FrameStreamDecoder::pop() {
  if (failed()) return std::nullopt;
  const std::size_t have = buffer_.size() - offset_;
  if (have < kFrameHeaderBytes) return std::nullopt;
  const std::uint8_t* p = buffer_.data() + offset_;
  const auto width = static_cast<int>(get(p + 16, 2)), height = static_cast<int>(get(p + 18, 2));
  const std::size_t image = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t total = kFrameHeaderBytes + 2 * image;
  if (have < total) return std::nullopt;
  StreamedFrame out;
  out.sequence = static_cast<std::uint32_t>(get(p + 4, 4));
  out.frame.timestamp_s = static_cast<double>(get(p + 8, 8)) / 1e6;
  out.frame.left = cv::Mat(height, width, CV_8U);
  out.frame.right = cv::Mat(height, width, CV_8U);
  std::memcpy(out.frame.left.data, p + kFrameHeaderBytes, image);
  std::memcpy(out.frame.right.data, p + kFrameHeaderBytes + image, image);
  offset_ += total;
  consumed_ += total;
  check_header();  // the next message may already have begun
  return out;
}

}  // namespace tino::stereo
