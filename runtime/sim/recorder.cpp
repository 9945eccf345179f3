#include "sim/recorder.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "geometry/geometry.hpp"

namespace tino::sim {

Recorder::Recorder(const std::string& trace_path) {
  if (trace_path.empty()) return;
  trace_.emplace(trace_path);
  if (!*trace_) throw std::runtime_error(fmt::format("cannot write the trace file `{}`", trace_path));
  *trace_ << "# t_s x_mm y_mm th_deg odo_x_mm odo_y_mm odo_th_deg vel_mm_s rot_vel_deg_s stall\n";
}

void Recorder::record(const TraceSample& s) {
  samples_.push_back(s);
  if (!trace_) return;
  constexpr double deg = geometry::rad_to_deg(1);
  *trace_ << fmt::format("{:.3f} {:.1f} {:.1f} {:.2f} {:.1f} {:.1f} {:.2f} {:.1f} {:.2f} {}\n", s.t_s, s.truth.x_mm,
                         s.truth.y_mm, s.truth.th_rad * deg, s.odometry.x_mm, s.odometry.y_mm,
                         s.odometry.th_rad * deg, s.vel_mm_s, s.rot_vel_rad_s * deg, s.stall ? 1 : 0);
  // Flushed every second of simulated time, so a killed run keeps its trace.
  if (samples_.size() % 10 == 0) trace_->flush();
}

void Recorder::note_door_change(double t_s, const DoorSetting& setting) { changes_.push_back({t_s, setting}); }

std::string render_svg(const World& world, const Recorder& recorder, double robot_radius_mm,
                       const std::vector<RangeLineDrawing>& range_lines) {
  // Plain variables, not a structured binding: clang 14 cannot capture those.
  const auto box = world.map().bounds();
  map::Point lo = box.first, hi = box.second;
  for (const auto& s : recorder.samples()) {
    lo = {std::min(lo.x, s.truth.x_mm), std::min(lo.y, s.truth.y_mm)};
    hi = {std::max(hi.x, s.truth.x_mm), std::max(hi.y, s.truth.y_mm)};
  }
  const double margin = 500;
  lo = {lo.x - margin, lo.y - margin};
  hi = {hi.x + margin, hi.y + margin};
  const double w = hi.x - lo.x, h = hi.y - lo.y;
  const double scale = 1000.0 / std::max(w, h);  // about 1000 px on the long side
  // SVG's y grows downward; the map's upward.
  const auto X = [&](double x) { return (x - lo.x) * scale; };
  const auto Y = [&](double y) { return (hi.y - y) * scale; };
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      w * scale, h * scale + 40, w * scale, h * scale + 40);
  const auto line = [&](const Segment& s, std::string_view style) {
    out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" {}/>\n", X(s.a.x), Y(s.a.y),
                       X(s.b.x), Y(s.b.y), style);
  };
  for (const auto& r : world.map().rooms)
    out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f4f1e8\"/>\n",
                       X(r.min.x), Y(r.max.y), (r.max.x - r.min.x) * scale, (r.max.y - r.min.y) * scale);
  for (const auto& s : world.map().lines) line(s, "stroke=\"black\" stroke-width=\"3\"");
  for (const auto& p : world.map().points)
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"1.5\" fill=\"black\"/>\n", X(p.x), Y(p.y));
  for (const auto& o : world.obstacles())
    out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#888\"/>\n", X(o.min.x),
                       Y(o.max.y), (o.max.x - o.min.x) * scale, (o.max.y - o.min.y) * scale);
  for (const auto& p : world.panels()) line(p.surface, "stroke=\"#666\" stroke-width=\"4\"");
  for (const auto& range_line : range_lines) {
    if (range_line.points.empty()) continue;
    const Point& first = range_line.points.front();
    const Point& last = range_line.points.back();
    out += fmt::format("<polygon points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"#e0a020\" fill-opacity=\"0.08\"/>\n",
                       X(range_line.robot.x), Y(range_line.robot.y), X(first.x), Y(first.y), X(last.x), Y(last.y));
    for (const Point& p : range_line.points)
      out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"1.2\" fill=\"#d07000\"/>\n", X(p.x), Y(p.y));
  }
  for (const auto& d : world.map().doors) {
    const bool open = world.door_open(d.name);
    line(d.gap, open ? "stroke=\"#2a2\" stroke-width=\"2\" stroke-dasharray=\"4 3\""
                     : "stroke=\"#c22\" stroke-width=\"5\"");
    const auto m = d.gap.midpoint();
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"{}\">{} ({})</text>\n", X(m.x) + 4,
                       Y(m.y) - 4, open ? "#2a2" : "#c22", d.name, open ? "open" : "closed");
  }
  // Lamps (yellow when lit, at the end of the run) and packages where they lie.
  for (const auto& [room, where] : world.lamps()) {
    const bool on = world.light_on(room);
    out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"7\" fill=\"{}\" stroke=\"#886\"/>\n"
                       "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#886\">{} light {}</text>\n",
                       X(where.x), Y(where.y), on ? "#fd3" : "#ddd", X(where.x) + 9, Y(where.y) + 4, room, on ? "on" : "off");
  }
  for (const auto& [name, where] : world.packages()) {
    if (!where) continue;  // held: drawn with the robot's end pose
    out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"#a0522d\"/>\n"
                       "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" fill=\"#a0522d\">{}</text>\n",
                       X(where->x) - 5, Y(where->y) - 5, X(where->x) + 8, Y(where->y) + 12, name);
  }
  for (const auto& r : world.map().rooms) {
    const map::Point c{(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2};
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" text-anchor=\"middle\">{}</text>\n", X(c.x),
                       Y(c.y), r.name);
  }
  for (const auto& c : world.map().corridors) {
    const auto m = c.centre_line.midpoint();
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" fill=\"#555\" text-anchor=\"middle\">{}</text>\n",
                       X(m.x), Y(m.y), c.name);
  }
  const auto& samples = recorder.samples();
  if (!samples.empty()) {
    out += "<polyline fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"2\" points=\"";
    for (const auto& s : samples) out += fmt::format("{:.1f},{:.1f} ", X(s.truth.x_mm), Y(s.truth.y_mm));
    out += "\"/>\n";
    for (const auto* s : {&samples.front(), &samples.back()}) {
      const auto& p = s->truth;
      out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"{}\"/>\n", X(p.x_mm),
                         Y(p.y_mm), robot_radius_mm * scale, s == &samples.front() ? "#1f5fbf" : "#000");
      line({{p.x_mm, p.y_mm},
            {p.x_mm + robot_radius_mm * std::cos(p.th_rad), p.y_mm + robot_radius_mm * std::sin(p.th_rad)}},
           "stroke=\"#000\"");
    }
  }
  std::string legend = fmt::format("{:.1f} s simulated", samples.empty() ? 0.0 : samples.back().t_s);
  for (const auto& c : recorder.door_changes())
    legend += fmt::format("; {} {} at {:.1f} s", c.setting.door, c.setting.open ? "opened" : "closed", c.at_s);
  out += fmt::format("<text x=\"8\" y=\"{:.0f}\" font-size=\"13\">{}</text>\n</svg>\n", h * scale + 25, legend);
  return out;
}

bool write_text_file(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    error = fmt::format("cannot write `{}`", path);
    return false;
  }
  out << text;
  if (!out) {
    error = fmt::format("error while writing `{}`", path);
    return false;
  }
  return true;
}

}  // namespace tino::sim
