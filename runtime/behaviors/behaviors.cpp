#include "geometry/geometry.hpp"
#include "behaviors/behaviors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace tino::behaviors {

using executor::Progress;
using executor::Tick;

namespace {

using tino::geometry::deg_to_rad;

double distance(map::Point a, map::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The carrot: the point `lookahead` ahead of the robot's projection on the
// axis from->to, never past `to`. Chasing it keeps the robot on the axis.
map::Point carrot(map::Point robot, map::Point from, map::Point to, double lookahead) {
  const map::Point on_axis = project(robot, {from, to});
  const double remaining = distance(on_axis, to);
  if (remaining <= lookahead) return to;
  return {on_axis.x + (to.x - on_axis.x) * lookahead / remaining, on_axis.y + (to.y - on_axis.y) * lookahead / remaining};
}

Tick done() { return {Progress::succeeded, false, {}}; }
Tick failed(std::string why) { return {Progress::failed, false, std::move(why)}; }

}  // namespace

MotionBehavior::MotionBehavior(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, double path_mm)
    : lps_(lps), blender_(blender), tuning_(tuning),
      // 20 s, plus the path at 150 mm/s on average: far more than it needs when it works.
      budget_cycles_(200 + static_cast<int>(path_mm / 15)) {}

std::optional<Tick> MotionBehavior::give_up(const std::string& what) {
  ++steps_;
  if (lps_.stalled_cycles() >= tuning_.stall_cycles)
    return failed(fmt::format("{}: stalled for {} cycles at ({:.0f}, {:.0f})", what, lps_.stalled_cycles(),
                              lps_.pose().x_mm, lps_.pose().y_mm));
  if (steps_ > budget_cycles_)
    return failed(fmt::format("{}: not there after {:.1f} s", what, geometry::cycles_to_seconds(budget_cycles_)));
  return std::nullopt;
}

// --- FollowCorridor ---------------------------------------------------------

FollowCorridor::FollowCorridor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning,
                               const map::Corridor& corridor, map::Point target, std::string target_name)
    : MotionBehavior(lps, blender, tuning, lps.distance_to(target)),
      corridor_(corridor), target_(target), target_name_(std::move(target_name)) {}

Tick FollowCorridor::step() {
  if (auto stop = give_up(fmt::format("following {} to {}", corridor_.name, target_name_))) return *stop;
  const map::Point robot = lps_.pose().point();
  const double to_go = distance(robot, target_);
  const map::Point start = project(robot, corridor_.centre_line);
  if (to_go < tuning_.reached_mm) return done();
  // Past the target along the axis and close to it: as good as reached.
  if (to_go < 2 * tuning_.reached_mm && std::abs(lps_.bearing_to(target_)) > deg_to_rad(100)) return done();
  const map::Point ahead = to_go <= tuning_.lookahead_mm ? target_ : carrot(start, start, target_, tuning_.lookahead_mm);
  blender_.want_goal(ahead);
  blender_.want_avoid();
  return {};
}

// --- PassDoor ---------------------------------------------------------------

PassDoor::PassDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage,
                   bool entering)
    : MotionBehavior(lps, blender, tuning, distance(passage.outside, passage.inside)),
      passage_(passage), from_(entering ? passage.outside : passage.inside), to_(entering ? passage.inside : passage.outside) {}

Tick PassDoor::step() {
  const auto& door = *passage_.door;
  if (auto stop = give_up(fmt::format("passing {}", door.name))) return *stop;
  const map::Point robot = lps_.pose().point();
  const double to_go = distance(robot, to_);
  if (to_go < tuning_.door_reached_mm) return done();
  if (to_go < 2 * tuning_.door_reached_mm && std::abs(lps_.bearing_to(to_)) > deg_to_rad(100)) return done();

  // A closed door is a wall across the gap: facing the gap, the front sonar's
  // echo comes from the gap itself instead of the room beyond.
  const double gap_ahead = (passage_.gap_mid.x - robot.x) * (to_.x - from_.x) / distance(from_, to_) +
                           (passage_.gap_mid.y - robot.y) * (to_.y - from_.y) / distance(from_, to_);
  const SonarEcho* front = lps_.sonar_toward(0, deg_to_rad(10));
  const bool facing_gap = std::abs(lps_.bearing_to(passage_.gap_mid)) < deg_to_rad(15);
  if (front && facing_gap && gap_ahead > 0 && gap_ahead < 1500 && front->echo &&
      front->hit().distance() < gap_ahead + 250) {
    blocked_at_mm_ = front->hit().distance();
    if (++blocked_cycles_ >= tuning_.closed_door_cycles)
      return failed(fmt::format("{} is closed: the sonar sees a wall in its gap {:.0f} mm ahead", door.name, blocked_at_mm_));
  } else {
    blocked_cycles_ = 0;
  }
  // Line up with the door's axis on the spot before driving: a gap leaves a
  // Pioneer 1 little more than 200 mm on either side.
  const map::Point ahead = carrot(robot, from_, to_, tuning_.door_lookahead_mm);
  if (std::abs(lps_.bearing_to(ahead)) > tuning_.door_align_rad) {
    blender_.want_face(ahead);
  } else {
    blender_.want_goal(ahead, 1, tuning_.door_speed_mm_s);
    blender_.want_avoid();
  }
  return {};
}

