// North-south targeting of GEO station keeping (Kim et al. 2006, sec. 3.2; the MFT of
// mft_target_nlp.h) stated as multi-phase optimal-control problems of the framework
// (core/multiphase_problem.h) instead of a two-variable NLP.
//
// State: the scaled inclination vector y = (i - c)/R of the mean model (W_c, W_s), time in days.
// Dynamics: the mean model's free drift over the targeting cycle, superposed on the target as
// the MFT assumes: y' = r(t), with r the piecewise-linear rate through nodes r_j at the sample
// times t_j of the predicted drift delta_j (t_0 = 0, delta_0 = 0) chosen so that the trapezoidal
// rule reproduces the samples exactly,
//   (t_{j+1} - t_j) (r_j + r_{j+1}) / 2 = (delta_{j+1} - delta_j) / R,
// with r_0 the value that minimises sum_j (r_{j+1} - r_j)^2 (the smoothest such rate), so the
// trapezoidal transcription on the mesh of the sample times reproduces y(t_j) = y(0) + delta_j/R
// exactly and every method integrates the same continuous model.  Path constraint: |y|^2 <= 1
// (the drift stays in the circle of radius R about c) from the first drift sample on.
//
// MftMultiPhase (the MFT, one burn at the start of the cycle): one phase "cycle" [0, t_m]
// started from the predicted y0 by a jump dy (MultiPhaseProblem::Start), cost |dy|^2:
//   minimise |dy|^2  subject to  |y0 + dy + delta_j/R|^2 <= 1,  j = 1..m,
// which is MftTargetNlp's problem (f = |y - y0|^2, g_j = |y + d_j|^2) in the variable
// y = y0 + dy: with the trapezoidal method on the sample mesh (MeshBreaks()) the two have the
// same optimum, the target i_t = c + R (y0 + dy).  Started like MftTargetNlp at the track-back
// chord y = -delta_m/(2R).
//
// NsBurnWindow (what the two-variable NLP cannot express): the cycle from the planning epoch,
// the burn in `parts` parts (one, or two half a sidereal revolution apart) whose directions are
// fixed by the satellite's right ascension at their times (eq. 3: dy = dV_w/(n a R)
// (cos Lambda, sin Lambda), Lambda(t) = Lambda_0 + Lambda' t), the first part's time free
// within a window after the planning epoch:
//   phase "wait" [0, t_1] (unconstrained), part 1, ["between" [t_1, t_1 + pi/Lambda'], part 2],
//   phase "after" [t_last, horizon] with |y|^2 <= 1,
//   minimise sum_k dV_k^2 [m^2/s^2]
// (equal parts are optimal for two, so sum |dV_k| is the burn's dV), i.e. the burn time and size
// and the drift before the burn optimised together.  The burn time makes the problem
// non-convex (the burn's direction turns with it, once per sidereal day): the window of half a
// revolution reaches every direction once, the guess is the time in it when the right
// ascension lines up with the track-back chord change, and a solve may still end at an edge of
// the window (measured: none of the 27 cycles of 2008-2009 at 128.2 E with the trapezoidal
// method on 8, 4 and 112 intervals; one with Hermite-Simpson on 16, 8 and 224).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/duration_boundary.h"
#include "ocplab/core/linkage.h"
#include "ocplab/core/model.h"
#include "ocplab/core/multiphase_problem.h"
#include "ocplab/problems/geo/mft_target_nlp.h"

namespace ocplab::problems::geo {

/// The piecewise-linear rate r(t) of the scaled drift (header comment).
class DriftRate {
 public:
  /// Samples delta_j at `times` (increasing, > 0; t_0 = 0 with delta_0 = 0 is implied), scaled
  /// by 1/radius.
  DriftRate(const std::vector<double>& times, const std::vector<Eigen::Vector2d>& drift,
            double radius);

  /// r(t); outside [0, t_m] the first or last piece is extended.
  template <typename T>
  void Evaluate(const T& t, std::span<T> rate) const {
    const double value = ValueOf(t);
    const size_t k = std::min<size_t>(
        std::upper_bound(times_.begin(), times_.end(), value) - times_.begin(),
        times_.size() - 1);
    const size_t j = k == 0 ? 0 : k - 1;
    const double h = times_[j + 1] - times_[j];
    const T s = (t - times_[j]) / h;
    for (int i = 0; i < 2; ++i) rate[i] = rates_[j][i] + (rates_[j + 1][i] - rates_[j][i]) * s;
  }

  /// delta(t)/R at the sample times (t_0 = 0 first).
  const std::vector<Eigen::Vector2d>& samples() const { return samples_; }
  const std::vector<double>& times() const { return times_; }

