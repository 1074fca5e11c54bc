// Torque allocation: a firing vector delta in [0, delta_lim]^n with D delta = u_R that burns
// as much as possible along the burn axis (Oh 1999, sec. 2-3).  One interface, four methods:
//
// (a) NullSpaceAllocator, the paper's rule (eq. 3-6):
//       delta_m = D^T (D D^T)^-1 u,  delta_n = (I - D^T (D D^T)^-1 D) beta  (> 0),
//       alpha_1 = max_j [-delta_m(j) / delta_n(j)],
//       alpha_2 = min_j [(delta_lim - delta_m(j) - alpha_1 delta_n(j)) / delta_n(j)],
//       delta = delta_m + (alpha_1 + alpha_2) delta_n.
//     alpha_2 < 0 means no firing vector within the limits makes u; the paper does not say
//     what then, we clip delta to [0, delta_lim] and report the torque error.
// (b) the LP  max a.(E delta)  s.t.  D delta = u, 0 <= delta <= delta_lim, and
// (c) the QP  min |delta - delta_lim 1|^2  s.t. the same, both in allocation_nlp.h (solved by
//     the caller's solver through a callback, problems/ seeing no solver).
// (d) RedistributedPseudoInverseAllocator: from the preferred all-on vector delta_p,
//       delta_F = delta_p,F + D_F^+ (u - D_S delta_S - D_F delta_p,F)
//     on the free set F; the thrusters outside their bounds are clipped, moved to the
//     saturated set S, and the pass repeated (Bordignon and Durham 1995).
// Every allocation reports |D delta - u| and the burn efficiency (thruster_geometry.h).
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "ocplab/problems/attitude/thruster_geometry.h"

namespace ocplab::problems::attitude {

/// One allocation: the firing vector and how well it serves.
struct Allocation {
  Eigen::VectorXd delta;         ///< Thrust of each thruster [N], within [0, delta_lim].
  double torque_error = 0.0;     ///< |D delta - u_R| [N m].
  double burn_efficiency = 0.0;  ///< a.(E delta) / a.(E delta_lim 1).
  bool solved = true;            ///< False: the method failed (its delta is then all on).
};

/// Maps a commanded torque to a firing vector.  Implementations are immutable and
/// const-callable; the thruster set must outlive the allocator.
class Allocator {
 public:
  virtual ~Allocator() = default;
  /// The command-line name: null-space, lp, qp, redistributed.
  virtual std::string_view name() const = 0;
  const ThrusterSet& thrusters() const { return thrusters_; }

  /// delta for u_R [N m], with its torque error and burn efficiency.
  Allocation Allocate(const Eigen::Vector3d& u) const;

 protected:
  explicit Allocator(const ThrusterSet& thrusters) : thrusters_(thrusters) {}
  /// Fills delta (size n, within bounds); false when the method failed.
  virtual bool DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const = 0;

 private:
  const ThrusterSet& thrusters_;
};

/// The paper's min-norm + null-space rule (a), eq. 3-6.
class NullSpaceAllocator final : public Allocator {
 public:
  /// beta selects the null-space vector delta_n = P beta; Table 1 has beta = e_1.  Throws
  /// InvalidInput when P beta is not componentwise positive.
  NullSpaceAllocator(const ThrusterSet& thrusters, const Eigen::VectorXd& beta);
  std::string_view name() const override { return "null-space"; }
  /// delta_n = P beta (> 0).
  const Eigen::VectorXd& null_vector() const { return null_vector_; }
  /// delta_m + alpha_1 delta_n of eq. 3-4 (the positive solution without the burn part).
  Eigen::VectorXd PositiveSolution(const Eigen::Vector3d& u) const;

 protected:
  bool DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const override;

 private:
  Eigen::MatrixXd pseudo_inverse_;  // D^T (D D^T)^-1
  Eigen::VectorXd null_vector_;
};

/// The positive minimum-fuel solution delta_m + alpha_1 delta_n of eq. 3-4 alone (no burn
/// term): the on-modulation firing, used with the reversed-torque off-modulation of eq. 9.
class PositiveSolutionAllocator final : public Allocator {
 public:
  PositiveSolutionAllocator(const ThrusterSet& thrusters, const Eigen::VectorXd& beta)
      : Allocator(thrusters), null_space_(thrusters, beta) {}
  std::string_view name() const override { return "positive"; }

 protected:
  bool DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const override;

 private:
  NullSpaceAllocator null_space_;
};

/// The redistributed pseudo-inverse (d), preferred vector all on.
class RedistributedPseudoInverseAllocator final : public Allocator {
 public:
  explicit RedistributedPseudoInverseAllocator(const ThrusterSet& thrusters)
      : Allocator(thrusters) {}
  std::string_view name() const override { return "redistributed"; }

 protected:
  bool DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const override;
};

}  // namespace ocplab::problems::attitude
