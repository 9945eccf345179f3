#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

namespace tino::sim {
namespace {

geometry::Pose start_pose(const World& world, const SimulationOptions& options) {
  if (options.start) return *options.start;
  if (auto home = world.map().robot_home()) return {home->x_mm, home->y_mm, geometry::deg_to_rad(home->th_deg)};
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
  std::stable_sort(scenario_.light_changes.begin(), scenario_.light_changes.end(),
                   [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  // A robot powered on here counts its odometry from here.
  odometry_origin_ = drive_.state().pose;
  recorder_.record({0, drive_.state().pose, odometry(), 0, 0, false});
}

pioneer::RobotIdentity Simulation::identity() const { return {options_.robot_name, "Pioneer", params_.subclass}; }

geometry::Pose Simulation::odometry() const { return odometry_; }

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
      if (arg > 0) limits.max_rot_vel_rad_s = geometry::deg_to_rad(std::min<double>(arg, params_.max_rot_vel_deg_s));
      break;
    case Command::setra:
      if (arg > 0) limits.rot_accel_rad_s2 = limits.rot_decel_rad_s2 = geometry::deg_to_rad(arg);
      break;
    case Command::seto:
      odometry_origin_ = drive_.state().pose;
      odometry_ = {};
      break;
    case Command::move: drive_.move(arg); break;
    case Command::rotate:
    case Command::rvel: drive_.set_rot_vel(geometry::deg_to_rad(arg)); break;
    case Command::vel: drive_.set_vel(arg); break;
    case Command::head: {
      // The robot turns until its odometry reads the heading asked for.
      const double odometric_turn = geometry::normalise_angle(geometry::deg_to_rad(arg) - odometry_.th_rad);
      drive_.set_heading(drive_.state().pose.th_rad + odometric_turn / (1 + options_.odometry_turn_error));
      break;
    }
    case Command::dhead: drive_.add_heading(geometry::deg_to_rad(arg)); break;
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
    case Command::gripper: gripper_.command(arg); break;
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

void Simulation::apply_scheduled_changes() {
  const auto& doors = scenario_.door_changes;
  while (next_door_change_ < doors.size() && doors[next_door_change_].at_s <= time_s() + 1e-9) {
    const auto& change = doors[next_door_change_++];
    world_.set_door_open(change.setting.door, change.setting.open);
    recorder_.note_door_change(time_s(), change.setting);
  }
  const auto& lights = scenario_.light_changes;
  while (next_light_change_ < lights.size() && lights[next_light_change_].at_s <= time_s() + 1e-9) {
    const auto& change = lights[next_light_change_++];
    world_.set_light_on(change.setting.room, change.setting.on);
  }
}

pioneer::RobotConfig Simulation::config() const {
  pioneer::RobotConfig c;
  c.subclass = params_.subclass;
  c.serial = "SIM";  // how ARIA tells a simulator (ArRobotConnector::getRemoteIsSim)
  c.name = options_.robot_name;
  c.rot_vel_top = static_cast<int>(params_.max_rot_vel_deg_s);
  c.trans_vel_top = static_cast<int>(params_.max_vel_mm_s);
  const auto& limits = drive_.limits();
  c.rot_accel_top = c.rot_accel = static_cast<int>(std::lround(geometry::rad_to_deg(limits.rot_accel_rad_s2)));
  c.rot_decel = static_cast<int>(std::lround(geometry::rad_to_deg(limits.rot_decel_rad_s2)));
  c.trans_accel_top = c.trans_accel = static_cast<int>(std::lround(limits.accel_mm_s2));
  c.trans_decel = static_cast<int>(std::lround(limits.decel_mm_s2));
  c.rot_vel_max = static_cast<int>(std::lround(geometry::rad_to_deg(limits.max_rot_vel_rad_s)));
  c.trans_vel_max = static_cast<int>(std::lround(limits.max_vel_mm_s));
  c.has_gripper = true;
  c.rear_sonar = params_.sonars.size() > 8;
  return c;
}

pioneer::SimStat Simulation::sim_stat() const {
  const auto& pose = drive_.state().pose;
  pioneer::SimStat s;
  s.true_x_mm = static_cast<std::int32_t>(std::lround(pose.x_mm));
  s.true_y_mm = static_cast<std::int32_t>(std::lround(pose.y_mm));
  s.true_th_deg = static_cast<std::int32_t>(std::lround(geometry::rad_to_deg(geometry::normalise_angle(pose.th_rad))));
  return s;
}

std::uint8_t Simulation::gripper_switches() const {
  return pioneer::encode_gripper_switches(gripper_.switches(world_, drive_.state().pose));
}

void Simulation::set_true_pose(const pioneer::TruePose& pose) {
  drive_.set_pose({static_cast<double>(pose.x_mm), static_cast<double>(pose.y_mm), geometry::deg_to_rad(pose.th_deg)});
}

void Simulation::integrate_odometry(const geometry::Pose& before, const geometry::Pose& after) {
  // The step as the wheels measured it: a distance along the mean heading and a turn.
  const double turn = geometry::normalise_angle(after.th_rad - before.th_rad);
  const double mid = before.th_rad + turn / 2;
  const double distance = (after.x_mm - before.x_mm) * std::cos(mid) + (after.y_mm - before.y_mm) * std::sin(mid);
  const double measured_turn = turn * (1 + options_.odometry_turn_error);
  const double odo_mid = odometry_.th_rad + measured_turn / 2;
  const double measured = distance * (1 + options_.odometry_distance_error);
  odometry_.x_mm += measured * std::cos(odo_mid);
  odometry_.y_mm += measured * std::sin(odo_mid);
  odometry_.th_rad = geometry::normalise_angle(odometry_.th_rad + measured_turn);
}

void Simulation::advance_cycle() {
  const int steps = static_cast<int>(std::lround(geometry::kCycleS / kStepS));
  bool stalled = false;
  for (int i = 0; i < steps; ++i) {
    apply_scheduled_changes();
    const geometry::Pose before = drive_.state().pose;
    drive_.step(kStepS, world_);
    gripper_.step(kStepS, world_, drive_.state().pose);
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
  // The tail's first five bytes for every subclass: the gripper's switches
  // (in both bytes ARIA might read them from, see pioneer/gripper.hpp) and
  // the photocell on the analog input. The rest as MobileSim's successor
  // sends it for a P3-DX (the doc's capture); a Pioneer 1 stops there.
  auto& t = sip.tail;
  const std::uint8_t switches = gripper_switches();
  t.grip = switches; t.analog_port = switches;
  t.analog = photocell_reading(world_, s.pose);
  t.digin = 0xFF; t.digout = 0xFF;
  if (p3) {
    t.battery_x10 = 130; t.charge_state = 0;
    t.rot_vel_x10 = clamp16(geometry::rad_to_deg(s.rot_vel_rad_s) * 10);
    t.fault_flags = 0; t.lat_vel = 0; t.temperature = -127; t.state_of_charge = 0;
  }
  return sip;
}

}  // namespace tino::sim
