// The analytic solution of the impulse problem (problems/formation/impulse_problem.h):
// hand-computed cases, the deputy-only (Gurfil 2005) and unweighted special cases, the energy
// condition and its derivative, and bad input.
#include "ocplab/problems/formation/impulse_problem.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/orbital_elements.h"
#include "ocplab/problems/formation/scenario_one.h"

namespace ocplab::problems::formation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double RelativeMismatchAfter(const ImpulseProblem& problem, const ImpulseSolution& solution) {
  const ImpulsedStates after = ApplyImpulses(problem, solution);
  const double chief = problems::astro::SpecificOrbitalEnergy(after.chief);
  return std::abs(problems::astro::SpecificOrbitalEnergy(after.deputy) - chief) / std::abs(chief);
}

// Both satellites at the same radius, velocities along +y with speeds vc and vd.
ImpulseProblem SameRadius(double vc, double vd, double alpha, double beta) {
  ImpulseProblem problem;
  problem.chief.position_km = {7000.0, 0.0, 0.0};
  problem.deputy.position_km = {0.0, 7000.0, 0.0};
  problem.chief.velocity_km_s = {0.0, vc, 0.0};
  problem.deputy.velocity_km_s = {-vd, 0.0, 0.0};
  problem.alpha = alpha;
  problem.beta = beta;
  return problem;
}

TEST_CASE("impulse_problem: equal radii end at the weighted mean speed", "[formation]") {
  // With r_c = r_d, eps_d^+ = eps_c^+ means equal speeds; from (20) lambda =
  // 2 alpha beta (v_d - v_c) / (alpha v_c + beta v_d) and both end at
  // (alpha v_c + beta v_d) / (alpha + beta) (worked out by hand from k_c v_c = k_d v_d).
  const double vc = 7.6, vd = 7.5;
  for (const auto& [alpha, beta] : {std::pair{0.5, 0.5}, std::pair{0.6, 0.4}, std::pair{0.1, 0.9}}) {
    const ImpulseProblem problem = SameRadius(vc, vd, alpha, beta);
    const ImpulseSolution solution = SolveImpulseAnalytically(problem);
    CHECK(solution.lambda == Approx(2.0 * alpha * beta * (vd - vc) / (alpha * vc + beta * vd)).epsilon(1e-13));
    const double mean = (alpha * vc + beta * vd) / (alpha + beta);
    const ImpulsedStates after = ApplyImpulses(problem, solution);
    CHECK(problems::astro::Norm(after.chief.velocity_km_s) == Approx(mean).epsilon(1e-14));
    CHECK(problems::astro::Norm(after.deputy.velocity_km_s) == Approx(mean).epsilon(1e-14));
    CHECK(after.chief.velocity_km_s.x() == 0.0);  // parallel to v_c, eq. (20)
    CHECK(after.deputy.velocity_km_s.y() == 0.0);
  }
}

TEST_CASE("impulse_problem: energies agree to 1e-12 after the Table 2 impulses", "[formation]") {
  const ScenarioOneSetup setup = SetUpScenarioOne();
  for (double alpha : {0.1, 0.4, 0.5, 0.6, 0.9}) {
    const ImpulseProblem problem = ScenarioOneProblem(setup, alpha, 1.0 - alpha);
    const ImpulseSolution solution = SolveImpulseAnalytically(problem);
    CHECK(RelativeMismatchAfter(problem, solution) <= 1e-12);
    CHECK(solution.lambda > -2.0 * problem.beta);
    CHECK(solution.lambda < 2.0 * problem.alpha);
    CHECK(solution.iterations <= 6);
    // First order: |dv_c| / |dv_d| = beta / alpha.
    CHECK(problems::astro::Norm(solution.chief_dv_km_s) / problems::astro::Norm(solution.deputy_dv_km_s) ==
          Approx(problem.beta / problem.alpha).epsilon(1e-3));
  }
}

TEST_CASE("impulse_problem: g is decreasing with the analytic derivative", "[formation]") {
  const ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), 0.6, 0.4);
  double previous = kInf;
  for (int k = 1; k < 40; ++k) {
    const double lambda = -0.8 + 2.0 * k / 40.0;  // inside (-0.8, 1.2)
    const double g = EnergyCondition(problem, lambda);
    CHECK(g < previous);
    previous = g;
    const double h = 1e-6;
    const double fd = (EnergyCondition(problem, lambda + h) - EnergyCondition(problem, lambda - h)) / (2 * h);
    CHECK(EnergyConditionDerivative(problem, lambda) == Approx(fd).epsilon(1e-6));
  }
}