// --- GoTo, AvoidObstacles ---------------------------------------------------

GoTo::GoTo(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, map::Point target, std::string name)
    : MotionBehavior(lps, blender, tuning, lps.distance_to(target)), target_(target), name_(std::move(name)) {}

Tick GoTo::step() {
  if (auto stop = give_up(fmt::format("going to {}", name_))) return *stop;
  if (lps_.distance_to(target_) < tuning_.reached_mm) return done();
  blender_.want_goal(target_);
  blender_.want_avoid();
  return {};
}

Tick AvoidObstacles::step() {
  blender_.want_avoid();
  return {};
}

// --- SenseDoor --------------------------------------------------------------

// Why sense from the door's axis, a metre away: the echo a sonar returns is
// the nearest of its beam's, so a beam wider than the gap where it reaches it
// meets a jamb and reads an open door as closed. From a room's centre (2.5 m
// from the office's doors) a 25-degree beam is 1.1 m wide at the gap, the gap
// 0.9 m; at a metre it is 0.4 m wide, with room for a few degrees of aim.
SenseDoor::SenseDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage)
    : SenseDoor(lps, blender, tuning, passage, reading_point(lps, passage)) {}

SenseDoor::SenseDoor(const Lps& lps, FuzzyBlender& blender, const BehaviorTuning& tuning, const DoorPassage& passage,
                     std::optional<map::Point> point)
    : MotionBehavior(lps, blender, tuning, point ? lps.distance_to(*point) : 0), passage_(passage), point_(point),
      positioned_(point && within_window(lps.pose().point(), *point)) {}

std::optional<map::Point> SenseDoor::reading_point(const Lps& lps, const DoorPassage& passage) {
  const std::string place = lps.map().place_at(lps.pose().point());
  if (place == passage.door->joins[0]) return passage.outside;
  if (place == passage.door->joins[1]) return passage.inside;
  return std::nullopt;
}

bool SenseDoor::within_window(map::Point robot, map::Point point) const {
  const map::Point off{robot.x - point.x, robot.y - point.y};
  const double along = off.x * passage_.normal.x + off.y * passage_.normal.y;
  const double across = off.x * passage_.normal.y - off.y * passage_.normal.x;
  return std::abs(along) <= tuning_.sense_window_along_mm && std::abs(across) <= tuning_.sense_window_across_mm;
}

double SenseDoor::aim_error(const SonarEcho& sonar) const {
  const map::Point sensor = lps_.to_map(sonar.sensor);
  const map::Point gap = passage_.gap_mid;
  return geometry::normalise_angle(std::atan2(gap.y - sensor.y, gap.x - sensor.x) - (lps_.pose().th_rad + sonar.heading_rad));
}

const SonarEcho* SenseDoor::aiming_sonar() const {
  const auto& sonars = lps_.sonars();
  const auto best = std::min_element(sonars.begin(), sonars.end(), [this](const SonarEcho& a, const SonarEcho& b) {
    return std::abs(aim_error(a)) < std::abs(aim_error(b));
  });
  return best == sonars.end() ? nullptr : &*best;
}

Tick SenseDoor::step() {
  const auto& door = *passage_.door;
  if (auto stop = give_up(fmt::format("sensing {}", door.name))) return *stop;
  if (!point_) {
    const std::string place = lps_.map().place_at(lps_.pose().point());
    return failed(fmt::format("{} joins {} and {}, and the robot is in {}", door.name, door.joins[0], door.joins[1],
                              place.empty() ? "neither" : place));
  }
  const geometry::Pose& pose = lps_.pose();
  if (!positioned_) {
    if (lps_.distance_to(*point_) >= tuning_.reached_mm) {
      blender_.want_goal(*point_);
      blender_.want_avoid();
      return {};
    }
    positioned_ = true;
  }
  const SonarEcho* sonar = aiming_sonar();
  if (!sonar) return failed(fmt::format("sensing {}: the robot reports no sonars", door.name));
  if (const double error = aim_error(*sonar); std::abs(error) > tuning_.sense_aim_rad) {
    readings_.clear();
    const double wanted = pose.th_rad + error;
    blender_.want_face({pose.x_mm + 1000 * std::cos(wanted), pose.y_mm + 1000 * std::sin(wanted)});
    return {};
  }
  // Read only standing still, and each ping once (a Pioneer 1 fires its sonars in turn).
  if (std::abs(lps_.vel_mm_s()) > 30 || !sonar->fresh || lps_.cycle() == last_cycle_) return {};
  last_cycle_ = lps_.cycle();
  readings_.push_back(sonar->echo ? sonar->range_mm : lps_.body().max_sonar_range_mm);
  if (static_cast<int>(readings_.size()) < tuning_.sense_samples) return {};

  auto sorted = readings_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const map::Point sensor = lps_.to_map(sonar->sensor);
  const double to_gap = std::hypot(passage_.gap_mid.x - sensor.x, passage_.gap_mid.y - sensor.y);
  return {Progress::succeeded, median > to_gap + tuning_.sense_open_margin_mm, {}};
}

}  // namespace tino::behaviors
