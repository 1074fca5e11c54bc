#include "ocplab/core/lagrange_interpolation.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

using Catch::Matchers::Contains;

/// Chebyshev points of the second kind in increasing order, x_j = -cos(j pi / (n - 1)); their
/// barycentric weights are (-1)^j delta_j, delta_j = 1/2 at the ends and 1 inside (Berrut
/// and Trefethen 2004, eq. (5.4)).
std::vector<double> ChebyshevPoints(int n) {
  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) x[j] = -std::cos(std::numbers::pi * j / (n - 1));
  return x;
}

TEST_CASE("lagrange_interpolation: barycentric weights", "[core]") {
  // lambda_j = 1 / prod_{k != j} (x_j - x_k), normalised to max |lambda_j| = 1.
  const Eigen::VectorXd w3 = BarycentricWeights(std::vector<double>{-1.0, 0.0, 1.0});
  CHECK(w3(0) == Approx(0.5).epsilon(1e-15));
  CHECK(w3(1) == Approx(-1.0).epsilon(1e-15));
  CHECK(w3(2) == Approx(0.5).epsilon(1e-15));
  // Equispaced points: lambda_j proportional to (-1)^j binomial(4, j).
  const Eigen::VectorXd w5 = BarycentricWeights(std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
  const double binomial[] = {1.0, -4.0, 6.0, -4.0, 1.0};
  for (int j = 0; j < 5; ++j) CHECK(w5(j) == Approx(binomial[j] / 6.0).epsilon(1e-14));
  CHECK(BarycentricWeights(std::vector<double>{3.0}) == Eigen::VectorXd::Ones(1));

  // Chebyshev closed form up to n = 1000, where the raw products (~2^-n) underflow, and on
  // points scaled by 1e150 or 1e-150, where they overflow or underflow after a few factors.
  // The rounded points differ by as little as ~1/n^2 near the ends, so the weights carry
  // O(n^2 eps) errors (measured 1.4e-13 at n = 100, 7.9e-12 at n = 1000).
  for (int n : {2, 9, 100, 1000}) {
    for (double scale : {1.0, 1e150, 1e-150}) {
      INFO("n = " << n << ", scale = " << scale);
      std::vector<double> x = ChebyshevPoints(n);
      for (double& v : x) v *= scale;
      const Eigen::VectorXd w = BarycentricWeights(x);
      Eigen::VectorXd expected(n);
      for (int j = 0; j < n; ++j) {
        expected(j) = (j % 2 == 0 ? 1.0 : -1.0) * (j == 0 || j == n - 1 ? 0.5 : 1.0);
      }
      // Normalised to max |.| = 1 with the sign of w(0) (the common factor is arbitrary).
      expected *= (w(0) > 0 ? 1.0 : -1.0) / expected.cwiseAbs().maxCoeff();
      CHECK((w - expected).lpNorm<Eigen::Infinity>() < 1e-14 + 2e-17 * n * n);
    }
  }
}

TEST_CASE("lagrange_interpolation: Lagrange basis", "[core]") {
  const std::vector<double> x = ChebyshevPoints(30);
  const Eigen::VectorXd w = BarycentricWeights(x);
  Eigen::VectorXd values(30);
  for (int j = 0; j < 30; ++j) values(j) = std::exp(x[j]);
  for (int j = 0; j < 30; ++j) {
    CHECK(LagrangeBasis(x, w, x[j]) == Eigen::VectorXd::Unit(30, j));
  }
  for (double t : Eigen::VectorXd::LinSpaced(101, -0.999, 0.999)) {
    INFO("t = " << t);
    const Eigen::VectorXd basis = LagrangeBasis(x, w, t);
    CHECK(std::abs(basis.dot(values) - std::exp(t)) < 1e-14);
    CHECK(basis.sum() == Approx(1.0).epsilon(1e-14));
  }
  // A polynomial of degree m - 1 is reproduced on irregular points, also outside them and
  // with weights off by a common factor.
  const std::vector<double> irregular = {0.0, 0.1, 0.35, 0.7, 1.0, 1.6};
  const auto quintic = [](double t) { return std::pow(t - 0.4, 5) - 3.0 * t * t + 0.5; };
  Eigen::VectorXd samples(6);
  for (int j = 0; j < 6; ++j) samples(j) = quintic(irregular[j]);
  const Eigen::VectorXd scaled = 7.0 * BarycentricWeights(irregular);
  for (double t : {-0.3, 0.05, 0.5, 1.3, 1.6, 2.0}) {
    CHECK(LagrangeBasis(irregular, scaled, t).dot(samples) == Approx(quintic(t)).margin(1e-13));
  }
}

TEST_CASE("lagrange_interpolation: differentiation matrix", "[core]") {
  // Three points: the derivative of the quadratic interpolant at -1, 0, 1.
  const Eigen::MatrixXd d3 = DifferentiationMatrix(std::vector<double>{-1.0, 0.0, 1.0});
  Eigen::MatrixXd expected(3, 3);
  expected << -1.5, 2.0, -0.5, -0.5, 0.0, 0.5, 0.5, -2.0, 1.5;
  CHECK((d3 - expected).lpNorm<Eigen::Infinity>() < 1e-15);

  // Exact on every monomial of degree <= m - 1 on irregular points; rows sum to zero.
  const std::vector<double> x = {0.0, 0.1, 0.35, 0.7, 1.0, 1.6};
  const Eigen::MatrixXd d = DifferentiationMatrix(x);
  for (int k = 0; k < 6; ++k) {
    INFO("k = " << k);
    Eigen::VectorXd f(6), df(6);
    for (int i = 0; i < 6; ++i) {
      f(i) = std::pow(x[i], k);
      df(i) = k == 0 ? 0.0 : k * std::pow(x[i], k - 1);
    }
    CHECK((d * f - df).lpNorm<Eigen::Infinity>() < 1e-11);
  }
  CHECK((d * Eigen::VectorXd::Ones(6)).lpNorm<Eigen::Infinity>() < 1e-14);

  // Chebyshev corner entry D_00 = -(2 N^2 + 1) / 6, N = n - 1 (Trefethen, Spectral Methods
  // in MATLAB, 2000, thm. 7; increasing order flips the sign).
  const Eigen::MatrixXd dc = DifferentiationMatrix(ChebyshevPoints(65));
  CHECK(dc(0, 0) == Approx(-(2.0 * 64 * 64 + 1) / 6).epsilon(1e-12));
  CHECK(dc(64, 64) == Approx((2.0 * 64 * 64 + 1) / 6).epsilon(1e-12));
}

TEST_CASE("lagrange_interpolation: invalid input throws InvalidInput", "[core]") {
  const std::vector<double> repeated = {-1.0, 0.5, 0.5};
  CHECK_THROWS_WITH(BarycentricWeights(repeated),
                    Contains("interpolation points[1]") && Contains("distinct"));
  CHECK_THROWS_AS(BarycentricWeights(std::vector<double>{}), InvalidInput);
  CHECK_THROWS_AS(DifferentiationMatrix(repeated), InvalidInput);
  const std::vector<double> two = {0.0, 1.0};
  CHECK_THROWS_AS(LagrangeBasis(two, Eigen::VectorXd::Ones(3), 0.5), InvalidInput);
  CHECK_THROWS_AS(LagrangeBasis(std::vector<double>{}, Eigen::VectorXd(), 0.5), InvalidInput);
}

}  // namespace
}  // namespace ocplab
