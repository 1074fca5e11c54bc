// Four-phase ascent of a Delta III-like launch vehicle to a transfer orbit (Benson 2005, PhD
// thesis, MIT, sec. 6.3; the GPOPS manuals; PSOPT's example "launch"; Betts, Practical Methods
// for Optimal Control, 2nd ed., 2010, sec. 6.15), the data of the project's spec
// (multiphase-launch.md).  States r (m, Earth-centred inertial), v (m/s), m (kg); control the
// thrust direction u with |u|^2 = 1 (a path equality), every phase:
//   r' = v,  v' = -mu r/|r|^3 + (T/m) u + D/m,  m' = -mdot,
//   D = -1/2 rho(h) Cd S |v_rel| v_rel,  v_rel = v - omega x r,  rho = rho0 exp(-h/H),  h = |r| - Re,
// with T and mdot the sums over the engines burning in the phase (constant flow rate, each
// engine's mdot = propellant / burn time):
//   phase 1  [0, 75.2]      6 boosters + first stage     (9 boosters on the pad);
//   phase 2  [75.2, 150.4]  3 boosters + first stage     (6 boosters' dry mass dropped at 75.2);
//   phase 3  [150.4, 261]   first stage                  (3 boosters' dry mass dropped);
//   phase 4  [261, tf]      second stage, tf <= 961      (the first stage's dry mass dropped).
// Linkages (StageSeparation): t, r, v continuous, m_b = m_a - m_dry.  Start on the surface at
// geocentric latitude 28.5 deg, at rest on the rotating Earth.  Target: the osculating orbit
// a = 24361140 m, e = 0.7308, i = 28.5 deg, RAAN 269.8 deg, argument of perigee 130.5 deg
// (true anomaly free), as five smooth boundary constraints of phase 4 with the target's
// perifocal unit vectors P, Q (from i, RAAN, omega):
//   (v^2/2 - mu/r) Re/mu + Re/(2a) = 0           (energy: the semi-major axis),
//   (r x v).P / sqrt(mu Re) = 0,  (r x v).Q / sqrt(mu Re) = 0     (the orbit plane: i, RAAN),
//   e.P - e_t = 0,  e.Q = 0,  e = ((v^2 - mu/r) r - (r.v) v)/mu  (eccentricity and perigee).
// Objective: maximise m(tf) (minimise -m(tf)).  Published optimum m(tf) = 7529.71 kg (Benson
// 2005, Table 6.5; GPOPS-II 7529.712 kg), tf about 924.1 s.  |v_rel| is evaluated as
// sqrt(|v_rel|^2 + (1e-6 m/s)^2) so that its derivatives exist on the pad (v_rel = 0 at t = 0);
// the drag changes by less than 1e-12 relative once |v_rel| > 1 m/s.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "ocplab/core/linkage.h"
#include "ocplab/core/model.h"
#include "ocplab/core/multiphase_problem.h"

namespace ocplab::problems::validation {

/// Constants of the launch problem (SI units).
struct LaunchData {
  static constexpr double kMu = 3.986012e14;           ///< m^3/s^2
  static constexpr double kRe = 6378145.0;             ///< m
  static constexpr double kOmega = 7.29211585e-5;      ///< rad/s
  static constexpr double kRho0 = 1.225;               ///< kg/m^3
  static constexpr double kScaleHeight = 7200.0;       ///< m
  static constexpr double kCd = 0.5;
  static constexpr double kArea = 4.0 * 3.14159265358979323846;  ///< m^2
  static constexpr double kG0 = 9.80665;               ///< m/s^2
  static constexpr double kLatitudeDeg = 28.5;
  // Vehicle: total mass, propellant, thrust each, burn time.
  static constexpr double kBoosterMass = 19290.0, kBoosterPropellant = 17010.0;
  static constexpr double kBoosterThrust = 628500.0, kBoosterBurn = 75.2;
  static constexpr double kFirstMass = 104380.0, kFirstPropellant = 95550.0;
  static constexpr double kFirstThrust = 1083100.0, kFirstBurn = 261.0;
  static constexpr double kSecondMass = 19300.0, kSecondPropellant = 16820.0;
  static constexpr double kSecondThrust = 110094.0, kSecondBurn = 700.0;
  static constexpr double kPayload = 4164.0;
  // Target orbit.
  static constexpr double kA = 24361140.0, kE = 0.7308;
  static constexpr double kIncDeg = 28.5, kRaanDeg = 269.8, kArgpDeg = 130.5;
};

/// One phase of the ascent: thrust T [N] and flow rate mdot [kg/s] of its engines.
class AscentPhase {
 public:
  static constexpr Dimensions kDimensions{.states = 7, .controls = 3, .path = 1};

