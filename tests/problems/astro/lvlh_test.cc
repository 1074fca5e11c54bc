#include "ocplab/problems/astro/lvlh.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

#include "ocplab/core/angles.h"
#include "ocplab/core/dual_numbers.h"
#include "ocplab/problems/astro/orbital_elements.h"
#include "ocplab/problems/astro/two_body_propagation.h"

namespace ocplab::problems::astro {
namespace {

// Mok et al. (2010), Table 3: chief and deputy of scenario 2.
CartesianState<double> Chief() {
  return StateFromElements(
      {7500.0, 0.05, 30.0 * kDegree, 50.0 * kDegree, 30.0 * kDegree, 30.0 * kDegree});
}
CartesianState<double> Deputy() {
  return StateFromElements(
      {7500.0, 0.051, 30.1 * kDegree, 50.1 * kDegree, 30.1 * kDegree, 30.1 * kDegree});
}

TEST_CASE("lvlh: frame axes and chief kinematics", "[astro]") {
  const CartesianState<double> chief = Chief();
  const LvlhFrame<double> frame = MakeLvlhFrame(chief);
  const Eigen::Matrix3d& c = frame.inertial_to_lvlh;
  CHECK((c * c.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(c.determinant() == Approx(1.0).epsilon(1e-15));
  // Chief position is on +x; its velocity is [rdot_c, r_c thetadot_c, 0] (eq. 5 with rho = 0).
  const Vector3<double> r = c * chief.position_km;
  const Vector3<double> v = c * chief.velocity_km_s;
  CHECK(r.x() == Approx(chief.position_km.norm()).epsilon(1e-15));
  CHECK(r.tail<2>().norm() < 1e-12);
  CHECK(v.x() == Approx(frame.radial_rate_km_s).epsilon(1e-14));
  CHECK(v.y() == Approx(frame.radius_km * frame.angular_rate_rad_s).epsilon(1e-14));
  CHECK(std::abs(v.z()) < 1e-15);
  // thetadot = h / r^2 = sqrt(mu p) / r^2.
  const double p = 7500.0 * (1.0 - 0.05 * 0.05);
  CHECK(frame.angular_rate_rad_s ==
        Approx(std::sqrt(kMuEarth * p) / (frame.radius_km * frame.radius_km)).epsilon(1e-13));
  CHECK(frame.radial_rate_km_s > 0.0);  // nu = 30 deg: moving away from perigee
}

TEST_CASE("lvlh: relative state round trip", "[astro]") {
  const CartesianState<double> chief = Chief();
  const CartesianState<double> deputy = Deputy();
  const CartesianState<double> relative = RelativeStateInLvlh(chief, deputy);
  CHECK(relative.position_km.norm() > 1.0);  // a real separation (about 37 km)
  const CartesianState<double> back = DeputyStateFromLvlh(chief, relative);
  CHECK((back.position_km - deputy.position_km).norm() / deputy.position_km.norm() < 1e-15);
  CHECK((back.velocity_km_s - deputy.velocity_km_s).norm() / deputy.velocity_km_s.norm() <
        1e-15);
  // Separation is frame-invariant.
  CHECK(relative.position_km.norm() ==
        Approx((deputy.position_km - chief.position_km).norm()).epsilon(1e-14));
}

TEST_CASE("lvlh: deputy inertial velocity and radius follow eqs. (5) and (7)", "[astro]") {
  const CartesianState<double> chief = Chief();
  const CartesianState<double> deputy = Deputy();
  const LvlhFrame<double> frame = MakeLvlhFrame(chief);
  const CartesianState<double> relative = RelativeStateInLvlh(chief, deputy);
  const Vector3<double> v_d = DeputyVelocityInLvlh(frame, relative);
  const Vector3<double> expected = frame.inertial_to_lvlh * deputy.velocity_km_s;
  CHECK((v_d - expected).norm() < 1e-14);
  CHECK(DeputyRadius(frame, relative) ==
        Approx(deputy.position_km.norm()).epsilon(1e-15));
  // Energy from LVLH quantities equals the inertial one (energy matching, eq. 8).
  const double energy = 0.5 * v_d.squaredNorm() - kMuEarth / DeputyRadius(frame, relative);
  CHECK(energy == Approx(SpecificOrbitalEnergy(deputy)).epsilon(1e-14));
}

TEST_CASE("lvlh: relative velocity is the time derivative in the rotating frame", "[astro]") {
  // Central difference of rho(t) = C(t) (r_d(t) - r_c(t)) along two-body trajectories;
  // with dt = 0.1 s the truncation error is about 3e-11 km/s (3.5e-9 at dt = 1 s), against
  // |rhodot| = 1.9e-2 km/s.
  const CartesianState<double> chief = Chief();
  const CartesianState<double> deputy = Deputy();
  PropagationOptions options;
  options.absolute_tolerance = 1e-14;
  options.relative_tolerance = 1e-14;
  const double dt = 0.1;
  const auto rho_at = [&](double t) {
    const CartesianState<double> c = Propagate(chief, 10.0 + t, options);
    const CartesianState<double> d = Propagate(deputy, 10.0 + t, options);
    return RelativeStateInLvlh(c, d);
  };
  const CartesianState<double> now = rho_at(0.0);
  const Vector3<double> fd = (rho_at(dt).position_km - rho_at(-dt).position_km) / (2 * dt);
  CHECK((fd - now.velocity_km_s).norm() < 1e-10);
  CHECK(now.velocity_km_s.norm() > 1e-3);  // the check is not vacuous
}

TEST_CASE("lvlh: Jet Jacobian of the relative velocity", "[astro]") {
  // rhodot = C (v_d - v_c) - w x rho, and rho does not depend on v_d: d rhodot / d v_d = C.
  using Jet = ceres::Jet<double, 3>;
  const CartesianState<double> chief = Chief();
  const CartesianState<double> deputy = Deputy();
  CartesianState<Jet> chief_jet{.position_km = chief.position_km.cast<Jet>(),
                                .velocity_km_s = chief.velocity_km_s.cast<Jet>()};
  CartesianState<Jet> deputy_jet{.position_km = deputy.position_km.cast<Jet>(),
                                 .velocity_km_s = deputy.velocity_km_s.cast<Jet>()};
  for (int k = 0; k < 3; ++k) deputy_jet.velocity_km_s[k].v[k] = 1.0;
  const CartesianState<Jet> relative = RelativeStateInLvlh(chief_jet, deputy_jet);
  const Eigen::Matrix3d c = MakeLvlhFrame(chief).inertial_to_lvlh;
  const CartesianState<double> plain = RelativeStateInLvlh(chief, deputy);
  for (int row = 0; row < 3; ++row) {
    CHECK(relative.velocity_km_s[row].a == Approx(plain.velocity_km_s[row]).epsilon(1e-14));
    CHECK(relative.position_km[row].v.norm() == 0.0);
    for (int col = 0; col < 3; ++col) {
      CHECK(relative.velocity_km_s[row].v[col] == Approx(c(row, col)).margin(1e-15));
    }
  }
}

TEST_CASE("lvlh: nested Jets through the energy-matching expression", "[astro]") {
  // eps_d(xdot) = |v_d|^2/2 - mu/r_d with v_d from eq. (5): d eps/d xdot = v_d,x and
  // d^2 eps / d xdot^2 = 1 exactly.
  using Jet = ceres::Jet<double, 1>;
  using Jet2 = ceres::Jet<Jet, 1>;
  const CartesianState<double> chief = Chief();
  const CartesianState<double> relative = RelativeStateInLvlh(chief, Deputy());
  const auto lift = [](const Vector3<double>& a) {
    return Vector3<Jet2>(Jet2(Jet(a.x())), Jet2(Jet(a.y())), Jet2(Jet(a.z())));
  };
  const CartesianState<Jet2> chief2{.position_km = lift(chief.position_km),
                                    .velocity_km_s = lift(chief.velocity_km_s)};
  CartesianState<Jet2> relative2{.position_km = lift(relative.position_km),
                                 .velocity_km_s = lift(relative.velocity_km_s)};
  relative2.velocity_km_s.x() = Jet2(Jet(relative.velocity_km_s.x(), 0), 0);
  const LvlhFrame<Jet2> frame2 = MakeLvlhFrame(chief2);
  const Vector3<Jet2> v_d = DeputyVelocityInLvlh(frame2, relative2);
  const Jet2 energy = 0.5 * SquaredNorm(v_d) - kMuEarth / DeputyRadius(frame2, relative2);
  CHECK(energy.a.a == Approx(SpecificOrbitalEnergy(Deputy())).epsilon(1e-14));
  CHECK(energy.v[0].a == Approx(v_d.x().a.a).epsilon(1e-14));
  CHECK(energy.v[0].v[0] == Approx(1.0).epsilon(1e-15));
  // The inverse map also runs on nested Jets.
  const CartesianState<Jet2> deputy2 = DeputyStateFromLvlh(chief2, relative2);
  CHECK(deputy2.position_km.x().a.a == Approx(Deputy().position_km.x()).epsilon(1e-15));
}

}  // namespace
}  // namespace ocplab::problems::astro
