#include "ocplab/problems/geo/cowell_propagation.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "ocplab/core/angles.h"
#include "ocplab/problems/astro/gravity.h"
#include "ocplab/problems/geo/station_keeping_planner.h"

namespace ocplab::problems::geo {
namespace {

using problems::astro::Vector3;

/// Checks that the acceleration a at r is the gradient of `potential` by central differences
/// (step 1e-2 km), to a relative 1e-7 and an absolute `margin`.
template <typename Potential>
void CheckGradientOf(Potential&& potential, const Vector3<double>& r, const Vector3<double>& a,
                     double margin) {
  const double h = 1e-2;  // [km]
  for (int k = 0; k < 3; ++k) {
    Vector3<double> plus = r, minus = r;
    plus[k] += h;
    minus[k] -= h;
    const double fd = (potential(plus) - potential(minus)) / (2.0 * h);
    CHECK(a[k] == Approx(fd).epsilon(1e-7).margin(margin));
  }
}

TEST_CASE("Sectorial acceleration is the gradient of U22 (central differences)") {
  const double jd = Table1JulianDate() + 0.3;
  const problems::astro::Vector3<double> r(30000.0, -28000.0, 900.0);
  const problems::astro::Vector3<double> a = SectorialAcceleration(r, jd);
  CheckGradientOf([jd](const Vector3<double>& x) { return SectorialPotential(x, jd); }, r, a,
                  1e-18);
}

TEST_CASE("Along-track sectorial acceleration matches the J22 drift of the mean model") {
  // On the synchronous circle at longitude L, d^2L/dt^2 = -(3/a) a_t: the numerical field's
  // tangential component against LongitudinalAcceleration(kJ22) (first order in the small
  // e and i of the synchronous circle, so to 0.1 %).
  for (double longitude_deg : {128.2, 116.0, 30.0}) {
    GeoElements x;
    x.semi_major_axis_km = SynchronousSemiMajorAxis();
    x.mean_longitude_rad = longitude_deg * kDegree;
    const double jd = Table1JulianDate();
    const problems::astro::CartesianState<double> s = StateFromGeoElements(x, jd);
    const problems::astro::Vector3<double> along = s.velocity_km_s / problems::astro::Norm(s.velocity_km_s);
    const double a_t = problems::astro::Dot(SectorialAcceleration(s.position_km, jd), along);
    const double lambda2 = -3.0 / x.semi_major_axis_km * a_t * 86400.0 * 86400.0;
    CHECK(lambda2 == Approx(LongitudinalAcceleration(x.mean_longitude_rad, 0.0,
                                                     x.semi_major_axis_km, TesseralModel::kJ22))
                         .epsilon(1e-3));
  }
}

TEST_CASE("Degree-3 tesseral acceleration is the gradient of U3 (central differences)") {
  const double jd = Table1JulianDate() + 0.7;
  const problems::astro::Vector3<double> r(-31000.0, 27000.0, 6000.0);
  const problems::astro::Vector3<double> a = TesseralDegree3Acceleration(r, jd);
  CheckGradientOf([jd](const Vector3<double>& x) { return TesseralDegree3Potential(x, jd); }, r,
                  a, 1e-20);
}

TEST_CASE("J22 and degree-3 tesseral field of the Cowell model against eq. 5 around the ring") {
  // d^2L/dt^2 = -(3/a) a_t on the synchronous circle from the EGM-96 field (J22 and degree 3)
  // against the paper's series (eq. 5, Choi 1997, Sun term off): the series' coefficients are
  // rounded to 0.01e-5 rad/day^2 and come from an older field; measured, they agree to
  // 6.1e-7 rad/day^2 (2 % of the 2.98e-5 term) at worst, and to 1.5e-7 at the COMS longitudes.
  const double jd = Table1JulianDate();
  const auto difference = [jd](double longitude_deg) {
    GeoElements x;
    x.semi_major_axis_km = SynchronousSemiMajorAxis();
    x.mean_longitude_rad = longitude_deg * kDegree;
    const problems::astro::CartesianState<double> s = StateFromGeoElements(x, jd);
    const problems::astro::Vector3<double> along = s.velocity_km_s / problems::astro::Norm(s.velocity_km_s);
    const problems::astro::Vector3<double> field = SectorialAcceleration(s.position_km, jd) +
                                         TesseralDegree3Acceleration(s.position_km, jd);
    const double lambda2 =
        -3.0 / x.semi_major_axis_km * problems::astro::Dot(field, along) * 86400.0 * 86400.0;
    return lambda2 - LongitudinalAcceleration(x.mean_longitude_rad, 0.0, x.semi_major_axis_km,
                                              TesseralModel::kPaperSeries);
  };
  for (double longitude_deg = 0.0; longitude_deg < 360.0; longitude_deg += 15.0) {
    INFO("longitude " << longitude_deg);
    CHECK(std::abs(difference(longitude_deg)) < 7e-7);
  }
  CHECK(std::abs(difference(128.2)) < 1.5e-7);
  CHECK(std::abs(difference(116.0)) < 1.5e-7);
}

TEST_CASE("Impulse frame: radial, along-track and normal unit vectors") {
  const GeoElements x = Table1Elements(128.2);
  const problems::astro::CartesianState<double> s = StateFromGeoElements(x, Table1JulianDate());
  const problems::astro::Vector3<double> dr = InertialDeltaV(s, {1.0, 0.0, 0.0});
  const problems::astro::Vector3<double> dt = InertialDeltaV(s, {0.0, 1.0, 0.0});
  const problems::astro::Vector3<double> dn = InertialDeltaV(s, {0.0, 0.0, 1.0});
  CHECK(problems::astro::Dot(dr, s.position_km) / problems::astro::Norm(s.position_km) == Approx(1.0));
  CHECK(std::abs(problems::astro::Dot(dt, dr)) < 1e-15);
  CHECK(problems::astro::Dot(dt, s.velocity_km_s) / problems::astro::Norm(s.velocity_km_s) ==
        Approx(1.0).epsilon(1e-6));
  CHECK(dn.z() == Approx(std::cos(Inclination(x))).epsilon(1e-12));
}

}  // namespace
}  // namespace ocplab::problems::geo
