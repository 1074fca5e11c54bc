#include "ocplab/problems/attitude/closed_loop.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab::problems::attitude {
namespace {

Eigen::VectorXd FirstColumn() {
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(4);
  beta(0) = 1.0;
  return beta;
}

double Lyapunov(const RigidBody& body, const std::array<double, 6>& x, const Vec3<double>& target,
                const Vec3<double>& k1) {
  const Vec3<double> w = {x[3], x[4], x[5]};
  double v = 0.5 * Dot(w, InertiaTimes(body, w));
  for (int i = 0; i < 3; ++i) v += 0.5 * k1[i] * (x[i] - target[i]) * (x[i] - target[i]);
  return v;
}

TEST_CASE("derived outer law gives V' = -omega_rel^T K3 omega_rel") {
  const RigidBody body{{100.0, 80.0, 50.0}, kPaperOrbitRate};
  const Vec3<double> target = {0.0, 1.3962634, 0.0};
  const Vec3<double> k1 = {0.005, 0.005, 0.005}, k3 = {0.75, 0.75, 0.75};
  const std::array<double, 6> x = {0.17, 1.05, -0.09, 0.004, -0.003, 0.002};
  const auto derivative = [&](const std::array<double, 6>& s) {
    const Vec3<double> u = OuterLawTorque(body, {s[0], s[1], s[2]}, {s[3], s[4], s[5]}, target,
                                          k1, k3);
    return EulerStateDerivative(body, s, u);
  };
  const std::array<double, 6> d = derivative(x);
  const double h = 1e-4;
  std::array<double, 6> xp, xm;
  for (int i = 0; i < 6; ++i) {
    xp[i] = x[i] + h * d[i];
    xm[i] = x[i] - h * d[i];
  }
  const double v_dot = (Lyapunov(body, xp, target, k1) - Lyapunov(body, xm, target, k1)) / (2 * h);
  const double expected = -(0.75 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]));
  CHECK(v_dot == Approx(expected).epsilon(1e-6));
}

TEST_CASE("printed eq. 11 is minus the derived law where B = I (roll = yaw = 0)") {
  const RigidBody body{{100.0, 80.0, 50.0}, kPaperOrbitRate};
  const Vec3<double> target = {0.0, 1.3962634, 0.0};
  const Vec3<double> k1 = {0.005, 0.005, 0.005}, k3 = {0.75, 0.75, 0.75};
  const Vec3<double> theta = {0.0, 1.1, 0.0}, w = {0.003, -0.002, 0.001};
  // Eq. 11 as printed: B^T K1 (theta - theta_f) - omega^x I omega + n I c2^x omega
  //   + 3 n^2 c3^x I c3 + K3 omega_rel, with B = I here.
  const Mat3<double> c = DcmFromEuler213(theta);
  const Vec3<double> c2 = Column(c, 1);
  const Vec3<double> omega = AbsoluteRate(body, w, c2);
  const Vec3<double> gyro = Cross(omega, InertiaTimes(body, omega));
  const Vec3<double> transport = InertiaTimes(body, Cross(c2, omega));
  const Vec3<double> gravity = GravityGradientTorque(body, Column(c, 2));
  const Vec3<double> ours = OuterLawTorque(body, theta, w, target, k1, k3);
  for (int i = 0; i < 3; ++i) {
    const double printed = k1[i] * (theta[i] - target[i]) - gyro[i] +
                           body.orbit_rate * transport[i] + gravity[i] + k3[i] * w[i];
    CHECK(ours[i] == Approx(-printed).epsilon(1e-12));
  }
}

TEST_CASE("closed loop of Table 1 settles on the delta-V attitude, one thruster always on") {
  const ThrusterSet thrusters = PaperThrusters();
  const NullSpaceAllocator allocator(thrusters, FirstColumn());
  const ClosedLoopOptions options;
  const ClosedLoopResult r = SimulateClosedLoop(options, allocator);
  REQUIRE(std::isfinite(r.settling_time_s));
  // Linear estimate: zeta omega_n = K3 / (2 I) >= 0.00375 1/s, 2 % of 22.5 deg from
  // exp(-zeta omega_n t) <= 0.02 over the slowest (roll) axis: about 1040 s at most.
  CHECK(r.settling_time_s < 1100.0);
  CHECK(r.settling_time_s > 300.0);
  CHECK(r.steady_error_deg < 0.1);
  CHECK(r.max_torque_error < 1e-12);
  int always_on = 0;
  for (int i = 0; i < 4; ++i) always_on += r.off_duty_percent(i) == 0.0;
  CHECK(always_on == 1);
  CHECK(r.dv_efficiency > 0.7);
  CHECK(r.dv_efficiency < 1.0);
  // Fuel: impulse / (Isp g0) with the thrusters on (1 - off/100) of the time.
  const double on_seconds = (1.0 - r.off_duty_percent.array() / 100.0).sum() * 2000.0;
  CHECK(r.fuel_kg == Approx(on_seconds * 1.0 / (220.0 * 9.80665)));
}

TEST_CASE("leading-edge pulses leave a steady error that centred pulses remove") {
  const ThrusterSet thrusters = PaperThrusters();
  const NullSpaceAllocator allocator(thrusters, FirstColumn());
  ClosedLoopOptions leading;
  leading.placement = PulsePlacement::kLeading;
  const ClosedLoopResult a = SimulateClosedLoop(leading, allocator);
  const ClosedLoopResult b = SimulateClosedLoop(ClosedLoopOptions{}, allocator);
  CHECK(a.steady_error_deg > 10.0 * b.steady_error_deg);
}

TEST_CASE("eq. 9 (reversed torque on an all-on baseline) cannot hold an asymmetric layout") {
  // The all-on torque D delta_lim 1 of Table 1 is about 0.023 N m; balancing it would take
  // K1 e = 0.023 N m, e = 4.6 rad: no equilibrium near the target.
  const ThrusterSet thrusters = PaperThrusters();
  const Eigen::Vector3d all_on = thrusters.torque_matrix() * Eigen::Vector4d::Ones();
  CHECK(all_on.norm() == Approx(0.0228).epsilon(0.01));
  const PositiveSolutionAllocator positive(thrusters, FirstColumn());
  ClosedLoopOptions o;
  o.law = OffModulationLaw::kReversedTorque;
  const ClosedLoopResult r = SimulateClosedLoop(o, positive);
  CHECK(r.steady_error_deg > 10.0);
  CHECK_FALSE(std::isfinite(r.settling_time_s));
}

TEST_CASE("closed-loop options are validated") {
  const ThrusterSet thrusters = PaperThrusters();
  const NullSpaceAllocator allocator(thrusters, FirstColumn());
  ClosedLoopOptions o;
  o.duration_s = 1.0;
  CHECK_THROWS_AS(SimulateClosedLoop(o, allocator), InvalidInput);
  o = ClosedLoopOptions{};
  o.k3[1] = -1.0;
  CHECK_THROWS_AS(SimulateClosedLoop(o, allocator), InvalidInput);
  o = ClosedLoopOptions{};
  o.initial_angles_deg[0] = std::nan("");
  CHECK_THROWS_AS(SimulateClosedLoop(o, allocator), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::attitude
