#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tino::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180;

Pose2 start_pose(const World& world, const SimulationOptions& options) {
  if (options.start) return *options.start;
  if (auto home = world.map().robot_home()) return {home->x_mm, home->y_mm, home->th_deg * kDegToRad};
  return {};
}

std::int16_t clamp16(double v) { return static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)); }

}  // namespace

Simulation::Simulation(World world, pioneer::RobotParams params, Scenario scenario, SimulationOptions options)
    : params_(std::move(params)),
      world_(std::move(world)),
      scenario_(std::move(scenario)),
      options_(std::move(options)),
      drive_(params_, start_pose(world_, options_)),
      sonar_(params_, options_.sonar, options_.seed),
      recorder_(options_.trace_path) {
  apply_initial(scenario_, world_);
  std::stable_sort(scenario_.door_changes.begin(), scenario_.door_changes.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  // A robot powered on here counts its odometry from here.
  odometry_origin_ = drive_.state().pose;
  recorder_.record({0, drive_.state().pose, odometry(), 0, 0, false});
}

pioneer::RobotIdentity Simulation::identity() const { return {options_.robot_name, "Pioneer", params_.subclass}; }

Pose2 Simulation::odometry() const { return odometry_; }

void Simulation::command(const pioneer::DecodedCommand& cmd) {
  using pioneer::Command;
  const int arg = cmd.integer.value_or(0);
  auto& limits = drive_.limits();
  switch (static_cast<Command>(cmd.id)) {
    case Command::enable: drive_.set_motors_enabled(arg != 0); break;
    case Command::seta:
      if (arg > 0) limits.accel_mm_s2 = arg;
      if (arg < 0) limits.decel_mm_s2 = -arg;
      break;
    case Command::setv: if (arg > 0) limits.max_vel_mm_s = std::min<double>(arg, params_.max_vel_mm_s); break;
    case Command::setrv:
      if (arg > 0) limits.max_rot_vel_rad_s = std::min<double>(arg, params_.max_rot_vel_deg_s) * kDegToRad;
      break;
    case Command::setra:
      if (arg > 0) limits.rot_accel_rad_s2 = limits.rot_decel_rad_s2 = arg * kDegToRad;
      break;
    case Command::seto:
      odometry_origin_ = drive_.state().pose;
      odometry_ = {};
      break;
    case Command::move: drive_.move(arg); break;
    case Command::rotate:
    case Command::rvel: drive_.set_rot_vel(arg * kDegToRad); break;
    case Command::vel: drive_.set_vel(arg); break;
    case Command::head: {
      // The robot turns until its odometry reads the heading asked for.
      const double odometric_turn = normalize_angle(arg * kDegToRad - odometry_.th_rad);
      drive_.set_heading(drive_.state().pose.th_rad + odometric_turn / (1 + options_.odometry_turn_error));
      break;
    }
    case Command::dhead: drive_.add_heading(arg * kDegToRad); break;
    case Command::vel2: {
      const auto [left, right] = pioneer::split_vel2(arg);
      drive_.set_wheels(left * params_.vel2_divisor, right * params_.vel2_divisor);
      break;
    }
    case Command::stop: drive_.stop(); break;
    case Command::estop:
      drive_.stop();
      drive_.set_motors_enabled(false);
      drive_.set_motors_enabled(true);
      break;
    case Command::sonar: sonar_on_ = arg != 0; break;
    case Command::sim_reset: {
      drive_.set_pose(start_pose(world_, options_));
      drive_.stop();
      odometry_origin_ = drive_.state().pose;
      odometry_ = {};
      break;
    }
    default: break;  // PULSE and the commands a simulator has nothing to do for
  }
}

void Simulation::apply_door_changes() {
  while (next_change_ < scenario_.door_changes.size() && scenario_.door_changes[next_change_].at_s <= time_s() + 1e-9) {
    const auto& change = scenario_.door_changes[next_change_++];
    world_.set_door_open(change.setting.door, change.setting.open);
    recorder_.note_door_change(time_s(), change.setting);
  }
}

void Simulation::integrate_odometry(const Pose2& before, const Pose2& after) {
  // The step as the wheels measured it: a distance along the mean heading and a turn.
  const double turn = normalize_angle(after.th_rad - before.th_rad);
  const double mid = before.th_rad + turn / 2;
  const double distance = (after.x_mm - before.x_mm) * std::cos(mid) + (after.y_mm - before.y_mm) * std::sin(mid);
  const double measured_turn = turn * (1 + options_.odometry_turn_error);
  const double odo_mid = odometry_.th_rad + measured_turn / 2;
  const double measured = distance * (1 + options_.odometry_distance_error);
  odometry_.x_mm += measured * std::cos(odo_mid);
  odometry_.y_mm += measured * std::sin(odo_mid);
  odometry_.th_rad = normalize_angle(odometry_.th_rad + measured_turn);
}

void Simulation::advance_cycle() {
  const int steps = static_cast<int>(std::lround(kCycleS / kStepS));
  bool stalled = false;
  for (int i = 0; i < steps; ++i) {
    apply_door_changes();
    const Pose2 before = drive_.state().pose;
    drive_.step(kStepS, world_);
    integrate_odometry(before, drive_.state().pose);
    stalled = stalled || drive_.blocked();
    ++steps_;
  }
  const auto& s = drive_.state();
  recorder_.record({time_s(), s.pose, odometry(), s.vel_mm_s, s.rot_vel_rad_s, stalled});
}

pioneer::RawSip Simulation::sip() {
  pioneer::RawSip sip;
  const auto& s = drive_.state();
  const auto odo = odometry();
  sip.id = (std::abs(s.vel_mm_s) > 0 || std::abs(s.rot_vel_rad_s) > 0) ? pioneer::kSipMoving : pioneer::kSipStopped;
  // Position counters are sent modulo 2^16; clients keep 15 bits and unwrap.
  sip.x = static_cast<std::uint16_t>(std::lround(odo.x_mm / params_.dist_conv_mm) & 0xFFFF);
  sip.y = static_cast<std::uint16_t>(std::lround(odo.y_mm / params_.dist_conv_mm) & 0xFFFF);
  const long per_rev = std::lround(params_.angle_units_per_rev());
  long th = std::lround(odo.th_rad / params_.angle_conv_rad) % per_rev;
  if (th >= per_rev / 2) th -= per_rev;
  if (th < -per_rev / 2) th += per_rev;
  sip.theta = static_cast<std::int16_t>(th);
  sip.left_vel = clamp16(s.left_mm_s / params_.vel_conv_mm_s);
  sip.right_vel = clamp16(s.right_mm_s / params_.vel_conv_mm_s);
  const bool p3 = params_.subclass == "p3dx-sh";
  sip.battery_dv = p3 ? 130 : 125;
  sip.stall_bumpers = static_cast<std::uint16_t>((s.left_stall ? 1 : 0) | (s.rear_bumpers << 1) |
                                                 (((s.right_stall ? 1 : 0) | (s.front_bumpers << 1)) << 8));
  sip.flags = static_cast<std::uint16_t>((s.motors_enabled ? pioneer::kFlagMotorsOn : 0) |
                                         (sonar_on_ ? pioneer::kFlagSonarArrays : 0));
  if (sonar_on_) {
    last_sonar_ = sonar_.read(world_, s.pose);
    for (std::size_t i = 0; i < last_sonar_.size() && i < pioneer::kMaxSonarPerSip; ++i)
      sip.sonars.push_back({static_cast<std::uint8_t>(i),
                            static_cast<std::uint16_t>(std::min(65535L, std::lround(last_sonar_[i] / params_.range_conv_mm)))});
  }
  if (p3) {
    // The tail as MobileSim's successor sends it (see the doc's capture).
    auto& t = sip.tail;
    t.grip = 0; t.analog_port = 0; t.analog = 0; t.digin = 0xFF; t.digout = 0xFF;
    t.battery_x10 = 130; t.charge_state = 0;
    t.rot_vel_x10 = clamp16(s.rot_vel_rad_s / kDegToRad * 10);
    t.fault_flags = 0; t.lat_vel = 0; t.temperature = -127; t.state_of_charge = 0;
  }
  return sip;
}

}  // namespace tino::sim
