#include "ocplab/core/finite_difference.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

/// The step h rounded so that (x + h) - x == h exactly (IEEE arithmetic, no fast-math).
double RoundedStep(double x, double h) { return (x + h) - x; }

/// The wrapped problem, checked before the base class copies its setup.
const Problem& Checked(const std::shared_ptr<const Problem>& inner) {
  OCPLAB_ASSERT(inner != nullptr);
  return *inner;
}

/// Central difference quotients of a vector function: column j of `columns` (outputs x n)
/// approximates d out / d x_j.  eval(x, out) -> bool.
template <typename Eval>
bool CentralDifferences(Eval&& eval, std::span<const double> x, int outputs,
                        const FiniteDifferenceOptions& options, Eigen::MatrixXd& columns) {
  const int n = static_cast<int>(x.size());
  columns.setZero(outputs, n);
  std::vector<double> point(x.begin(), x.end());
  Eigen::VectorXd plus(outputs), minus(outputs);
  const auto quotient = [&](int j, double h, Eigen::VectorXd& q) {
    point[j] = x[j] + h;
    if (!eval(std::span<const double>(point), plus)) return false;
    point[j] = x[j] - h;
    if (!eval(std::span<const double>(point), minus)) return false;
    point[j] = x[j];
    q = (plus - minus) / (2.0 * h);
    return true;
  };
  Eigen::VectorXd coarse(outputs), fine(outputs);
  for (int j = 0; j < n; ++j) {
    const double h = options.first_step * std::max(1.0, std::abs(x[j]));
    if (!quotient(j, RoundedStep(x[j], h), coarse)) return false;
    if (options.richardson) {
      if (!quotient(j, RoundedStep(x[j], 0.5 * h), fine)) return false;
      columns.col(j) = (4.0 * fine - coarse) / 3.0;
    } else {
      columns.col(j) = coarse;
    }
  }
  return true;
}

/// Second differences of a scalar function s(x, value) -> bool: the symmetric Hessian.
template <typename Scalar>
bool SecondDifferences(Scalar&& s, std::span<const double> x,
                       const FiniteDifferenceOptions& options, Eigen::MatrixXd& hessian) {
  const int n = static_cast<int>(x.size());
  hessian.setZero(n, n);
  std::vector<double> point(x.begin(), x.end());
  double center = 0.0;
  if (!s(std::span<const double>(point), center)) return false;
  const auto value = [&](double& out) { return s(std::span<const double>(point), out); };

  // Quotients for one refinement level: steps h_j = `relative` max(1, |x_j|).
  const auto level = [&](double relative, Eigen::MatrixXd& q) {
    q.setZero(n, n);
    std::vector<double> h(n);
    for (int j = 0; j < n; ++j) h[j] = DifferenceStep(x[j], relative);
    for (int j = 0; j < n; ++j) {
      double up = 0.0, down = 0.0;
      point[j] = x[j] + h[j];
      if (!value(up)) return false;
      point[j] = x[j] - h[j];
      if (!value(down)) return false;
      point[j] = x[j];
      q(j, j) = (up - 2.0 * center + down) / (h[j] * h[j]);
      for (int k = 0; k < j; ++k) {
        double pp = 0.0, pm = 0.0, mp = 0.0, mm = 0.0;
        for (auto [sj, sk, out] : {std::tuple{1.0, 1.0, &pp}, std::tuple{1.0, -1.0, &pm},
                                   std::tuple{-1.0, 1.0, &mp}, std::tuple{-1.0, -1.0, &mm}}) {
          point[j] = x[j] + sj * h[j];
          point[k] = x[k] + sk * h[k];
          if (!value(*out)) return false;
        }
        point[j] = x[j];
        point[k] = x[k];
        q(j, k) = q(k, j) = (pp - pm - mp + mm) / (4.0 * h[j] * h[k]);
      }
    }
    return true;
  };
  Eigen::MatrixXd coarse, fine;
  if (!level(options.second_step, coarse)) return false;
  if (!options.richardson) {
    hessian = coarse;
    return true;
  }
  if (!level(0.5 * options.second_step, fine)) return false;
  hessian = (4.0 * fine - coarse) / 3.0;
  return true;
}

bool AllZero(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; });
}

/// Gradient and Hessian of s(v) = weights . F(v) by differences of F's values.
template <typename Values>
void WeightedHessian(Values&& values, int outputs, std::span<const double> v,
                     std::span<const double> weights, const FiniteDifferenceOptions& options,
                     std::span<double> gradient, std::span<double> hessian) {
  const int n = static_cast<int>(v.size());
  OCPLAB_ASSERT(static_cast<int>(weights.size()) == outputs);
  OCPLAB_ASSERT(static_cast<int>(gradient.size()) == n);
  OCPLAB_ASSERT(static_cast<int>(hessian.size()) == n * n);
  if (AllZero(weights)) {
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill(hessian.begin(), hessian.end(), 0.0);
    return;
  }
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), outputs);
  std::vector<double> scratch(outputs);
  const auto s = [&](std::span<const double> point, double& out) {
    values(point, std::span<double>(scratch));
    out = w.dot(Eigen::Map<const Eigen::VectorXd>(scratch.data(), outputs));
    return true;
  };
  Eigen::MatrixXd row;
  CentralDifferences(
      [&](std::span<const double> point, Eigen::VectorXd& out) { return s(point, out[0]); }, v,
      1, options, row);
  Eigen::Map<Eigen::VectorXd>(gradient.data(), n) = row.row(0).transpose();
  Eigen::MatrixXd h;
  SecondDifferences(s, v, options, h);
  Eigen::Map<Eigen::MatrixXd>(hessian.data(), n, n) = h;  // symmetric: layout is immaterial
}

