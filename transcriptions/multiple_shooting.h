// Direct multiple shooting (Bock and Plitt, "A multiple shooting algorithm for direct
// solution of optimal control problems", IFAC 1984; Betts, Practical Methods for Optimal
// Control, 2nd ed., 2010, sec. 3.3).
//
// The mesh 0 = tau_0 < ... < tau_K = 1 (t = t0 + tau (tf - t0)) has K shooting intervals.
// Variables, in order: x_0, u_0, x_1, u_1, ..., x_{K-1}, u_{K-1}, x_K, then u_K for a
// piecewise-linear control, then p, then t0 and tf where they are free; each divided by its
// characteristic scale (PhaseSetup::scales); the layout, the path and boundary rows and the
// cache of the evaluations are transcriptions/phase_program.h, shared with CollocationProgram.
// The control on interval k is u_k (piecewise constant) or (1 - sigma) u_k + sigma u_{k+1}
// (piecewise linear, continuous at the nodes), sigma = (tau - tau_k) / (tau_{k+1} - tau_k) in
// [0, 1].
//
// Interval map.  In the interval's own time sigma the augmented state s = [x; q] obeys
//   ds/dsigma = T F(x, U(sigma), p, t(sigma)),   F = [f; L],   T = (tau_{k+1} - tau_k)(tf - t0),
//   t(sigma) = t0 + (tau_k + sigma (tau_{k+1} - tau_k)) (tf - t0),
// integrated from s(0) = [x_k; 0] to sigma = 1 with M equal steps of a fixed-step Boost.Odeint
// stepper: classical RK4 (odeint::runge_kutta4, order 4) or Runge-Kutta-Fehlberg 7(8) used
// at fixed step (odeint::runge_kutta_fehlberg78, 13 stages, the order-8 solution; Fehlberg,
// NASA TR R-287, 1968), giving [Phi_k; Q_k] = RK^M(y_k), y_k = [x_k, u_k, (u_{k+1}), p, t0, tf].
// Constraints: continuity x_{k+1} - Phi_k = 0 (row k nx + i, divided by the state scale),
// then g at the nodes t_0..t_K (node k with the control at that node: u_min(k, K-1) for a
// constant control, u_k for a linear one), then b.
// Objective: (Phi(t0, x_0, tf, x_K, p) + sum_k Q_k) / objective scale.
//
// Sensitivities: the stepper integrates, beside s, the variational equation of S = ds/dy_k,
//   dS/dsigma = T (F_x S_x + F_u dU/dy + F_p dp/dy + F_t dt/dy) + F dT/dy,   S(0) = [I 0; 0 0],
// with F_z the problem's exact AD Jacobian (the same ceres::Jet machinery as every other
// method).  The step in sigma does not depend on y (the free times are inside T and t), so an
// explicit Runge-Kutta step applied to the pair (s, S) is exactly the derivative of the
// discrete step (differentiation and explicit RK discretisation commute; Hairer, Norsett and
// Wanner, Solving ODEs I, sec. II.6, internal differentiation): the NLP Jacobian is exact for
// the discrete map, with no finite differences.
//
// Sparsity: Phi_k,i can depend on x_k,j only when state i is reachable from state j in the
// graph of df/dx (its reflexive-transitive closure: every explicit Runge-Kutta stage composes
// f once more, so no step reaches further), on a control or parameter entry only through such
// a state whose f depends on it, and on t0 and tf always (they scale every rate); the path and
// boundary rows follow the problem's patterns (core/derivative_pattern.h).
//
// Hessian: not implemented (has_hessian() is false); solvers use their quasi-Newton
// approximation (Ipopt's L-BFGS, hessian_approximation = limited-memory, which the Ipopt
// adapter selects for an NLP without a Hessian even when an exact one is requested; SLSQP's
// BFGS).  Why: the exact Hessian of the Lagrangian would need second-order sensitivities of
// every interval map, a tensor of nx x ny x ny per step (or a forward-over-adjoint sweep),
// several times the cost of the first-order sweep, while the shooting NLP has few variables
// per interval and converges well quasi-Newton.  Costates are not estimated
// (Trajectory::nodes.costates empty).
//
// Recover(): the control as parameterised (constant or linear pieces); the state is
// re-integrated on each interval and each step becomes a cubic piece (the Hermite cubic
// through the step's end states and rates, sampled at 4 points), fourth-order accurate
// between the step points (exact at them, to the stepper's order).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "ocplab/core/problem.h"
#include "ocplab/transcriptions/phase_program.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab::transcriptions {

/// The fixed-step integrator of each shooting interval.
enum class ShootingStepper {
  kRk4,    ///< Classical Runge-Kutta, order 4 (odeint::runge_kutta4); "rk4".
  kRkf78,  ///< Runge-Kutta-Fehlberg 7(8) at fixed step, order 8; "rkf78".
};

