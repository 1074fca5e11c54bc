#include "ocplab/problems/geo/geo_mean_model.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/astro/sun_moon_ephemeris.h"
#include "ocplab/problems/geo/station_keeping_planner.h"

namespace ocplab::problems::geo {
namespace {

double SemiMajorAxisRateMetresPerDay(double longitude_deg, TesseralModel model) {
  GeoForceModel force;
  force.tesseral = model;
  force.sun = force.moon = force.srp = false;
  GeoElements x;
  x.semi_major_axis_km = SynchronousSemiMajorAxis();
  x.mean_longitude_rad = longitude_deg * kDegree;
  // The Sun term of eq. 5 vanishes at a Sun right ascension of 0 (the 2009 March equinox).
  return MeanRates(x, problems::astro::JulianDate({2009, 3, 20, 11, 44, 0.0}), force).semi_major_axis_km *
         1e3;
}

TEST_CASE("Secular semi-major axis change at the two COMS longitudes (eq. 5-6, Fig. 5)") {
  // The paper reads +144 m/day at 128.2 E and +155 m/day at 116.0 E off Fig. 5b (sec. 3.1);
  // eq. 6 itself gives 143.5 and 155.3 m/day.
  CHECK(SemiMajorAxisRateMetresPerDay(128.2, TesseralModel::kPaperSeries) ==
        Approx(144.0).margin(1.0));
  CHECK(SemiMajorAxisRateMetresPerDay(116.0, TesseralModel::kPaperSeries) ==
        Approx(155.0).margin(1.0));
  // Eq. 6 at 128.2 E: -5.89 sin(299.6) - 132.69 sin 2(143.12) - 18.35 sin 3(107.13).
  const double eq6 = -5.89 * std::sin(299.6 * kDegree) - 132.69 * std::sin(286.24 * kDegree) -
                     18.35 * std::sin(321.39 * kDegree);
  CHECK(SemiMajorAxisRateMetresPerDay(128.2, TesseralModel::kPaperSeries) ==
        Approx(eq6).epsilon(0.01));
}

TEST_CASE("Eq. 2 read literally doubles the secular semi-major axis rate only") {
  // L = L0 + D0 t + lambda2 t^2 makes d^2L/dt^2 = 2 lambda2, so da/dt = -(2a/3n) 2 lambda2:
  // 287 m/day at 128.2 E instead of eq. 6's 144 (the sensitivity reading of the E/W study).
  GeoForceModel half, literal;
  literal.eq2_reading = Eq2Reading::kLiteral;
  GeoElements x;
  x.semi_major_axis_km = SynchronousSemiMajorAxis();
  x.mean_longitude_rad = 128.2 * kDegree;
  const double jd = Table1JulianDate();
  const GeoRates r1 = MeanRates(x, jd, half), r2 = MeanRates(x, jd, literal);
  CHECK(r2.semi_major_axis_km == Approx(2.0 * r1.semi_major_axis_km).epsilon(1e-14));
  CHECK(r2.mean_longitude_rad == r1.mean_longitude_rad);
  CHECK(r2.e_c == r1.e_c);
  CHECK(r2.w_s == r1.w_s);
}

TEST_CASE("J22 longitudinal acceleration: stable points and amplitude") {
  const double a = SynchronousSemiMajorAxis();
  // Stable points 90 deg from lambda22 = -14.93 deg (Soop 1994: near 75 E and 255 E).
  CHECK(std::abs(LongitudinalAcceleration(75.07 * kDegree, 0.0, a, TesseralModel::kJ22)) <
        1e-8);
  CHECK(LongitudinalAcceleration(80.0 * kDegree, 0.0, a, TesseralModel::kJ22) < 0.0);
  CHECK(LongitudinalAcceleration(70.0 * kDegree, 0.0, a, TesseralModel::kJ22) > 0.0);
  // Amplitude 18 n^2 J22 (R/a)^2 against the 2.98e-5 rad/day^2 of eq. 5's J22 term.
  CHECK(LongitudinalAcceleration(30.07 * kDegree, 0.0, a, TesseralModel::kJ22) ==
        Approx(2.98e-5).epsilon(0.01));
}

TEST_CASE("Solar radiation pressure: the natural eccentricity circle, perigee on the Sun") {
  GeoForceModel force;
  force.sun = force.moon = force.j2_pole = false;
  const double jd0 = problems::astro::JulianDate({2009, 1, 1, 0, 0, 0.0});
  const double r_n = NaturalEccentricityRadius(force, SynchronousSemiMajorAxis());
  // 3 P C_R (A/m) / (2 V n_s) with P = 4.56e-6 N/m^2, C_R = 1.4, A/m = 0.014 m^2/kg.
  CHECK(r_n == Approx(2.19e-4).epsilon(0.01));
  GeoElements x;
  x.semi_major_axis_km = SynchronousSemiMajorAxis();
  const problems::astro::Vector3<double> sun = problems::astro::SunPosition(jd0);
  const double alpha0 = std::atan2(sun.y(), sun.x());
  x.e_c = r_n * std::cos(alpha0);
  x.e_s = r_n * std::sin(alpha0);
  for (double days : {91.0, 182.0, 273.0}) {
    const GeoElements y = PropagateMean(x, jd0, days, force);
    const problems::astro::Vector3<double> s = problems::astro::SunPosition(jd0 + days);
    // Not an exact circle: the in-plane part of the force shrinks with the Sun's declination
    // (by up to cos 23.44 deg = 0.917) and with its distance (+-1.7 %), so the radius holds to
    // 15 % and the perigee follows the Sun to 5 deg.
    CHECK(std::hypot(y.e_c, y.e_s) == Approx(r_n).epsilon(0.15));
    CHECK(std::abs(std::remainder(std::atan2(y.e_s, y.e_c) - std::atan2(s.y(), s.x()),
                                  2.0 * std::numbers::pi)) < 5.0 * kDegree);
  }
  // After one year the curve closes.
  const GeoElements year = PropagateMean(x, jd0, 365.2422, force);
  CHECK(std::hypot(year.e_c - x.e_c, year.e_s - x.e_s) < 0.02 * r_n);
}

TEST_CASE("Inclination drift over the 18.6-year lunar cycle") {
  // Soop (1994), sec. 4.4: the yearly drift of the inclination vector from i = 0 ranges from
  // about 0.75 deg (lunar orbit least inclined to the equator, minor standstill, 2015) to
  // about 0.95 deg (most inclined, major standstill 2024-2025), towards right ascension
  // 81-98 deg (the spec quotes 0.75 to 0.95 deg/yr).
  const GeoForceModel force;
  double lowest = 10.0, highest = 0.0;
  int lowest_year = 0, highest_year = 0;
  for (int year = 2010; year <= 2028; ++year) {
    const double jd = problems::astro::JulianDate({year, 1, 1, 0, 0, 0.0});
    GeoElements x;
    x.semi_major_axis_km = SynchronousSemiMajorAxis();
    const GeoElements y = PropagateMean(x, jd, 365.25, force, 0.5);
    const double drift = std::hypot(y.w_c, y.w_s) / kDegree;
    const double direction = std::atan2(y.w_s, y.w_c) / kDegree;
    CHECK(direction > 74.0);
    CHECK(direction < 98.0);
    if (drift < lowest) lowest = drift, lowest_year = year;
    if (drift > highest) highest = drift, highest_year = year;
  }
  CHECK(lowest == Approx(0.75).margin(0.02));
  CHECK(highest == Approx(0.95).margin(0.02));
  CHECK(std::abs(lowest_year - 2015) <= 1);
  CHECK(std::abs(highest_year - 2024.5) <= 1.5);
}

TEST_CASE("Force model input checks") {
  GeoForceModel force;
  force.reflectivity = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(force.Validate(), InvalidInput);
  CHECK_THROWS_AS(TesseralModelFromString("j33"), InvalidInput);
  CHECK(TesseralModelFromString(ToString(TesseralModel::kJ22)) == TesseralModel::kJ22);
}

}  // namespace
}  // namespace ocplab::problems::geo
