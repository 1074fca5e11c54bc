#include "ocplab/problems/formation/impulse_nlp.h"

#include <cmath>
#include <limits>

#include "ocplab/core/dual_numbers.h"

namespace ocplab::problems::formation {
namespace {

constexpr int kN = ImpulseNlp::kVariables;

template <typename T>
T Squared(const T& x) {
  return x * x;
}

/// The derivatives of the scalar f(u) at x, by first-order dual numbers.
template <typename F>
void Derivative(std::span<const double> x, F&& f, std::span<double> derivative) {
  Dual<kN> u[kN];
  for (int j = 0; j < kN; ++j) u[j] = Dual<kN>(x[j], j);
  const Dual<kN> value = f(u);
  for (int j = 0; j < kN; ++j) derivative[j] = value.v[j];
}

}  // namespace

ImpulseNlp::ImpulseNlp(const ImpulseProblem& problem, EnergyConstraint form)
    : problem_(problem) {
  problem_.Validate();
  chief_weight_ = std::isinf(problem_.alpha) ? 0.0 : problem_.alpha;
  deputy_weight_ = std::isinf(problem_.beta) ? 0.0 : problem_.beta;
  gap_km2_s2_ = problem_.EnergyGap();
  const double vc = astro::Norm(problem_.chief.velocity_km_s);
  scale_km_s_ = gap_km2_s2_ == 0.0 ? 1e-3 : std::abs(gap_km2_s2_) / vc;
  constraint_scale_ = 1.0 / (vc * scale_km_s_);

  constexpr double kInf = std::numeric_limits<double>::infinity();
  variable_lower_ = Eigen::VectorXd::Constant(kN, -kInf);
  variable_upper_ = Eigen::VectorXd::Constant(kN, kInf);
  for (int offset : {0, 3}) {
    if (std::isinf(offset == 0 ? problem_.alpha : problem_.beta)) {
      variable_lower_.segment<3>(offset).setZero();
      variable_upper_.segment<3>(offset).setZero();
    }
  }
  constraint_lower_ = constraint_upper_ = Eigen::VectorXd::Zero(1);
  if (form == EnergyConstraint::kInequality) {
    (gap_km2_s2_ < 0.0 ? constraint_upper_ : constraint_lower_)[0] = gap_km2_s2_ < 0.0 ? kInf : -kInf;
  }
  initial_point_ = Eigen::VectorXd::Zero(kN);
  for (int j = 0; j < kN; ++j) {
    jacobian_pattern_.rows.push_back(0);
    jacobian_pattern_.cols.push_back(j);
    hessian_pattern_.rows.push_back(j);
    hessian_pattern_.cols.push_back(j);
    residual_pattern_.rows.push_back(j);
    residual_pattern_.cols.push_back(j);
  }
  num_residuals_ = kN;
}

double ImpulseNlp::ResidualWeight(int j) const {
  return std::sqrt(2.0 * (j < 3 ? chief_weight_ : deputy_weight_));
}

template <typename T>
T ImpulseNlp::Cost(const T* u) const {
  T cost = T{};
  for (int i = 0; i < 3; ++i) cost += chief_weight_ * Squared(u[i]) + deputy_weight_ * Squared(u[i + 3]);
  return cost;
}

template <typename T>
T ImpulseNlp::Condition(const T* u) const {
  T change = T{} + gap_km2_s2_;
  for (int i = 0; i < 3; ++i) {
    const T dv_c = scale_km_s_ * u[i];
    const T dv_d = scale_km_s_ * u[i + 3];
    change += problem_.deputy.velocity_km_s[i] * dv_d + 0.5 * Squared(dv_d) -
              problem_.chief.velocity_km_s[i] * dv_c - 0.5 * Squared(dv_c);
  }
  return change * constraint_scale_;
}

ImpulseSolution ImpulseNlp::SolutionAt(std::span<const double> u) const {
  ImpulseSolution solution;
  solution.lambda = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 3; ++i) {
    solution.chief_dv_km_s[i] = scale_km_s_ * u[i];
    solution.deputy_dv_km_s[i] = scale_km_s_ * u[i + 3];
  }
  return solution;
}

bool ImpulseNlp::DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const {
  f = Cost(x.data());
  return true;
}

bool ImpulseNlp::DoGradient(std::span<const double> x, NlpWorkspace&,
                            std::span<double> gradient) const {
  Derivative(x, [this](const auto* u) { return Cost(u); }, gradient);
  return true;
}

bool ImpulseNlp::DoConstraints(std::span<const double> x, NlpWorkspace&,
                               std::span<double> c) const {
  c[0] = Condition(x.data());
  return true;
}

bool ImpulseNlp::DoJacobianValues(std::span<const double> x, NlpWorkspace&,
                                  std::span<double> values) const {
  Derivative(x, [this](const auto* u) { return Condition(u); }, values);
  return true;
}

bool ImpulseNlp::DoHessianValues(std::span<const double> x, double sigma,
                                 std::span<const double> lambda, NlpWorkspace&,
                                 std::span<double> values) const {
  Dual2<kN> u[kN];
  for (int j = 0; j < kN; ++j) {
    u[j] = Dual2<kN>(Dual<kN>(x[j], j));
    u[j].v[j] = Dual<kN>(1.0);
  }
  const Dual2<kN> lagrangian = sigma * Cost(u) + lambda[0] * Condition(u);
  for (int j = 0; j < kN; ++j) values[j] = lagrangian.v[j].v[j];
  return true;
}

bool ImpulseNlp::DoResiduals(std::span<const double> x, NlpWorkspace&,
                             std::span<double> r) const {
  for (int j = 0; j < kN; ++j) r[j] = ResidualWeight(j) * x[j];
  return true;
}

bool ImpulseNlp::DoResidualJacobianValues(std::span<const double>, NlpWorkspace&,
                                          std::span<double> values) const {
  for (int j = 0; j < kN; ++j) values[j] = ResidualWeight(j);
  return true;
}

}  // namespace ocplab::problems::formation
