// The NLP of a collocation scheme (transcriptions/collocation_scheme.h) applied to a Problem.
//
// Variables, in order: for each node j the state x_j and, at evaluated nodes, the control
// u_j; then the parameters p; then t0 and tf where they are free.  Each variable is divided
// by its characteristic scale (PhaseSetup::scales); transcriptions/phase_program.h holds what
// this program shares with multiple shooting: the layout, the path and boundary rows, the cache.
// Constraints: the defects (row r * nx + i for state component i, divided by the state
// scale), then g at the path nodes, then b.
// Objective: (Phi(t0, x_0, tf, x_N, p) + (tf - t0) sum_j q_j L(z_j)) / objective scale.
//
// Costates (the covector mapping): comparing the defect terms of the Lagrangian,
// -T sum_r nu_r sum_j B_rj f_j, with the quadrature of the continuous term
// integral lambda^T f dt = T sum_j q_j lambda_j^T f_j gives, at every node with q_j > 0,
//   lambda_j = -(B^T nu)_j / q_j          (nu in physical units),
// which is GPOPS-II's Lambda_j / w_j for LGR (Garg et al. 2010) and the average of the two
// adjacent interval multipliers for trapezoidal.  Nodes without quadrature weight (the
// final LGR node) get NaN.
//
// Residual form (core/nlp.h), offered when the running cost is a sum of squares
// (Problem::running_residuals() = m > 0), there is no terminal cost, t0 and tf are fixed and
// every quadrature weight is >= 0: f = T sum_j q_j 1/2 |rho(z_j)|^2 / s_f = 1/2 sum r^2 with
//   r_{j,i} = sqrt(T q_j / s_f) rho_i(z_j)   for the nodes with q_j > 0.
//
// Derivatives are exact: per node the problem's AD Jacobian and Hessian of F, mapped
// through z_j = M_j y_j (y_j = [x_j, u_j, p, t0, tf], with t_j = (1 - tau_j) t0 + tau_j tf).
// The Lagrangian's node term is T phi_j(z_j) + psi_j(z_j) with T = tf - t0, phi_j the
// weighted f and L terms and psi_j the path multipliers' term, so its Hessian is
//   T M^T H_phi M + e (M^T grad phi)^T + (M^T grad phi) e^T + M^T H_psi M,   e = dT/dy.
// Sparsity: only the entries of the problem's derivative patterns (Problem::point_pattern(),
// boundary_pattern(), core/derivative_pattern.h) are emitted: a defect row r, state i holds
// A_rj at x_j,i and, for every node j with B_rj != 0, the columns of the inputs f_i depends
// on (and t0, tf where free); a node's Hessian block holds M^T H M over the pattern H of F
// and the t0/tf rows over the support of grad phi.  The patterns are recorded once
// (core/sparse_assembly.h), so the NLP's non-zero counts are those of the structure.
#pragma once

#include <memory>
#include <vector>

#include "ocplab/core/problem.h"
#include "ocplab/transcriptions/collocation_scheme.h"
#include "ocplab/transcriptions/phase_program.h"

namespace ocplab::transcriptions {

class CollocationProgram final : public PhaseProgram {
 public:
  CollocationProgram(const Problem& problem, CollocationScheme scheme);

  Trajectory Recover(std::span<const double> x,
                     std::span<const double> multipliers = {}) const override;
  std::unique_ptr<NlpWorkspace> MakeWorkspace() const override;

  const CollocationScheme& scheme() const { return scheme_; }

 private:
  class Workspace;

  /// (tf - t0) sum_j q_j L(z_j) and its gradient.
  double RunningCostIntegral(const PhaseWorkspace& work) const override;
  void AddIntegralGradient(const PhaseWorkspace& work, std::span<double> gradient) const override;
  /// sum_j A_rj x_j - (tf - t0) sum_j B_rj f(z_j).
  void AddDefects(const PhaseWorkspace& work, std::span<double> c) const override;
  template <typename Sink>
  void EmitJacobian(const PhaseWorkspace& work, Sink& sink) const;
  void EmitJacobianValues(const PhaseWorkspace& work, ValueAccumulator& sink) const override;

  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace& work, std::span<double> values) const override;
  template <typename Sink>
  void EmitHessian(Workspace& work, double sigma, bool structural, Sink& sink) const;
  /// Records the Jacobian's and the Hessian's patterns.
  void BuildPatterns();

  /// Sets num_residuals_ and residual_pattern_ when the objective has the residual form.
  void BuildResiduals();
  /// r (if non-empty) and the values of dr/dx (if non-empty) at x.
  bool EvaluateResiduals(std::span<const double> x, Workspace& work, std::span<double> r,
                         std::span<double> values) const;
  bool DoResiduals(std::span<const double> x, NlpWorkspace& work,
                   std::span<double> r) const override;
  bool DoResidualJacobianValues(std::span<const double> x, NlpWorkspace& work,
                                std::span<double> values) const override;

  CollocationScheme scheme_;
  /// Rate coefficients grouped by node: (defect row, B).
  std::vector<std::vector<std::pair<int, double>>> rates_by_node_;
  /// Entries of z that f or L depend on (the support of grad phi).
  std::vector<int> phi_inputs_;

  std::vector<int> residual_nodes_;       ///< Evaluated-node indices k with q_j > 0.
  std::vector<double> residual_weights_;  ///< sqrt(T q_j / s_f) per residual node.

  std::vector<int> hessian_slots_;
  Eigen::VectorXd hessian_factor_;
};

}  // namespace ocplab::transcriptions
