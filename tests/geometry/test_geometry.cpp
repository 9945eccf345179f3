#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "geometry/geometry.hpp"

using namespace tino::geometry;

TEST_CASE("normalise_angle: into the half-open interval from -pi to pi, pi stays, -pi becomes pi") {
  constexpr double pi = std::numbers::pi;
  CHECK(normalise_angle(0) == 0);
  CHECK(normalise_angle(pi) == doctest::Approx(pi));
  CHECK(normalise_angle(-pi) == doctest::Approx(pi));
  CHECK(normalise_angle(3 * pi / 2) == doctest::Approx(-pi / 2));
  CHECK(normalise_angle(-5 * pi / 2) == doctest::Approx(-pi / 2));
  CHECK(normalise_angle(20 * pi + 0.25) == doctest::Approx(0.25));
  for (double a = -50; a < 50; a += 0.37) {
    const double n = normalise_angle(a);
    CHECK(n > -pi);
    CHECK(n <= pi);
    CHECK(std::cos(n) == doctest::Approx(std::cos(a)));
    CHECK(std::sin(n) == doctest::Approx(std::sin(a)));
  }
}

TEST_CASE("degrees and radians, millimetres and metres, and the cycle: 100 ms, whole cycles for a duration") {
  CHECK(deg_to_rad(180) == doctest::Approx(std::numbers::pi));
  CHECK(rad_to_deg(deg_to_rad(-37.5)) == doctest::Approx(-37.5));
  CHECK(mm_to_m(2500) == doctest::Approx(2.5));
  CHECK(m_to_mm(mm_to_m(-137)) == doctest::Approx(-137));
  CHECK(kCycle == std::chrono::milliseconds(100));
  CHECK(cycles_to_seconds(971) == doctest::Approx(97.1));
  CHECK(seconds_to_cycles(600) == 6000);
  CHECK(seconds_to_cycles(0.25) == 3);
  CHECK(seconds_to_cycles(0.3) == 3);  // not 4 for 0.3's binary rounding
  CHECK(seconds_to_cycles(0) == 0);
  CHECK(seconds_to_cycles(-2) == 0);
  CHECK(seconds_to_cycles(1e30) == UINT64_MAX);
  static_assert(seconds_to_cycles(600) == 6000);
  CHECK(duration_to_cycles(std::chrono::milliseconds(300)) == 3);
  CHECK(duration_to_cycles(std::chrono::milliseconds(301)) == 4);
  CHECK(duration_to_cycles(std::chrono::milliseconds(1)) == 1);
  CHECK(duration_to_cycles(std::chrono::milliseconds(0)) == 0);
  CHECK(kCycleS == doctest::Approx(0.1));
  const Pose p{12, -7, 1};
  CHECK(p.point() == Point{12, -7});
}
