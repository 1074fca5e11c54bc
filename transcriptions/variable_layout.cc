#include "ocplab/transcriptions/variable_layout.h"

#include <algorithm>

#include "ocplab/core/error.h"

namespace ocplab::transcriptions {

VariableLayout::VariableLayout(const Problem& problem, const std::vector<bool>& control_at_node) {
  const Dimensions& dims = problem.dimensions();
  const PhaseSetup& setup = problem.setup();
  nx_ = dims.states;
  nu_ = dims.controls;
  np_ = dims.parameters;
  t0_fixed_ = setup.time.t0_lower;
  tf_fixed_ = setup.time.tf_lower;
  const int n = static_cast<int>(control_at_node.size());
  OCPLAB_ASSERT(n >= 2);
  int column = 0;
  state_column_.resize(n);
  control_column_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    state_column_[j] = column;
    column += nx_;
    if (control_at_node[j]) {
      control_column_[j] = column;
      column += nu_;
    }
  }
  parameter_column_ = column;
  column += np_;
  if (setup.time.t0_free()) t0_column_ = column++;
  if (setup.time.tf_free()) tf_column_ = column++;

  scale_ = Eigen::VectorXd::Ones(column);
  offset_ = Eigen::VectorXd::Zero(column);
  lower_.resize(column);
  upper_.resize(column);
  const Scales& scales = setup.scales;
  const auto set = [&](int c, double scale, double lower, double upper, double offset = 0.0) {
    scale_[c] = scale;
    offset_[c] = offset;
    lower_[c] = (lower - offset) / scale;
    upper_[c] = (upper - offset) / scale;
  };
  for (int j = 0; j < n; ++j) {
    const Bounds* bounds = &setup.state;
    if (j == 0 && setup.initial_state.size() > 0) bounds = &setup.initial_state;
    if (j == n - 1 && setup.final_state.size() > 0) bounds = &setup.final_state;
    for (int i = 0; i < nx_; ++i) {
      set(state_column_[j] + i, scales.states.empty() ? 1.0 : scales.states[i], bounds->lower[i],
          bounds->upper[i], scales.state_offsets.empty() ? 0.0 : scales.state_offsets[i]);
    }
    for (int i = 0; i < nu_ && control_column_[j] >= 0; ++i) {
      set(control_column_[j] + i, scales.controls.empty() ? 1.0 : scales.controls[i],
          setup.control.lower[i], setup.control.upper[i]);
    }
  }
  for (int i = 0; i < np_; ++i) {
    set(parameter_column_ + i, scales.parameters.empty() ? 1.0 : scales.parameters[i],
        setup.parameter.lower[i], setup.parameter.upper[i]);
  }
  if (t0_column_ >= 0) set(t0_column_, scales.time, setup.time.t0_lower, setup.time.t0_upper);
  if (tf_column_ >= 0) set(tf_column_, scales.time, setup.time.tf_lower, setup.time.tf_upper);
}

void VariableLayout::ToPhysical(std::span<const double> x, std::span<double> y) const {
  for (int c = 0; c < num_variables(); ++c) y[c] = offset_[c] + scale_[c] * x[c];
}

Eigen::VectorXd VariableLayout::ToNlp(const Eigen::VectorXd& y) const {
  return (y - offset_).cwiseQuotient(scale_);
}

double VariableLayout::T0(std::span<const double> y) const {
  return t0_column_ >= 0 ? y[t0_column_] : t0_fixed_;
}

double VariableLayout::Tf(std::span<const double> y) const {
  return tf_column_ >= 0 ? y[tf_column_] : tf_fixed_;
}

void VariableLayout::BoundaryPoint(std::span<const double> y, std::span<double> w) const {
  w[0] = T0(y);
  std::copy_n(y.begin() + state_column_.front(), nx_, w.begin() + 1);
  w[1 + nx_] = Tf(y);
  std::copy_n(y.begin() + state_column_.back(), nx_, w.begin() + 2 + nx_);
  std::copy_n(y.begin() + parameter_column_, np_, w.begin() + 2 + 2 * nx_);
}

}  // namespace ocplab::transcriptions
