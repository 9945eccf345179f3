#pragma once
// The behaviors the office KB binds its actions to, as running behaviors for
// the executor. Each cycle a behavior reads the LPS, switches on the fuzzy
// behaviors it is made of (goal seeking towards an artifact, facing, obstacle
// avoidance) in the blender, and says whether its goal is reached or it must
// give up: stalled for a second, out of time, or (EnterDoor, ExitDoor) the
// sonar sees a wall across the gap.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "behaviors/artifacts.hpp"
#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

struct BehaviorTuning {
  double reached_mm = 120;        // goal tolerance for corridor and place targets
  double door_reached_mm = 250;   // for the point beyond a door
  double door_depth_mm = 1000;    // how far beyond the gap EnterDoor/ExitDoor go
  double lookahead_mm = 1500;     // the carrot on a corridor's axis
  double door_lookahead_mm = 600; // the carrot on a door's axis
  double door_speed_mm_s = 250;   // through a gap
  double door_align_rad = 0.44;   // 25 degrees: farther off the door's axis, turn on the spot first
  int stall_cycles = 10;          // a second of robot time
  int closed_door_cycles = 5;     // readings in a row that see the gap blocked
  int sense_samples = 5;          // sonar readings voted on by SenseDoor
  double sense_open_margin_mm = 500;  // farther than the gap by this: it is open
  // SenseDoor reads from the door's axis, this far from the gap (on a
  // corridor's side: its centre line), where a 25-degree sonar beam still
  // passes through a 0.9 m gap without meeting its jambs.
  double sense_standoff_mm = 1000;
  double sense_window_along_mm = 300;   // already this close to that point along the axis,
  double sense_window_across_mm = 150;  // and to the axis: it reads where it is
  double sense_aim_rad = 0.07;          // 4 degrees: the sonar's axis this close to the gap's middle
};

// Shared by the motion behaviors: stall and time limits.
class MotionBehavior : public executor::RunningBehavior {
 protected:
  MotionBehavior(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, double path_mm);
  // A failure tick when stalled or out of time, nothing otherwise.
  std::optional<executor::Tick> give_up(const std::string& what);

  const Lps& lps_;
  FuzzyBlender& blender_;
  const BehaviorTuning& tuning_;
  int steps_ = 0;
  int budget_cycles_ = 0;
};

// FollowCorridor(from, to): along `from`'s centre line to the approach point of
// door `to` or to the junction with corridor `to`, avoiding what the sonars see.
class FollowCorridor final : public MotionBehavior {
 public:
  FollowCorridor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const map::Corridor& corridor,
                 map::Point target, std::string target_name);
  executor::Tick step() override;
  map::Point target() const { return target_; }

 private:
  const map::Corridor& corridor_;
  map::Point target_;
  std::string target_name_;
};

// EnterDoor(door) / ExitDoor(door): along the door's axis through the gap to a
// point beyond it; fails when the sonar sees the gap blocked.
class PassDoor final : public MotionBehavior {
 public:
  PassDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage, bool entering);
  executor::Tick step() override;
  map::Point target() const { return to_; }

 private:
  DoorPassage passage_;
  map::Point from_, to_;
  int blocked_cycles_ = 0;
  double blocked_at_mm_ = 0;
};

// GoTo(place): straight to a room's centre, a corridor's middle or a door's gap.
class GoTo final : public MotionBehavior {
 public:
  GoTo(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, map::Point target, std::string name);
  executor::Tick step() override;

 private:
  map::Point target_;
  std::string name_;
};

// AvoidObstacles(): only the avoidance rules, for as long as it runs (noblock).
class AvoidObstacles final : public executor::RunningBehavior {
 public:
  explicit AvoidObstacles(FuzzyBlender& blender) : blender_(blender) {}
  executor::Tick step() override;

 private:
  FuzzyBlender& blender_;
};

// SenseDoor(door): is the door open? From either place the door joins: goes
// to the point on the door's axis `sense_standoff_mm` from the gap on its own
// side (unless it is there already), turns until the sonar nearest to it
// points at the gap's middle, stands still, and votes over a few readings:
// open when the echo comes from well beyond the gap. Fails when the robot is
// in neither of the door's places.
class SenseDoor final : public MotionBehavior {
 public:
  // `passage` is the door's, `sense_standoff_mm` deep on either side.
  SenseDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage);
  executor::Tick step() override;

 private:
  SenseDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage,
            std::optional<map::Point> point);
  // The reading point on the robot's side, or nothing when the robot is in
  // neither of the door's places.
  static std::optional<map::Point> reading_point(const Lps& lps, const DoorPassage& passage);
  bool within_window(map::Point robot, map::Point point) const;
  // How far `sonar` must turn to point at the gap's middle (signed, radians).
  double aim_error(const SonarEcho& sonar) const;
  // The transducer the least turn points at the gap (none when the robot
  // reports no sonars).
  const SonarEcho* aiming_sonar() const;

  DoorPassage passage_;
  std::optional<map::Point> point_;
  bool positioned_ = false;
  std::vector<double> readings_;
  std::uint64_t last_cycle_ = 0;
};

}  // namespace tino::behaviors
