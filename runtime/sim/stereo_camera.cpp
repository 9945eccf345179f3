#include "sim/stereo_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "stereo/value_noise.hpp"

namespace tino::sim {
namespace {

// --- Textures ---------------------------------------------------------------
// Band-limited value noise in periodic tiles, with a mip pyramid so that a
// far wall is sampled at about one texel per pixel (no aliasing that would
// differ between the two eyes).

constexpr double kWallTexelM = 0.01;   // 512 x 256 texels: 5.12 m x 2.56 m before it repeats
constexpr double kFloorTexelM = 0.02;  // 512 x 512: 10.24 m square
constexpr int kMipLevels = 5;

// The straight features of a real building, which the plumb-line calibration
// needs (the texture is noise: it has none). Every edge is drawn with the
// share of the pixel it covers, so that it lies where the geometry puts it to
// a fraction of a pixel and stays straight on the pinhole canvas.
constexpr double kSkirtingM = 0.10;       // a dark skirting board along the foot of every wall
constexpr double kCorniceM = 0.06;        // and a dark band where the wall meets the ceiling
constexpr double kFrameM = 0.07;          // a door frame's width on the wall beside each jamb
constexpr float kSkirtingGrey = 25, kCorniceGrey = 70, kFrameGrey = 45;
constexpr double kTileM = 0.5, kGroutHalfM = 0.008;   // floor tiles and their grout lines
constexpr double kPanelM = 0.6, kPanelGapHalfM = 0.01;  // ceiling panels
constexpr float kGroutShade = 0.2f, kPanelGapShade = 0.45f;  // times the plane's grey

std::vector<cv::Mat> make_tile(unsigned seed, int cols, int rows, double base, double contrast) {
  cv::Mat tile(rows, cols, CV_32F);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      // Octaves of 4, 2 and 1 texels, each periodic over the tile.
      auto octave = [&](unsigned s, int cell) {
        return stereo::value_noise(s, static_cast<double>(x) / cell, static_cast<double>(y) / cell, cols / cell, rows / cell);
      };
      const double n = 0.5 * octave(seed, 4) + 0.35 * octave(seed + 1, 2) + 0.15 * octave(seed + 2, 1);
      tile.at<float>(y, x) = static_cast<float>(base + contrast * n);
    }
  std::vector<cv::Mat> mips{tile};
  for (int level = 1; level < kMipLevels; ++level) {
    cv::Mat smaller;
    cv::pyrDown(mips.back(), smaller, cv::Size(mips.back().cols / 2, mips.back().rows / 2), cv::BORDER_WRAP);
    mips.push_back(smaller);
  }
  return mips;
}

const std::vector<cv::Mat>& wall_tile() {
  static const std::vector<cv::Mat> tile = make_tile(11, 512, 256, stereo::kWallGreyBase, stereo::kWallGreyContrast);
  return tile;
}
const std::vector<cv::Mat>& floor_tile() {
  static const std::vector<cv::Mat> tile = make_tile(99, 512, 512, 55, 80);
  return tile;
}

// Bilinear, wrapping (tile sides are powers of two): (u, v) in texels of the tile's level.
inline float sample(const cv::Mat& tile, double u, double v) {
  const int mask_x = tile.cols - 1, mask_y = tile.rows - 1;
  // floor() by truncation: without SSE4.1 std::floor is a library call per pixel.
  int iu = static_cast<int>(u), iv = static_cast<int>(v);
  iu -= u < iu ? 1 : 0;
  iv -= v < iv ? 1 : 0;
  const float a = static_cast<float>(u - iu), b = static_cast<float>(v - iv);
  const int x0 = iu & mask_x, y0 = iv & mask_y;
  const int x1 = (x0 + 1) & mask_x, y1 = (y0 + 1) & mask_y;
  const float* r0 = tile.ptr<float>(y0);
  const float* r1 = tile.ptr<float>(y1);
  return (r0[x0] * (1 - a) + r0[x1] * a) * (1 - b) + (r1[x0] * (1 - a) + r1[x1] * a) * b;
}

// The share of a pixel covered by a grout line every `pitch` m, `half_width`
// either side: the pixel's footprint on the plane along the axis is `footprint`
// m (box filter).
inline float line_coverage(double x, double pitch, double half_width, double footprint) {
  const double q = x / pitch;
  const double distance = std::abs(q - std::nearbyint(q)) * pitch;
  return static_cast<float>(std::clamp(0.5 + (half_width - distance) / std::max(footprint, 1e-6), 0.0, 1.0));
}

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

// The mip level at which one texel of `texel_m` covers about `footprint_m`.
int mip_level(double footprint_m, double texel_m) {
  if (footprint_m <= texel_m) return 0;
  return std::min(kMipLevels - 1, static_cast<int>(std::log2(footprint_m / texel_m)));
}

double unit_hash(double x, double y, unsigned salt) {
  return stereo::lattice_value(salt, std::lround(x), std::lround(y));
}

// An axis-aligned rectangle in metres: the place the camera stands in.
struct Rect {
  double x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

}  // namespace

struct StereoCamera::Surface {
  double ax, ay, bx, by;  // metres
  double height;
  double albedo;
  double u0;              // texture offset along the surface, metres
  bool building = false;  // a wall of the map: skirting, cornice, door frames
  // Stretches along the surface (metres from a) painted as a door frame.
  std::array<std::pair<double, double>, 2> frames{};
  int frame_count = 0;
};

// The stretches of a wall beside the jambs of the map's doors that end on it:
// where a door frame is painted.
void StereoCamera::add_door_frames(Surface& surface, const map::Map& map) {
  const double ex = surface.bx - surface.ax, ey = surface.by - surface.ay, length = std::hypot(ex, ey);
  if (length < 1e-6) return;
  for (const auto& door : map.doors)
    for (const map::Point& jamb : {door.gap.a, door.gap.b}) {
      const double jx = jamb.x / 1000 - surface.ax, jy = jamb.y / 1000 - surface.ay;
      const double along = (jx * ex + jy * ey) / length, off = std::abs(jx * ey - jy * ex) / length;
      if (off > 0.03 || along < -0.03 || along > length + 0.03 || surface.frame_count == 2) continue;
      surface.frames[static_cast<std::size_t>(surface.frame_count++)] = {along - kFrameM, along + kFrameM};
    }
}

void StereoHeadGeometry::validate() const {
  if (width < 32 || height < 16 || width > 1280 || height > 960)
    throw std::invalid_argument(fmt::format("camera size {}x{}: expected 32x16 to 1280x960", width, height));
  if (width % 4 != 0) throw std::invalid_argument(fmt::format("camera width {}: must be a multiple of 4 (the pyramid halves it twice)", width));
  if (!(focal_px > 10 && focal_px < 10000)) throw std::invalid_argument(fmt::format("camera focal length {} px: expected 10 to 10000", focal_px));
  if (!(baseline_m > 0.005 && baseline_m < 1)) throw std::invalid_argument(fmt::format("camera baseline {} m: expected 0.005 to 1", baseline_m));
  if (!(height_m > 0.05 && height_m < wall_height_m))
    throw std::invalid_argument(fmt::format("camera height {} m: expected above the floor and below the ceiling ({} m)", height_m, wall_height_m));
  if (!(std::abs(tilt_rad) <= 0.6)) throw std::invalid_argument(fmt::format("camera tilt {} rad: at most 0.6 either way", tilt_rad));
  for (const auto* lens : {&left_lens, &right_lens})
    if (lens->width > 0 && !(std::abs(lens->k1) <= 0.5))
      throw std::invalid_argument(fmt::format("lens k1 {}: at most 0.5 either way", lens->k1));
}

stereo::StereoCalibration true_calibration(const StereoHeadGeometry& head) {
  stereo::StereoCalibration c;
  c.image_width = head.width;
  c.image_height = head.height;
  c.left = head.left_lens.width > 0 ? head.left_lens : stereo::LensParams::ideal(head.width, head.height);
  c.right = head.right_lens.width > 0 ? head.right_lens : stereo::LensParams::ideal(head.width, head.height);
  c.geometry.focal_px = head.focal_px;
  c.geometry.baseline_m = head.baseline_m;
  c.geometry.centre_x = (head.width - 1) / 2.0;  // rectification moves the optical centre there
  c.geometry.mount_x = head.forward_m;
  c.geometry.mount_y = head.baseline_m / 2;      // the left eye, the reference camera
  return c;
}

StereoCamera::StereoCamera(StereoHeadGeometry head) : head_(std::move(head)) {
  head_.validate();
  left_.lens = head_.left_lens.width > 0 ? head_.left_lens.scaled_to(head_.width, head_.height)
                                         : stereo::LensParams::ideal(head_.width, head_.height);
  right_.lens = head_.right_lens.width > 0 ? head_.right_lens.scaled_to(head_.width, head_.height)
                                           : stereo::LensParams::ideal(head_.width, head_.height);
  // Level normalised coordinates of every image pixel of both eyes, then the
  // canvas that covers them all.
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  const double ct = std::cos(head_.tilt_rad), st = std::sin(head_.tilt_rad);
  for (Eye* eye : {&left_, &right_}) {
    eye->map_x.create(head_.height, head_.width, CV_32F);
    eye->map_y.create(head_.height, head_.width, CV_32F);
    for (int r = 0; r < head_.height; ++r)
      for (int c = 0; c < head_.width; ++c) {
        // Distorted pixel -> pinhole pixel of the tilted camera -> level ray.
        const cv::Point2d p = stereo::undistort_point(eye->lens, {static_cast<double>(c), static_cast<double>(r)});
        const double xn = (p.x - eye->lens.ox) / head_.focal_px, yn = (p.y - eye->lens.oy) / head_.focal_px;
        const double level_y = yn * ct + st, level_z = -yn * st + ct;
        const double lx = xn / level_z, ly = level_y / level_z;
        eye->map_x.at<float>(r, c) = static_cast<float>(lx);
        eye->map_y.at<float>(r, c) = static_cast<float>(ly);
        min_x = std::min(min_x, lx), max_x = std::max(max_x, lx), min_y = std::min(min_y, ly), max_y = std::max(max_y, ly);
      }
  }
  const double f = head_.focal_px;
  canvas_cx_ = -min_x * f + 2, canvas_cy_ = -min_y * f + 2;
  canvas_size_ = cv::Size(static_cast<int>(std::ceil((max_x - min_x) * f)) + 5, static_cast<int>(std::ceil((max_y - min_y) * f)) + 5);
  for (Eye* eye : {&left_, &right_}) {
    eye->map_x = eye->map_x * f + canvas_cx_;
    eye->map_y = eye->map_y * f + canvas_cy_;
  }
  canvas_.create(canvas_size_, CV_32F);
  // A bank of sensor noise images, picked per frame and eye.
  noise_.create(head_.height * 16, head_.width, CV_32F);
  cv::RNG rng(7);
  rng.fill(noise_, cv::RNG::NORMAL, 0.0, head_.noise_sigma);
}

void StereoCamera::render_canvas(const std::vector<Surface>& surfaces, const World& world, double cam_x, double cam_y,
                                 double heading) {
  const double f = head_.focal_px, h = head_.height_m, ceiling = head_.wall_height_m;
  const double fx = std::cos(heading), fy = std::sin(heading);  // forward
  const double rx = std::sin(heading), ry = -std::cos(heading); // image x to the right
  const auto& walls = wall_tile();
  const auto& floor = floor_tile();  // and, elsewhere in it, the ceiling
  const map::Map& map = world.map();

  // How lit a surface is: rooms by their lights, corridors (and anything
  // outside every place) always.
  auto lighting_at = [&](double x_m, double y_m) {
    const std::string place = map.place_at({x_m * 1000, y_m * 1000});
    if (!place.empty() && map.find_room(place)) return world.light_on(place) ? 1.0 : head_.dark_factor;
    return 1.0;
  };
  // The camera's own place, for the floor and ceiling near it.
  Rect here;
  const std::string place = map.place_at({cam_x * 1000, cam_y * 1000});
  if (const auto* room = map.find_room(place)) {
    here = {room->min.x / 1000, room->min.y / 1000, room->max.x / 1000, room->max.y / 1000};
  } else if (const auto* corridor = map.find_corridor(place)) {
    const auto& l = corridor->centre_line;
    const double half = corridor->width_mm / 2;
    here = {(std::min(l.a.x, l.b.x) - half) / 1000, (std::min(l.a.y, l.b.y) - half) / 1000,
            (std::max(l.a.x, l.b.x) + half) / 1000, (std::max(l.a.y, l.b.y) + half) / 1000};
  }
  const double here_light = lighting_at(cam_x, cam_y);

  // Pass 1, per column: the ray, the surface it meets and the rows that see it.
  columns_.resize(static_cast<std::size_t>(canvas_size_.width));
  for (int c = 0; c < canvas_size_.width; ++c) {
    Column& col = columns_[static_cast<std::size_t>(c)];
    const double xn = (c - canvas_cx_) / f;
    col.dx = fx + xn * rx, col.dy = fy + xn * ry;  // not normalised: depth 1 along the axis
    // The nearest surface along the column's ray; t in depths along the axis.
    double best_t = std::numeric_limits<double>::infinity();
    const Surface* hit = nullptr;
    double hit_s = 0;
    for (const auto& s : surfaces) {
      const double ex = s.bx - s.ax, ey = s.by - s.ay;
      const double denom = col.dx * ey - col.dy * ex;
      if (std::abs(denom) < 1e-12) continue;
      const double qx = s.ax - cam_x, qy = s.ay - cam_y;
      const double t = (qx * ey - qy * ex) / denom;
      const double u = (qx * col.dy - qy * col.dx) / denom;
      if (t <= 1e-4 || u < 0 || u > 1 || t >= best_t) continue;
      best_t = t, hit = &s, hit_s = u * std::hypot(ex, ey);
    }
    col.wall_top = canvas_size_.height, col.wall_bottom = -1;
    col.beyond_light = static_cast<float>(here_light);
    if (!hit) continue;
    col.frame = false;
    for (int k = 0; k < hit->frame_count; ++k)
      col.frame = col.frame || (hit_s >= hit->frames[static_cast<std::size_t>(k)].first &&
                                hit_s <= hit->frames[static_cast<std::size_t>(k)].second);
    const double ray_len = std::hypot(col.dx, col.dy);
    col.level = mip_level(best_t * ray_len / f, kWallTexelM);
    const double texel = kWallTexelM * (1 << col.level);
    col.u = (hit_s + hit->u0) / texel;
    col.v0 = h / texel, col.dv = -best_t / (f * texel);  // v at row r: v0 + (r - cy) dv
    // Step 5 cm back toward the camera: the side of the wall it sees.
    const double back = std::max(0.0, best_t - 0.05 / ray_len);
    const double light = lighting_at(cam_x + back * col.dx, cam_y + back * col.dy);
    col.beyond_light = static_cast<float>(light);
    col.gain = static_cast<float>(hit->albedo * light);
    col.light = static_cast<float>(light);
    // The row where a height z of the surface is seen: h - yn t = z.
    auto row_of = [&](double z) { return canvas_cy_ + f * (h - z) / best_t; };
    col.top_edge = row_of(hit->height), col.bottom_edge = row_of(0);
    const double none = std::numeric_limits<double>::infinity();
    col.skirting_edge = hit->building ? row_of(kSkirtingM) : none;
    col.cornice_edge = hit->building ? row_of(hit->height - kCorniceM) : -none;
    // The rows whose pixel (row +- 0.5) sees some of the surface.
    col.wall_top = std::max(0, static_cast<int>(std::ceil(col.top_edge - 0.5)));
    col.wall_bottom = std::min(canvas_size_.height - 1, static_cast<int>(std::floor(col.bottom_edge + 0.5)));
  }
  // Pass 2, row by row: the floor and ceiling are at one distance per row.
  for (int r = 0; r < canvas_size_.height; ++r) {
    float* out = canvas_.ptr<float>(r);
    const double yn = (r - canvas_cy_) / f;
    const bool horizon = std::abs(yn) < 1e-6, below = yn > 0;
    const double lambda = horizon ? 0 : below ? h / yn : (ceiling - h) / -yn;
    const int level = horizon ? 0 : mip_level(lambda / f * std::sqrt(1 + 1 / (yn * yn)), kFloorTexelM);
    const cv::Mat& plane = floor[level];
    const double scale = 1 / (kFloorTexelM * (1 << level));
    const double ox = below ? 0 : 3.7, oy = below ? 0 : 1.3;  // the ceiling: the same tile elsewhere
    const float plane_gain = below ? 1.0f : 0.5f, plane_bias = below ? 0.0f : 110.0f;
    // Tiles on the floor, panels on the ceiling: a pixel's footprint on the
    // plane is one row along the ray (lambda / (|yn| f) per unit of depth) and
    // one column across it (lambda / f).
    const double pitch = below ? kTileM : kPanelM, line_half = below ? kGroutHalfM : kPanelGapHalfM;
    const float line_shade = below ? kGroutShade : kPanelGapShade;
    const double along = horizon ? 0 : lambda / (std::abs(yn) * f), across = lambda / f;
    auto plane_at = [&](const Column& col) -> float {
      if (horizon) return 150 * col.beyond_light;  // the horizon of an open space
      const double px = cam_x + lambda * col.dx, py = cam_y + lambda * col.dy;
      const float light = here.contains(px, py) ? static_cast<float>(here_light) : col.beyond_light;
      const float grey = plane_gain * sample(plane, (px + ox) * scale, (py + oy) * scale) + plane_bias;
      const double foot_x = std::abs(along * col.dx) + std::abs(across * rx);
      const double foot_y = std::abs(along * col.dy) + std::abs(across * ry);
      const float line = std::max(line_coverage(px, pitch, line_half, foot_x), line_coverage(py, pitch, line_half, foot_y));
      return light * lerp(grey, line_shade * grey, line);
    };
    for (int c = 0; c < canvas_size_.width; ++c) {
      const Column& col = columns_[static_cast<std::size_t>(c)];
      if (r < col.wall_top || r > col.wall_bottom) {
        out[c] = plane_at(col);
        continue;
      }
      float wall = col.gain * sample(walls[col.level], col.u, col.v0 + (r - canvas_cy_) * col.dv);
      // Paint over the texture by the share of the pixel (rows r - 0.5 to r + 0.5) each covers.
      auto below_edge = [&](double edge) { return static_cast<float>(std::clamp(r + 0.5 - edge, 0.0, 1.0)); };
      auto above_edge = [&](double edge) { return static_cast<float>(std::clamp(edge - (r - 0.5), 0.0, 1.0)); };
      if (col.frame) wall = kFrameGrey * col.light;  // a frame's edges run down whole columns
      wall = lerp(wall, kSkirtingGrey * col.light, below_edge(col.skirting_edge));
      wall = lerp(wall, kCorniceGrey * col.light, above_edge(col.cornice_edge));
      const double covered = std::min(r + 0.5, col.bottom_edge) - std::max(r - 0.5, col.top_edge);
      out[c] = covered >= 1 ? wall : lerp(plane_at(col), wall, static_cast<float>(std::clamp(covered, 0.0, 1.0)));
    }
  }
}

void StereoCamera::finish(const Eye& eye, cv::Mat& out) {
  cv::remap(canvas_, remapped_, eye.map_x, eye.map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  // A different noise image per frame and eye (16 in the bank).
  const int pick = static_cast<int>((frames_ * 7 + (&eye == &right_ ? 3 : 0)) % 16);
  remapped_ += noise_.rowRange(pick * head_.height, (pick + 1) * head_.height);
  remapped_.convertTo(out, CV_8U);  // saturating
}

stereo::StereoFrame StereoCamera::render(const World& world, const geometry::Pose& robot, double time_s) {
  // Every surface within range, in metres, with its texture placement.
  std::vector<Surface> surfaces;
  const double x = robot.x_mm / 1000, y = robot.y_mm / 1000, th = robot.th_rad;
  const double range_mm = head_.max_range_m * 1000;
  const map::Point centre{robot.x_mm, robot.y_mm};
  auto add = [&](const map::Segment& s, double height, double albedo_base, unsigned salt, bool building = false) {
    if (distance_to_segment(centre, s) > range_mm) return;
    // Placement from the segment's own end points: the same wall looks the
    // same from frame to frame whatever order the world lists it in.
    const bool a_first = s.a.x < s.b.x || (s.a.x == s.b.x && s.a.y < s.b.y);
    const map::Point lo = a_first ? s.a : s.b, hi = a_first ? s.b : s.a;
    const double u0 = 5.12 * unit_hash(lo.x + 7 * hi.x, lo.y + 3 * hi.y, salt);
    const double albedo = albedo_base + 0.15 * unit_hash(lo.x, lo.y, salt + 1);
    Surface surface{lo.x / 1000, lo.y / 1000, hi.x / 1000, hi.y / 1000, height, albedo, u0, building};
    if (building && head_.door_frames) add_door_frames(surface, world.map());
    surfaces.push_back(surface);
  };
  const map::Map& map = world.map();
  for (const auto& line : map.lines) add(line, head_.wall_height_m, 0.85, 1, true);
  const double half = std::max(map.resolution_mm / 2, 10.0);
  for (const auto& p : map.points) {
    add({{p.x - half, p.y}, {p.x + half, p.y}}, head_.wall_height_m, 0.85, 1);
    add({{p.x, p.y - half}, {p.x, p.y + half}}, head_.wall_height_m, 0.85, 1);
  }
  for (const auto& door : map.doors)
    if (!world.door_open(door.name)) add(door.gap, head_.wall_height_m, 0.7, 5);  // the leaf: darker wood
  for (const auto& o : world.obstacles()) {
    const map::Point a = o.min, b{o.max.x, o.min.y}, c = o.max, e{o.min.x, o.max.y};
    for (const map::Segment& s : {map::Segment{a, b}, map::Segment{b, c}, map::Segment{c, e}, map::Segment{e, a}})
      add(s, head_.obstacle_height_m, 0.6, 9);
  }
  for (const auto& panel : world.panels()) add(panel.surface, head_.obstacle_height_m, 0.6, 9);

  stereo::StereoFrame frame;
  frame.timestamp_s = time_s;
  // The left eye baseline/2 to the left of the head's centre, the right one to its right.
  const double head_x = x + head_.forward_m * std::cos(th), head_y = y + head_.forward_m * std::sin(th);
  const double half_base = head_.baseline_m / 2;
  const double left_x = head_x - half_base * std::sin(th), left_y = head_y + half_base * std::cos(th);
  const double right_x = head_x + half_base * std::sin(th), right_y = head_y - half_base * std::cos(th);
  render_canvas(surfaces, world, left_x, left_y, th);
  finish(left_, frame.left);
  render_canvas(surfaces, world, right_x, right_y, th);
  finish(right_, frame.right);
  ++frames_;
  return frame;
}

}  // namespace tino::sim
