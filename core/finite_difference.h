// Finite-difference derivatives: the test oracle for every analytic or AD derivative, and the
// derivative fallback for problems whose functions are not templates on the scalar type
// (formulas and step analysis as in Nocedal and Wright, Numerical Optimization, 2nd ed.,
// 2006, sec. 8.1; Richardson extrapolation as in Press et al., Numerical Recipes, 3rd ed.,
// 2007, sec. 5.7).
//
// First derivatives, central differences with step h_j = r1 max(1, |x_j|):
//   D(h) = [F(x + h e_j) - F(x - h e_j)] / (2 h)
//        = dF/dx_j + h^2/6 F''' + O(h^4) + O(eps |F| / h),
// so r1 = eps^(1/3) ~ 6.1e-6 balances truncation and rounding (error ~ eps^(2/3) ~ 4e-11
// for a function whose length scale is of order max(1, |x_j|)).
// Second derivatives of a scalar s, second differences with step h_j = r2 max(1, |x_j|):
//   H_jj ~ [s(x + h_j e_j) - 2 s(x) + s(x - h_j e_j)] / h_j^2,
//   H_jk ~ [s(x + h_j e_j + h_k e_k) - s(x + h_j e_j - h_k e_k)
//           - s(x - h_j e_j + h_k e_k) + s(x - h_j e_j - h_k e_k)] / (4 h_j h_k),
// truncation O(h^2), rounding O(eps |s| / h^2), so r2 = eps^(1/4) ~ 1.2e-4 (error ~ eps^(1/2)).
// Richardson extrapolation (on by default): every quotient Q(h) above is even in h, so
//   R = [4 Q(h/2) - Q(h)] / 3
// removes the h^2 term (truncation O(h^4)) at twice the evaluations.  It keeps the default
// steps accurate for functions with a length scale much shorter than max(1, |x|), such as the
// Goddard drag exp(-500 (h - 1)), where the plain quotients are accurate only to about
// (500 h)^2 / 6 ~ 1.5e-6 (first) and (500 h)^2 / 12 ~ 3e-4 (second derivatives).
// Steps are rounded so that x + h is representable (h = (x + h) - x) and every quotient
// divides by the step actually taken.  Rounding bounds with Richardson: about
// 3 eps |F| / h ~ 1e-10 |F| for first derivatives and up to 23 eps |s| / h^2 ~ 3e-7 |s| for
// second differences (6e-8 |s| without): a Hessian from values alone is accurate relative to
// the size of the function, not of its curvature.
//
// NLP level (core/nlp.h): gradient of f and dense Jacobian of c from function values; the
// dense Hessian of the Lagrangian L = sigma f + lambda^T c either from central differences of
// the analytic gradient of L, grad L = sigma grad f + J^T lambda, column by column (r1 steps,
// then symmetrised as (H + H^T)/2), or from second differences of L itself (r2 steps).
// Problem level (core/problem.h): FiniteDifferenceProblem keeps the wrapped problem's values
// and computes its Jacobians by first differences and its Hessians by second differences of
// s = weights . F, so only PointValues and BoundaryValues of the wrapped problem are used;
// its derivative patterns are the wrapped problem's.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "ocplab/core/nlp.h"
#include "ocplab/core/problem.h"

namespace ocplab {

/// Relative steps and extrapolation of the finite differences.
struct FiniteDifferenceOptions {
  /// r1: first-derivative step h = r1 max(1, |x|); default eps^(1/3).
  double first_step = std::cbrt(std::numeric_limits<double>::epsilon());
  /// r2: second-derivative step h = r2 max(1, |x|); default eps^(1/4).
  double second_step = std::sqrt(std::sqrt(std::numeric_limits<double>::epsilon()));
  /// One Richardson step, [4 Q(h/2) - Q(h)] / 3: truncation O(h^4), twice the evaluations.
  bool richardson = true;

