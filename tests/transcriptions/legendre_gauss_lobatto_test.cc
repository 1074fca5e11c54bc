#include "ocplab/transcriptions/legendre_gauss_lobatto.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/transcriptions/collocation_program.h"
#include "ocplab/transcriptions/registry.h"
#include "tests/transcriptions/pseudospectral_test_models.h"

namespace ocplab::transcriptions {
namespace {

TEST_CASE("lgl: tables of a multi-interval mesh", "[transcriptions]") {
  const Mesh mesh{{0.0, 0.25, 0.6, 1.0}, {4, 7, 3}};
  const CollocationScheme scheme = LobattoPseudospectral().Scheme(mesh);
  scheme.CheckConsistency();
  CHECK(scheme.num_nodes() == 1 + 3 + 6 + 2);
  CHECK(scheme.num_defect_rows == 4 + 7 + 3);
  CHECK(scheme.intervals == std::vector<std::pair<int, int>>{{0, 3}, {3, 9}, {9, 11}});
  CHECK(scheme.tau[3] == 0.25);
  CHECK(scheme.tau[9] == 0.6);
  CHECK(std::count(scheme.evaluated.begin(), scheme.evaluated.end(), 1) == scheme.num_nodes());
  // The LGL rule on each interval integrates tau^3 exactly (degree 3 <= 2 * 3 - 3).
  double integral = 0.0;
  for (int j = 0; j < scheme.num_nodes(); ++j) {
    integral += scheme.quadrature[j] * std::pow(scheme.tau[j], 3);
  }
  CHECK(integral == Approx(0.25).epsilon(1e-15));
  CHECK(FindTranscription("lgl").name() == "lgl");
  CHECK(FindTranscription("lgl").UniformMesh(1, 12).degrees == std::vector<int>{12});
}

TEST_CASE("lgl: minimum degree is 3", "[transcriptions]") {
  const auto problem = test::MakeProblem<test::PolynomialRates>();
  CHECK_THROWS_AS(LobattoPseudospectral().Transcribe(problem, Mesh::Uniform(2, 2)), InvalidInput);
  CHECK_NOTHROW(LobattoPseudospectral().Transcribe(problem, Mesh::Uniform(2, 3)));
}

TEST_CASE("lgl: zero defects on a polynomial of degree n - 1, not n", "[transcriptions]") {
  for (const Mesh& mesh : {Mesh::Uniform(1, 3), Mesh::Uniform(1, 9), Mesh::Uniform(1, 20),
                           Mesh{{0.0, 0.3, 0.45, 1.0}, {6, 9, 7}}}) {
    const int n = *std::min_element(mesh.degrees.begin(), mesh.degrees.end());
    INFO("intervals = " << mesh.intervals() << ", smallest degree = " << n);
    const auto exact = test::MakeProblem<test::PolynomialRates>(n - 2);
    const CollocationProgram nlp(exact, LobattoPseudospectral().Scheme(mesh));
    const Eigen::VectorXd x = test::PolynomialPoint(nlp, n - 1, n - 2);
    // Rounding of D X with |D| up to n^2 / 4 = 100: measured 2.3e-13 at n = 20.
    CHECK(test::MaxDefect(nlp, x) < 1e-12);
    // One degree more in x0, or in x1 through f(t): measured >= 1.1e-5.
    CHECK(test::MaxDefect(nlp, test::PolynomialPoint(nlp, n, n - 2)) > 1e-6);
    const auto too_high = test::MakeProblem<test::PolynomialRates>(n - 1);
    const CollocationProgram nlp_high(too_high, LobattoPseudospectral().Scheme(mesh));
    CHECK(test::MaxDefect(nlp_high, test::PolynomialPoint(nlp_high, n - 1, n - 1)) > 1e-6);

    // The recovered trajectory is the same polynomial between the nodes.
    const Trajectory trajectory = nlp.Recover(AsSpan(x));
    double worst = 0.0;
    for (double t = 0.5; t <= 2.0; t += 0.01) {
      double state[2], control[1];
      trajectory.State(t, state);
      trajectory.Control(t, control);
      const auto [x0, x1, u] = test::PolynomialSolution(n - 1, n - 2, t);
      worst = std::max({worst, std::abs(state[0] - x0), std::abs(state[1] - x1),
                        std::abs(control[0] - u)});
    }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("lgl: gradient, Jacobian and Hessian match finite differences", "[transcriptions]") {
  test::CheckNlpDerivatives(LobattoPseudospectral());
}

TEST_CASE("lgl: exponential convergence on lq-scalar", "[transcriptions]") {
  // Measured |J - tanh(1)/2| for n = 3..8 points: 6.6e-4, 3.5e-6, 1.6e-8, 3.4e-11, 6.5e-14,
  // 1e-16, i.e. a factor of 190 to 520 per point, then rounding.
  test::CheckExponentialConvergence(LobattoPseudospectral(), 3, 100, 1e-4);
}

TEST_CASE("lgl: multi-interval meshes reach the references", "[transcriptions]") {
  // Smooth problems: spectral accuracy on every interval (measured 5.7e-13 for lq-scalar,
  // 1.2e-11 for brachistochrone; its reference is the cycloid time to rounding).
  // Bryson-Denham, l = 1/9 (J = 4): the control has kinks at the junctions t = 1/3, 2/3.
  // Breaks there make the exact solution piecewise polynomial (x cubic, u linear); what
  // remains (measured 3.5e-7) is Ipopt's bound relaxation, 1e-8 on x <= l, times
  // dJ/dl = -4/(9 l^2) = -36.  A uniform mesh of 8 intervals of 6 points converges only
  // algebraically (measured 8.2e-5).
  test::CheckMultiIntervalReferences(LobattoPseudospectral(),
                                     {.lq_scalar = 1e-11,
                                      .brachistochrone = 1e-9,
                                      .bryson_denham_at_junctions = 1e-6,
                                      .bryson_denham_uniform = 3e-4});
}

}  // namespace
}  // namespace ocplab::transcriptions
