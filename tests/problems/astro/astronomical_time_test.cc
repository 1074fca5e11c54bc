#include "ocplab/problems/astro/astronomical_time.h"

#include <catch2/catch.hpp>
#include <limits>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"

namespace ocplab::problems::astro {
namespace {

TEST_CASE("Julian date of published epochs") {
  // Vallado (2013), Fundamentals of Astrodynamics and Applications, 4th ed., Example 3-4:
  // 1996 October 26, 14:20:00 UT -> JD 2450383.09722222.
  CHECK(JulianDate({1996, 10, 26, 14, 20, 0.0}) == Approx(2450383.09722222).margin(1e-8));
  // Meeus (1998), Astronomical Algorithms, 2nd ed., Example 7.a: 1957 October 4.81
  // (Sputnik 1) -> JD 2436116.31.
  CHECK(JulianDate({1957, 10, 4, 19, 26, 24.0}) == Approx(2436116.31).margin(1e-8));
  // J2000.0 itself: 2000 January 1, 12:00.
  CHECK(JulianDate({2000, 1, 1, 12, 0, 0.0}) == Approx(kJulianDateJ2000).margin(1e-9));
}

TEST_CASE("Greenwich mean sidereal angle of published epochs") {
  // Meeus (1998), Example 12.a: 1987 April 10, 0h UT -> 13h10m46.3668s = 197.693195 deg.
  CHECK(GreenwichMeanSiderealAngle(JulianDate({1987, 4, 10, 0, 0, 0.0})) ==
        Approx(197.693195 * kDegree).margin(2e-7));
  // Meeus (1998), Example 12.b: 1987 April 10, 19:21:00 UT -> 8h34m57.0896s = 128.737873 deg.
  CHECK(GreenwichMeanSiderealAngle(JulianDate({1987, 4, 10, 19, 21, 0.0})) ==
        Approx(128.737873 * kDegree).margin(2e-7));
  // Vallado (2013), Example 3-15: 2004 April 6, 07:51:27.946047 UT1 -> 312.8098943 deg
  // (5.459562588 rad, also the value of SatelliteToolbox.jl's IAU-82 test).
  CHECK(GreenwichMeanSiderealAngle(JulianDate({2004, 4, 6, 7, 51, 27.946047})) ==
        Approx(5.459562588).margin(2e-8));
}

TEST_CASE("Calendar fields outside their ranges are rejected") {
  CHECK_THROWS_AS(JulianDate({2009, 13, 1, 0, 0, 0.0}), InvalidInput);
  CHECK_THROWS_AS(JulianDate({1850, 1, 1, 0, 0, 0.0}), InvalidInput);
  CHECK_THROWS_AS(JulianDate({2009, 1, 1, 0, 0, std::numeric_limits<double>::quiet_NaN()}),
                  InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::astro