 private:
  std::vector<double> times_;  ///< t_0 = 0, t_1, ..., t_m.
  std::vector<Eigen::Vector2d> samples_, rates_;
};

/// One phase of the targeting: y' = r(t); with `constrained`, |y|^2 <= 1 from `active_from`
/// [days] on; tf - t0 within [duration_lower, duration_upper].
class InclinationDriftPhase : public DurationBoundary {
 public:
  static constexpr Dimensions kDimensions{.states = 2, .path = 1, .boundary = 1};

  InclinationDriftPhase(PhaseSetup setup, std::shared_ptr<const DriftRate> rate, bool constrained,
                        double active_from);

  PhaseSetup Setup() const { return setup_; }

  template <typename T>
  void Dynamics(const T& t, std::span<const T>, std::span<const T>, std::span<const T>,
                std::span<T> ydot) const {
    rate_->Evaluate(t, ydot);
  }

  /// |y|^2 where the circle applies, else 0 (always within the bounds).
  template <typename T>
  void PathConstraints(const T& t, std::span<const T> y, std::span<const T>, std::span<const T>,
                       std::span<T> g) const {
    g[0] = constrained_ && ValueOf(t) >= active_from_ ? y[0] * y[0] + y[1] * y[1] : T{};
  }

 private:
  PhaseSetup setup_;
  std::shared_ptr<const DriftRate> rate_;
  bool constrained_;
  double active_from_;
};

/// The MFT as a multi-phase problem (header comment).
class MftMultiPhase {
 public:
  /// Validates like MftTargetNlp (InvalidInput).
  explicit MftMultiPhase(MftTarget target);

  MultiPhaseProblem Setup() const;
  /// The breaks of the sample mesh, t_j / t_m (0 first, 1 last), for the trapezoidal method.
  std::vector<double> MeshBreaks() const;
  /// The target i_t of a solution's global variables (the jump dy).
  Eigen::Vector2d Target(std::span<const double> globals) const;

 private:
  MftTarget target_;
  std::shared_ptr<const DriftRate> rate_;
};

/// A targeting cycle from the planning epoch, for NsBurnWindow.
struct NsCycle {
  Eigen::Vector2d initial = Eigen::Vector2d::Zero();  ///< i at the planning epoch [-].
  std::vector<double> times;           ///< Drift sample times [days], increasing, > 0.
  std::vector<Eigen::Vector2d> drift;  ///< Free drift delta(t_j) from the epoch [-].
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;                  ///< R [-], > 0.
  double right_ascension_rad = 0.0;     ///< Lambda_0 at the epoch.
  double right_ascension_rate_rad_day = 0.0;  ///< Lambda', > 0.
  double velocity_km_s = 0.0;           ///< n a, > 0.
  double window_days = 0.5;             ///< The first part within [0, window], (0, horizon).
  int parts = 2;                        ///< 1 or 2.
  /// Throws InvalidInput naming the field.
  void Validate() const;
};

/// One part of an N/S burn: its time [days after the planning epoch] and signed
/// orbit-normal dV [m/s].
struct NsBurn {
  double time_days = 0.0;
  double dv_m_s = 0.0;
};

/// dy = k dV (cos Lambda(t_a), sin Lambda(t_a)), t continuous (3 rows, zero), k = 1e-3/(n a R).
class NormalBurnLinkage {
 public:
  static constexpr LinkageDimensions kDimensions{
      .states_before = 2, .states_after = 2, .jumps = 1, .constraints = 3};

  NormalBurnLinkage(double lambda0, double rate, double gain)
      : lambda0_(lambda0), rate_(rate), gain_(gain) {}

  template <typename T>
  void Linkage(const T& t_a, std::span<const T> y_a, const T& t_b, std::span<const T> y_b,
               std::span<const T>, std::span<const T> dv, std::span<T> c) const {
    using std::cos;
    using std::sin;
    const T lambda = lambda0_ + rate_ * t_a;
    c[0] = t_b - t_a;
    c[1] = y_b[0] - y_a[0] - gain_ * dv[0] * cos(lambda);
    c[2] = y_b[1] - y_a[1] - gain_ * dv[0] * sin(lambda);
  }

 private:
  double lambda0_, rate_, gain_;
};

/// The windowed, direction-constrained burn as a multi-phase problem (header comment).
class NsBurnWindow {
 public:
  explicit NsBurnWindow(NsCycle cycle);

  MultiPhaseProblem Setup() const;
  /// The burn parts of a solution (phase end times, jumps).
  std::vector<NsBurn> Burns(const std::vector<double>& phase_end_times,
                            std::span<const double> globals) const;

 private:
  NsCycle cycle_;
  std::shared_ptr<const DriftRate> rate_;
};

}  // namespace ocplab::problems::geo
