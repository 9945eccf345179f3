#pragma once
// The simulated stereo head: the left and right images a camera pair on the
// robot would see of the simulator's world (walls, closed doors, obstacles,
// floor and ceiling, rooms lit or dark), through the lens distortion the
// plumb-line calibration estimates. Fast enough to render every SIP at many
// times real time: the walls are vertical, so one ray per column of a level
// pinhole canvas finds the surface of every row; the head's tilt and the
// lens become one precomputed cv::remap from that canvas to each image.
// Needs OpenCV, so it is its own library (tino_sim_camera): tino_sim_core
// stays free of it.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/diff_drive.hpp"
#include "sim/world.hpp"
#include "stereo/calibration_file.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/lens.hpp"

namespace tino::sim {

// The head's geometry. The defaults are the thesis's STH-V1 as the pipeline
// runs it (chapter 7): 320x120, f = 240 px, Tx = 9 cm.
struct StereoHeadGeometry {
  int width = 320, height = 120;   // 320x240 gives the full frame, 320x120 the band the pipeline uses
  double focal_px = 240;
  double baseline_m = 0.09;
  double height_m = 0.6;           // optical centres above the floor
  double tilt_rad = 0;             // downward positive
  double forward_m = 0.1;          // the head's centre ahead of the robot's centre
  // Distortion applied when rendering, in the thesis's model (k1 > 0 barrel,
  // radius in half-widths; width 0 = none).
  stereo::LensParams left_lens, right_lens;
  double noise_sigma = 1.5;        // grey levels of sensor noise
  double dark_factor = 0.25;       // a dark room's surfaces, against a lit one's
  double wall_height_m = 2.5;      // walls and closed doors; also the ceiling's height
  double obstacle_height_m = 1.0;  // --obstacle boxes
  double max_range_m = 15;         // walls farther away are not drawn (ceiling colour)
  // Door frames painted beside the jambs: straight vertical lines for the
  // plumb-line calibration. Off by default: with them the panel avoidance
  // mission ranges phantoms near Door4 and fails (docs/stereo.md, not yet understood).
  bool door_frames = false;

  // Throws std::invalid_argument for a size, focal length, baseline, height
  // or tilt the renderer cannot use, naming it.
  void validate() const;
};

// The calibration of this head as the pipeline needs it: the lenses the
// renderer applies, the geometry, the left camera's mount on the robot. The
// truth a calibration run should recover.
stereo::StereoCalibration true_calibration(const StereoHeadGeometry& head);

class StereoCamera {
 public:
  // Throws std::invalid_argument (StereoHeadGeometry::validate).
  explicit StereoCamera(StereoHeadGeometry head);

  // Both images for the robot at `robot` (map frame, mm) in `world` now.
  // Grey 8-bit, head.width x head.height; the timestamp is `time_s`.
  stereo::StereoFrame render(const World& world, const geometry::Pose& robot, double time_s);
  const StereoHeadGeometry& head() const { return head_; }

 private:
  struct Eye {
    stereo::LensParams lens;
    cv::Mat map_x, map_y;  // image pixel -> canvas pixel (CV_32F)
  };
  struct Surface;  // a wall segment in metres, with its texture placement
  // One canvas column's ray and what it meets.
  struct Column {
    double dx = 0, dy = 0;     // the ray's horizontal direction per unit of depth
    int wall_top = 0, wall_bottom = -1;  // canvas rows that see some of the surface
    double top_edge = 0, bottom_edge = 0;  // the surface's top and foot, in fractional canvas rows
    // The top of the skirting and the foot of the cornice (fractional rows;
    // +-infinity where the surface has none), and whether a door frame is hit.
    double skirting_edge = 0, cornice_edge = 0;
    bool frame = false;
    int level = 0;             // its texture's mip level
    double u = 0, v0 = 0, dv = 0;
    float gain = 1, light = 1, beyond_light = 1;
  };
  static void add_door_frames(Surface& surface, const map::Map& map);
  void render_canvas(const std::vector<Surface>& surfaces, const World& world, double cam_x, double cam_y,
                     double heading);
  void finish(const Eye& eye, cv::Mat& out);

  StereoHeadGeometry head_;
  Eye left_, right_;
  // The level pinhole canvas both eyes sample: its size and principal point.
  cv::Size canvas_size_;
  double canvas_cx_ = 0, canvas_cy_ = 0;
  std::vector<Column> columns_;
  cv::Mat canvas_, remapped_, noise_;
  std::uint64_t frames_ = 0;
};

}  // namespace tino::sim
