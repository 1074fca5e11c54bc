#include "ocplab/problems/geo/mft_target_nlp.h"

#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab::problems::geo {

namespace {

MftTarget WithSampleTimes(const Eigen::Vector2d& predicted, std::vector<Eigen::Vector2d> drift,
                          const Eigen::Vector2d& center, double radius) {
  MftTarget target{predicted, {}, std::move(drift), center, radius};
  for (size_t j = 1; j <= target.drift.size(); ++j) target.times.push_back(static_cast<double>(j));
  return target;
}

}  // namespace

MftTargetNlp::MftTargetNlp(const Eigen::Vector2d& predicted, std::vector<Eigen::Vector2d> drift,
                           const Eigen::Vector2d& center, double radius)
    : MftTargetNlp(WithSampleTimes(predicted, std::move(drift), center, radius)) {}

MftTargetNlp::MftTargetNlp(MftTarget target)
    : target_(std::move(target)), center_(target_.center), radius_(target_.radius) {
  const double radius = radius_;
  if (!(radius > 0.0)) throw InvalidInput("radius", FormatNumber(radius), "> 0");
  if (target_.drift.empty()) throw InvalidInput("drift", "0 samples", ">= 1 sample");
  if (target_.times.size() != target_.drift.size()) {
    throw InvalidInput("times", std::to_string(target_.times.size()) + " entries",
                       std::to_string(target_.drift.size()) + ", one per drift sample");
  }
  for (size_t j = 0; j < target_.times.size(); ++j) {
    if (!(target_.times[j] > (j == 0 ? 0.0 : target_.times[j - 1]))) {
      throw InvalidInput("times[" + std::to_string(j) + "]", FormatNumber(target_.times[j]),
                         "increasing times > 0");
    }
  }
  scaled_predicted_ = (target_.predicted - center_) / radius;
  for (const Eigen::Vector2d& d : target_.drift) scaled_drift_.push_back(d / radius);
  const int m = static_cast<int>(scaled_drift_.size());
  double reach = 0.0;
  for (const Eigen::Vector2d& d : scaled_drift_) reach = std::max(reach, d.norm());
  variable_lower_ = Eigen::VectorXd::Constant(2, -(1.0 + reach));
  variable_upper_ = Eigen::VectorXd::Constant(2, 1.0 + reach);
  constraint_lower_ = Eigen::VectorXd::Constant(m, -1e20);
  constraint_upper_ = Eigen::VectorXd::Ones(m);
  initial_point_ = -0.5 * scaled_drift_.back();
  for (int j = 0; j < m; ++j) {
    jacobian_pattern_.rows.insert(jacobian_pattern_.rows.end(), {j, j});
    jacobian_pattern_.cols.insert(jacobian_pattern_.cols.end(), {0, 1});
  }
  hessian_pattern_.rows = {0, 1};
  hessian_pattern_.cols = {0, 1};
}

Eigen::Vector2d MftTargetNlp::Target(const Eigen::VectorXd& x) const {
  return center_ + radius_ * Eigen::Vector2d(x[0], x[1]);
}

bool MftTargetNlp::DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const {
  f = (Eigen::Vector2d(x[0], x[1]) - scaled_predicted_).squaredNorm();
  return std::isfinite(f);
}

bool MftTargetNlp::DoGradient(std::span<const double> x, NlpWorkspace&,
                              std::span<double> gradient) const {
  gradient[0] = 2.0 * (x[0] - scaled_predicted_.x());
  gradient[1] = 2.0 * (x[1] - scaled_predicted_.y());
  return std::isfinite(gradient[0]) && std::isfinite(gradient[1]);
}

bool MftTargetNlp::DoConstraints(std::span<const double> x, NlpWorkspace&,
                                 std::span<double> c) const {
  const Eigen::Vector2d y(x[0], x[1]);
  for (size_t j = 0; j < scaled_drift_.size(); ++j) c[j] = (y + scaled_drift_[j]).squaredNorm();
  return std::isfinite(y.x()) && std::isfinite(y.y());
}

bool MftTargetNlp::DoJacobianValues(std::span<const double> x, NlpWorkspace&,
                                    std::span<double> values) const {
  for (size_t j = 0; j < scaled_drift_.size(); ++j) {
    values[2 * j] = 2.0 * (x[0] + scaled_drift_[j].x());
    values[2 * j + 1] = 2.0 * (x[1] + scaled_drift_[j].y());
  }
  return std::isfinite(x[0]) && std::isfinite(x[1]);
}

bool MftTargetNlp::DoHessianValues(std::span<const double>, double sigma,
                                   std::span<const double> lambda, NlpWorkspace&,
                                   std::span<double> values) const {
  double diagonal = 2.0 * sigma;
  for (double l : lambda) diagonal += 2.0 * l;
  values[0] = diagonal;
  values[1] = diagonal;
  return std::isfinite(diagonal);
}

}  // namespace ocplab::problems::geo
