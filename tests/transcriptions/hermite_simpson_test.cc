#include "ocplab/transcriptions/hermite_simpson.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

#include "tests/transcriptions/local_collocation_test_models.h"

namespace ocplab::transcriptions {
namespace {

using test::kT0;
using test::kTf;

/// Node times: break k is node 2k, the midpoint of interval k node 2k + 1.
std::vector<double> NodeTimes(const Mesh& mesh) {
  std::vector<double> times;
  for (int k = 0; k < mesh.intervals(); ++k) {
    times.push_back(kT0 + mesh.breaks[k] * (kTf - kT0));
    times.push_back(kT0 + 0.5 * (mesh.breaks[k] + mesh.breaks[k + 1]) * (kTf - kT0));
  }
  times.push_back(kTf);
  return times;
}

/// NLP point with x_j = x(t_j), u_j = u(t_j), scaled.
Eigen::VectorXd PointFrom(const TranscribedNlp& nlp, const Mesh& mesh,
                          const std::function<double(double)>& x,
                          const std::function<double(double)>& u) {
  return test::PointAt(nlp, NodeTimes(mesh), x, u);
}

double CubicState(double t) { return 1 + 2 * t + 3 * t * t - t * t * t; }
double QuadraticControl(double t) { return 2 + 6 * t - 3 * t * t; }

TEST_CASE("Hermite-Simpson: zero defects and exact quadrature on a cubic state") {
  // x cubic, u = x' quadratic: the Hermite cubic is x itself and Simpson's rule is exact.
  const test::RampOnUnevenMesh ramp{HermiteSimpson()};
  REQUIRE(ramp.nlp->num_variables() == 18);
  REQUIRE(ramp.nlp->num_constraints() == 8);
  const test::Evaluated e =
      test::Evaluate(*ramp.nlp, PointFrom(*ramp.nlp, ramp.mesh, CubicState, QuadraticControl));
  CHECK(e.defects.cwiseAbs().maxCoeff() < 1e-14);
  CHECK(e.objective == Approx(CubicState(kTf) - CubicState(kT0)).epsilon(1e-15));
}

TEST_CASE("Hermite-Simpson: the defects of a quartic state are the methods' errors") {
  // x = t^4, u = 4t^3.  Simpson is exact for the cubic rate: Simpson rows 0.  The Hermite
  // cubic misses x at the midpoint by x''''/4! (h/2)^2 (h/2)^2 = h^4/16 (h in time units).
  const test::RampOnUnevenMesh ramp{HermiteSimpson()};
  const auto x = [](double t) { return t * t * t * t; };
  const auto u = [](double t) { return 4 * t * t * t; };
  const test::Evaluated e = test::Evaluate(*ramp.nlp, PointFrom(*ramp.nlp, ramp.mesh, x, u));
  for (int k = 0; k < ramp.mesh.intervals(); ++k) {
    const double h = (ramp.mesh.breaks[k + 1] - ramp.mesh.breaks[k]) * (kTf - kT0);
    CHECK(e.defects[2 * k] == Approx(h * h * h * h / 16).epsilon(1e-11));
    CHECK(std::abs(e.defects[2 * k + 1]) < 1e-13);
  }
  CHECK(e.objective == Approx(x(kTf) - x(kT0)).epsilon(1e-14));
}

TEST_CASE("Hermite-Simpson: Recover gives the cubic state and quadratic control") {
  const test::RampOnUnevenMesh ramp{HermiteSimpson()};
  const Trajectory trajectory =
      ramp.nlp->Recover(AsSpan(PointFrom(*ramp.nlp, ramp.mesh, CubicState, QuadraticControl)));
  CHECK(trajectory.t0 == kT0);
  CHECK(trajectory.tf == kTf);
  REQUIRE(trajectory.state.num_pieces() == 4);
  REQUIRE(trajectory.control.num_pieces() == 4);
  REQUIRE(trajectory.nodes.times.size() == 9);
  CHECK(trajectory.nodes.times[3] == Approx(NodeTimes(ramp.mesh)[3]).epsilon(1e-15));
  const std::vector<double> t = NodeTimes(ramp.mesh);
  CHECK(trajectory.state.Breaks() == std::vector<double>{t[0], t[2], t[4], t[6], t[8]});
  CHECK(t[4] == Approx(1.2).epsilon(1e-15));
  test::CheckTrajectoryFollows(trajectory, CubicState, QuadraticControl);
}

TEST_CASE("Hermite-Simpson: fourth-order convergence of the lq-scalar objective") {
  // J = tanh(1)/2 (Riccati).  Measured errors: 7.335e-8, 4.587e-9, 2.867e-10, 1.792e-11 at
  // 10, 20, 40, 80 intervals: orders 4.00, 4.00, 4.00 (a QP: Ipopt solves it in one step,
  // far below these errors).
  test::CheckLqScalarOrder(HermiteSimpson(), 7.335e-8, 3.6, 4.4);
}

TEST_CASE("Hermite-Simpson: the recovered trajectory at a solution follows the method") {
  // lq-scalar (x' = u, f_j = u_j) at 10 intervals.  On interval k (nodes 2k, 2k + 1, 2k + 2):
  // the state is the cubic Hermite through (x_k, f_k, x_{k+1}, f_{k+1}), which at the
  // midpoint is (x_k + x_{k+1})/2 + h/8 (f_k - f_{k+1}) = x_m (the Hermite defect), and the
  // control is the quadratic through (u_k, u_m, u_{k+1}).
  const test::Solved s = test::Solve(HermiteSimpson(), "lq-scalar", 10, 1e-10);
  const NodeValues& nodes = s.trajectory.nodes;
  REQUIRE(nodes.times.size() == 21);
  std::vector<double> x(1), u(1);
  for (int k = 0; k < 10; ++k) {
    const int left = 2 * k, mid = left + 1, right = left + 2;
    const double h = nodes.times[right] - nodes.times[left];
    const double xk = nodes.states(left, 0), xk1 = nodes.states(right, 0);
    const double fk = nodes.controls(left, 0), fm = nodes.controls(mid, 0),
                 fk1 = nodes.controls(right, 0);
    s.trajectory.State(nodes.times[mid], x);
    CHECK(x[0] == Approx(0.5 * (xk + xk1) + h / 8 * (fk - fk1)).epsilon(1e-14));
    CHECK(x[0] == Approx(nodes.states(mid, 0)).epsilon(1e-12));
    s.trajectory.State(nodes.times[left] + h / 4, x);
    // Hermite basis at s = 1/4: 27/32, 9/64, 5/32, -3/64.
    CHECK(x[0] == Approx(27.0 / 32 * xk + 9.0 / 64 * h * fk + 5.0 / 32 * xk1 - 3.0 / 64 * h * fk1)
                      .epsilon(1e-14));
    s.trajectory.Control(nodes.times[mid], u);
    CHECK(u[0] == fm);
    s.trajectory.Control(nodes.times[left] + h / 4, u);
    CHECK(u[0] == Approx(0.375 * fk + 0.75 * fm - 0.125 * fk1).epsilon(1e-14));
  }
}

TEST_CASE("Hermite-Simpson: the validation problems reach their references") {
  // Tolerances from the measured errors at the meshes used (margin about 3 to 10) and the
  // references' own precision:
  //   bryson-denham   100: J - 4 = -1.19e-6 (1.06e-6 at 50; the boundary arc's junctions fall
  //                         between nodes, so the error is not monotone), state error 1.2e-7
  //   brachistochrone  50: 1.06e-9 (1.7e-8 at 25, 7e-11 at 100; cycloid reference to 1e-15)
  //   orbit-raising   200: -7.5e-10, but the reference 1.5252777 has 8 digits (+-5e-8)
  //   goddard         100: -9.6e-6 (-1.0e-5 at 50, -6.8e-6 at 200): the 6-digit reference
  //                         1.01283 (+-5e-6) and the singular arc's slow convergence.
  // Path violations between nodes are the method's: orbit-raising's quadratic control leaves
  // the unit circle by 8.4e-4; Goddard's quadratic control overshoots the thrust bound by at
  // most T_max / 8 = 0.4375 across the switch from full thrust (samples 3.5, 3.5, 0), 1/8 of
  // the thrust's normaliser 3.5; Bryson-Denham's x exceeds l by 1.1e-7 between nodes, 1e-6 of
  // x's normaliser l (core/verification.h).
  const std::vector<test::ReferenceCase> cases{
      {"bryson-denham", 100, 1e-5, 1e-6, 3e-6, 1e-12},
      {"brachistochrone", 50, 1e-8, 2e-7, 1e-12, 5e-8},
      {"orbit-raising", 200, 1e-7, 2e-7, 2e-3, 1e-9},
      {"goddard", 100, 3e-5, 5e-4, 1.0 / 8 + 1e-9, 2e-4},
  };
  test::CheckReferences(HermiteSimpson(), cases);
}

}  // namespace
}  // namespace ocplab::transcriptions
