// Acceptance (issue 10, section 1): three rounds of PATROL (the surveillance
// plans for Room11, 12, 13 and 10 in turn) with the odometry 5% off in
// distance and in turn, both signs: every plan succeeds and the estimate stays
// within 300 mm and 5 degrees of the simulator's truth at every cycle; without
// localisation the same run drifts beyond that.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "error_plot.hpp"
#include "patrol.hpp"

using namespace tino;

namespace {

constexpr double kBoundMm = 300;
constexpr double kBoundRad = tino::geometry::deg_to_rad(5);
using tino::geometry::deg_to_rad;
using tino::geometry::rad_to_deg;

test::PatrolOptions five_percent(double sign, bool localisation) {
  test::PatrolOptions options;
  options.distance_error = 0.05 * sign;
  options.turn_error = 0.05 * sign;
  options.localisation = localisation;
  return options;
}

std::string summary(const test::PatrolRun& run) {
  return fmt::format("{} cycles, worst {:.0f} mm and {:.2f} deg, {} corrections; relocaliser: {} searches, {} resets, "
                     "at least {:.0f}% of a window's echoes near a wall{}",
                     run.errors.size(), run.max_position_mm(), rad_to_deg(run.max_heading_rad()), run.corrections,
                     run.relocaliser_searches, run.relocalisations, run.lowest_inlier_share * 100,
                     run.failure.empty() ? "" : "; " + run.failure);
}

}  // namespace

TEST_CASE("localisation: three PATROL rounds with odometry 5% long in distance and turn stay within 300 mm and 5 degrees") {
  const auto options = five_percent(+1, true);
  const auto run = test::run_patrol(test::office_map(), options);
  MESSAGE(summary(run));
  CHECK(run.completed(options.rounds));
  CHECK(run.errors.size() > 4000);  // 3 rounds: about 10 minutes of robot time
  CHECK(run.max_position_mm() < kBoundMm);
  CHECK(run.max_heading_rad() < kBoundRad);
  CHECK(run.relocaliser_searches == 0);  // a tracked estimate never looks lost
}

TEST_CASE("localisation: three PATROL rounds with odometry 5% short in distance and turn stay within 300 mm and 5 degrees") {
  const auto options = five_percent(-1, true);
  const auto run = test::run_patrol(test::office_map(), options);
  MESSAGE(summary(run));
  CHECK(run.completed(options.rounds));
  CHECK(run.errors.size() > 4000);
  CHECK(run.max_position_mm() < kBoundMm);
  CHECK(run.max_heading_rad() < kBoundRad);
  CHECK(run.relocaliser_searches == 0);  // a tracked estimate never looks lost

  // The plot of this run against the same run on odometry alone, in the build tree.
  const auto without = test::run_patrol(test::office_map(), five_percent(-1, false));
  const std::filesystem::path svg = TINO_BINARY_DIR "/tests/localisation/localisation-error.svg";
  test::write_error_plot(svg, "PATROL, odometry -5% in distance and turn",
                         {{"with localisation", run.errors}, {"odometry only", without.errors}});
  CHECK(std::filesystem::file_size(svg) > 1000);
}

TEST_CASE("localisation: a PATROL round with the distance and turn errors of opposite signs stays within the bound") {
  for (const double sign : {1.0, -1.0}) {
    CAPTURE(sign);
    test::PatrolOptions options;
    options.rounds = 1;  // the three-round runs above are the acceptance; this one keeps the suite fast
    options.distance_error = 0.05 * sign;
    options.turn_error = -0.05 * sign;
    const auto run = test::run_patrol(test::office_map(), options);
    MESSAGE(summary(run));
    CHECK(run.completed(options.rounds));
    CHECK(run.max_position_mm() < kBoundMm);
    CHECK(run.max_heading_rad() < kBoundRad);
  }
}

TEST_CASE("localisation: without it, the same PATROL runs drift beyond the bound, whichever the sign") {
  for (const double sign : {1.0, -1.0}) {
    CAPTURE(sign);
    const auto run = test::run_patrol(test::office_map(), five_percent(sign, false));
    MESSAGE(summary(run));
    CHECK(run.corrections == 0);
    CHECK((run.max_position_mm() > kBoundMm || run.max_heading_rad() > kBoundRad));
  }
}

TEST_CASE("localisation: with exact odometry it does not make the pose worse than a few centimetres") {
  test::PatrolOptions options;
  options.rounds = 1;
  const auto run = test::run_patrol(test::office_map(), options);
  MESSAGE(summary(run));
  CHECK(run.completed(options.rounds));
  CHECK(run.max_position_mm() < 100);
  CHECK(run.max_heading_rad() < deg_to_rad(3));
}