  AscentPhase(PhaseSetup setup, double thrust, double flow)
      : setup_(std::move(setup)), thrust_(thrust), flow_(flow) {}

  PhaseSetup Setup() const { return setup_; }

  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    using std::exp;
    using std::sqrt;
    using D = LaunchData;
    const T r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const T r = sqrt(r2);
    const T gravity = -D::kMu / (r2 * r);
    const T vrel[3] = {x[3] + D::kOmega * x[1], x[4] - D::kOmega * x[0], x[5]};
    const T speed = sqrt(vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2] + 1e-12);
    const T rho = D::kRho0 * exp(-(r - D::kRe) / D::kScaleHeight);
    const T drag = -0.5 * D::kCd * D::kArea * rho * speed / x[6];
    for (int i = 0; i < 3; ++i) {
      xdot[i] = x[3 + i];
      xdot[3 + i] = gravity * x[i] + thrust_ * u[i] / x[6] + drag * vrel[i];
    }
    xdot[6] = Constant<T>(-flow_);
  }

  /// |u|^2 = 1.
  template <typename T>
  void PathConstraints(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                       std::span<T> g) const {
    g[0] = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  }

 private:
  PhaseSetup setup_;
  double thrust_, flow_;
};

/// The last phase: the objective -m(tf) and the target orbit as five boundary constraints
/// (header comment).
class AscentFinalPhase : public AscentPhase {
 public:
  static constexpr Dimensions kDimensions{.states = 7, .controls = 3, .path = 1, .boundary = 5};

  AscentFinalPhase(PhaseSetup setup, double thrust, double flow);

  template <typename T>
  T TerminalCost(const T&, std::span<const T>, const T&, std::span<const T> xf,
                 std::span<const T>) const {
    return -xf[6];
  }

  template <typename T>
  void BoundaryConstraints(const T&, std::span<const T>, const T&, std::span<const T> xf,
                           std::span<const T>, std::span<T> b) const {
    using std::sqrt;
    using D = LaunchData;
    const T r2 = xf[0] * xf[0] + xf[1] * xf[1] + xf[2] * xf[2];
    const T r = sqrt(r2);
    const T v2 = xf[3] * xf[3] + xf[4] * xf[4] + xf[5] * xf[5];
    const T rv = xf[0] * xf[3] + xf[1] * xf[4] + xf[2] * xf[5];
    const T h[3] = {xf[1] * xf[5] - xf[2] * xf[4], xf[2] * xf[3] - xf[0] * xf[5],
                    xf[0] * xf[4] - xf[1] * xf[3]};
    T e[3];
    for (int i = 0; i < 3; ++i) e[i] = ((v2 - D::kMu / r) * xf[i] - rv * xf[3 + i]) / D::kMu;
    const double h_scale = std::sqrt(D::kMu * D::kRe);
    b[0] = (0.5 * v2 - D::kMu / r) * (D::kRe / D::kMu) + D::kRe / (2.0 * D::kA);
    b[1] = (h[0] * p_[0] + h[1] * p_[1] + h[2] * p_[2]) / h_scale;
    b[2] = (h[0] * q_[0] + h[1] * q_[1] + h[2] * q_[2]) / h_scale;
    b[3] = e[0] * p_[0] + e[1] * p_[1] + e[2] * p_[2] - D::kE;
    b[4] = e[0] * q_[0] + e[1] * q_[1] + e[2] * q_[2];
  }

 private:
  std::array<double, 3> p_, q_;  ///< Target perifocal unit vectors.
};

/// t, r and v continuous, m_b = m_a - m_dry (8 rows, zero).
class StageSeparation {
 public:
  static constexpr LinkageDimensions kDimensions{
      .states_before = 7, .states_after = 7, .constraints = 8};

  explicit StageSeparation(double dry_mass) : dry_mass_(dry_mass) {}

  template <typename T>
  void Linkage(const T& t_a, std::span<const T> x_a, const T& t_b, std::span<const T> x_b,
               std::span<const T>, std::span<const T>, std::span<T> c) const {
    c[0] = t_b - t_a;
    for (int i = 0; i < 6; ++i) c[1 + i] = x_b[i] - x_a[i];
    c[7] = x_b[6] - (x_a[6] - dry_mass_);
  }

 private:
  double dry_mass_;
};

class LaunchAscent {
 public:
  /// The four phases, the three stage separations, the reference (header comment).
  MultiPhaseProblem Setup() const;
};

}  // namespace ocplab::problems::validation
