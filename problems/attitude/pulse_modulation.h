// Pulse-width conversion of a thrust command into on/off times of a constant-thrust
// thruster (Oh 1999, eq. 7-9).  Control period t_s, threshold delta_d, limit delta_lim,
// gain k_t [s/N]:
//   t_on = t_s            for delta >= delta_lim                      (7-1)
//   t_on = k_t delta      for delta_lim > delta >= delta_d           (7-2)
//   t_on = 0              for delta < delta_d                         (7-3)
// Off-modulation by eq. 8: u_T = u_R and t_off = t_s - t_on; the burn part of delta keeps
// the thrusters on and the attitude part shortens their on-time.  (Eq. 9 instead reverses
// the torque and uses the on-time law as an off-time law; with an asymmetric layout its
// all-on baseline makes the torque D delta_lim 1 != 0, which is why the paper needs the
// null-space term and why we modulate by eq. 8.)  A valve also cannot open or close for
// less than a minimum pulse t_min: an off-pulse 0 < t_off < t_min is dropped (the thruster
// stays on), as is an on-pulse 0 < t_on < t_min.  The impulse delta_lim t_on equals the
// commanded delta t_s when k_t = t_s / delta_lim (2 s/N with t_s = 2 s, delta_lim = 1 N).
// Remainder carrying: each thruster keeps the impulse it was commanded but did not deliver,
// r_i <- r_i + (delta_i + r_i / t_s) t_s - delta_lim t_on,i, and adds r_i / t_s to its next
// command, so that the threshold and minimum pulse lose no impulse on average.
#pragma once

#include <Eigen/Core>

namespace ocplab::problems::attitude {

/// Settings of eq. 7-9; Table 1 of Oh (1999) by default.
struct PulseModulationOptions {
  double period_s = 2.0;          ///< t_s (= k_t delta_lim) [s].
  double gain_s_per_n = 2.0;      ///< k_t [s/N].
  double threshold_n = 0.25e-3;   ///< delta_d [N] (0.25 mN as printed).
  double limit_n = 1.0;           ///< delta_lim [N].
  double min_pulse_s = 0.0;       ///< t_min [s]; 0: none beyond the threshold.
  bool carry_remainder = false;
  /// Throws InvalidInput naming the first field out of range (positive values,
  /// k_t delta_lim <= t_s, t_min < t_s).
  void Validate() const;
};

/// t_on [s] of eq. 7 for a thrust command delta [N], with the minimum pulse.
double OnTime(const PulseModulationOptions& options, double delta);

/// t_off = t_s - t_on [s] of eq. 8, with the minimum (off-)pulse.
double OffTime(const PulseModulationOptions& options, double delta);

/// Per-thruster off-modulator, with the optional remainder carrying; holds the remainders.
class OffModulator {
 public:
  OffModulator(const PulseModulationOptions& options, int thrusters);
  /// The on-times [s] of this period for the firing vector delta [N].
  Eigen::VectorXd Step(const Eigen::VectorXd& delta);
  /// Impulse commanded but not delivered so far [N s].
  const Eigen::VectorXd& remainder() const { return remainder_; }

 private:
  PulseModulationOptions options_;
  Eigen::VectorXd remainder_;
};

}  // namespace ocplab::problems::attitude
