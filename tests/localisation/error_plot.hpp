#pragma once
// An SVG plot of a run's error against the truth over time: position (mm)
// above, heading (degrees) below, one line per series, the acceptance bounds
// dashed.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "patrol.hpp"

namespace tino::test {

struct ErrorSeries {
  std::string label;
  std::span<const ErrorSample> samples;
};

std::string error_plot_svg(const std::string& title, const std::vector<ErrorSeries>& series);
// Throws std::runtime_error when the file cannot be written.
void write_error_plot(const std::filesystem::path& path, const std::string& title, const std::vector<ErrorSeries>& series);

}  // namespace tino::test
