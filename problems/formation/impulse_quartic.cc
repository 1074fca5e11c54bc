#include "ocplab/problems/formation/impulse_quartic.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::formation {
namespace {

struct QuarticData {
  double a, b, rho, vc2, vd2;
};

QuarticData DataOf(const ImpulseProblem& problem) {
  problem.Validate();
  if (std::isinf(problem.alpha) || std::isinf(problem.beta)) {
    throw InvalidInput("alpha, beta", "an infinite weight", "finite weights for the quartic");
  }
  const double rc = astro::Norm(problem.chief.position_km);
  const double rd = astro::Norm(problem.deputy.position_km);
  return {problem.alpha, problem.beta, problem.mu_km3_s2 / rc - problem.mu_km3_s2 / rd,
          astro::SquaredNorm(problem.chief.velocity_km_s),
          astro::SquaredNorm(problem.deputy.velocity_km_s)};
}

}  // namespace

Quartic DerivedQuartic(const ImpulseProblem& problem) {
  const auto [a, b, rho, vc2, vd2] = DataOf(problem);
  return {rho, 4.0 * (b - a) * rho,
          (4.0 * a * a + 4.0 * b * b - 16.0 * a * b) * rho - 2.0 * a * a * vc2 + 2.0 * b * b * vd2,
          16.0 * a * b * (a - b) * rho - 8.0 * a * a * b * vc2 - 8.0 * a * b * b * vd2,
          16.0 * a * a * b * b * rho - 8.0 * a * a * b * b * vc2 + 8.0 * a * a * b * b * vd2};
}

Quartic PrintedQuartic(const ImpulseProblem& problem) {
  const auto [a, b, rho, vc2, vd2] = DataOf(problem);
  return {rho, (4.0 * b - 4.0 * a) * rho,
          (4.0 * a * a + 4.0 * b * b - 16.0 * a * b * b) * rho - 2.0 * a * a * vc2 +
              2.0 * b * b * vd2,
          (16.0 * a * a * b - 16.0 * a * b * b * b) * rho - 8.0 * a * a * b * vc2 -
              8.0 * a * b * b * vd2,
          16.0 * a * a * b * b * rho - 8.0 * a * a * b * b * vc2 + 8.0 * b * b * a * a * vd2};
}

double EvaluateQuartic(const Quartic& quartic, double lambda) {
  double value = 0.0;
  for (double coefficient : quartic) value = value * lambda + coefficient;
  return value;
}

std::vector<double> QuarticRootsIn(const Quartic& quartic, double lower, double upper) {
  OCPLAB_ASSERT(quartic[0] != 0.0);
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  for (int j = 0; j < 4; ++j) companion(0, j) = -quartic[j + 1] / quartic[0];
  for (int i = 1; i < 4; ++i) companion(i, i - 1) = 1.0;
  const Eigen::Vector4cd eigenvalues = Eigen::EigenSolver<Eigen::Matrix4d>(companion, false).eigenvalues();
  std::vector<double> roots;
  for (const std::complex<double>& z : eigenvalues) {
    if (std::abs(z.imag()) > 1e-6 * std::abs(z)) continue;
    double root = z.real();
    for (int step = 0; step < 8; ++step) {
      double value = 0.0, slope = 0.0;
      for (double coefficient : quartic) {
        slope = slope * root + value;
        value = value * root + coefficient;
      }
      if (slope == 0.0) break;
      root -= value / slope;
    }
    if (root > lower && root < upper) roots.push_back(root);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

}  // namespace ocplab::problems::formation
