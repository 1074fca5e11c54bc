#include "ocplab/transcriptions/legendre_gauss_radau.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/collocation_program.h"
#include "ocplab/transcriptions/registry.h"
#include "tests/support/registered_problems.h"
#include "tests/transcriptions/pseudospectral_test_models.h"

namespace ocplab::transcriptions {
namespace {

TEST_CASE("lgr: tables of a multi-interval mesh", "[transcriptions]") {
  const Mesh mesh{{0.0, 0.25, 0.6, 1.0}, {4, 7, 1}};
  const CollocationScheme scheme = RadauPseudospectral().Scheme(mesh);
  scheme.CheckConsistency();
  CHECK(scheme.num_nodes() == 4 + 7 + 1 + 1);
  CHECK(scheme.num_defect_rows == 4 + 7 + 1);
  CHECK(scheme.intervals == std::vector<std::pair<int, int>>{{0, 4}, {4, 11}, {11, 12}});
  CHECK(scheme.tau[4] == 0.25);
  CHECK(scheme.tau[11] == 0.6);
  // Only the final node is a state-only node.
  CHECK(std::count(scheme.evaluated.begin(), scheme.evaluated.end(), 1) == 12);
  CHECK(!scheme.evaluated.back());
  CHECK(scheme.path == scheme.evaluated);
  // The LGR rule on each interval integrates tau^6 exactly (degree 6 <= 2 * 4 - 2) on the
  // first two intervals; the last (n = 1) is the rectangle rule.
  double integral = 0.0;
  for (int j = 0; j < 11; ++j) integral += scheme.quadrature[j] * std::pow(scheme.tau[j], 6);
  CHECK(integral == Approx(std::pow(0.6, 7) / 7).epsilon(1e-14));
  CHECK(scheme.quadrature[11] == Approx(0.4).epsilon(1e-15));
  CHECK(scheme.quadrature[12] == 0.0);
  CHECK(FindTranscription("lgr").name() == "lgr");
  CHECK(FindTranscription("lgr").UniformMesh(1, 12).degrees == std::vector<int>{12});
}

TEST_CASE("lgr: minimum degree is 1", "[transcriptions]") {
  const auto problem = test::MakeProblem<test::PolynomialRates>();
  CHECK_THROWS_AS(RadauPseudospectral().Transcribe(problem, Mesh{{0.0, 0.5, 1.0}, {3, 0}}),
                  InvalidInput);
  CHECK_NOTHROW(RadauPseudospectral().Transcribe(problem, Mesh::Uniform(3, 1)));
}

TEST_CASE("lgr: zero defects on a polynomial of degree n, not n + 1", "[transcriptions]") {
  for (const Mesh& mesh : {Mesh::Uniform(3, 1), Mesh::Uniform(1, 2), Mesh::Uniform(1, 9),
                           Mesh::Uniform(1, 20), Mesh{{0.0, 0.3, 0.45, 1.0}, {6, 9, 7}}}) {
    const int n = *std::min_element(mesh.degrees.begin(), mesh.degrees.end());
    INFO("intervals = " << mesh.intervals() << ", smallest degree = " << n);
    const auto exact = test::MakeProblem<test::PolynomialRates>(n - 1);
    const CollocationProgram nlp(exact, RadauPseudospectral().Scheme(mesh));
    const Eigen::VectorXd x = test::PolynomialPoint(nlp, n, n - 1);
    // Rounding of D X: measured 7.5e-14 at n = 20.
    CHECK(test::MaxDefect(nlp, x) < 1e-12);
    // One degree more in x0, or in x1 through f(t): measured >= 1.1e-5.
    CHECK(test::MaxDefect(nlp, test::PolynomialPoint(nlp, n + 1, n - 1)) > 1e-6);
    const auto too_high = test::MakeProblem<test::PolynomialRates>(n);
    const CollocationProgram nlp_high(too_high, RadauPseudospectral().Scheme(mesh));
    CHECK(test::MaxDefect(nlp_high, test::PolynomialPoint(nlp_high, n, n)) > 1e-6);

    // The recovered trajectory is the same polynomial between the nodes, the control also
    // on the extrapolated end of each interval and at the final, state-only node.
    const Trajectory trajectory = nlp.Recover(AsSpan(x));
    double worst = 0.0;
    for (double t = 0.5; t <= 2.0 + 1e-12; t += 0.01) {
      double state[2], control[1];
      trajectory.State(t, state);
      trajectory.Control(t, control);
      const auto [x0, x1, u] = test::PolynomialSolution(n, n - 1, t);
      worst = std::max({worst, std::abs(state[0] - x0), std::abs(state[1] - x1),
                        std::abs(control[0] - u)});
    }
    CHECK(worst < 1e-12);
    const int last = nlp.scheme().num_nodes() - 1;
    CHECK(trajectory.nodes.controls(last, 0) ==
          Approx(test::PolynomialSolution(n, n - 1, 2.0)[2]).margin(1e-12));
    CHECK(trajectory.control.end() == 2.0);
  }
}

TEST_CASE("lgr: gradient, Jacobian and Hessian match finite differences", "[transcriptions]") {
  test::CheckNlpDerivatives(RadauPseudospectral());
}

TEST_CASE("lgr: exponential convergence on lq-scalar", "[transcriptions]") {
  // Measured |J - tanh(1)/2| for n = 1..7 points: 0.12 (explicit Euler), 3.8e-3, 3.5e-5,
  // 1.8e-7, 5.5e-10, 1.1e-12, 1.7e-15, i.e. a factor of 110 to 660 per point from n = 2,
  // then rounding.
  test::CheckExponentialConvergence(RadauPseudospectral(), 2, 50, 1e-3);
}

TEST_CASE("lgr: multi-interval meshes reach the references", "[transcriptions]") {
  // Smooth problems: spectral accuracy on every interval (measured 7.2e-15 for lq-scalar,
  // 5.0e-12 for brachistochrone; its reference is the cycloid time to rounding).
  // Bryson-Denham, l = 1/9 (J = 4): the control has kinks at the junctions t = 1/3, 2/3.
  // Breaks there make the exact solution piecewise polynomial (x cubic, u linear); what
  // remains (measured 3.5e-7, the same for Ipopt tolerances 1e-8 to 1e-12) is Ipopt's bound
  // relaxation, 1e-8 on x <= l, times dJ/dl = -4/(9 l^2) = -36.  A uniform mesh of 8
  // intervals of 6 points converges only algebraically (measured 2.1e-4).
  test::CheckMultiIntervalReferences(RadauPseudospectral(),
                                     {.lq_scalar = 1e-11,
                                      .brachistochrone = 1e-9,
                                      .bryson_denham_at_junctions = 1e-6,
                                      .bryson_denham_uniform = 6e-4});
}

TEST_CASE("lgr: orbit-raising on 8 intervals of 12 points within 1e-5 of r(tf)",
          "[transcriptions]") {
  // Bryson and Ho (1975): r(tf) = 1.5252777.  Measured |J - J*| = 6.8e-9 (45 iterations).
  const auto problem = test::MakeRegisteredProblem("orbit-raising");
  const RadauPseudospectral lgr;
  const auto nlp = lgr.Transcribe(*problem, lgr.UniformMesh(8, 12));
  const auto result = solvers::MakeSolver("ipopt")->Solve(*nlp, {});
  REQUIRE(result.status == solvers::SolverStatus::kConverged);
  CHECK(std::abs(result.objective + 1.5252777) < 1e-5);
}

}  // namespace
}  // namespace ocplab::transcriptions
