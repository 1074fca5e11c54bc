#include "ocplab/problems/astro/sun_moon_ephemeris.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/problems/astro/astronomical_time.h"

namespace ocplab::problems::astro {
namespace {

double AngleDifference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

TEST_CASE("Sun position against Meeus Example 25.a") {
  // Meeus (1998), Astronomical Algorithms, 2nd ed., Example 25.a, 1992 October 13.0 TD
  // (JD 2448908.5): true geometric longitude 199.90988 deg (mean equinox of date),
  // R = 0.99760775 AU, declination -7.78507 deg (apparent). Low-precision accuracy is
  // 0.01 deg (Vallado 2013, Algorithm 29); in distance the three-term series omits the
  // Earth's monthly motion about the Earth-Moon barycentre (4670 km = 3e-5 AU) and the
  // planetary terms, so it is held to 1e-4 AU.
  const double jd = 2448908.5;
  CHECK(std::abs(AngleDifference(SunEclipticLongitude(jd), 199.90988 * kDegree)) <
        0.01 * kDegree);
  const Vector3<double> r = SunPosition(jd);
  CHECK(Norm(r) / kAstronomicalUnitKm == Approx(0.99760775).margin(1e-4));
  CHECK(std::asin(r.z() / Norm(r)) == Approx(-7.78507 * kDegree).margin(0.01 * kDegree));
}

TEST_CASE("Sun at the 2009 equinox, solstice and perihelion") {
  // U.S. Naval Observatory, Earth's seasons 2009: March equinox 2009 March 20 11:44 UT,
  // June solstice June 21 05:45 UT, perihelion January 4 15:30 UT at 0.983272 AU
  // (perihelion distance from the Astronomical Almanac for 2009).
  const Vector3<double> equinox = SunPosition(JulianDate({2009, 3, 20, 11, 44, 0.0}));
  CHECK(std::abs(std::asin(equinox.z() / Norm(equinox))) < 0.01 * kDegree);
  const Vector3<double> solstice = SunPosition(JulianDate({2009, 6, 21, 5, 45, 0.0}));
  CHECK(std::asin(solstice.z() / Norm(solstice)) ==
        Approx(23.438 * kDegree).margin(0.01 * kDegree));
  const Vector3<double> perihelion = SunPosition(JulianDate({2009, 1, 4, 15, 30, 0.0}));
  CHECK(Norm(perihelion) / kAstronomicalUnitKm == Approx(0.983272).margin(1e-4));
}

TEST_CASE("Moon position against Meeus Example 47.a") {
  // Meeus (1998), Example 47.a, 1992 April 12.0 TD (JD 2448724.5): longitude 133.162655 deg,
  // latitude -3.229126 deg, distance 368409.7 km. The low-precision series (Vallado 2013,
  // Algorithm 31) is good to about 0.3 deg in longitude, 0.2 deg in latitude and, through
  // the parallax series, about 0.5 % in distance.
  const double jd = 2448724.5;
  const EclipticCoordinates c = MoonEclipticCoordinates(jd);
  CHECK(std::abs(AngleDifference(c.longitude_rad, 133.162655 * kDegree)) < 0.3 * kDegree);
  CHECK(c.latitude_rad == Approx(-3.229126 * kDegree).margin(0.2 * kDegree));
  CHECK(c.distance_km == Approx(368409.7).epsilon(5e-3));
  // The same position in the equator of date: apparent right ascension 134.688470 deg and
  // declination 13.768368 deg (same example).
  const Vector3<double> r = MoonPosition(jd);
  CHECK(std::abs(AngleDifference(std::atan2(r.y(), r.x()), 134.688470 * kDegree)) <
        0.3 * kDegree);
  CHECK(std::asin(r.z() / Norm(r)) == Approx(13.768368 * kDegree).margin(0.2 * kDegree));
}

TEST_CASE("Lunar node regresses once in 18.6 years") {
  // Meeus (1998), eq. 47.7: Omega = 125.04452 deg at J2000.0, -1934.136261 deg per century.
  CHECK(MoonAscendingNode(kJulianDateJ2000) == Approx(125.04452 * kDegree).margin(1e-12));
  const double period_days = 18.6130 * 365.25;  // published 18.6 years (6798.4 days)
  CHECK(std::abs(AngleDifference(MoonAscendingNode(kJulianDateJ2000 + period_days),
                                 125.04452 * kDegree)) < 0.01 * kDegree);
}

}  // namespace
}  // namespace ocplab::problems::astro
