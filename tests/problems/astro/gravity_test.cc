#include "ocplab/problems/astro/gravity.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

namespace ocplab::problems::astro {
namespace {

// Point-mass plus J2 potential (positive convention, a = grad U):
// U = mu/r - (mu J2 R^2 / (2 r^3)) (3 z^2/r^2 - 1).
template <typename T>
T Potential(const Vector3<T>& r, bool with_j2) {
  using std::sqrt;
  const T r2 = r.squaredNorm();
  const T rn = sqrt(r2);
  T u = kMuEarth / rn;
  if (with_j2) {
    u -= kMuEarth * kJ2 * kEarthRadiusKm * kEarthRadiusKm / (2.0 * r2 * rn) *
         (3.0 * r.z() * r.z() / r2 - 1.0);
  }
  return u;
}

TEST_CASE("gravity: accelerations are gradients of the potential", "[astro]") {
  using Jet = ceres::Jet<double, 3>;
  for (const Vector3<double>& r :
       {Vector3<double>(7000.0, 0.0, 0.0), Vector3<double>(-3000.0, 5500.0, 4100.0),
        Vector3<double>(1200.0, -800.0, -6900.0)}) {
    const Vector3<Jet> r_jet(Jet(r.x(), 0), Jet(r.y(), 1), Jet(r.z(), 2));
    const Jet u_pm = Potential(r_jet, false);
    const Jet u_all = Potential(r_jet, true);
    const Vector3<double> a_pm = PointMassAcceleration(r);
    const Vector3<double> a_j2 = J2Acceleration(r);
    for (int k = 0; k < 3; ++k) {
      CHECK(a_pm[k] == Approx(u_pm.v[k]).epsilon(1e-13));
      CHECK(a_j2[k] == Approx(u_all.v[k] - u_pm.v[k]).epsilon(1e-9).margin(1e-22));
    }
  }
}

TEST_CASE("gravity: hand-computed values", "[astro]") {
  // |a_pm| at r = 7000 km: mu/r^2 = 8.134702894e-3 km/s^2.
  CHECK(PointMassAcceleration(Vector3<double>(0.0, 7000.0, 0.0)).y() ==
        Approx(-8.134702894e-3).epsilon(1e-9));
  // J2 on the equator at r = R: -1.5 J2 mu / R^2 = -1.591183e-5 km/s^2 (radial, inward);
  // over the pole: +3 J2 mu / R^2 (outward).
  const double g_surface = kMuEarth / (kEarthRadiusKm * kEarthRadiusKm);
  const Vector3<double> equator = J2Acceleration(Vector3<double>(kEarthRadiusKm, 0.0, 0.0));
  const Vector3<double> pole = J2Acceleration(Vector3<double>(0.0, 0.0, kEarthRadiusKm));
  CHECK(equator.x() == Approx(-1.5 * kJ2 * g_surface).epsilon(1e-14));
  CHECK(equator.x() == Approx(-1.591183e-5).epsilon(1e-6));
  CHECK(equator.tail<2>().norm() == 0.0);
  CHECK(pole.z() == Approx(3.0 * kJ2 * g_surface).epsilon(1e-14));
}

TEST_CASE("gravity: nested Jets give second derivatives", "[astro]") {
  // d^2 a_x / dx^2 from Jet<Jet> against a central difference of the Jet first derivative.
  using Jet = ceres::Jet<double, 1>;
  using Jet2 = ceres::Jet<Jet, 1>;
  const Vector3<double> r(-3000.0, 5500.0, 4100.0);
  const auto first = [&](double x) {
    const Vector3<Jet> r_jet(Jet(x, 0), Jet(r.y()), Jet(r.z()));
    return (PointMassAcceleration(r_jet) + J2Acceleration(r_jet)).x().v[0];
  };
  const Vector3<Jet2> r_jet2(Jet2(Jet(r.x(), 0), 0), Jet2(Jet(r.y())), Jet2(Jet(r.z())));
  const Jet2 a_x = (PointMassAcceleration(r_jet2) + J2Acceleration(r_jet2)).x();
  const double step = 1.0;
  CHECK(a_x.v[0].a == Approx(first(r.x())).epsilon(1e-14));
  CHECK(a_x.v[0].v[0] ==
        Approx((first(r.x() + step) - first(r.x() - step)) / (2 * step)).epsilon(1e-6));
}

}  // namespace
}  // namespace ocplab::problems::astro
