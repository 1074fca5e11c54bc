// The NLP variables shared by the collocation (transcriptions/collocation_program.h) and
// multiple-shooting (transcriptions/multiple_shooting.h) programs.
//
// Columns, in order: for each node j = 0..N-1 the state x_j and, at the nodes that carry one,
// the control u_j; then the parameters p; then t0 and tf where they are free.  Each column is
// an affine image of its physical value (PhaseSetup::scales): physical = offset + scale * NLP,
// the offset zero except for states with a state offset.
// Variable bounds: x_0 within initial_state and x_{N-1} within final_state where given, the
// other states within state, controls within control, p within parameter, t0 and tf within
// their time bounds.  The boundary point of the problem's boundary functions is
//   w = [t0, x_0, tf, x_{N-1}, p]   (Problem::boundary_size()).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "ocplab/core/problem.h"

namespace ocplab::transcriptions {

class VariableLayout {
 public:
  /// `control_at_node[j]`: node j carries a control; its size is the number of nodes.
  VariableLayout(const Problem& problem, const std::vector<bool>& control_at_node);

  int num_variables() const { return static_cast<int>(scale_.size()); }
  int num_nodes() const { return static_cast<int>(state_column_.size()); }
  int state_column(int node) const { return state_column_[node]; }
  /// -1 where the node carries no control.
  int control_column(int node) const { return control_column_[node]; }
  int parameter_column() const { return parameter_column_; }
  /// -1 when t0 (tf) is fixed.
  int t0_column() const { return t0_column_; }
  int tf_column() const { return tf_column_; }
  /// Physical value = offset + scale * NLP value, per column.
  const Eigen::VectorXd& scale() const { return scale_; }
  const Eigen::VectorXd& offset() const { return offset_; }
  /// y = offset + scale * x (physical from NLP values), and its inverse.
  void ToPhysical(std::span<const double> x, std::span<double> y) const;
  Eigen::VectorXd ToNlp(const Eigen::VectorXd& y) const;
  /// The scaled variable bounds (see the header comment).
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// t0 and tf of the physical point y (the fixed values where they are not variables).
  double T0(std::span<const double> y) const;
  double Tf(std::span<const double> y) const;
  /// w = [t0, x_0, tf, x_{N-1}, p] from the physical point y.
  void BoundaryPoint(std::span<const double> y, std::span<double> w) const;

  /// Calls visit(column) for the NLP column of entry a of w, if it is a variable.
  template <typename Visit>
  void ForBoundaryColumn(int a, Visit&& visit) const {
    if (a == 0) {
      if (t0_column_ >= 0) visit(t0_column_);
    } else if (a < 1 + nx_) {
      visit(state_column_.front() + a - 1);
    } else if (a == 1 + nx_) {
      if (tf_column_ >= 0) visit(tf_column_);
    } else if (a < 2 + 2 * nx_) {
      visit(state_column_.back() + a - 2 - nx_);
    } else {
      visit(parameter_column_ + a - 2 - 2 * nx_);
    }
  }

 private:
  int nx_, nu_, np_;
  double t0_fixed_, tf_fixed_;
  std::vector<int> state_column_, control_column_;
  int parameter_column_ = 0, t0_column_ = -1, tf_column_ = -1;
  Eigen::VectorXd scale_, offset_, lower_, upper_;
};

}  // namespace ocplab::transcriptions
