#pragma once
// What a stereo head tells the behaviors, without OpenCV: the interpretation
// of the newest range line through a doorway, and whether the head works.
// It also reports how bright its images are, for DetectLight. The implementation (stereo_perception.hpp, library tino_stereo_behaviors)
// runs the stereo pipeline on a FrameSource; a robot without a camera has
// none, and the stereo behaviors fail with that reason.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "behaviors/lps.hpp"

namespace tino::behaviors {

enum class DoorSeen { open, closed, unknown };

struct DoorwayLook {
  DoorSeen seen = DoorSeen::unknown;
  int columns = 0;                  // range-line columns whose rays cross the doorway
  int beyond = 0, on_line = 0, in_front = 0, invalid = 0;
  double confidence = 0;            // agreement x coverage, 0 to 1
};

enum class LightSeen { on, off, unknown };

class StereoHead {
 public:
  virtual ~StereoHead() = default;
  // The robot cycle of the newest range line (0: none yet).
  virtual std::uint64_t scan_cycle() const = 0;
  // Why the head gives nothing ("" while it works): no stream, the camera
  // stopped, a malformed stream, images of the wrong size.
  virtual std::string fault() const = 0;
  // The newest range line read across the doorway between two jambs (robot frame, mm).
  virtual DoorwayLook look_through(Local jamb_a, Local jamb_b) const = 0;
  // Mean grey level (0-255) of the newest left image.
  virtual std::optional<double> brightness() const = 0;
  // Whether the newest left image shows a lit room (section 8.2's routine).
  virtual LightSeen light_seen() const = 0;
  // The newest range line's surfaces (robot frame, mm, from the robot's
  // centre): what the LPS keeps beside the sonar echoes.
  virtual const std::vector<Local>& range_points() const = 0;
  // The controller's cycle `robot_cycle` begins: a head fed from another
  // thread takes up its newest frame here, so that every behavior of the
  // cycle reads the same one. A head updated by its caller ignores it.
  virtual void begin_cycle(std::uint64_t robot_cycle) { (void)robot_cycle; }
};

}  // namespace tino::behaviors