/// Values and row-major Jacobian of F by central differences.
template <typename Values>
void Jacobian(Values&& values, int outputs, std::span<const double> v,
              const FiniteDifferenceOptions& options, std::span<double> out,
              std::span<double> jacobian) {
  const int n = static_cast<int>(v.size());
  OCPLAB_ASSERT(static_cast<int>(out.size()) == outputs);
  OCPLAB_ASSERT(static_cast<int>(jacobian.size()) == outputs * n);
  values(v, out);
  std::vector<double> scratch(outputs);
  Eigen::MatrixXd columns;
  CentralDifferences(
      [&](std::span<const double> point, Eigen::VectorXd& result) {
        values(point, std::span<double>(scratch));
        result = Eigen::Map<const Eigen::VectorXd>(scratch.data(), outputs);
        return true;
      },
      v, outputs, options, columns);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      jacobian.data(), outputs, n) = columns;
}

/// sigma grad f + J^T lambda at x.
bool LagrangianGradient(const Nlp& nlp, std::span<const double> x, double sigma,
                        std::span<const double> lambda, NlpWorkspace& work,
                        std::vector<double>& jacobian_values, Eigen::VectorXd& out) {
  out.resize(nlp.num_variables());
  if (!nlp.Gradient(x, work, AsSpan(out))) return false;
  out *= sigma;
  if (!nlp.JacobianValues(x, work, jacobian_values)) return false;
  const SparsityPattern& pattern = nlp.jacobian_pattern();
  for (int k = 0; k < pattern.nonzeros(); ++k) {
    out[pattern.cols[k]] += jacobian_values[k] * lambda[pattern.rows[k]];
  }
  return true;
}

}  // namespace

void FiniteDifferenceOptions::Validate() const {
  const auto check = [](const char* field, double step) {
    if (!(step > 0.0 && step <= 0.1)) throw InvalidInput(field, FormatNumber(step), "(0, 0.1]");
  };
  check("first_step", first_step);
  check("second_step", second_step);
}

double DifferenceStep(double x, double relative_step) {
  return RoundedStep(x, relative_step * std::max(1.0, std::abs(x)));
}

bool FiniteDifferenceGradient(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                              Eigen::VectorXd& gradient, const FiniteDifferenceOptions& options) {
  options.Validate();
  Eigen::MatrixXd row;
  const bool ok = CentralDifferences(
      [&](std::span<const double> point, Eigen::VectorXd& out) {
        return nlp.Objective(point, work, out[0]);
      },
      x, 1, options, row);
  if (ok) gradient = row.row(0).transpose();
  return ok;
}

bool FiniteDifferenceJacobian(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                              Eigen::MatrixXd& jacobian, const FiniteDifferenceOptions& options) {
  options.Validate();
  return CentralDifferences(
      [&](std::span<const double> point, Eigen::VectorXd& out) {
        return nlp.Constraints(point, work, AsSpan(out));
      },
      x, nlp.num_constraints(), options, jacobian);
}

bool FiniteDifferenceHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                             std::span<const double> lambda, NlpWorkspace& work,
                             Eigen::MatrixXd& hessian, const FiniteDifferenceOptions& options) {
  options.Validate();
  OCPLAB_ASSERT(static_cast<int>(lambda.size()) == nlp.num_constraints());
  std::vector<double> jacobian_values(nlp.jacobian_pattern().nonzeros());
  const bool ok = CentralDifferences(
      [&](std::span<const double> point, Eigen::VectorXd& out) {
        return LagrangianGradient(nlp, point, sigma, lambda, work, jacobian_values, out);
      },
      x, nlp.num_variables(), options, hessian);
  if (ok) hessian = (0.5 * (hessian + hessian.transpose())).eval();
  return ok;
}

bool SecondDifferenceHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                             std::span<const double> lambda, NlpWorkspace& work,
                             Eigen::MatrixXd& hessian, const FiniteDifferenceOptions& options) {
  options.Validate();
  OCPLAB_ASSERT(static_cast<int>(lambda.size()) == nlp.num_constraints());
  Eigen::VectorXd c(nlp.num_constraints());
  const Eigen::Map<const Eigen::VectorXd> multipliers(lambda.data(), nlp.num_constraints());
  return SecondDifferences(
      [&](std::span<const double> point, double& value) {
        double f = 0.0;
        if (!nlp.Objective(point, work, f) || !nlp.Constraints(point, work, AsSpan(c))) {
          return false;
        }
        value = sigma * f + multipliers.dot(c);
        return true;
      },
      x, options, hessian);
}

