// Numerical propagation of an inertial state (r [km], v [km/s]) under
//
//   d r/dt = v,   d v/dt = -mu r / r^3  [+ a_J2(r)]  [+ a_drag(r, v)]
//   a_drag = -1/2 Cd (A/m) rho(|r| - R_E) |v| v     (non-rotating atmosphere, constant m)
//
// (gravity.h, drag.h), with Boost.Odeint's Runge-Kutta-Fehlberg 7(8) pair (Fehlberg 1968,
// NASA TR R-287) in a controlled stepper: a step dt is accepted when every component's
// error estimate satisfies |err_i| <= absolute_tolerance + relative_tolerance (|x_i| +
// dt |dx_i/dt|) (odeint's default error checker); output times are hit exactly. This
// is the independent verification integrator for the satellite problems: it evaluates the
// same model functions as the optimal-control dynamics, with plain doubles. The ODE state is
// a std::vector<double> of size 6: with fixed-size states (Eigen, and std::array too) GCC
// 12.2 -O2 warns -Wmaybe-uninitialized inside odeint 1.74's RKF78 stepper copy.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/drag.h"

namespace ocplab::problems::astro {

/// Drag perturbation: vehicle, constant mass and a density model of the altitude.
struct DragModel {
  DragProperties vehicle;
  double mass_kg = 500.0;  ///< [kg], > 0
  /// Density [kg/m^3] at altitude above the spherical Earth [km], e.g.
  /// [](double h) { return ExponentialAtmosphere().Density(h); }. Exceptions propagate.
  std::function<double(double h_km)> density_kg_m3;
};

/// Force model and integrator settings.
struct PropagationOptions {
  double mu_km3_s2 = kMuEarth;              ///< [km^3/s^2], > 0
  double earth_radius_km = kEarthRadiusKm;  ///< R for J2 and altitude [km], > 0
  bool include_j2 = false;                  ///< add a_J2 with kJ2
  std::optional<DragModel> drag;            ///< add a_drag when set
  double absolute_tolerance = 1e-12;        ///< per step, in km and km/s, > 0
  double relative_tolerance = 1e-12;        ///< per step [-], >= 0
  double initial_step_s = 10.0;             ///< first trial step [s], > 0

  /// Throws std::invalid_argument naming the field, value and valid range.
  void Validate() const;
};

/// State after duration_s >= 0 [s]. Validates options and duration.
CartesianState<double> Propagate(const CartesianState<double>& initial, double duration_s,
                                 const PropagationOptions& options);

/// States at times_s [s after the initial state], which must be >= 0 and non-decreasing.
std::vector<CartesianState<double>> PropagateToTimes(const CartesianState<double>& initial,
                                                     const std::vector<double>& times_s,
                                                     const PropagationOptions& options);

}  // namespace ocplab::problems::astro
