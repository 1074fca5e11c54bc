// Closed-loop attitude hold during a delta-V burn (Oh 1999, sec. 5-6, Table 1): the outer
// law gives u_R, an allocator (allocation.h) a firing vector, the off-modulator
// (pulse_modulation.h, eq. 8) on-times held over each control period t_s, and the body
// (attitude_dynamics.h, quaternion form) is integrated through the resulting piecewise
// constant torque by an adaptive Dormand-Prince 5(4) integrator (Boost.Odeint).
//
// Outer law.  With e = theta - theta_f, omega = omega_rel - n c2 and
//   V = 1/2 omega_rel^T I omega_rel + 1/2 e^T K1 e,
// eq. 10 gives I omega_rel' = -omega^x I omega + 3 n^2 c3^x I c3 + n I c2^x omega + u and
// e' = B^-1 omega_rel, so
//   u_R = omega^x I omega - 3 n^2 c3^x I c3 - n I c2^x omega - B^-T K1 e - K3 omega_rel
// makes V' = -omega_rel^T K3 omega_rel <= 0, and by LaSalle's principle (omega_rel = 0
// forces B^-T K1 e = 0, so e = 0 while cos(theta1) != 0) the target is asymptotically
// stable.  Eq. 11 as printed is exactly -u_R of this law with B^T for B^-T: it is the
// torque command of the reversed convention u_T = -u_R of eq. 9-1 (applied with +u_R in
// eq. 10-2 it doubles the gyroscopic and gravity-gradient torques and feeds +K1 e and
// +K3 omega_rel back, which diverges).  For the 2-1-3 sequence B(theta_f) = I at the
// paper's target (roll = yaw = 0), so B^T and B^-T agree to first order there; B^-T makes
// the Lyapunov argument exact.  See docs/thruster-attitude.md.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ocplab/core/angles.h"
#include "ocplab/problems/attitude/allocation.h"
#include "ocplab/problems/attitude/attitude_dynamics.h"
#include "ocplab/problems/attitude/pulse_modulation.h"

namespace ocplab::problems::attitude {

/// Orbit rate [rad/s] taken for the paper: 0.0607 deg/s (period 98.8 min, about 710 km
/// altitude), the magnitude of the Table 1 initial rate read in deg/s (see docs).
inline constexpr double kPaperOrbitRate = 0.0607 * kDegree;

/// u_R of the derived outer law [N m] for the attitude theta (2-1-3, rad) and omega_rel.
Vec3<double> OuterLawTorque(const RigidBody& body, const Vec3<double>& theta,
                            const Vec3<double>& omega_rel, const Vec3<double>& target,
                            const Vec3<double>& k1, const Vec3<double>& k3);

/// Where each thruster's on-time sits in its control period.  kLeading: on from the start of
/// the period (off-pulse at its end); kCentred: on-window centred in the period (off-pulse
/// split at both ends).  With kLeading the torque-free null-space firing has zero impulse per
/// period but a nonzero first moment, int (t_s - t) u_T dt != 0, which turns the attitude a
/// little every period, a constant drift rate that the law balances with a steady error
/// (about K3 / K1 = 150 s times the drift rate); centring the windows makes the first moment
/// of every torque-free firing vanish.
enum class PulsePlacement { kLeading, kCentred };

/// The off-modulation law.  kComplement (eq. 8): allocate u_R, t_off = t_s - t_on(delta).
/// kReversedTorque (eq. 9): allocate -u_R, t_off = t_on(delta') from the on-time law, on an
/// all-on baseline; meant for an on-modulation allocation (PositiveSolutionAllocator).
enum class OffModulationLaw { kComplement, kReversedTorque };

/// The simulation; Table 1 of Oh (1999) by default.
struct ClosedLoopOptions {
  RigidBody body{{100.0, 80.0, 50.0}, kPaperOrbitRate};
  Vec3<double> initial_angles_deg = {10.0, 60.0, -5.0};
  /// Absolute rate omega(0) [rad/s]: Table 1's (0, -0.0607, 0) read in deg/s.
  Vec3<double> initial_rate = {0.0, -kPaperOrbitRate, 0.0};
  Vec3<double> target_angles_deg = {0.0, 80.0, 0.0};
  Vec3<double> k1 = {0.005, 0.005, 0.005};  ///< [N m / rad]
  Vec3<double> k3 = {0.75, 0.75, 0.75};     ///< [N m s / rad]
  /// Table 1 thrusters; minimum pulse k_t delta_d = 0.5 ms.
  PulseModulationOptions pulse{2.0, 2.0, 0.25e-3, 1.0, 0.5e-3, false};
  PulsePlacement placement = PulsePlacement::kCentred;
  OffModulationLaw law = OffModulationLaw::kComplement;
  double duration_s = 2000.0;
  double specific_impulse_s = 220.0;  ///< Not in the paper: a 1 N hydrazine thruster.
  double settle_fraction = 0.02;      ///< Settling band: this fraction of the initial error.
  double steady_window = 0.25;        ///< Steady error: max over this final fraction.
  double integrator_tolerance = 1e-10;
  void Validate() const;
};

/// The run: one sample per control period, and the figures of merit.
struct ClosedLoopResult {
  std::vector<double> time_s;
  std::vector<Vec3<double>> angles_deg;  ///< 2-1-3 angles relative to the orbit frame.
  std::vector<double> error_deg;         ///< Rotation angle to the target attitude.
  Eigen::MatrixXd on_time_s;             ///< periods x thrusters.
  double settling_time_s = 0.0;          ///< NaN if the error leaves the band at the end.
  double steady_error_deg = 0.0;
  Eigen::VectorXd off_duty_percent;      ///< 100 sum t_off / duration, per thruster.
  double dv_efficiency = 0.0;            ///< Delivered axial impulse / all-on impulse.
  double fuel_kg = 0.0;                  ///< sum delta_lim t_on / (Isp g0).
  double max_torque_error = 0.0;         ///< max |D delta - u_R| of the allocations [N m].
  int failed_allocations = 0;
};

/// Simulates options.duration_s with the allocator (whose thrusters must have
/// thrust_limit == options.pulse.limit_n).
ClosedLoopResult SimulateClosedLoop(const ClosedLoopOptions& options, const Allocator& allocator);

}  // namespace ocplab::problems::attitude
