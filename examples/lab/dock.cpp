#include "dock.hpp"

#include <cmath>

#include <fmt/format.h>

#include "behaviors/register_behaviors.hpp"
#include "geometry/geometry.hpp"

namespace lab {

namespace {

constexpr double facing_tolerance_rad = 0.1;  // about 6 degrees
constexpr std::uint64_t facing_budget_cycles = tino::geometry::seconds_to_cycles(10);  // to turn on the spot

tino::executor::Tick ended(tino::executor::Progress progress, std::string why = {}) {
  tino::executor::Tick tick;
  tick.progress = progress;
  tick.why = std::move(why);
  return tick;
}

}  // namespace

Dock::Dock(const tino::behaviors::BehaviorContext& context, tino::map::Point bench, std::string room)
    : MotionBehavior(context.lps, context.blender, context.tuning, context.lps.distance_to(bench)),
      bench_(bench),
      room_(std::move(room)) {}

tino::executor::Tick Dock::step() {
  using tino::executor::Progress;
  if (!at_bench_) {
    if (auto stop = give_up(fmt::format("docking in {}", room_))) return *stop;
    if (lps_.distance_to(bench_) >= tuning_.reached_mm) {
      blender_.want_goal(bench_);
      blender_.want_avoid();
      return {};
    }
    at_bench_ = true;
  }
  const tino::map::Point east{bench_.x + 1000, bench_.y};
  if (std::abs(lps_.bearing_to(east)) < facing_tolerance_rad) return ended(Progress::succeeded);
  if (++facing_cycles_ > facing_budget_cycles)
    return ended(Progress::failed, fmt::format("docking in {}: not facing the bench after {:.0f} s", room_, tino::geometry::cycles_to_seconds(facing_budget_cycles)));
  blender_.want_face(east);
  return {};
}

}  // namespace lab

// The lab's vocabulary: tino_add_vocabulary(lab_behaviors NAME lab) writes its
// manifest from this, and tino_add_robot registers it in lab-robot.
TINO_REGISTER_BEHAVIORS(lab, vocabulary) {
  using tino::behaviors::ArtifactKind;
  vocabulary.add({"Dock", {{"room", {ArtifactKind::room}}}, false, "drive to the bench at the room's centre and face east"},
                 [](const tino::behaviors::BehaviorContext& context, const std::vector<tino::behaviors::Argument>& arguments) {
                   const std::string& room = arguments[0].name;
                   return std::make_unique<lab::Dock>(context, tino::behaviors::place_point(context.map(), room), room);
                 });
}
