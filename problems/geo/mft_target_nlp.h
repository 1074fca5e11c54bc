// The Minimum Fuel Target (MFT) of north-south station keeping as a small NLP
// (docs/geo-station-keeping.md; Gartrell 1983, JGCD 6(3); Lee & Eun 1995, JA&SS 12(1)):
// with i0 the predicted inclination vector at the burn, delta_j = delta(t_j) its predicted free
// drift over the cycle after the burn at samples t_j, c the box centre and R the usable radius
// (latitude limit minus margin), the target is
//
//   i_t = argmin |i_t - i0|^2   subject to   |i_t + delta_j - c|^2 <= R^2,  j = 1..m,
//
// the target nearest to i0 (least burn dV = V |i_t - i0|) from which the whole free drift of
// the cycle stays in the circle. Posed in the scaled variable y = (i_t - c)/R so that
// f = |y - y0|^2, g_j = |y + d_j|^2 <= 1 (y0 = (i0 - c)/R, d_j = delta_j/R): both convex,
// with exact gradient, Jacobian (2 (y + d_j)) and Hessian (2 sigma + 2 sum lambda_j) I.
// The start is the track-back chord target y = -d_m/2.
// The same problem stated as a multi-phase optimal-control problem is MftMultiPhase
// (ns_targeting_multiphase.h), through which `reproduce geo-station-keeping` solves MFT; this
// NLP stays as the planner's statement of a targeting problem (geo::MftSolver), the "mft"
// strategy's direct solve and the oracle the multi-phase statement is tested against (1e-8).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ocplab/core/nlp.h"

namespace ocplab::problems::geo {

/// The data of one MFT targeting problem: inclination vectors (W_c, W_s) [-], times [days
/// after the burn].
struct MftTarget {
  Eigen::Vector2d predicted = Eigen::Vector2d::Zero();  ///< i0, at the burn.
  std::vector<double> times;           ///< t_j of the drift samples, increasing, > 0.
  std::vector<Eigen::Vector2d> drift;  ///< delta_j = delta(t_j), one per time.
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< > 0.
};

/// The MFT targeting problem of one N/S burn (header). Immutable.
class MftTargetNlp final : public Nlp {
 public:
  /// At least one drift sample, as many times, radius > 0.
  explicit MftTargetNlp(MftTarget target);
  /// The same with the samples at times 1, 2, ... (in units of the sample step).
  MftTargetNlp(const Eigen::Vector2d& predicted, std::vector<Eigen::Vector2d> drift,
               const Eigen::Vector2d& center, double radius);

  /// The inclination-vector target of a solution x of this NLP.
  Eigen::Vector2d Target(const Eigen::VectorXd& x) const;
  /// The problem's data.
  const MftTarget& target() const { return target_; }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace& work, double& f) const override;
  bool DoGradient(std::span<const double> x, NlpWorkspace& work,
                  std::span<double> gradient) const override;
  bool DoConstraints(std::span<const double> x, NlpWorkspace& work,
                     std::span<double> c) const override;
  bool DoJacobianValues(std::span<const double> x, NlpWorkspace& work,
                        std::span<double> values) const override;
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace& work, std::span<double> values) const override;

 private:
  MftTarget target_;
  Eigen::Vector2d scaled_predicted_;
  std::vector<Eigen::Vector2d> scaled_drift_;
  Eigen::Vector2d center_;
  double radius_;
};

}  // namespace ocplab::problems::geo