  /// Throws InvalidInput naming the first step outside (0, 0.1].
  void Validate() const;
};

/// The step r max(1, |x|), rounded so that (x + h) - x == h exactly.
double DifferenceStep(double x, double relative_step);

// ---- NLP level -------------------------------------------------------------------------
// Each returns false (leaving the output unspecified) when an evaluation fails.

/// Central-difference gradient of the objective at x (size n).
bool FiniteDifferenceGradient(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                              Eigen::VectorXd& gradient,
                              const FiniteDifferenceOptions& options = {});

/// Dense central-difference Jacobian of the constraints at x (m x n).
bool FiniteDifferenceJacobian(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                              Eigen::MatrixXd& jacobian,
                              const FiniteDifferenceOptions& options = {});

/// Dense Hessian of sigma f + lambda^T c at x (n x n, symmetric) from central differences of
/// the NLP's analytic gradient and Jacobian (first-derivative steps).
bool FiniteDifferenceHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                             std::span<const double> lambda, NlpWorkspace& work,
                             Eigen::MatrixXd& hessian,
                             const FiniteDifferenceOptions& options = {});

/// Dense Hessian of sigma f + lambda^T c at x from second differences of the function values
/// only (second-derivative steps); for checking the first derivatives and Hessian together.
bool SecondDifferenceHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                             std::span<const double> lambda, NlpWorkspace& work,
                             Eigen::MatrixXd& hessian,
                             const FiniteDifferenceOptions& options = {});

/// The rows x cols matrix with values[k] at (pattern.rows[k], pattern.cols[k]); duplicate
/// coordinates are summed.
Eigen::MatrixXd ExpandSparse(const SparsityPattern& pattern, std::span<const double> values,
                             int rows, int cols);

/// The symmetric n x n matrix whose lower triangle is given (asserts row >= col); duplicate
/// coordinates are summed.
Eigen::MatrixXd ExpandSymmetricLower(const SparsityPattern& pattern,
                                     std::span<const double> values, int n);

/// The NLP's own constraint Jacobian at x, dense (m x n).
bool EvaluateDenseJacobian(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                           Eigen::MatrixXd& jacobian);

/// The NLP's own Hessian of the Lagrangian at x, dense and symmetric (n x n).
bool EvaluateDenseHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                          std::span<const double> lambda, NlpWorkspace& work,
                          Eigen::MatrixXd& hessian);

// ---- Problem level -----------------------------------------------------------------------

/// A Problem whose derivatives are finite differences of another Problem's values.
///
/// Ownership: shares ownership of the wrapped problem (a std::unique_ptr converts), so the
/// wrapper can outlive the caller's handle.  Only the wrapped PointValues and BoundaryValues
/// are called; its own Jacobian and Hessian functions may be unimplemented (for example
/// throwing), which is how a model whose functions are not templates gets derivatives.
/// Name, dimensions, setup, parameters, costs present and Derived() are the wrapped ones.
/// Thread-safe (no mutable state); each derivative call allocates its small scratch vectors.
/// Costs per call, n = point or boundary size: Jacobian 4n evaluations (2n without
/// Richardson); Hessian 1 + 8n + 4n(n - 1) evaluations (half without Richardson).
class FiniteDifferenceProblem final : public Problem {
 public:
  explicit FiniteDifferenceProblem(std::shared_ptr<const Problem> inner,
                                   FiniteDifferenceOptions options = {});

  const Problem& inner() const { return *inner_; }
  const FiniteDifferenceOptions& options() const { return options_; }

  bool has_running_cost() const override { return inner_->has_running_cost(); }
  bool has_terminal_cost() const override { return inner_->has_terminal_cost(); }

  void PointValues(std::span<const double> z, std::span<double> values) const override;
  void PointJacobian(std::span<const double> z, std::span<double> values,
                     std::span<double> jacobian) const override;
  void PointHessian(std::span<const double> z, std::span<const double> weights,
                    std::span<double> gradient, std::span<double> hessian) const override;

  void BoundaryValues(std::span<const double> w, std::span<double> values) const override;
  void BoundaryJacobian(std::span<const double> w, std::span<double> values,
                        std::span<double> jacobian) const override;
  void BoundaryHessian(std::span<const double> w, std::span<const double> weights,
                       std::span<double> gradient, std::span<double> hessian) const override;

  std::vector<DerivedValue> Derived(const Trajectory& trajectory) const override;

 private:
  std::shared_ptr<const Problem> inner_;
  FiniteDifferenceOptions options_;
};

}  // namespace ocplab
