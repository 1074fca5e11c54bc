#include "ocplab/transcriptions/trapezoidal.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

#include "tests/transcriptions/local_collocation_test_models.h"

namespace ocplab::transcriptions {
namespace {

using test::kT0;
using test::kTf;

/// NLP point with x_j = x(t_j), u_j = u(t_j) (trapezoidal: node j at break j), scaled.
Eigen::VectorXd PointFrom(const TranscribedNlp& nlp, const Mesh& mesh,
                          const std::function<double(double)>& x,
                          const std::function<double(double)>& u) {
  std::vector<double> times;
  for (const double b : mesh.breaks) times.push_back(kT0 + b * (kTf - kT0));
  return test::PointAt(nlp, times, x, u);
}

TEST_CASE("Trapezoidal: zero defects and exact quadrature on a quadratic state") {
  // x = 1 + 2t + 3t^2, u = x' = 2 + 6t: the trapezoidal rule is exact for the linear rate.
  const test::RampOnUnevenMesh ramp{Trapezoidal()};
  REQUIRE(ramp.nlp->num_variables() == 10);
  REQUIRE(ramp.nlp->num_constraints() == 4);
  const auto x = [](double t) { return 1 + 2 * t + 3 * t * t; };
  const auto u = [](double t) { return 2 + 6 * t; };
  const test::Evaluated e = test::Evaluate(*ramp.nlp, PointFrom(*ramp.nlp, ramp.mesh, x, u));
  CHECK(e.defects.cwiseAbs().maxCoeff() < 1e-14);
  CHECK(e.objective == Approx(x(kTf) - x(kT0)).epsilon(1e-15));
}

TEST_CASE("Trapezoidal: the defect of a cubic state is the rule's error -h^3/2") {
  // x = t^3, u = 3t^2: x_{k+1} - x_k - h/2 (u_k + u_{k+1}) = -h^3/12 u'' = -h^3/2 per
  // interval (h in time units), and the quadrature overestimates integral u by sum h^3/2.
  const test::RampOnUnevenMesh ramp{Trapezoidal()};
  const auto x = [](double t) { return t * t * t; };
  const auto u = [](double t) { return 3 * t * t; };
  const test::Evaluated e = test::Evaluate(*ramp.nlp, PointFrom(*ramp.nlp, ramp.mesh, x, u));
  double quadrature_error = 0.0;
  for (int k = 0; k < ramp.mesh.intervals(); ++k) {
    const double h = (ramp.mesh.breaks[k + 1] - ramp.mesh.breaks[k]) * (kTf - kT0);
    CHECK(e.defects[k] == Approx(-h * h * h / 2).epsilon(1e-12));
    quadrature_error += h * h * h / 2;
  }
  CHECK(e.objective == Approx(x(kTf) - x(kT0) + quadrature_error).epsilon(1e-14));
}

TEST_CASE("Trapezoidal: Recover gives the quadratic state and linear control") {
  const test::RampOnUnevenMesh ramp{Trapezoidal()};
  const auto x = [](double t) { return 1 + 2 * t + 3 * t * t; };
  const auto u = [](double t) { return 2 + 6 * t; };
  const Trajectory trajectory = ramp.nlp->Recover(AsSpan(PointFrom(*ramp.nlp, ramp.mesh, x, u)));
  CHECK(trajectory.t0 == kT0);
  CHECK(trajectory.tf == kTf);
  REQUIRE(trajectory.state.num_pieces() == 4);
  REQUIRE(trajectory.nodes.times.size() == 5);
  CHECK(trajectory.nodes.times[2] == Approx(kT0 + 0.35 * 2.0).epsilon(1e-15));
  CHECK(trajectory.nodes.states(2, 0) == Approx(x(1.2)).epsilon(1e-15));
  CHECK(trajectory.nodes.controls(2, 0) == Approx(u(1.2)).epsilon(1e-15));
  // Everywhere, not only at nodes: the quadratic with x' = f at both ends is x itself.
  test::CheckTrajectoryFollows(trajectory, x, u);
}

TEST_CASE("Trapezoidal: second-order convergence of the lq-scalar objective") {
  // J = tanh(1)/2 (Riccati).  Measured errors: 1.041e-3, 2.708e-4, 6.906e-5, 1.744e-5 at
  // 10, 20, 40, 80 intervals: orders 1.94, 1.97, 1.99.
  test::CheckLqScalarOrder(Trapezoidal(), 1.041e-3, 1.8, 2.2);
}

TEST_CASE("Trapezoidal: the recovered trajectory at a solution follows the method") {
  // lq-scalar (x' = u, f_k = u_k) at 10 intervals: on each interval the state is the quadratic
  // with x(t_k + h/2) = x_k + h/8 (3 f_k + f_{k+1}) and the control is linear.
  const test::Solved s = test::Solve(Trapezoidal(), "lq-scalar", 10, 1e-10);
  const NodeValues& nodes = s.trajectory.nodes;
  std::vector<double> x(1), u(1);
  for (int k = 0; k < 10; ++k) {
    const double h = nodes.times[k + 1] - nodes.times[k];
    const double fk = nodes.controls(k, 0), fk1 = nodes.controls(k + 1, 0);
    s.trajectory.State(nodes.times[k] + h / 2, x);
    CHECK(x[0] == Approx(nodes.states(k, 0) + h / 8 * (3 * fk + fk1)).epsilon(1e-14));
    s.trajectory.Control(nodes.times[k] + h / 4, u);
    CHECK(u[0] == Approx(0.75 * fk + 0.25 * fk1).epsilon(1e-14));
    // The state's slope at the right end is f_{k+1}: quadratic through three samples.
    const double d = 1e-6 * h;
    s.trajectory.State(nodes.times[k + 1] - d, x);
    const double before = x[0];
    s.trajectory.State(nodes.times[k + 1] - 2 * d, x);
    CHECK((3 * nodes.states(k + 1, 0) - 4 * before + x[0]) / (2 * d) ==
          Approx(fk1).epsilon(1e-6).margin(1e-6));
  }
}

TEST_CASE("Trapezoidal: the validation problems reach their references") {
  // Tolerances from the measured second-order errors (about 1/3 of each), and the reference's
  // own precision.  Measured at the meshes used:
  //   bryson-denham   100: J - 4 = 3.53e-3 (1.38e-2 at 50),  state error 4.4e-4
  //   brachistochrone  50: 8.96e-5 (2.28e-5 at 100),          state error 2.7e-4
  //   orbit-raising   200: 3.19e-5 (1.27e-4 at 100),          state error 3.5e-5
  //   goddard         100: -2.0e-6, below the 6-digit reference's rounding (5e-6) plus the
  //                         singular arc's slow convergence (-5.7e-6 at 200); state error 2.2e-4;
  //                         the linear control stays within its nodes' values, which lie on
  //                         T >= 0 relaxed by Ipopt (7.9e-9 below it)
  const std::vector<test::ReferenceCase> cases{
      {"bryson-denham", 100, 5e-3, 1e-3, 1.8e-5, 1e-12},  // overshoot 6e-7 over x's l = 1/9
      {"brachistochrone", 50, 2e-4, 1e-3, 1e-12, 5e-3},
      {"orbit-raising", 200, 1e-4, 1e-4, 5e-2, 2e-5},
      {"goddard", 100, 3e-5, 5e-4, 1e-8, 1e-8},
  };
  test::CheckReferences(Trapezoidal(), cases);
}

}  // namespace
}  // namespace ocplab::transcriptions
