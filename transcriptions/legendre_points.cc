#include "ocplab/transcriptions/legendre_points.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "ocplab/core/lagrange_interpolation.h"
#include "ocplab/core/nlp.h"  // AsSpan

namespace ocplab::transcriptions {
namespace {

// Newton's method stops once a step is below kNewtonTolerance (the next step would be
// below rounding); the iteration cap only guards the invariant that it converges.
constexpr double kNewtonTolerance = 1e-15;
constexpr int kMaxNewtonIterations = 100;

void CheckPointCount(const char* function, int n, int min_n) {
  if (n < min_n || n > kMaxCollocationPoints) {
    throw std::invalid_argument(std::string(function) + ": n = " + std::to_string(n) +
                                " is out of range; n must be in [" + std::to_string(min_n) +
                                ", " + std::to_string(kMaxCollocationPoints) + "]");
  }
}

// P_N, P_{N-1} and their derivatives at x, N >= 1, by the three-term recurrence.
struct Legendre {
  double p = 0.0;
  double p_prev = 0.0;
  double dp = 0.0;
  double dp_prev = 0.0;
};

Legendre EvaluateLegendre(int degree, double x) {
  Legendre l{x, 1.0, 1.0, 0.0};
  for (int k = 1; k < degree; ++k) {
    const double p_next = ((2 * k + 1) * x * l.p - k * l.p_prev) / (k + 1);
    const double dp_next = x * l.dp + (k + 1) * l.p;
    l = {p_next, l.p, dp_next, l.dp};
  }
  return l;
}

// Root of a function near `x` by Newton's method; `step(x)` returns f(x) / f'(x).
template <typename Step>
double NewtonRoot(double x, const Step& step) {
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const double dx = step(x);
    x -= dx;
    if (std::abs(dx) <= kNewtonTolerance) return x;
  }
  throw std::logic_error("legendre_points: Newton iteration did not converge");
}

CollocationPoints WithBarycentricWeights(Eigen::VectorXd nodes, Eigen::VectorXd weights) {
  Eigen::VectorXd bary = BarycentricWeights(AsSpan(nodes));
  return {std::move(nodes), std::move(weights), std::move(bary)};
}

}  // namespace

CollocationPoints LegendreGaussLobatto(int n) {
  CheckPointCount("LegendreGaussLobatto", n, 2);
  const int N = n - 1;  // degree of P_N; interior nodes are the roots of P'_N
  Eigen::VectorXd nodes(n);
  Eigen::VectorXd weights(n);
  const double end_weight = 2.0 / (N * (N + 1.0));
  nodes(0) = -1.0;
  nodes(N) = 1.0;
  weights(0) = weights(N) = end_weight;
  // Lower half from Chebyshev-Gauss-Lobatto guesses; Newton on P'_N with P''_N from the
  // Legendre equation; the upper half by symmetry.
  for (int i = 1; 2 * i < N; ++i) {
    const double x = NewtonRoot(-std::cos(std::numbers::pi * i / N), [N](double t) {
      const Legendre l = EvaluateLegendre(N, t);
      return l.dp * (1.0 - t * t) / (2.0 * t * l.dp - N * (N + 1.0) * l.p);
    });
    const double p = EvaluateLegendre(N, x).p;
    nodes(i) = x;
    nodes(N - i) = -x;
    weights(i) = weights(N - i) = end_weight / (p * p);
  }
  if (N % 2 == 0) {
    const double p = EvaluateLegendre(N, 0.0).p;
    nodes(N / 2) = 0.0;
    weights(N / 2) = end_weight / (p * p);
  }
  return WithBarycentricWeights(std::move(nodes), std::move(weights));
}

CollocationPoints LegendreGaussRadau(int n) {
  CheckPointCount("LegendreGaussRadau", n, 1);
  Eigen::VectorXd nodes(n);
  Eigen::VectorXd weights(n);
  nodes(0) = -1.0;
  weights(0) = 2.0 / (static_cast<double>(n) * n);
  // Chebyshev-Gauss-Radau guesses; Newton on f / (1 + x), f = P_{n-1} + P_n, which
  // deflates the known root -1. At a root P_{n-1} = (1 - x) f' / (2n), so the weight
  // (1 - x) / (n^2 P_{n-1}^2) equals 4 / ((1 - x) f'^2); this form is insensitive to the
  // rounding of x, unlike the former whose P_{n-1} is O(1 - x) near +1.
  for (int i = 1; i < n; ++i) {
    const double guess = -std::cos(2.0 * std::numbers::pi * i / (2.0 * n - 1.0));
    const double x = NewtonRoot(guess, [n](double t) {
      const Legendre l = EvaluateLegendre(n, t);
      const double f = l.p + l.p_prev;
      return f / (l.dp + l.dp_prev - f / (1.0 + t));
    });
    const Legendre l = EvaluateLegendre(n, x);
    const double df = l.dp + l.dp_prev;
    nodes(i) = x;
    weights(i) = 4.0 / ((1.0 - x) * df * df);
  }
  return WithBarycentricWeights(std::move(nodes), std::move(weights));
}

Eigen::MatrixXd RadauDifferentiationMatrix(const Eigen::VectorXd& lgr_nodes) {
  const Eigen::Index n = lgr_nodes.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(lgr_nodes(i) < 1.0)) {
      throw std::invalid_argument("RadauDifferentiationMatrix: lgr_nodes(" + std::to_string(i) +
                                  ") = " + std::to_string(lgr_nodes(i)) +
                                  "; LGR nodes must lie in [-1, 1)");
    }
  }
  Eigen::VectorXd support(n + 1);
  support << lgr_nodes, 1.0;
  return DifferentiationMatrix(AsSpan(support)).topRows(n);
}

}  // namespace ocplab::transcriptions
