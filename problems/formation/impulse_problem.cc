#include "ocplab/problems/formation/impulse_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::formation {
namespace {

constexpr int kMaxIterations = 200;

bool IsWeight(double w) { return w > 0.0 && !std::isnan(w); }

void CheckFinite(const astro::CartesianState<double>& state, const char* field) {
  if (!state.position_km.allFinite() || !state.velocity_km_s.allFinite() ||
      astro::Norm(state.position_km) == 0.0 || astro::Norm(state.velocity_km_s) == 0.0) {
    throw InvalidInput(field, "a zero or non-finite state", "finite, non-zero r and v");
  }
}

}  // namespace

void ImpulseProblem::Validate() const {
  if (!IsWeight(alpha)) throw InvalidInput("alpha", FormatNumber(alpha), "a number in (0, inf]");
  if (!IsWeight(beta)) throw InvalidInput("beta", FormatNumber(beta), "a number in (0, inf]");
  if (std::isinf(alpha) && std::isinf(beta)) {
    throw InvalidInput("alpha, beta", "inf, inf", "at most one infinite weight");
  }
  if (!(mu_km3_s2 > 0.0) || !std::isfinite(mu_km3_s2)) {
    throw InvalidInput("mu", FormatNumber(mu_km3_s2), "a number > 0");
  }
  CheckFinite(chief, "chief state");
  CheckFinite(deputy, "deputy state");
}

double ImpulseProblem::EnergyGap() const {
  return astro::SpecificOrbitalEnergy(deputy, mu_km3_s2) -
         astro::SpecificOrbitalEnergy(chief, mu_km3_s2);
}

double EnergyCondition(const ImpulseProblem& problem, double lambda) {
  const double vc2 = astro::SquaredNorm(problem.chief.velocity_km_s);
  const double vd2 = astro::SquaredNorm(problem.deputy.velocity_km_s);
  double g = problem.EnergyGap();
  if (std::isfinite(problem.beta)) {
    const double b = 2.0 * problem.beta + lambda;
    g -= 0.5 * vd2 * lambda * (4.0 * problem.beta + lambda) / (b * b);
  }
  if (std::isfinite(problem.alpha)) {
    const double a = 2.0 * problem.alpha - lambda;
    g -= 0.5 * vc2 * lambda * (4.0 * problem.alpha - lambda) / (a * a);
  }
  return g;
}

double EnergyConditionDerivative(const ImpulseProblem& problem, double lambda) {
  const double vc2 = astro::SquaredNorm(problem.chief.velocity_km_s);
  const double vd2 = astro::SquaredNorm(problem.deputy.velocity_km_s);
  double derivative = 0.0;
  if (std::isfinite(problem.beta)) {
    const double b = 2.0 * problem.beta + lambda;
    derivative -= 4.0 * problem.beta * problem.beta * vd2 / (b * b * b);
  }
  if (std::isfinite(problem.alpha)) {
    const double a = 2.0 * problem.alpha - lambda;
    derivative -= 4.0 * problem.alpha * problem.alpha * vc2 / (a * a * a);
  }
  return derivative;
}

ImpulseSolution ImpulsesOfMultiplier(const ImpulseProblem& problem, double lambda) {
  ImpulseSolution solution;
  solution.lambda = lambda;
  if (std::isfinite(problem.alpha)) {
    solution.chief_dv_km_s = problem.chief.velocity_km_s * (lambda / (2.0 * problem.alpha - lambda));
  }
  if (std::isfinite(problem.beta)) {
    solution.deputy_dv_km_s =
        problem.deputy.velocity_km_s * (-lambda / (2.0 * problem.beta + lambda));
  }
  return solution;
}

ImpulseSolution SolveImpulseAnalytically(const ImpulseProblem& problem) {
  problem.Validate();
  const double gap = problem.EnergyGap();
  if (std::isinf(problem.alpha) || std::isinf(problem.beta)) {
    // One satellite thrusts: its speed ratio k solves k^2 = 1 +- 2 deps / v^2 directly.
    const bool deputy_thrusts = std::isinf(problem.alpha);
    const double v2 = astro::SquaredNorm(deputy_thrusts ? problem.deputy.velocity_km_s
                                                        : problem.chief.velocity_km_s);
    const double k2 = deputy_thrusts ? 1.0 - 2.0 * gap / v2 : 1.0 + 2.0 * gap / v2;
    if (!(k2 > 0.0)) {
      throw InvalidInput(deputy_thrusts ? "deputy state" : "chief state", FormatNumber(gap),
                         "an energy gap the single thrusting satellite can close by a speed "
                         "change (2 |deps| < v^2)");
    }
    const double k = std::sqrt(k2);
    // k_d = 2 beta / (2 beta + lambda), k_c = 2 alpha / (2 alpha - lambda).
    const double lambda = deputy_thrusts ? 2.0 * problem.beta * (1.0 / k - 1.0)
                                         : 2.0 * problem.alpha * (1.0 - 1.0 / k);
    ImpulseSolution solution = ImpulsesOfMultiplier(problem, lambda);
    const astro::Vector3<double>& v =
        deputy_thrusts ? problem.deputy.velocity_km_s : problem.chief.velocity_km_s;
    (deputy_thrusts ? solution.deputy_dv_km_s : solution.chief_dv_km_s) = v * (k - 1.0);
    return solution;
  }
  // Bracket (lower, upper) with g(lower) > 0 > g(upper); the open ends are the poles of g.
  double lower = -2.0 * problem.beta, upper = 2.0 * problem.alpha;
  const double vc2 = astro::SquaredNorm(problem.chief.velocity_km_s);
  const double vd2 = astro::SquaredNorm(problem.deputy.velocity_km_s);
  double lambda = gap / (vd2 / (2.0 * problem.beta) + vc2 / (2.0 * problem.alpha));
  if (!(lambda > lower && lambda < upper)) lambda = 0.5 * (lower + upper);
  int iterations = 0;
  for (; iterations < kMaxIterations; ++iterations) {
    const double g = EnergyCondition(problem, lambda);
    if (g == 0.0) break;
    (g > 0.0 ? lower : upper) = lambda;
    double next = lambda - g / EnergyConditionDerivative(problem, lambda);
    if (!(next > lower && next < upper)) next = 0.5 * (lower + upper);
    const double step = next - lambda;
    lambda = next;
    if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(lambda) ||
        next == lower || next == upper) {
      ++iterations;
      break;
    }
  }
  OCPLAB_ASSERT(iterations < kMaxIterations);
  ImpulseSolution solution = ImpulsesOfMultiplier(problem, lambda);
  solution.iterations = iterations;
  return solution;
}

double ImpulseCost(const ImpulseProblem& problem, const ImpulseSolution& solution) {
  double cost = 0.0;
  if (std::isfinite(problem.alpha)) cost += problem.alpha * astro::SquaredNorm(solution.chief_dv_km_s);
  if (std::isfinite(problem.beta)) cost += problem.beta * astro::SquaredNorm(solution.deputy_dv_km_s);
  return cost;
}

ImpulsedStates ApplyImpulses(const ImpulseProblem& problem, const ImpulseSolution& solution) {
  ImpulsedStates after{problem.chief, problem.deputy};
  after.chief.velocity_km_s += solution.chief_dv_km_s;
  after.deputy.velocity_km_s += solution.deputy_dv_km_s;
  return after;
}

double PropellantForImpulse(double mass_kg, double dv_km_s, double isp_s) {
  return mass_kg * -std::expm1(-1e3 * dv_km_s / (isp_s * astro::kStandardGravity));
}

}  // namespace ocplab::problems::formation