/// How the control is parameterised on each interval.
enum class ShootingControl {
  kPiecewiseConstant,  ///< One value per interval; "constant".
  kPiecewiseLinear,    ///< Values at the K + 1 nodes, linear in between; "linear".
};

/// Options of the multiple-shooting transcription.
struct MultipleShootingOptions {
  ShootingStepper stepper = ShootingStepper::kRk4;
  int substeps = 8;  ///< M: stepper steps per shooting interval, >= 1.
  ShootingControl control = ShootingControl::kPiecewiseConstant;

  /// Throws InvalidInput naming `substeps` when it is below 1.
  void Validate() const;
};

/// The NLP of multiple shooting applied to a Problem (see the header comment).
class MultipleShootingProgram final : public PhaseProgram {
 public:
  MultipleShootingProgram(const Problem& problem, const Mesh& mesh,
                          MultipleShootingOptions options = {});

  bool has_hessian() const override { return false; }
  Trajectory Recover(std::span<const double> x,
                     std::span<const double> multipliers = {}) const override;
  std::unique_ptr<NlpWorkspace> MakeWorkspace() const override;

  int intervals() const { return num_nodes() - 1; }
  const MultipleShootingOptions& options() const { return options_; }

 private:
  class Workspace;

  /// Integrates every interval (with sensitivities on request).
  void PrepareMethod(bool jacobians, PhaseWorkspace& work) const override;
  /// sum_k Q_k and its gradient, from the sensitivities.
  double RunningCostIntegral(const PhaseWorkspace& work) const override;
  void AddIntegralGradient(const PhaseWorkspace& work, std::span<double> gradient) const override;
  /// x_{k+1} - Phi_k.
  void AddDefects(const PhaseWorkspace& work, std::span<double> c) const override;
  void EmitJacobianValues(const PhaseWorkspace& work, ValueAccumulator& sink) const override;

  /// flow_inputs_: which entries of y_k each end state Phi_k,i can depend on.
  void BuildFlowPattern();

  /// Integrates interval k from the physical point in `work`; writes s(t_{k+1}) and, with
  /// `sensitivities`, d s(t_{k+1}) / d y_k.  With `samples`, also appends the augmented state
  /// at the M + 1 sub-step points (nx + 1 values each).
  void Integrate(int k, bool sensitivities, Workspace& work,
                 std::vector<double>* samples = nullptr) const;
  /// The control at fraction sigma of interval k, into work.z.
  void SetControl(int k, double sigma, Workspace& work) const;
  bool linear_control() const { return options_.control == ShootingControl::kPiecewiseLinear; }

  /// Calls visit(column) for the NLP column of entry a of y_k = [x_k, u_k, (u_{k+1}), p, t0, tf].
  template <typename Visit>
  void ForIntervalColumn(int k, int a, Visit&& visit) const;
  template <typename Sink>
  void EmitJacobian(const PhaseWorkspace& work, Sink& sink) const;

  MultipleShootingOptions options_;
  int ny_;  ///< Size of y_k = [x_k, u_k, (u_{k+1}), p, t0, tf].
  int y_parameter_;  ///< Offset of p in y_k.

  /// Per state i, the entries a of y_k with d Phi_k,i / d y_k,a possibly non-zero.
  std::vector<std::vector<int>> flow_inputs_;
};

/// `multiple-shooting`: K uniform shooting intervals, M steps of the chosen stepper
/// each (options from the specification, transcriptions/registry.h).
class MultipleShooting final : public Transcription {
 public:
  explicit MultipleShooting(MultipleShootingOptions options = {});

  std::string_view name() const override { return "multiple-shooting"; }
  std::string_view description() const override {
    return "direct multiple shooting (Boost.Odeint, AD sensitivities), quasi-Newton Hessian, "
           "one per interval; options multiple-shooting:stepper=rk4|rkf78:substeps=8:"
           "control=constant|linear (defaults rk4, 8, constant)";
  }
  std::string specification() const override;
  /// The order of the control parameterisation, which bounds the accuracy long before the
  /// stepper does (order 4 or 8 with M substeps): 1 for a piecewise-constant control (the
  /// state of an interval of length h is off by O(h^2)), 2 for a piecewise-linear one.
  int order() const override {
    return options_.control == ShootingControl::kPiecewiseConstant ? 1 : 2;
  }
  const MultipleShootingOptions& options() const { return options_; }
  NlpSizeEstimate EstimateSize(const Dimensions& dims, const Mesh& mesh) const override;

 protected:
  std::unique_ptr<TranscribedNlp> DoTranscribe(const Problem& problem,
                                               const Mesh& mesh) const override;

 private:
  MultipleShootingOptions options_;
};

}  // namespace ocplab::transcriptions
