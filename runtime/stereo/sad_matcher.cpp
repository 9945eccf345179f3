#include "stereo/sad_matcher.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <stdexcept>
#include <utility>

#include "stereo/fixed_point.hpp"
#include "stereo/multires.hpp"
#include "stereo/types.hpp"

namespace tino::stereo {
namespace {

constexpr int kPrefilterCap = 31;   // StereoBM's default preFilterCap
constexpr int16_t kFiltered = -16;  // StereoBM's "no match" at minDisparity 0 (16x fixed point)

// Index of the highest set bit of a non-zero mask: on a tie StereoBM keeps
// the largest disparity (it scans them from the top).
int highest_set_bit64(uint64_t bits) { return 63 - std::countl_zero(bits); }

}  // namespace

SadBlockMatcher::SadBlockMatcher(const LevelParams& level, const MultiresParams& common)
    : num_disparities_(level.num_disparities),
      block_size_(level.block_size),
      texture_threshold_(common.texture_threshold),
      uniqueness_ratio_(common.uniqueness_ratio),
      speckle_window_(common.speckle_window),
      speckle_range_(common.speckle_range),
      left_right_max_diff_(common.left_right_max_diff),
      reject_range_end_(common.reject_range_end) {
  if (num_disparities_ <= 0 || num_disparities_ % 16 != 0 || num_disparities_ > 64)
    throw std::invalid_argument(fmt::format(
        "SAD matcher: num_disparities {} must be a positive multiple of 16 up to 64", num_disparities_));
  if (block_size_ < 5 || block_size_ > 21 || block_size_ % 2 == 0)
    throw std::invalid_argument(fmt::format(
        "SAD matcher: block_size {} must be odd and in 5..21 (costs in 15 bits)", block_size_));
}

// StereoBM's PREFILTER_XSOBEL: the horizontal Sobel response clipped to
// [-31, 31] and shifted to [0, 62]; rows mirrored at the border, the first and
// last columns flat. `mirrored` writes each row right to left (for the right
// image, so that right(x - d), d = 0, 1, ..., are contiguous bytes) in the
// same pass: a separate flip cost a pass over a buffer the cache had lost.
void SadBlockMatcher::prefilter(const cv::Mat& image, cv::Mat& out, bool mirrored) {
  out.create(image.size(), CV_8U);
  const int w = image.cols, h = image.rows;
  filter_row_.resize(static_cast<std::size_t>(w));
  for (int y = 0; y < h; ++y) {
    const uchar* above = image.ptr(y > 0 ? y - 1 : std::min(1, h - 1));
    const uchar* row = image.ptr(y);
    const uchar* below = image.ptr(y < h - 1 ? y + 1 : std::max(0, h - 2));
    uchar* o = mirrored ? filter_row_.data() : out.ptr(y);
    o[0] = o[w - 1] = kPrefilterCap;
    int x = 1;
    const cv::v_int16x8 cap = cv::v_setall_s16(kPrefilterCap), neg_cap = cv::v_setall_s16(-kPrefilterCap);
    auto diff = [](const uchar* p) {  // p[x + 1] - p[x - 1] for 8 columns
      return cv::v_reinterpret_as_s16(cv::v_load_expand(p + 1)) - cv::v_reinterpret_as_s16(cv::v_load_expand(p - 1));
    };
    for (; x + 8 <= w - 1; x += 8) {
      const cv::v_int16x8 d = diff(above + x) + diff(row + x) + diff(row + x) + diff(below + x);
      const cv::v_int16x8 clipped = cv::v_min(cv::v_max(d, neg_cap), cap) + cap;
      cv::v_pack_u_store(o + x, clipped);
    }
    for (; x < w - 1; ++x) {
      const int v = (above[x + 1] - above[x - 1]) + 2 * (row[x + 1] - row[x - 1]) + (below[x + 1] - below[x - 1]);
      o[x] = static_cast<uchar>(std::clamp(v, -kPrefilterCap, kPrefilterCap) + kPrefilterCap);
    }
    if (mirrored) {
      uchar* m = out.ptr(y);
      int i = 0;
      for (; i + 16 <= w; i += 16) cv::v_store(m + w - 16 - i, cv::v_reverse(cv::v_load(o + i)));
      for (; i < w; ++i) m[w - 1 - i] = o[i];
    }
  }
}

void SadBlockMatcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& out) {
  if (left.empty() || left.size() != right.size() || left.type() != CV_8UC1 || right.type() != CV_8UC1)
    throw std::invalid_argument("SAD matcher: two 8-bit grey images of the same size are needed");
  const int w = left.cols, h = left.rows, nd = num_disparities_, half = block_size_ / 2;
  out.create(left.size(), CV_32F);
  // Without the speckle filter, which needs the whole 1/16-px map, each row
  // goes to pixels as soon as it is matched, from a row buffer the cache
  // still holds: no second pass over a map it has lost.
  const bool speckles = speckle_window_ > 0 && speckle_range_ > 0;
  if (speckles) {
    raw_.create(left.size(), CV_16S);
    raw_.setTo(kFiltered);
  }
  row_.resize(static_cast<std::size_t>(w));
  const bool matchable = w >= nd + block_size_ && h >= block_size_;
  for (int y = 0; y < h; ++y)  // std::fill: cv::Mat::setTo's dispatch costs more than a row of 320
    if (!matchable || y < half || y >= h - half) std::fill_n(out.ptr<float>(y), w, kInvalid);
  if (matchable) {
    prefilter(left, left_filtered_, false);
    prefilter(right, right_flipped_, true);
    column_sums_.resize(static_cast<std::size_t>(w) * nd);
    texture_columns_.assign(w, 0);

    // Per column, the sum over the block's rows of |prefiltered - cap| (StereoBM's texture measure).
    auto update_texture = [&](const uchar* row, int width, bool add) {
      const cv::v_uint8x16 cap = cv::v_setall_u8(kPrefilterCap);
      int x = 0;
      for (; x + 16 <= width; x += 16) {
        cv::v_uint16x8 lo, hi;
        cv::v_expand(cv::v_absdiff(cv::v_load(row + x), cap), lo, hi);
        uint16_t* t = &texture_columns_[x];
        cv::v_store(t, add ? cv::v_add_wrap(cv::v_load(t), lo) : cv::v_sub_wrap(cv::v_load(t), lo));
        cv::v_store(t + 8, add ? cv::v_add_wrap(cv::v_load(t + 8), hi) : cv::v_sub_wrap(cv::v_load(t + 8), hi));
      }
      for (; x < width; ++x) {
        const int v = std::abs(row[x] - kPrefilterCap);
        texture_columns_[x] = static_cast<uint16_t>(add ? texture_columns_[x] + v : texture_columns_[x] - v);
      }
    };
    // Adds the absolute differences of image row `in` to the column sums and
    // removes those of row `out` (-1: none), in one pass over the sums; the
    // first row stores them (no pass to clear the sums first).
    auto slide = [&](int in, int out_row) {
      const uchar* l = left_filtered_.ptr(in);
      const uchar* rr = right_flipped_.ptr(in);
      update_texture(l, w, true);
      const uchar* lo_row = nullptr;
      const uchar* ro = nullptr;
      if (out_row >= 0) {
        lo_row = left_filtered_.ptr(out_row);
        ro = right_flipped_.ptr(out_row);
        update_texture(lo_row, w, false);
      }
      for (int x = nd - 1; x < w; ++x) {
        const cv::v_uint8x16 lv = cv::v_setall_u8(l[x]);
        // flipped[w - 1 - x + d] == right(x - d): 16 disparities per load.
        const uint8_t* rv = rr + (w - 1 - x);
        uint16_t* sums = &column_sums_[static_cast<std::size_t>(x) * nd];
        if (lo_row) {
          const cv::v_uint8x16 lvo = cv::v_setall_u8(lo_row[x]);
          const uint8_t* rvo = ro + (w - 1 - x);
          for (int d = 0; d < nd; d += 16) {
            cv::v_uint16x8 a0, a1, b0, b1;
            cv::v_expand(cv::v_absdiff(lv, cv::v_load(rv + d)), a0, a1);
            cv::v_expand(cv::v_absdiff(lvo, cv::v_load(rvo + d)), b0, b1);
            cv::v_store(sums + d, cv::v_sub_wrap(cv::v_add_wrap(cv::v_load(sums + d), a0), b0));
            cv::v_store(sums + d + 8, cv::v_sub_wrap(cv::v_add_wrap(cv::v_load(sums + d + 8), a1), b1));
          }
        } else if (in == 0) {
          for (int d = 0; d < nd; d += 16) {
            cv::v_uint16x8 a0, a1;
            cv::v_expand(cv::v_absdiff(lv, cv::v_load(rv + d)), a0, a1);
            cv::v_store(sums + d, a0);
            cv::v_store(sums + d + 8, a1);
          }
        } else {
          for (int d = 0; d < nd; d += 16) {
            cv::v_uint16x8 a0, a1;
            cv::v_expand(cv::v_absdiff(lv, cv::v_load(rv + d)), a0, a1);
            cv::v_store(sums + d, cv::v_add_wrap(cv::v_load(sums + d), a0));
            cv::v_store(sums + d + 8, cv::v_add_wrap(cv::v_load(sums + d + 8), a1));
          }
        }
      }
    };
    for (int r = 0; r < block_size_; ++r) slide(r, -1);
    for (int y = half; y < h - half; ++y) {
      if (y > half) slide(y + half, y - half - 1);
      int16_t* disparity_row = speckles ? raw_.ptr<int16_t>(y) : row_.data();
      if (!speckles) std::fill(row_.begin(), row_.end(), kFiltered);
      match_row(w, disparity_row);
      if (!speckles) fixed_point_row_to_pixels(disparity_row, w, out.ptr<float>(y));
    }
  }
  if (speckles) {
    // As StereoBM: the range is compared with the 16x fixed-point values as given.
    if (matchable) cv::filterSpeckles(raw_, kFiltered, speckle_window_, speckle_range_, speckle_buffer_);
    fixed_point_to_pixels(raw_, out);
  }
}

