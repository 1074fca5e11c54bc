// Small NLPs with known answers for the solver tests, first derivatives only unless noted:
//   HalfPlane         min (x1 - 1)^2 + (x2 - 2)^2  s.t.  x1 + x2 <= 1,  -10 <= x <= 10:
//                     the projection of (1, 2) onto the half-plane, x* = (0, 1), f* = 2;
//   Infeasible        min x^2 on 0 <= x <= 1 s.t. c(x) = x >= 2: no feasible point; with the
//                     Hessian of L = sigma x^2 + lambda x, 2 sigma, for Ipopt;
//   FailsBeyondTwo    min (x - 3)^2 on 0 <= x <= 5, from x = 1, evaluable only for x <= 2;
//   DuplicateEntries  c(x) = x + x = 2 with the Jacobian given as two entries (0, 0): x* = 1;
//   Box               min sum (x_i - 1/2)^2 on [0, 1]^n, no constraints: x* = 1/2.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>

#include "ocplab/core/error.h"
#include "ocplab/core/nlp.h"
#include "tests/solvers/hock_schittkowski_71.h"

namespace ocplab::test {

/// An NLP without HessianValues (the first-order solvers never ask for it).
class FirstOrderNlp : public Nlp {
 public:
  bool has_hessian() const override { return false; }
};

/// An NLP (first-order unless Base says otherwise) with one constraint, c(x) = the sum of the
/// variables its Jacobian pattern lists (a column listed twice counts twice), every Jacobian
/// value 1.
template <typename Base = FirstOrderNlp>
class SumConstraintNlp : public Base {
 protected:
  bool DoConstraints(std::span<const double> x, NlpWorkspace&, std::span<double> c) const override {
    c[0] = 0.0;
    for (const int column : this->jacobian_pattern_.cols) c[0] += x[column];
    return true;
  }
  bool DoJacobianValues(std::span<const double>, NlpWorkspace&,
                        std::span<double> values) const override {
    std::fill(values.begin(), values.end(), 1.0);
    return true;
  }
};

/// A first-order NLP without constraints.
class UnconstrainedNlp : public FirstOrderNlp {
 protected:
  bool DoConstraints(std::span<const double>, NlpWorkspace&, std::span<double>) const override {
    return true;
  }
  bool DoJacobianValues(std::span<const double>, NlpWorkspace&, std::span<double>) const override {
    return true;
  }
};

class HalfPlane final : public SumConstraintNlp<> {
 public:
  HalfPlane() {
    variable_lower_ = Eigen::Vector2d::Constant(-10.0);
    variable_upper_ = Eigen::Vector2d::Constant(10.0);
    constraint_lower_ = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
    constraint_upper_ = Eigen::VectorXd::Constant(1, 1.0);
    initial_point_ = Eigen::Vector2d(-1.0, -1.0);
    jacobian_pattern_ = {{0, 0}, {0, 1}};
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0);
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    g[0] = 2.0 * (x[0] - 1.0);
    g[1] = 2.0 * (x[1] - 2.0);
    return true;
  }
};

class Infeasible final : public SumConstraintNlp<Nlp> {
 public:
  Infeasible() {
    variable_lower_ = Eigen::VectorXd::Constant(1, 0.0);
    variable_upper_ = Eigen::VectorXd::Constant(1, 1.0);
    constraint_lower_ = Eigen::VectorXd::Constant(1, 2.0);
    constraint_upper_ = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
    initial_point_ = Eigen::VectorXd::Constant(1, 0.5);
    jacobian_pattern_ = {{0}, {0}};
    hessian_pattern_ = {{0}, {0}};
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = x[0] * x[0];
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    g[0] = 2.0 * x[0];
    return true;
  }
  bool DoHessianValues(std::span<const double>, double sigma, std::span<const double>,
                       NlpWorkspace&, std::span<double> values) const override {
    values[0] = 2.0 * sigma;
    return true;
  }
};

class FailsBeyondTwo final : public UnconstrainedNlp {
 public:
  FailsBeyondTwo() {
    variable_lower_ = Eigen::VectorXd::Constant(1, 0.0);
    variable_upper_ = Eigen::VectorXd::Constant(1, 5.0);
    initial_point_ = Eigen::VectorXd::Constant(1, 1.0);
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = (x[0] - 3.0) * (x[0] - 3.0);
    return x[0] <= 2.0;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    g[0] = 2.0 * (x[0] - 3.0);
    return x[0] <= 2.0;
  }
};

class DuplicateEntries final : public SumConstraintNlp<> {
 public:
  DuplicateEntries() {
    variable_lower_ = Eigen::VectorXd::Constant(1, -10.0);
    variable_upper_ = Eigen::VectorXd::Constant(1, 10.0);
    constraint_lower_ = constraint_upper_ = Eigen::VectorXd::Constant(1, 2.0);
    initial_point_ = Eigen::VectorXd::Constant(1, 5.0);
    jacobian_pattern_ = {{0, 0}, {0, 0}};
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = (x[0] - 3.0) * (x[0] - 3.0);
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    g[0] = 2.0 * (x[0] - 3.0);
    return true;
  }
};

class Box final : public UnconstrainedNlp {
 public:
  explicit Box(int n) {
    variable_lower_ = Eigen::VectorXd::Zero(n);
    variable_upper_ = Eigen::VectorXd::Ones(n);
    initial_point_ = Eigen::VectorXd::Zero(n);
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = 0.0;
    for (const double xi : x) f += (xi - 0.5) * (xi - 0.5);
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    for (std::size_t i = 0; i < x.size(); ++i) g[i] = 2.0 * (x[i] - 0.5);
    return true;
  }
};

/// HS71 whose objective never evaluates.
class FailingObjective final : public HockSchittkowski71 {
 protected:
  bool DoObjective(std::span<const double>, NlpWorkspace&, double&) const override { return false; }
};

/// HS71 whose constraints never evaluate.
class FailingConstraints final : public HockSchittkowski71 {
 protected:
  bool DoConstraints(std::span<const double>, NlpWorkspace&, std::span<double>) const override {
    return false;
  }
};

/// HS71 whose Jacobian hits a broken invariant (a bug, not a failed evaluation).
class BrokenJacobian final : public HockSchittkowski71 {
 protected:
  bool DoJacobianValues(std::span<const double>, NlpWorkspace&, std::span<double>) const override {
    throw InternalError("broken Jacobian");
  }
};

}  // namespace ocplab::test
