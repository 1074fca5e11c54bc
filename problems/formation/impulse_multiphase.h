// The impulse of formation keeping (Mok, Choi, Cho, Bang 2010, KSAS, eqs. 9-12;
// impulse_problem.h) stated as a multi-phase optimal-control problem of the framework
// (core/multiphase_problem.h) instead of a hand-written NLP.  The state is the chief's
// inertial state and the deputy's offset from it, x = [r_c, v_c, rho, rho'] (km, km/s),
// rho = r_d - r_c, rho' = v_d - v_c, both under two-body gravity:
//   r_c'' = -mu r_c / |r_c|^3,   rho'' = -mu (r_c + rho) / |r_c + rho|^3 + mu r_c / |r_c|^3;
//
//   phase "before"  [0, t_i]       from scenario 1's initial states (eq. 21, 22);
//   jumps at t_i                   dv_c (cost alpha |dv_c|^2) and dv_d (beta |dv_d|^2), by the
//                                  linkage v_c+ = v_c + dv_c, rho'+ = rho' + dv_d - dv_c, t, r_c
//                                  and rho continuous;
//   event at the start of "after"  eps_d^+ - eps_c^+ = 0 (eq. 9), written without subtracting
//                                  energies of size mu/r:
//       eps_d - eps_c = v_c.rho' + |rho'|^2/2 + mu (2 r_c.rho + |rho|^2) / (|r_c||r_d|(|r_c| + |r_d|));
//   phase "after"   [t_i, t_end]   both coast on (t_end = t_i + coast_after_orbits periods, or
//                                  that after the window's end with a free t_i).
//
// Why offsets: the energy gap is 1e-3 km^2/s^2 of energies of 25 km^2/s^2, so in inertial
// states the event's derivatives are 1e4 times those in the offsets, and a step of the impulse
// time moves both satellites along their curved orbits: the linearisation of each energy fails
// after a few seconds, while the offsets and the gap vary slowly along the orbit.
// With t_i fixed at one chief period (the paper's time) the coasts have no freedom, so the
// optimum is the impulse problem at the propagated states: the Lagrange-multiplier closed form
// (SolveImpulseAnalytically) is its reference, matched to the discretisation error of the
// coast and the solver's tolerance.  With t_i free in a window of +-window_orbits periods
// around it, the optimiser also chooses where on the orbit to match the energies: deps is
// conserved by two-body motion and |dv| ~ |deps| / v, so the best time is where both move
// fastest, the chief's perigee pass (f = 0, 0.0553 periods before the paper's f = 30 deg),
// where |dv| falls by the factor v(30 deg) / v(0) = sqrt((2/r30 - 1/a) / (2/rp - 1/a)).
// A free impulse time starts from the paper's impulse at t_i; the fixed one from no impulse.
// Scales: r_c a, v_c sqrt(mu/a), rho 10 km, rho' 0.01 km/s, times the period, the jumps
// s = |deps| / |v_c| (the linearised total impulse, as in impulse_nlp.h), the objective s^2,
// the event row 1 / (|v_c| s).
#pragma once

#include <span>
#include <vector>

#include "ocplab/core/duration_boundary.h"
#include "ocplab/core/linkage.h"
#include "ocplab/core/model.h"
#include "ocplab/core/multiphase_problem.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/formation/impulse_problem.h"
#include "ocplab/problems/formation/scenario_one.h"

namespace ocplab::problems::formation {

/// Chief and deputy under two-body gravity in x = [r_c, v_c, rho, rho'] (header comment), no
/// control; one boundary constraint tf - t0 >= 0.
class FormationCoast : public DurationBoundary {
 public:
  static constexpr Dimensions kDimensions{.states = 12, .boundary = 1};

  explicit FormationCoast(PhaseSetup setup) : setup_(std::move(setup)) {}

