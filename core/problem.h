// The optimal-control problem as transcriptions see it: a PhaseSetup plus pointwise
// evaluation of its functions with exact first and second derivatives.
//
// Point functions, at z = [x, u, p, t] (sizes nx, nu, np, 1):
//   F(z) = [ f(t, x, u, p) ; L(t, x, u, p) ; g(t, x, u, p) ]        (nx + 1 + ng outputs)
// Boundary functions, at w = [t0, x(t0), tf, x(tf), p] (sizes 1, nx, 1, nx, np):
//   B(w) = [ Phi(t0, x0, tf, xf, p) ; b(t0, x0, tf, xf, p) ]        (1 + nb outputs)
// For each, the values, the dense Jacobian dF/dz (row-major, outputs x inputs), and for a
// weight vector w_F the gradient and Hessian of w_F . F.  Problems written as scalar
// templates get all of this from automatic differentiation (core/autodiff_problem.h).
// Each function also states which derivative entries can be non-zero
// (core/derivative_pattern.h): dense unless the problem knows better; an AutoDiffProblem
// traces its model once (core/dependency_tracer.h).  The dense Jacobian and Hessian arrays
// are filled in full either way; entries outside the pattern are zero.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ocplab/core/derivative_pattern.h"
#include "ocplab/core/parameters.h"
#include "ocplab/core/phase_setup.h"

namespace ocplab {

class Trajectory;

/// A problem-specific result in physical units (e.g. fuel in kg).
struct DerivedValue {
  std::string name;
  double value = 0.0;
};

class Problem {
 public:
  Problem(std::string name, Dimensions dims, PhaseSetup setup, ParameterValues parameters);
  virtual ~Problem() = default;

  const std::string& name() const { return name_; }
  const Dimensions& dimensions() const { return dims_; }
  const PhaseSetup& setup() const { return setup_; }
  const ParameterValues& parameters() const { return parameters_; }

  int point_size() const { return dims_.states + dims_.controls + dims_.parameters + 1; }
  int point_outputs() const { return dims_.states + 1 + dims_.path; }
  int boundary_size() const { return 2 * dims_.states + dims_.parameters + 2; }
  int boundary_outputs() const { return 1 + dims_.boundary; }
  /// Offsets inside z and w.
  int point_time_index() const { return dims_.states + dims_.controls + dims_.parameters; }
  int running_cost_index() const { return dims_.states; }

  /// Entries of dF/dz and of the Hessian of weights . F at a point that can be non-zero.
  const DerivativePattern& point_pattern() const { return point_pattern_; }
  /// The same for B(w).
  const DerivativePattern& boundary_pattern() const { return boundary_pattern_; }

  virtual bool has_running_cost() const = 0;
  virtual bool has_terminal_cost() const = 0;

  /// F(z).
  virtual void PointValues(std::span<const double> z, std::span<double> values) const = 0;
  /// F(z) and dF/dz.
  virtual void PointJacobian(std::span<const double> z, std::span<double> values,
                             std::span<double> jacobian) const = 0;
  /// Gradient and full symmetric Hessian (row-major) of weights . F at z.
  virtual void PointHessian(std::span<const double> z, std::span<const double> weights,
                            std::span<double> gradient, std::span<double> hessian) const = 0;

  virtual void BoundaryValues(std::span<const double> w, std::span<double> values) const = 0;
  virtual void BoundaryJacobian(std::span<const double> w, std::span<double> values,
                                std::span<double> jacobian) const = 0;
  virtual void BoundaryHessian(std::span<const double> w, std::span<const double> weights,
                               std::span<double> gradient, std::span<double> hessian) const = 0;

  /// m > 0 when the running cost has the least-squares form L(z) = 1/2 sum_{i<m} r_i(z)^2
  /// (core/model.h, RunningResiduals); 0 otherwise.
  virtual int running_residuals() const { return 0; }
  /// r(z) and dr/dz (m x point_size, row-major); only when running_residuals() > 0.
  virtual void RunningResidualJacobian(std::span<const double> z, std::span<double> r,
                                       std::span<double> jacobian) const;

  /// Problem-specific results of a solution, in physical units; empty by default.
  virtual std::vector<DerivedValue> Derived(const Trajectory& trajectory) const;

  /// x' = f(t, x, u, p) at one time, for integrators.
  void Dynamics(double t, std::span<const double> x, std::span<const double> u,
                std::span<const double> p, std::span<double> xdot) const;

 protected:
  /// Replaces the dense default patterns (a derived class that knows its structure, once,
  /// in its constructor).
  void SetDerivativePatterns(DerivativePattern point, DerivativePattern boundary);

 private:
  std::string name_;
  Dimensions dims_;
  PhaseSetup setup_;
  ParameterValues parameters_;
  DerivativePattern point_pattern_, boundary_pattern_;
};

}  // namespace ocplab
