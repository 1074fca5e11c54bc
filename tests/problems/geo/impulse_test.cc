#include "ocplab/problems/geo/impulse.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "ocplab/core/angles.h"
#include "ocplab/problems/geo/cowell_propagation.h"
#include "ocplab/problems/geo/geo_elements.h"
#include "ocplab/problems/geo/station_keeping_planner.h"

namespace ocplab::problems::geo {
namespace {

// The elements after an exact impulse: to Cartesian, add the velocity change, and back.
GeoElements ExactImpulse(const GeoElements& x, double jd, const Impulse& impulse) {
  problems::astro::CartesianState<double> state = StateFromGeoElements(x, jd);
  state.velocity_km_s += InertialDeltaV(state, impulse);
  return GeoElementsFromState(state, jd);
}

Eigen::Matrix<double, 6, 1> AsVector(const GeoElements& x) {
  Eigen::Matrix<double, 6, 1> v;
  v << x.semi_major_axis_km, x.e_c, x.e_s, x.w_c, x.w_s, x.mean_longitude_rad;
  return v;
}

TEST_CASE("Impulse equations (eq. 3) against finite differences of the element conversion") {
  const double jd = Table1JulianDate();
  GeoElements x;
  x.semi_major_axis_km = 42166.0;
  x.e_c = 1.5e-4;
  x.e_s = -1.0e-4;
  x.w_c = std::sin(0.03 * kDegree);
  x.w_s = std::sin(0.02 * kDegree);
  const double h = 1e-6;  // [km/s]
  for (double longitude_deg : {128.2, 116.0, -40.0}) {
    x.mean_longitude_rad = longitude_deg * kDegree;
    const problems::astro::CartesianState<double> state = StateFromGeoElements(x, jd);
    // Lambda: the satellite's right ascension at the burn.
    const double ra = std::atan2(state.position_km.y(), state.position_km.x());
    const double na = MeanMotion(x.semi_major_axis_km) * x.semi_major_axis_km;
    const Impulse directions[] = {{h, 0.0, 0.0}, {0.0, h, 0.0}, {0.0, 0.0, h}};
    for (const Impulse& d : directions) {
      const Impulse minus{-d.radial_km_s, -d.along_track_km_s, -d.normal_km_s};
      const Eigen::Matrix<double, 6, 1> fd =
          (AsVector(ExactImpulse(x, jd, d)) - AsVector(ExactImpulse(x, jd, minus))) / (2.0 * h);
      const Eigen::Matrix<double, 6, 1> eq3 =
          (AsVector(ApplyImpulse(x, ra, d)) - AsVector(x)) / h;
      // Scale each row to O(1): a by 2/n, the others by 1/(n a). Eq. 3 is linear in e and i,
      // so its coefficients hold to O(e, i) ~ 1e-3 here.
      const double a_scale = 2.0 / MeanMotion(x.semi_major_axis_km);
      CHECK(std::abs(fd[0] - eq3[0]) / a_scale < 1e-3);
      for (int k = 1; k < 6; ++k) {
        INFO("element " << k << " at " << longitude_deg << " deg");
        CHECK(std::abs(fd[k] - eq3[k]) * na < 2e-3);
      }
    }
  }
}

TEST_CASE("Element conversion round trip") {
  const double jd = Table1JulianDate();
  const GeoElements x = Table1Elements(128.2);
  const GeoElements y = GeoElementsFromState(StateFromGeoElements(x, jd), jd);
  CHECK(y.semi_major_axis_km == Approx(x.semi_major_axis_km).epsilon(1e-12));
  CHECK(y.e_c == Approx(x.e_c).margin(1e-12));
  CHECK(y.e_s == Approx(x.e_s).margin(1e-12));
  CHECK(y.w_c == Approx(x.w_c).margin(1e-12));
  CHECK(y.w_s == Approx(x.w_s).margin(1e-12));
  CHECK(y.mean_longitude_rad == Approx(x.mean_longitude_rad).margin(1e-10));
}

TEST_CASE("Synchronous radius under J2") {
  // Soop (1994), Handbook of Geostationary Orbits, sec. 2: the J2-corrected synchronous
  // semi-major axis is about 2 km above the Keplerian 42164.17 km (mean a, drift-free).
  CHECK(SynchronousSemiMajorAxis() == Approx(42166.26).margin(0.05));
  CHECK(std::abs(LongitudeDriftRate(SynchronousSemiMajorAxis())) < 1e-15);
}

}  // namespace
}  // namespace ocplab::problems::geo