namespace {

struct RowContext {
  int width, num_disparities, half, texture_threshold, uniqueness_ratio, left_right_max_diff;
  bool reject_range_end;
  const uint16_t* column_sums;
  const uint16_t* texture_columns;
  uint16_t* right_best_cost;
  int16_t* right_best_disparity;
};

// One output row. NV vectors of 8 disparities stay in registers as the
// block slides along the row: two column updates, a minimum, its index and
// the uniqueness test are each NV vector operations per pixel.
template <int NV>
void match_row_simd(const RowContext& c, int16_t* disparity_row) {
  constexpr int nd = NV * 8;
  const int half = c.half;
  const int x_first = nd - 1 + half, x_last = c.width - 1 - half;
  cv::v_uint16x8 box[NV];
  for (int v = 0; v < NV; ++v) box[v] = cv::v_setzero_u16();
  int texture = 0;
  for (int x = x_first - half; x <= x_first + half; ++x) {
    const uint16_t* col = c.column_sums + static_cast<std::size_t>(x) * nd;
    for (int v = 0; v < NV; ++v) box[v] = cv::v_add_wrap(box[v], cv::v_load(col + 8 * v));
    texture += c.texture_columns[x];
  }
  const bool left_right = c.left_right_max_diff >= 0;
  alignas(16) uint16_t costs[nd];
  for (int x = x_first; x <= x_last; ++x) {
    if (x > x_first) {
      const uint16_t* in = c.column_sums + static_cast<std::size_t>(x + half) * nd;
      const uint16_t* out = c.column_sums + static_cast<std::size_t>(x - half - 1) * nd;
      for (int v = 0; v < NV; ++v)
        box[v] = cv::v_sub_wrap(cv::v_add_wrap(box[v], cv::v_load(in + 8 * v)), cv::v_load(out + 8 * v));
      texture += c.texture_columns[x + half] - c.texture_columns[x - half - 1];
    }
    if (left_right) {
      for (int v = 0; v < NV; ++v) cv::v_store_aligned(costs + 8 * v, box[v]);
      for (int d = 0; d < nd; ++d)
        if (costs[d] < c.right_best_cost[x - d]) {
          c.right_best_cost[x - d] = costs[d];
          c.right_best_disparity[x - d] = static_cast<int16_t>(d);
        }
    }
    // Branch-free from here: texture, uniqueness and the range end only decide
    // the value stored, so that no data-dependent branch mispredicts.
    // Costs stay below 2^15 (blocks up to 21: 441 x 62): signed 16-bit
    // minimum and comparisons, which SSE2 has natively, are exact.
    cv::v_int16x8 signed_box[NV];
    for (int v = 0; v < NV; ++v) signed_box[v] = cv::v_reinterpret_as_s16(box[v]);
    cv::v_int16x8 vmin = signed_box[0];
    for (int v = 1; v < NV; ++v) vmin = cv::v_min(vmin, signed_box[v]);
    const int min_cost = cv::v_reduce_min(vmin);
    const cv::v_int16x8 vmin_all = cv::v_setall_s16(static_cast<int16_t>(min_cost));
    const int threshold = std::min(32767, min_cost + min_cost * c.uniqueness_ratio / 100);
    const cv::v_int16x8 vthr = cv::v_setall_s16(static_cast<int16_t>(threshold));
    uint64_t at_min = 0, below_threshold = 0;
    for (int v = 0; v < NV; ++v) {
      at_min |= static_cast<uint64_t>(cv::v_signmask(signed_box[v] == vmin_all)) << (8 * v);
      below_threshold |= static_cast<uint64_t>(cv::v_signmask(signed_box[v] <= vthr)) << (8 * v);
    }
    const int best = highest_set_bit64(at_min);
    // The minimum and its two neighbours may lie under the threshold; anything else is a rival.
    const uint64_t neighbourhood = best > 0 ? uint64_t{7} << (best - 1) : uint64_t{3};
    const bool ambiguous = c.uniqueness_ratio > 0 && (below_threshold & ~neighbourhood) != 0;
    const bool accepted = texture >= c.texture_threshold && !ambiguous && !(c.reject_range_end && best == nd - 1);
    int value = kFiltered;
    if (accepted) value = best * 16;
    if (accepted && best > 0 && best < nd - 1) {
      for (int v = 0; v < NV; ++v) cv::v_store_aligned(costs + 8 * v, box[v]);
      // Equiangular (V-shaped) fit through the minimum and its neighbours, as StereoBM.
      const int up = costs[best + 1], down = costs[best - 1], centre = min_cost;
      const int den = up + down - 2 * centre + std::abs(up - down);
      value = (best * 256 + (den != 0 ? (down - up) * 256 / den : 0) + 15) >> 4;
    }
    disparity_row[x] = static_cast<int16_t>(value);
  }
  if (left_right)
    for (int x = x_first; x <= x_last; ++x) {
      if (disparity_row[x] < 0) continue;
      const int d = (disparity_row[x] + 8) >> 4;
      const int xr = x - d;
      if (xr < 0 || c.right_best_disparity[xr] < 0 ||
          std::abs(c.right_best_disparity[xr] - d) > c.left_right_max_diff)
        disparity_row[x] = kFiltered;
    }
}

}  // namespace

void SadBlockMatcher::match_row(int w, int16_t* disparity_row) {
  if (left_right_max_diff_ >= 0) {
    right_best_cost_.assign(w, UINT16_MAX);
    right_best_disparity_.assign(w, -1);
  }
  const RowContext c{w, num_disparities_, block_size_ / 2, texture_threshold_, uniqueness_ratio_,
                     left_right_max_diff_, reject_range_end_, column_sums_.data(), texture_columns_.data(),
                     right_best_cost_.data(), right_best_disparity_.data()};
  // num_disparities / 8 = 2, 4, 6, 8 (16 to 64 disparities; the masks are 64 bits).
  switch (num_disparities_ / 8) {
    case 2: match_row_simd<2>(c, disparity_row); break;
    case 4: match_row_simd<4>(c, disparity_row); break;
    case 6: match_row_simd<6>(c, disparity_row); break;
    default: match_row_simd<8>(c, disparity_row); break;
  }
}

}  // namespace tino::stereo
