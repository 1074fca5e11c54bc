#include "ocplab/problems/attitude/attitude_recovery.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "ocplab/core/finite_difference.h"
#include "tests/support/derivative_checks.h"
#include "tests/support/registered_problems.h"

namespace ocplab::problems::attitude {
namespace {

TEST_CASE("recovery problem: AD derivatives of the point functions match finite differences") {
  const std::shared_ptr<const Problem> ad = test::MakeRegisteredProblem("thruster-attitude-recovery");
  const FiniteDifferenceProblem fd(ad);
  const int n = ad->point_size(), m = ad->point_outputs();
  // z = (theta, omega_rel, delta, t) near the Table 1 state.
  const std::vector<std::vector<double>> points = {
      {0.17, 1.05, -0.09, 0.004, -0.003, 0.002, 0.3, 0.9, 0.1, 0.6, 12.0},
      {-0.4, 1.3, 0.5, -0.01, 0.02, -0.005, 1.0, 0.0, 0.5, 0.25, 50.0}};
  for (const auto& z : points) {
    REQUIRE(static_cast<int>(z.size()) == n);
    std::vector<double> v_ad(m), j_ad(m * n), v_fd(m), j_fd(m * n);
    ad->PointJacobian(z, v_ad, j_ad);
    fd.PointJacobian(z, v_fd, j_fd);
    CHECK(test::RelativeError(test::AsMatrix(j_fd, m, n), test::AsMatrix(j_ad, m, n)) < 1e-6);
    std::vector<double> w(m, 0.7), g_ad(n), h_ad(n * n), g_fd(n), h_fd(n * n);
    ad->PointHessian(z, w, g_ad, h_ad);
    fd.PointHessian(z, w, g_fd, h_fd);
    CHECK(test::RelativeError(test::AsMatrix(h_fd, n, n), test::AsMatrix(h_ad, n, n)) < 1e-6);
  }
}

TEST_CASE("recovery problem: torque of the controls is D delta of Table 1") {
  const ParameterValues values(AttitudeRecovery::Parameters());
  const AttitudeRecovery model(values);
  const ThrusterSet thrusters = PaperThrusters();
  // At rest in the orbit-frame-aligned attitude with n-terms cancelling, omega_rel' = D delta / I.
  // Use zero attitude and rate: the gravity-gradient and gyroscopic terms vanish there.
  const std::vector<double> x(6, 0.0), u = {0.2, 0.4, 0.6, 0.8}, p;
  std::vector<double> xdot(6);
  model.Dynamics<double>(0.0, x, u, p, xdot);
  const Eigen::Vector3d torque =
      thrusters.torque_matrix() * Eigen::Vector4d(u[0], u[1], u[2], u[3]);
  const double inertia[3] = {100.0, 80.0, 50.0};
  for (int i = 0; i < 3; ++i) {
    CHECK(xdot[i] == Approx(0.0).margin(1e-15));
    CHECK(xdot[3 + i] == Approx(torque(i) / inertia[i]).epsilon(1e-12));
  }
}

}  // namespace
}  // namespace ocplab::problems::attitude