TEST_CASE("impulse_problem: deputy-only is Gurfil's closed form", "[formation]") {
  // Gurfil (2005), eq. (10): the deputy alone matches the chief's energy; the cheapest change
  // of speed at fixed position is along v_d, to |v_d^+| = sqrt(2 (eps_c + mu / r_d)).
  ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), kInf, 1.0);
  const ImpulseSolution solution = SolveImpulseAnalytically(problem);
  CHECK(problems::astro::Norm(solution.chief_dv_km_s) == 0.0);
  const double target = std::sqrt(2.0 * (problems::astro::SpecificOrbitalEnergy(problem.chief) +
                                         problems::astro::kMuEarth / problems::astro::Norm(problem.deputy.position_km)));
  const ImpulsedStates after = ApplyImpulses(problem, solution);
  CHECK(problems::astro::Norm(after.deputy.velocity_km_s) == Approx(target).epsilon(1e-15));
  CHECK(problems::astro::Norm(solution.deputy_dv_km_s.cross(problem.deputy.velocity_km_s)) <=
        1e-15 * problems::astro::Norm(solution.deputy_dv_km_s) * problems::astro::Norm(problem.deputy.velocity_km_s));
  CHECK(RelativeMismatchAfter(problem, solution) <= 1e-12);
  // The multiplier is that of (20): dv_d = -lambda v_d / (2 beta + lambda).
  const ImpulseSolution from_lambda = ImpulsesOfMultiplier(problem, solution.lambda);
  CHECK(problems::astro::Norm(problems::astro::Vector3<double>(from_lambda.deputy_dv_km_s - solution.deputy_dv_km_s)) <=
        1e-9 * problems::astro::Norm(solution.deputy_dv_km_s));
  // A very large finite chief weight approaches it (dv_c ~ 1/alpha).
  problem.alpha = 1e6;
  const ImpulseSolution heavy = SolveImpulseAnalytically(problem);
  CHECK(problems::astro::Norm(problems::astro::Vector3<double>(heavy.deputy_dv_km_s - solution.deputy_dv_km_s)) <=
        1e-5 * problems::astro::Norm(solution.deputy_dv_km_s));
  // Chief-only, the mirror case.
  problem.alpha = 1.0;
  problem.beta = kInf;
  const ImpulseSolution chief_only = SolveImpulseAnalytically(problem);
  CHECK(problems::astro::Norm(chief_only.deputy_dv_km_s) == 0.0);
  CHECK(RelativeMismatchAfter(problem, chief_only) <= 1e-12);
}

TEST_CASE("impulse_problem: unweighted is any equal pair of weights", "[formation]") {
  // Eq. (11), alpha = beta = 1, against (12) with alpha = beta = 0.5: only alpha / beta
  // matters, lambda scales with the weights.
  const ScenarioOneSetup setup = SetUpScenarioOne();
  const ImpulseSolution one = SolveImpulseAnalytically(ScenarioOneProblem(setup, 1.0, 1.0));
  const ImpulseSolution half = SolveImpulseAnalytically(ScenarioOneProblem(setup, 0.5, 0.5));
  CHECK(one.lambda == Approx(2.0 * half.lambda).epsilon(1e-14));
  CHECK(problems::astro::Norm(problems::astro::Vector3<double>(one.chief_dv_km_s - half.chief_dv_km_s)) <=
        1e-13 * problems::astro::Norm(half.chief_dv_km_s));
  CHECK(problems::astro::Norm(problems::astro::Vector3<double>(one.deputy_dv_km_s - half.deputy_dv_km_s)) <=
        1e-13 * problems::astro::Norm(half.deputy_dv_km_s));
}

TEST_CASE("impulse_problem: propellant from the rocket equation", "[formation]") {
  // dv = Isp g0 gives m (1 - 1/e).
  CHECK(PropellantForImpulse(500.0, 300.0 * problems::astro::kStandardGravity * 1e-3, 300.0) ==
        Approx(500.0 * (1.0 - std::exp(-1.0))).epsilon(1e-14));
  CHECK(PropellantForImpulse(500.0, 0.0, 300.0) == 0.0);
}

TEST_CASE("impulse_problem: bad input throws InvalidInput", "[formation]") {
  ImpulseProblem problem = SameRadius(7.6, 7.5, 0.0, 0.5);
  CHECK_THROWS_AS(SolveImpulseAnalytically(problem), InvalidInput);
  problem.alpha = std::nan("");
  CHECK_THROWS_AS(SolveImpulseAnalytically(problem), InvalidInput);
  problem.alpha = kInf;
  problem.beta = kInf;
  CHECK_THROWS_AS(SolveImpulseAnalytically(problem), InvalidInput);
  problem = SameRadius(7.6, 7.5, 0.5, 0.5);
  problem.deputy.velocity_km_s.setZero();
  CHECK_THROWS_AS(SolveImpulseAnalytically(problem), InvalidInput);
  // The deputy alone cannot reach a chief energy below -mu / r_d.
  problem = SameRadius(1.0, 7.5, kInf, 1.0);
  problem.deputy.position_km = {0.0, 8000.0, 0.0};
  CHECK_THROWS_AS(SolveImpulseAnalytically(problem), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::formation