Eigen::MatrixXd ExpandSparse(const SparsityPattern& pattern, std::span<const double> values,
                             int rows, int cols) {
  OCPLAB_ASSERT(static_cast<int>(values.size()) == pattern.nonzeros());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(rows, cols);
  for (int k = 0; k < pattern.nonzeros(); ++k) {
    OCPLAB_ASSERT(pattern.rows[k] >= 0 && pattern.rows[k] < rows);
    OCPLAB_ASSERT(pattern.cols[k] >= 0 && pattern.cols[k] < cols);
    dense(pattern.rows[k], pattern.cols[k]) += values[k];
  }
  return dense;
}

Eigen::MatrixXd ExpandSymmetricLower(const SparsityPattern& pattern,
                                     std::span<const double> values, int n) {
  OCPLAB_ASSERT(static_cast<int>(values.size()) == pattern.nonzeros());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < pattern.nonzeros(); ++k) {
    const int row = pattern.rows[k], col = pattern.cols[k];
    OCPLAB_ASSERT(row >= col && col >= 0 && row < n);
    dense(row, col) += values[k];
    if (row != col) dense(col, row) += values[k];
  }
  return dense;
}

bool EvaluateDenseJacobian(const Nlp& nlp, std::span<const double> x, NlpWorkspace& work,
                           Eigen::MatrixXd& jacobian) {
  std::vector<double> values(nlp.jacobian_pattern().nonzeros());
  if (!nlp.JacobianValues(x, work, values)) return false;
  jacobian =
      ExpandSparse(nlp.jacobian_pattern(), values, nlp.num_constraints(), nlp.num_variables());
  return true;
}

bool EvaluateDenseHessian(const Nlp& nlp, std::span<const double> x, double sigma,
                          std::span<const double> lambda, NlpWorkspace& work,
                          Eigen::MatrixXd& hessian) {
  std::vector<double> values(nlp.hessian_pattern().nonzeros());
  if (!nlp.HessianValues(x, sigma, lambda, work, values)) return false;
  hessian = ExpandSymmetricLower(nlp.hessian_pattern(), values, nlp.num_variables());
  return true;
}

FiniteDifferenceProblem::FiniteDifferenceProblem(std::shared_ptr<const Problem> inner,
                                                 FiniteDifferenceOptions options)
    : Problem(Checked(inner).name(), Checked(inner).dimensions(), Checked(inner).setup(),
              Checked(inner).parameters()),
      inner_(std::move(inner)),
      options_(options) {
  options_.Validate();
  // The structure is the wrapped problem's (dense unless it knows better): differences of
  // structurally zero entries are rounding noise.
  SetDerivativePatterns(inner_->point_pattern(), inner_->boundary_pattern());
}

void FiniteDifferenceProblem::PointValues(std::span<const double> z,
                                          std::span<double> values) const {
  inner_->PointValues(z, values);
}

void FiniteDifferenceProblem::PointJacobian(std::span<const double> z, std::span<double> values,
                                            std::span<double> jacobian) const {
  OCPLAB_ASSERT(static_cast<int>(z.size()) == point_size());
  Jacobian([this](std::span<const double> v, std::span<double> out) { inner_->PointValues(v, out); },
           point_outputs(), z, options_, values, jacobian);
}

void FiniteDifferenceProblem::PointHessian(std::span<const double> z,
                                           std::span<const double> weights,
                                           std::span<double> gradient,
                                           std::span<double> hessian) const {
  OCPLAB_ASSERT(static_cast<int>(z.size()) == point_size());
  WeightedHessian(
      [this](std::span<const double> v, std::span<double> out) { inner_->PointValues(v, out); },
      point_outputs(), z, weights, options_, gradient, hessian);
}

void FiniteDifferenceProblem::BoundaryValues(std::span<const double> w,
                                             std::span<double> values) const {
  inner_->BoundaryValues(w, values);
}

void FiniteDifferenceProblem::BoundaryJacobian(std::span<const double> w,
                                               std::span<double> values,
                                               std::span<double> jacobian) const {
  OCPLAB_ASSERT(static_cast<int>(w.size()) == boundary_size());
  Jacobian(
      [this](std::span<const double> v, std::span<double> out) { inner_->BoundaryValues(v, out); },
      boundary_outputs(), w, options_, values, jacobian);
}

void FiniteDifferenceProblem::BoundaryHessian(std::span<const double> w,
                                              std::span<const double> weights,
                                              std::span<double> gradient,
                                              std::span<double> hessian) const {
  OCPLAB_ASSERT(static_cast<int>(w.size()) == boundary_size());
  WeightedHessian(
      [this](std::span<const double> v, std::span<double> out) { inner_->BoundaryValues(v, out); },
      boundary_outputs(), w, weights, options_, gradient, hessian);
}

std::vector<DerivedValue> FiniteDifferenceProblem::Derived(const Trajectory& trajectory) const {
  return inner_->Derived(trajectory);
}

}  // namespace ocplab
