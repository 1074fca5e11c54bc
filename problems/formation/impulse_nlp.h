// The impulse problem (impulse_problem.h; Mok et al. 2010, KSAS, eqs. 9 and 12) as a
// nonlinear program for the framework's solvers:
//
//   minimise  f(u) = alpha |u_c|^2 + beta |u_d|^2
//   subject to c(u) = [deps + v_d.dv_d + |dv_d|^2/2 - v_c.dv_c - |dv_c|^2/2] / (|v_c| s) = 0,
//   dv_c = s u_c, dv_d = s u_d  [km/s],  u = (u_c, u_d) in R^6,
//
// which is eps_d^+ - eps_c^+ = 0 with |v + dv|^2/2 = |v|^2/2 + v.dv + |dv|^2/2 expanded, so
// that the constraint does not subtract energies of size mu/r. The scale s = |deps| / |v_c|
// [km/s] (the linearised total impulse; 1 m/s if deps = 0) makes u, f and c of order one.
// A satellite with an infinite weight does not thrust: its three u are fixed at 0 by their
// bounds and its term leaves f. Starts from u = 0 (no impulse). Derivatives by forward-mode
// automatic differentiation (ceres::Jet, core/dual_numbers.h): the gradient and Jacobian
// with Jet<double, 6>, the Hessian of L = sigma f + lambda c with the nested Jet; the
// Hessian is diagonal (f and c are sums of functions of one variable each).
// Least-squares form (core/nlp.h): f = 1/2 |r|^2 with r = (sqrt(2 alpha) u_c, sqrt(2 beta)
// u_d), a diagonal Jacobian, so that Ceres' least-squares mode takes the same NLP.
// The inequality form asks only that the gap be closed or overshot, c(u) >= 0 when
// deps < 0 (c(u) <= 0 when deps > 0): the same minimiser, since f is convex with its
// unconstrained minimum u = 0 outside that set, so the minimiser lies on its boundary c = 0;
// it lets solvers without equality constraints (NLopt MMA) take the problem.
// The impulse stated as a multi-phase optimal-control problem is ImpulseMultiPhase
// (impulse_multiphase.h); this NLP stays for the reproduction's comparison of four solvers on
// one small NLP (Ipopt, SLSQP, Ceres' least-squares mode, MMA through the inequality form),
// which the multi-phase statement, with its coasts, cannot offer.
#pragma once

#include <span>

#include "ocplab/core/nlp.h"
#include "ocplab/problems/formation/impulse_problem.h"

namespace ocplab::problems::formation {

/// How the energy condition enters the NLP.
enum class EnergyConstraint {
  kEquality,    ///< c(u) = 0
  kInequality,  ///< c(u) >= 0 if deps < 0, c(u) <= 0 otherwise (same minimiser)
};

/// The NLP of one impulse problem; immutable and thread-safe.
class ImpulseNlp final : public Nlp {
 public:
  static constexpr int kVariables = 6;

  /// Validates the problem (InvalidInput).
  explicit ImpulseNlp(const ImpulseProblem& problem,
                      EnergyConstraint form = EnergyConstraint::kEquality);

  /// s [km/s]: dv = s u.
  double scale_km_s() const { return scale_km_s_; }

  /// The impulses [km/s] of a point u (lambda is NaN: it is not the solver's multiplier).
  ImpulseSolution SolutionAt(std::span<const double> u) const;

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace& work, double& f) const override;
  bool DoGradient(std::span<const double> x, NlpWorkspace& work,
                  std::span<double> gradient) const override;
  bool DoConstraints(std::span<const double> x, NlpWorkspace& work,
                     std::span<double> c) const override;
  bool DoJacobianValues(std::span<const double> x, NlpWorkspace& work,
                        std::span<double> values) const override;
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace& work, std::span<double> values) const override;
  bool DoResiduals(std::span<const double> x, NlpWorkspace& work,
                   std::span<double> r) const override;
  bool DoResidualJacobianValues(std::span<const double> x, NlpWorkspace& work,
                                std::span<double> values) const override;

 private:
  template <typename T>
  T Cost(const T* u) const;
  template <typename T>
  T Condition(const T* u) const;

  ImpulseProblem problem_;
  /// sqrt(2 alpha) for u_c (j < 3), sqrt(2 beta) for u_d: r_j = ResidualWeight(j) u_j.
  double ResidualWeight(int j) const;

  double chief_weight_, deputy_weight_;  ///< alpha, beta; 0 for an infinite weight
  double gap_km2_s2_;
  double scale_km_s_;
  double constraint_scale_;  ///< 1 / (|v_c| s)
};

}  // namespace ocplab::problems::formation
