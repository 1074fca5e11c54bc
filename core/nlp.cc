#include "ocplab/core/nlp.h"

#include <algorithm>
#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

bool AllFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

int Nlp::num_equalities() const {
  int count = 0;
  for (int i = 0; i < num_constraints(); ++i) count += constraint_lower_[i] == constraint_upper_[i];
  return count;
}

void Nlp::SetInitialPoint(const Eigen::VectorXd& x) {
  OCPLAB_ASSERT(x.size() == num_variables());
  initial_point_ = x;
}

std::unique_ptr<NlpWorkspace> Nlp::MakeWorkspace() const { return std::make_unique<NlpWorkspace>(); }

bool Nlp::Objective(std::span<const double> x, NlpWorkspace& work, double& f) const {
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  return DoObjective(x, work, f) && std::isfinite(f);
}

bool Nlp::Gradient(std::span<const double> x, NlpWorkspace& work,
                   std::span<double> gradient) const {
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(gradient.size()) == num_variables());
  return DoGradient(x, work, gradient) && AllFinite(gradient);
}

bool Nlp::Constraints(std::span<const double> x, NlpWorkspace& work, std::span<double> c) const {
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(c.size()) == num_constraints());
  return DoConstraints(x, work, c) && AllFinite(c);
}

bool Nlp::JacobianValues(std::span<const double> x, NlpWorkspace& work,
                         std::span<double> values) const {
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(values.size()) == jacobian_pattern_.nonzeros());
  return DoJacobianValues(x, work, values) && AllFinite(values);
}

bool Nlp::HessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                        NlpWorkspace& work, std::span<double> values) const {
  OCPLAB_ASSERT(has_hessian());
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(lambda.size()) == num_constraints());
  OCPLAB_ASSERT(static_cast<int>(values.size()) == hessian_pattern_.nonzeros());
  return DoHessianValues(x, sigma, lambda, work, values) && AllFinite(values);
}

bool Nlp::Residuals(std::span<const double> x, NlpWorkspace& work, std::span<double> r) const {
  OCPLAB_ASSERT(num_residuals_ > 0);
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(r.size()) == num_residuals_);
  return DoResiduals(x, work, r) && AllFinite(r);
}

bool Nlp::ResidualJacobianValues(std::span<const double> x, NlpWorkspace& work,
                                 std::span<double> values) const {
  OCPLAB_ASSERT(num_residuals_ > 0);
  OCPLAB_ASSERT(static_cast<int>(x.size()) == num_variables());
  OCPLAB_ASSERT(static_cast<int>(values.size()) == residual_pattern_.nonzeros());
  return DoResidualJacobianValues(x, work, values) && AllFinite(values);
}

bool Nlp::DoResiduals(std::span<const double>, NlpWorkspace&, std::span<double>) const {
  return false;
}

bool Nlp::DoResidualJacobianValues(std::span<const double>, NlpWorkspace&,
                                   std::span<double>) const {
  return false;
}

bool Nlp::DoHessianValues(std::span<const double>, double, std::span<const double>,
                          NlpWorkspace&, std::span<double>) const {
  throw InternalError("HessianValues called on an NLP without a Hessian");
}

double MaxViolation(const Nlp& nlp, std::span<const double> x, std::span<const double> c) {
  double violation = 0.0;
  for (int i = 0; i < nlp.num_variables(); ++i) {
    violation = std::max({violation, nlp.variable_lower()[i] - x[i], x[i] - nlp.variable_upper()[i]});
  }
  for (int i = 0; i < nlp.num_constraints(); ++i) {
    violation = std::max({violation, nlp.constraint_lower()[i] - c[i], c[i] - nlp.constraint_upper()[i]});
  }
  return violation;
}

}  // namespace ocplab
