// The fixed-time impulse problem of fuel-balanced formation keeping, Mok, Choi, Cho, Bang
// (2010), KSAS, eqs. (9)-(20); Gurfil (2005), JGCD 28(4), eq. (10), is the deputy-only case:
//
//   minimise    alpha |dv_c|^2 + beta |dv_d|^2
//   subject to  eps_d^+ = |v_d + dv_d|^2/2 - mu/r_d = |v_c + dv_c|^2/2 - mu/r_c = eps_c^+   (9)
//
// with v_c, v_d the inertial velocities just before the impulses (the positions do not jump).
// Stationarity of Phi' = alpha|dv_c|^2 + beta|dv_d|^2 + lambda (eps_d^+ - eps_c^+) (12, 13):
//
//   dv_c = lambda v_c / (2 alpha - lambda),   dv_d = -lambda v_d / (2 beta + lambda)      (20)
//
// so both impulses are parallel to the current velocities: v_c^+ = k_c v_c, v_d^+ = k_d v_d,
// k_c = 2 alpha / (2 alpha - lambda), k_d = 2 beta / (2 beta + lambda). Substituted into (9)
// (eq. 14) and written with k^2 - 1 factored, so that no two energies of size mu/r are
// subtracted once deps = eps_d - eps_c (before the impulses) is known:
//
//   g(lambda) = deps - (v_d^2/2) lambda (4 beta + lambda) / (2 beta + lambda)^2
//                    - (v_c^2/2) lambda (4 alpha - lambda) / (2 alpha - lambda)^2 = 0.
//
// Admissible interval (18, 19): the Hessian of Phi' in (dv_c, dv_d) is
// diag(2 alpha - lambda (three times), 2 beta + lambda (three times)), positive definite iff
// -2 beta < lambda < 2 alpha. There
//
//   g'(lambda) = -4 beta^2 v_d^2 / (2 beta + lambda)^3 - 4 alpha^2 v_c^2 / (2 alpha - lambda)^3 < 0,
//
// and g -> +inf as lambda -> -2 beta from above, g -> -inf as lambda -> 2 alpha from below
// (v_c, v_d != 0): g is continuous and strictly decreasing, so it has exactly one root
// lambda* in the interval, found by Newton's method kept inside a shrinking sign bracket
// (bisection whenever a Newton step would leave it). The root is the global minimum: Phi'(., lambda*)
// is strictly convex, so its stationary point dv* minimises it, and for every feasible dv
// J(dv) = Phi'(dv, lambda*) >= Phi'(dv*, lambda*) = J(dv*).
// Linearised (|dv| << v): lambda ~ deps / (v_d^2/(2 beta) + v_c^2/(2 alpha)) and
// |dv_c| / |dv_d| ~ beta/alpha, |dv_c| + |dv_d| ~ |deps| / v, independent of the weights.
//
// A weight of +infinity means that satellite does not thrust. alpha = inf is Gurfil's
// deputy-only problem: k_c = 1 and g = deps - (v_d^2/2)(1 - k_d^2) = 0 gives
// k_d = sqrt(1 - 2 deps / v_d^2) in closed form (likewise for beta = inf); it needs
// 2 deps < v_d^2 (the deputy can reach the chief's energy by changing its speed).
// Only the ratio alpha/beta matters: (alpha, beta) and (s alpha, s beta) give the same
// impulses and lambda scaled by s. lambda is dimensionless.
#pragma once

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::formation {

/// The data of one impulse: both inertial states just before it and the weights.
struct ImpulseProblem {
  astro::CartesianState<double> chief;   ///< r [km], v [km/s], Earth-centred inertial
  astro::CartesianState<double> deputy;  ///< r [km], v [km/s], Earth-centred inertial
  double alpha = 0.5;  ///< chief weight, in (0, inf]; inf: the chief does not thrust
  double beta = 0.5;   ///< deputy weight, in (0, inf]; inf: the deputy does not thrust
  double mu_km3_s2 = astro::kMuEarth;

  /// Throws InvalidInput (field, value, allowed range) for weights outside (0, inf], both
  /// weights infinite, mu <= 0, a zero velocity or position, or non-finite states.
  void Validate() const;

  /// eps_d - eps_c before the impulses [km^2/s^2].
  double EnergyGap() const;
};

/// The impulses of a solution and how they were found.
struct ImpulseSolution {
  double lambda = 0.0;  ///< Lagrange multiplier of the energy condition [-]
  astro::Vector3<double> chief_dv_km_s = astro::Vector3<double>::Zero();
  astro::Vector3<double> deputy_dv_km_s = astro::Vector3<double>::Zero();
  int iterations = 0;  ///< Newton/bisection steps (0 for the closed forms)
};

/// g(lambda) above [km^2/s^2], for lambda strictly inside (-2 beta, 2 alpha).
double EnergyCondition(const ImpulseProblem& problem, double lambda);

/// g'(lambda) above [km^2/s^2].
double EnergyConditionDerivative(const ImpulseProblem& problem, double lambda);

/// The impulses (20) of a multiplier.
ImpulseSolution ImpulsesOfMultiplier(const ImpulseProblem& problem, double lambda);

/// The minimum-cost impulses: the unique admissible root of g (or the closed form for an
/// infinite weight). Validates the problem; throws InvalidInput when a single thrusting
/// satellite cannot reach the other's energy.
ImpulseSolution SolveImpulseAnalytically(const ImpulseProblem& problem);

/// Cost alpha |dv_c|^2 + beta |dv_d|^2 [km^2/s^2] (an infinite weight contributes 0).
double ImpulseCost(const ImpulseProblem& problem, const ImpulseSolution& solution);

/// Both inertial states just after the impulses.
struct ImpulsedStates {
  astro::CartesianState<double> chief;
  astro::CartesianState<double> deputy;
};
ImpulsedStates ApplyImpulses(const ImpulseProblem& problem, const ImpulseSolution& solution);

/// Propellant [kg] of an impulse |dv| [km/s] from mass_kg with specific impulse isp_s,
/// dm = m (1 - exp(-|dv| / (Isp g0))) (Tsiolkovsky).
double PropellantForImpulse(double mass_kg, double dv_km_s, double isp_s);

}  // namespace ocplab::problems::formation
