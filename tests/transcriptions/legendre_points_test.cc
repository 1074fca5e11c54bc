#include "ocplab/transcriptions/legendre_points.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ocplab/core/lagrange_interpolation.h"
#include "ocplab/core/nlp.h"  // AsSpan

namespace ocplab::transcriptions {
namespace {

using Catch::Matchers::Contains;

// Integral of x^k over [-1, 1].
double MonomialIntegral(int k) { return k % 2 == 1 ? 0.0 : 2.0 / (k + 1); }

// Largest quadrature error over the monomials x^0..x^max_degree, each relative to
// max(1, sum_i |w_i x_i^k|), the scale of rounding in the sum.
double MaxMonomialQuadratureError(const CollocationPoints& points, int max_degree) {
  double worst = 0.0;
  for (int k = 0; k <= max_degree; ++k) {
    const Eigen::ArrayXd terms = points.weights.array() * points.nodes.array().pow(k);
    const double scale = std::max(1.0, terms.abs().sum());
    worst = std::max(worst, std::abs(terms.sum() - MonomialIntegral(k)) / scale);
  }
  return worst;
}

// Largest error of D * x^k against k x^(k-1) at `at`, k = 0..max_degree, relative to
// max(1, k).
double MaxMonomialDerivativeError(const Eigen::MatrixXd& D, const Eigen::VectorXd& support,
                                  const Eigen::VectorXd& at, int max_degree) {
  double worst = 0.0;
  for (int k = 0; k <= max_degree; ++k) {
    const Eigen::VectorXd f = support.array().pow(k).matrix();
    const Eigen::VectorXd exact =
        k == 0 ? Eigen::VectorXd::Zero(at.size()) : Eigen::VectorXd(k * at.array().pow(k - 1));
    worst = std::max(worst, (D * f - exact).lpNorm<Eigen::Infinity>() / std::max(1, k));
  }
  return worst;
}

const std::vector<int> kLargeN = {50, 150, 400, 1000};

/// The n-point rule on [-1, 1]: LegendreGaussLobatto or LegendreGaussRadau.
using Rule = CollocationPoints (*)(int n);

/// An n-point rule's nodes and weights in closed form.
struct ExpectedRule {
  int n;
  std::vector<double> nodes, weights;
};

/// Checks rule(n) against each expected rule: sizes, nodes to 1e-15, weights to 1e-14 relative.
void CheckSmallRules(Rule rule, const std::vector<ExpectedRule>& cases) {
  for (const ExpectedRule& e : cases) {
    const CollocationPoints p = rule(e.n);
    REQUIRE(p.nodes.size() == e.n);
    REQUIRE(p.weights.size() == e.n);
    REQUIRE(p.barycentric_weights.size() == e.n);
    for (int i = 0; i < e.n; ++i) {
      CHECK(p.nodes(i) == Approx(e.nodes[i]).margin(1e-15));
      CHECK(p.weights(i) == Approx(e.weights[i]).epsilon(1e-14));
    }
  }
}

/// Checks that rule(n) integrates x^0..x^(2n - deficit) exactly (1e-13) for n = first_n..20
/// and kLargeN, and not x^(2n - deficit + 1): the degree is sharp; the error there decays
/// like 4^-n, so that is checked for n <= 10.
void CheckExactDegree(Rule rule, int first_n, int deficit) {
  for (int n = first_n; n <= 20; ++n) {
    INFO("n = " << n);
    const CollocationPoints p = rule(n);
    CHECK(MaxMonomialQuadratureError(p, 2 * n - deficit) < 1e-13);
    if (n <= 10) {
      const int above = 2 * n - deficit + 1;
      const double error_above =
          p.weights.dot(p.nodes.array().pow(above).matrix()) - MonomialIntegral(above);
      CHECK(std::abs(error_above) > 1e-6);
    }
  }
  for (int n : kLargeN) {
    INFO("n = " << n);
    CHECK(MaxMonomialQuadratureError(rule(n), 2 * n - deficit) < 1e-13);
  }
}

TEST_CASE("legendre_points: LGL nodes and weights for small n", "[transcriptions]") {
  const double s5 = 1.0 / std::sqrt(5.0);
  const double s37 = std::sqrt(3.0 / 7.0);
  const std::vector<ExpectedRule> cases = {
      {2, {-1.0, 1.0}, {1.0, 1.0}},
      {3, {-1.0, 0.0, 1.0}, {1.0 / 3, 4.0 / 3, 1.0 / 3}},
      {4, {-1.0, -s5, s5, 1.0}, {1.0 / 6, 5.0 / 6, 5.0 / 6, 1.0 / 6}},
      {5, {-1.0, -s37, 0.0, s37, 1.0}, {0.1, 49.0 / 90, 32.0 / 45, 49.0 / 90, 0.1}},
  };
  CheckSmallRules(LegendreGaussLobatto, cases);
}

TEST_CASE("legendre_points: LGR nodes and weights for small n", "[transcriptions]") {
  const double s6 = std::sqrt(6.0);
  const std::vector<ExpectedRule> cases = {
      {1, {-1.0}, {2.0}},
      {2, {-1.0, 1.0 / 3}, {0.5, 1.5}},
      {3, {-1.0, (1 - s6) / 5, (1 + s6) / 5}, {2.0 / 9, (16 + s6) / 18, (16 - s6) / 18}},
  };
  CheckSmallRules(LegendreGaussRadau, cases);
}

TEST_CASE("legendre_points: nodes are increasing, LGL symmetric, LGR below +1",
          "[transcriptions]") {
  std::vector<int> ns = kLargeN;
  for (int n = 2; n <= 30; ++n) ns.push_back(n);
  for (int n : ns) {
    INFO("n = " << n);
    const CollocationPoints lgl = LegendreGaussLobatto(n);
    const CollocationPoints lgr = LegendreGaussRadau(n);
    CHECK(lgl.nodes(0) == -1.0);
    CHECK(lgl.nodes(n - 1) == 1.0);
    CHECK(lgr.nodes(0) == -1.0);
    CHECK(lgr.nodes(n - 1) < 1.0);
    for (int i = 1; i < n; ++i) {
      CHECK(lgl.nodes(i) > lgl.nodes(i - 1));
      CHECK(lgr.nodes(i) > lgr.nodes(i - 1));
    }
    for (int i = 0; i < n; ++i) {
      CHECK(lgl.nodes(i) == -lgl.nodes(n - 1 - i));
      CHECK(lgl.weights(i) == lgl.weights(n - 1 - i));
    }
    CHECK(lgl.weights.minCoeff() > 0.0);
    CHECK(lgr.weights.minCoeff() > 0.0);
    CHECK(lgl.weights.sum() == Approx(2.0).epsilon(1e-14));
    CHECK(lgr.weights.sum() == Approx(2.0).epsilon(1e-14));
  }
}

TEST_CASE("legendre_points: LGL quadrature is exact to degree 2n - 3 and no further",
          "[transcriptions]") {
  CheckExactDegree(LegendreGaussLobatto, 2, 3);
}

TEST_CASE("legendre_points: LGR quadrature is exact to degree 2n - 2 and no further",
          "[transcriptions]") {
  CheckExactDegree(LegendreGaussRadau, 1, 2);
}

TEST_CASE("legendre_points: quadrature of exp(x) stays accurate for large n",
          "[transcriptions]") {
  const double exact = std::exp(1.0) - std::exp(-1.0);
  for (int n : kLargeN) {
    INFO("n = " << n);
    for (const CollocationPoints& p : {LegendreGaussLobatto(n), LegendreGaussRadau(n)}) {
      CHECK(std::abs(p.weights.dot(p.nodes.array().exp().matrix()) - exact) < 1e-13);
    }
  }
}

TEST_CASE("legendre_points: barycentric weights match the closed forms", "[transcriptions]") {
  // Closed forms (Wang, Huybrechs & Vandewalle, Math. Comp. 83, 2014): on LGL points
  // lambda_j ~ (-1)^j sqrt(w_j); on LGR points including -1, lambda_j ~ (-1)^j sqrt((1 -
  // x_j) w_j). Checked up to n = 1000, where the raw products would underflow; the closed
  // forms carry the O(n^2 eps) rounding of the quadrature weights, hence the tolerance.
  for (int n : {2, 3, 7, 20, 150, 1000}) {
    INFO("n = " << n);
    const CollocationPoints lgl = LegendreGaussLobatto(n);
    const CollocationPoints lgr = LegendreGaussRadau(n);
    Eigen::VectorXd lgl_expected = lgl.weights.cwiseSqrt();
    Eigen::VectorXd lgr_expected = ((1.0 - lgr.nodes.array()) * lgr.weights.array()).sqrt();
    for (int j = 1; j < n; j += 2) {
      lgl_expected(j) = -lgl_expected(j);
      lgr_expected(j) = -lgr_expected(j);
    }
    lgl_expected *= lgl.barycentric_weights(0) / lgl_expected(0);
    lgr_expected *= lgr.barycentric_weights(0) / lgr_expected(0);
    const double tolerance = 1e-14 + 2e-17 * n * n;
    CHECK((lgl.barycentric_weights - lgl_expected).lpNorm<Eigen::Infinity>() < tolerance);
    CHECK((lgr.barycentric_weights - lgr_expected).lpNorm<Eigen::Infinity>() < tolerance);
    CHECK(lgl.barycentric_weights.cwiseAbs().maxCoeff() == 1.0);
    CHECK(lgl.barycentric_weights == BarycentricWeights(AsSpan(lgl.nodes)));
  }
}

TEST_CASE("legendre_points: differentiation is exact on polynomials of degree n - 1",
          "[transcriptions]") {
  for (int n = 2; n <= 20; ++n) {
    INFO("n = " << n);
    for (const Eigen::VectorXd& x : {LegendreGaussLobatto(n).nodes, LegendreGaussRadau(n).nodes}) {
      const Eigen::MatrixXd D = DifferentiationMatrix(AsSpan(x));
      REQUIRE(D.rows() == n);
      REQUIRE(D.cols() == n);
      CHECK(MaxMonomialDerivativeError(D, x, x, n - 1) < 1e-12);
      CHECK((D * Eigen::VectorXd::Ones(n)).lpNorm<Eigen::Infinity>() < 1e-12);
    }
  }
  // LGL corner entries D_00 = -N (N + 1) / 4 = -D_NN, N = n - 1 (Canuto et al. 2006).
  const Eigen::MatrixXd D = DifferentiationMatrix(AsSpan(LegendreGaussLobatto(150).nodes));
  CHECK(D(0, 0) == Approx(-149.0 * 150.0 / 4).epsilon(1e-12));
  CHECK(D(149, 149) == Approx(149.0 * 150.0 / 4).epsilon(1e-12));
}

TEST_CASE("legendre_points: Radau differentiation matrix is exact on degree n",
          "[transcriptions]") {
  Eigen::VectorXd lgr1(1);
  lgr1 << -1.0;
  const Eigen::MatrixXd D1 = RadauDifferentiationMatrix(lgr1);
  REQUIRE(D1.rows() == 1);
  REQUIRE(D1.cols() == 2);
  CHECK(D1(0, 0) == Approx(-0.5).epsilon(1e-15));
  CHECK(D1(0, 1) == Approx(0.5).epsilon(1e-15));

  for (int n = 1; n <= 20; ++n) {
    INFO("n = " << n);
    const Eigen::VectorXd tau = LegendreGaussRadau(n).nodes;
    Eigen::VectorXd support(n + 1);
    support << tau, 1.0;
    const Eigen::MatrixXd D = RadauDifferentiationMatrix(tau);
    REQUIRE(D.rows() == n);
    REQUIRE(D.cols() == n + 1);
    CHECK(MaxMonomialDerivativeError(D, support, tau, n) < 1e-12);
    // Not exact one degree higher: the support has only n + 1 points.
    if (n >= 2) CHECK(MaxMonomialDerivativeError(D, support, tau, n + 1) > 1e-6);
  }
  Eigen::VectorXd bad(2);
  bad << -1.0, 1.0;
  CHECK_THROWS_AS(RadauDifferentiationMatrix(bad), std::invalid_argument);
}

TEST_CASE("legendre_points: spectral accuracy is kept for n = 150", "[transcriptions]") {
  const CollocationPoints lgl = LegendreGaussLobatto(150);
  const Eigen::VectorXd& x = lgl.nodes;
  const Eigen::MatrixXd D = DifferentiationMatrix(AsSpan(x));
  const Eigen::VectorXd sin_x = x.array().sin().matrix();
  const Eigen::VectorXd exp_x = x.array().exp().matrix();
  CHECK((D * sin_x - Eigen::VectorXd(x.array().cos())).lpNorm<Eigen::Infinity>() < 1e-10);
  CHECK((D * exp_x - exp_x).lpNorm<Eigen::Infinity>() < 1e-10);
  CHECK(std::abs(lgl.weights.dot(exp_x) - (std::exp(1.0) - std::exp(-1.0))) < 1e-13);

  const Eigen::VectorXd tau = LegendreGaussRadau(150).nodes;
  Eigen::VectorXd support(151);
  support << tau, 1.0;
  const Eigen::VectorXd exp_support = support.array().exp().matrix();
  const Eigen::VectorXd exp_tau = tau.array().exp().matrix();
  CHECK((RadauDifferentiationMatrix(tau) * exp_support - exp_tau).lpNorm<Eigen::Infinity>() <
        1e-10);
}

TEST_CASE("legendre_points: interpolation on LGR points extrapolates to +1",
          "[transcriptions]") {
  // A polynomial of degree n - 1 is reproduced on the n LGR points, also at the
  // non-collocated end +1 (where the LGR transcription extrapolates its control).
  const CollocationPoints r = LegendreGaussRadau(8);
  const auto septic = [](double x) { return std::pow(x - 0.3, 7) + 2.0 * x * x - 1.0; };
  Eigen::VectorXd samples(8);
  for (int i = 0; i < 8; ++i) samples(i) = septic(r.nodes(i));
  for (double x : {-0.95, -0.2, 0.5, 1.0}) {
    CHECK(LagrangeBasis(AsSpan(r.nodes), r.barycentric_weights, x).dot(samples) ==
          Approx(septic(x)).margin(1e-13));
  }
}

TEST_CASE("legendre_points: invalid input throws std::invalid_argument", "[transcriptions]") {
  for (int n : {-3, 0, 1, 1001}) {
    INFO("n = " << n);
    CHECK_THROWS_AS(LegendreGaussLobatto(n), std::invalid_argument);
  }
  for (int n : {-3, 0, 1001}) {
    INFO("n = " << n);
    CHECK_THROWS_AS(LegendreGaussRadau(n), std::invalid_argument);
  }
  CHECK_THROWS_WITH(LegendreGaussLobatto(1), Contains("n = 1") && Contains("[2, 1000]"));
  CHECK_THROWS_WITH(LegendreGaussRadau(1001), Contains("n = 1001") && Contains("[1, 1000]"));
  CHECK_NOTHROW(LegendreGaussLobatto(1000));
  CHECK_NOTHROW(LegendreGaussRadau(1));
}

}  // namespace
}  // namespace ocplab::transcriptions