  PhaseSetup Setup() const { return setup_; }

  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                std::span<T> xdot) const {
    using std::sqrt;
    const T rc2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const T rd[3] = {x[0] + x[6], x[1] + x[7], x[2] + x[8]};
    const T rd2 = rd[0] * rd[0] + rd[1] * rd[1] + rd[2] * rd[2];
    const T chief = -astro::kMuEarth / (rc2 * sqrt(rc2));
    const T deputy = -astro::kMuEarth / (rd2 * sqrt(rd2));
    for (int i = 0; i < 3; ++i) {
      xdot[i] = x[3 + i];
      xdot[3 + i] = chief * x[i];
      xdot[6 + i] = x[9 + i];
      xdot[9 + i] = deputy * rd[i] - chief * x[i];
    }
  }

 private:
  PhaseSetup setup_;
};

/// The impulse: t, r_c, rho continuous, v_c+ = v_c + dv_c, rho'+ = rho' + dv_d - dv_c
/// (13 rows, zero), dv = [dv_c, dv_d].
class ImpulseLinkage {
 public:
  static constexpr LinkageDimensions kDimensions{
      .states_before = 12, .states_after = 12, .jumps = 6, .constraints = 13};

  template <typename T>
  void Linkage(const T& t_a, std::span<const T> x_a, const T& t_b, std::span<const T> x_b,
               std::span<const T>, std::span<const T> dv, std::span<T> c) const {
    c[0] = t_b - t_a;
    for (int i = 0; i < 3; ++i) {
      c[1 + i] = x_b[i] - x_a[i];
      c[4 + i] = x_b[3 + i] - x_a[3 + i] - dv[i];
      c[7 + i] = x_b[6 + i] - x_a[6 + i];
      c[10 + i] = x_b[9 + i] - x_a[9 + i] - (dv[3 + i] - dv[i]);
    }
  }
};

/// eps_d - eps_c [km^2/s^2] (eq. 9, the header comment's form) at one end of a coast.
class EnergyMatchingEvent {
 public:
  static constexpr EventDimensions kDimensions{.states = 12, .constraints = 1};

  template <typename T>
  void Event(const T&, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    using std::sqrt;
    const T rc = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const T rd = sqrt((x[0] + x[6]) * (x[0] + x[6]) + (x[1] + x[7]) * (x[1] + x[7]) +
                      (x[2] + x[8]) * (x[2] + x[8]));
    const T rc_rho = x[0] * x[6] + x[1] * x[7] + x[2] * x[8];
    const T rho2 = x[6] * x[6] + x[7] * x[7] + x[8] * x[8];
    const T vc_rhodot = x[3] * x[9] + x[4] * x[10] + x[5] * x[11];
    const T rhodot2 = x[9] * x[9] + x[10] * x[10] + x[11] * x[11];
    c[0] = vc_rhodot + 0.5 * rhodot2 +
           astro::kMuEarth * (2.0 * rc_rho + rho2) / (rc * rd * (rc + rd));
  }
};

/// What the multi-phase impulse problem is asked.
struct ImpulseMultiPhaseOptions {
  ScenarioOneOptions scenario;  ///< Initial states, paper's impulse time, mass, Isp.
  double alpha = 0.5, beta = 0.5;  ///< > 0 (finite: both satellites thrust).
  bool free_impulse_time = false;
  double window_orbits = 0.5;       ///< Free t_i within +- this many periods, (0, 1).
  double coast_after_orbits = 0.25;  ///< The coast after t_i (after the window), > 0.
  /// Throws InvalidInput naming the field.
  void Validate() const;
};

/// The multi-phase problem of the header comment.
class ImpulseMultiPhase {
 public:
  /// alpha, beta, impulse_time (fixed or free).
  static std::vector<ParameterSpec> Parameters();
  explicit ImpulseMultiPhase(const ParameterValues& values);
  explicit ImpulseMultiPhase(ImpulseMultiPhaseOptions options);

  MultiPhaseProblem Setup() const;
  const ScenarioOneSetup& scenario() const { return setup_; }

 private:
  ImpulseMultiPhaseOptions options_;
  ScenarioOneSetup setup_;
};

/// The impulses of a solution's global variables (jumps dv_c, then dv_d) [km/s].
ImpulseSolution ImpulsesOfGlobals(std::span<const double> globals);

}  // namespace ocplab::problems::formation
