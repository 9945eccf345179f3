#include "geometry/geometry.hpp"
#include "error_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::test {

namespace {

constexpr double kWidth = 900, kPanelHeight = 220, kLeft = 70, kRight = 20, kTop = 40, kGap = 50;
constexpr std::size_t kMaxPoints = 600;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

struct Panel {
  std::string name, unit;
  double bound = 0;
  double (*value)(const ErrorSample&);
};

// A round number of units for the axis' top: 1, 2 or 5 times a power of ten.
double nice_ceiling(double v) {
  if (v <= 0) return 1;
  const double power = std::pow(10, std::floor(std::log10(v)));
  for (const double step : {1.0, 2.0, 5.0, 10.0})
    if (step * power >= v) return step * power;
  return 10 * power;
}

}  // namespace

std::string error_plot_svg(const std::string& title, const std::vector<ErrorSeries>& series) {
  const Panel panels[] = {
      {"position error", "mm", 300, [](const ErrorSample& s) { return s.position_mm; }},
      {"heading error", "deg", 5, [](const ErrorSample& s) { return geometry::rad_to_deg(s.heading_rad); }},
  };
  double end_s = 1;
  for (const auto& s : series)
    if (!s.samples.empty()) end_s = std::max(end_s, s.samples.back().time_s);
  const double plot_width = kWidth - kLeft - kRight;
  const double height = kTop + 2 * kPanelHeight + kGap + 60;

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" font-size=\"15\">{3}</text>\n",
      kWidth, height, kLeft, title);
  for (int p = 0; p < 2; ++p) {
    const auto& panel = panels[p];
    double top_value = panel.bound * 1.2;
    for (const auto& s : series)
      for (const auto& sample : s.samples) top_value = std::max(top_value, panel.value(sample));
    // Drift without localisation runs to metres: clip the axis at four times
    // the bound, so that the bound and a localised run stay readable.
    const bool clipped = top_value > 4 * panel.bound;
    top_value = clipped ? 4 * panel.bound : nice_ceiling(top_value);
    const double y0 = kTop + p * (kPanelHeight + kGap);
    auto x_of = [&](double t) { return kLeft + t / end_s * plot_width; };
    auto y_of = [&](double v) { return y0 + kPanelHeight - v / top_value * kPanelHeight; };
    svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", kLeft, y0,
                       plot_width, kPanelHeight);
    for (int tick = 0; tick <= 4; ++tick) {
      const double v = top_value * tick / 4;
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", kLeft - 6, y_of(v) + 4, v);
    }
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" transform=\"rotate(-90 {} {:.1f})\" text-anchor=\"middle\">{} ({})</text>\n",
                       18, y0 + kPanelHeight / 2, 18, y0 + kPanelHeight / 2, panel.name,
                       clipped ? panel.unit + ", clipped" : panel.unit);
    svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>\n",
                       kLeft, y_of(panel.bound), kLeft + plot_width, y_of(panel.bound));
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\" fill=\"#444\">bound {:g} {}</text>\n",
                       kLeft + plot_width - 4, y_of(panel.bound) - 4, panel.bound, panel.unit);
    for (std::size_t i = 0; i < series.size(); ++i) {
      // At most kMaxPoints points a line: the largest error of each run of
      // samples, so that no peak is lost.
      const auto& samples = series[i].samples;
      const std::size_t bucket = std::max<std::size_t>(1, (samples.size() + kMaxPoints - 1) / kMaxPoints);
      std::string points;
      for (std::size_t first = 0; first < samples.size(); first += bucket) {
        const std::size_t last = std::min(samples.size(), first + bucket);
        double worst = 0;
        for (std::size_t k = first; k < last; ++k) worst = std::max(worst, panel.value(samples[k]));
        points += fmt::format("{:.1f},{:.1f} ", x_of(samples[first].time_s), y_of(std::min(worst, top_value)));
      }
      svg += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\" points=\"{}\"/>\n",
                         kColours[i % std::size(kColours)], points);
    }
  }
  const double axis_y = kTop + 2 * kPanelHeight + kGap;
  for (int tick = 0; tick <= 5; ++tick) {
    const double t = end_s * tick / 5;
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.0f}</text>\n",
                       kLeft + t / end_s * plot_width, axis_y + 16, t);
  }
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">robot time (s)</text>\n",
                     kLeft + plot_width / 2, axis_y + 34);
  for (std::size_t i = 0; i < series.size(); ++i)
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{}\" width=\"14\" height=\"3\" fill=\"{}\"/><text x=\"{:.1f}\" y=\"{}\">{}</text>\n",
                       kWidth - kRight - 360 + 180.0 * i, 14, kColours[i % std::size(kColours)],
                       kWidth - kRight - 342 + 180.0 * i, 19, series[i].label);
  svg += "</svg>\n";
  return svg;
}

void write_error_plot(const std::filesystem::path& path, const std::string& title, const std::vector<ErrorSeries>& series) {
  std::ofstream out(path);
  out << error_plot_svg(title, series);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

}  // namespace tino::test
