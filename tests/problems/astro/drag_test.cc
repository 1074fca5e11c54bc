#include "ocplab/problems/astro/drag.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

namespace ocplab::problems::astro {
namespace {

TEST_CASE("drag: magnitude in km/s^2 from SI inputs", "[astro]") {
  // Mok et al. (2010) scenario 2 vehicle: 0.5 * 2.2 * (4/500) m^2/kg * 1e-13 kg/m^3 *
  // (7500 m/s)^2 = 4.95e-8 m/s^2 = 4.95e-11 km/s^2.
  const DragProperties vehicle{.drag_coefficient = 2.2, .area_m2 = 4.0};
  CHECK(DragAccelerationMagnitude(vehicle, 500.0, 1e-13, 7.5) ==
        Approx(4.95e-11).epsilon(1e-14));

  // Park et al. (2008): Cd 3.4, A 13.6 m^2, m 800 kg on the 400 km circular orbit at solar
  // max (rho = 7.1124e-12 kg/m^3, v = 7.66856 km/s): D = m |a| = 9.670 mN, the "about
  // 10 mN" of drag against the 12.8 mN thruster.
  const DragProperties kompsat{.drag_coefficient = 3.4, .area_m2 = 13.6};
  const double a = DragAccelerationMagnitude(kompsat, 800.0, 7.1123556e-12, 7.668558175);
  CHECK(800.0 * a * 1e3 == Approx(9.670050e-3).epsilon(1e-6));
}

TEST_CASE("drag: vector opposes the velocity with the same magnitude", "[astro]") {
  const DragProperties vehicle{.drag_coefficient = 2.2, .area_m2 = 4.0};
  const Vector3<double> v(1.0, -7.0, 2.5);
  const Vector3<double> a = DragAcceleration(vehicle, 500.0, 3e-12, v);
  CHECK(a.norm() == Approx(DragAccelerationMagnitude(vehicle, 500.0, 3e-12, v.norm()))
                        .epsilon(1e-14));
  CHECK(a.normalized().dot(v.normalized()) == Approx(-1.0).epsilon(1e-15));
}

TEST_CASE("drag: Jet Jacobian with respect to velocity", "[astro]") {
  // d a / d v = -k (|v| I + v v^T / |v|),  k = 1e3 * 0.5 Cd (A/m) rho.
  const DragProperties vehicle{.drag_coefficient = 2.2, .area_m2 = 4.0};
  const double mass = 500.0;
  const double rho = 3e-12;
  const Vector3<double> v(1.0, -7.0, 2.5);
  using Jet = ceres::Jet<double, 3>;
  const Vector3<Jet> v_jet(Jet(v.x(), 0), Jet(v.y(), 1), Jet(v.z(), 2));
  const Vector3<Jet> a = DragAcceleration(vehicle, mass, Jet(rho), v_jet);
  const double k = 0.5e3 * 2.2 * 4.0 / mass * rho;
  const Eigen::Matrix3d expected =
      -k * (v.norm() * Eigen::Matrix3d::Identity() + v * v.transpose() / v.norm());
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      CHECK(a[row].v[col] == Approx(expected(row, col)).epsilon(1e-13));
    }
  }
}

TEST_CASE("drag: nested Jets with a plain-double mass", "[astro]") {
  // |a| = k rho v^2 / m: d|a|/dv = 2 k rho v / m, d^2|a|/dv^2 = 2 k rho / m, k = 0.5e3 Cd A.
  using Jet = ceres::Jet<double, 1>;
  using Jet2 = ceres::Jet<Jet, 1>;
  const DragProperties vehicle{.drag_coefficient = 3.4, .area_m2 = 13.6};
  const double rho = 7.1e-12;
  const double v = 7.67;
  const Jet2 a = DragAccelerationMagnitude(vehicle, 800.0, Jet2(Jet(rho)), Jet2(Jet(v, 0), 0));
  const double k = 0.5e3 * 3.4 * 13.6;
  CHECK(a.a.a == Approx(k * rho * v * v / 800.0).epsilon(1e-15));
  CHECK(a.v[0].a == Approx(2.0 * k * rho * v / 800.0).epsilon(1e-15));
  CHECK(a.v[0].v[0] == Approx(2.0 * k * rho / 800.0).epsilon(1e-15));
}

}  // namespace
}  // namespace ocplab::problems::astro
