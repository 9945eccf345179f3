#pragma once
// What a run leaves behind: a trace of poses (one line per SIP cycle) and an
// SVG picture of the world with the robot's path, like the thesis's
// Figs. 8.2 to 8.4.

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "sim/diff_drive.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace tino::sim {

struct TraceSample {
  double t_s = 0;
  geometry::Pose truth, odometry;
  double vel_mm_s = 0, rot_vel_rad_s = 0;
  bool stall = false;
};

class Recorder {
 public:
  // An empty path writes no trace file; samples are kept for the picture anyway.
  explicit Recorder(const std::string& trace_path);
  void record(const TraceSample& sample);
  void note_door_change(double t_s, const DoorSetting& setting);
  const std::vector<TraceSample>& samples() const { return samples_; }
  const std::vector<DoorChange>& door_changes() const { return changes_; }

 private:
  std::optional<std::ofstream> trace_;
  std::vector<TraceSample> samples_;
  std::vector<DoorChange> changes_;
};

// A stereo range line as the robot placed it (map frame, mm), for the picture.
struct RangeLineDrawing {
  Point robot;
  std::vector<Point> points;
};

// The world at the end of the run and the robot's true path; `range_lines`
// (optional) drawn as dots, each joined to where the robot stood.
std::string render_svg(const World& world, const Recorder& recorder, double robot_radius_mm,
                       const std::vector<RangeLineDrawing>& range_lines = {});
// Returns false (and says why in `error`) if the file cannot be written.
bool write_text_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace tino::sim
