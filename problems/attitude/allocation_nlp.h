// The exact allocations (b) and (c) of allocation.h as NLPs of the framework (core/nlp.h):
//   variables  z = (delta [N], s+ [N m], s- [N m]),   0 <= delta <= delta_lim,  s+-  >= 0,
//   constraints  D delta + s+ - s- = u_R,
//   LP (kMaximumBurn):   min  -a.(E delta) / a.(E delta_lim 1) + w 1.(s+ + s-),
//   QP (kNearestAllOn):  min  1/2 |delta - delta_lim 1|^2 / (n delta_lim^2) + w 1.(s+ + s-).
// The slacks make every torque demand feasible: the L1 penalty is exact (Nocedal and Wright
// 2006, thm. 17.3) once w exceeds the largest multiplier of D delta = u_R, so when the
// demand can be met the slacks vanish and the optimum is that of the constrained program;
// otherwise it is the least-|torque error|_1 firing vector.  Problems may not name a
// solver: NlpAllocator takes the solve as a callback supplied by the application layer.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string_view>

#include "ocplab/core/nlp.h"
#include "ocplab/problems/attitude/allocation.h"

namespace ocplab::problems::attitude {

enum class AllocationObjective { kMaximumBurn, kNearestAllOn };

/// The allocation LP / QP for one torque demand; immutable.
class AllocationNlp final : public Nlp {
 public:
  /// start: the initial firing vector (clipped to the bounds; slacks made consistent).
  AllocationNlp(const ThrusterSet& thrusters, AllocationObjective objective,
                const Eigen::Vector3d& u, const Eigen::VectorXd& start,
                double slack_weight = kDefaultSlackWeight);
  /// w [1 / (N m)]: 1e3, above the multipliers of D delta = u_R for Table 1 (the burn
  /// efficiency gained per N m of torque; checked against brute force in the tests).
  static constexpr double kDefaultSlackWeight = 1e3;
  bool has_hessian() const override { return true; }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override;
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override;
  bool DoConstraints(std::span<const double> x, NlpWorkspace&, std::span<double> c) const override;
  bool DoJacobianValues(std::span<const double> x, NlpWorkspace&,
                        std::span<double> values) const override;
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace&, std::span<double> values) const override;

 private:
  int n_;
  AllocationObjective objective_;
  double limit_, slack_weight_, burn_scale_, quadratic_scale_;
  Eigen::MatrixXd d_;
  Eigen::VectorXd axial_;
};

/// Solves an NLP from its initial point; returns false on failure, x the solution otherwise.
using NlpSolveFunction = std::function<bool(const Nlp& nlp, Eigen::VectorXd& x)>;

/// Allocation (b) ("lp") or (c) ("qp") through a solver supplied by the caller.  Starts each
/// solve from the paper's null-space firing vector.
class NlpAllocator final : public Allocator {
 public:
  NlpAllocator(const ThrusterSet& thrusters, AllocationObjective objective,
               NlpSolveFunction solve, const Eigen::VectorXd& beta);
  std::string_view name() const override {
    return objective_ == AllocationObjective::kMaximumBurn ? "lp" : "qp";
  }

 protected:
  bool DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const override;

 private:
  AllocationObjective objective_;
  NlpSolveFunction solve_;
  NullSpaceAllocator start_;
};

}  // namespace ocplab::problems::attitude
