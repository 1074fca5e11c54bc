// Mean-element (long-period and secular) evolution of the GEO elements of geo_elements.h
// (Kim et al. 2006, eq. 2), as orbit-averaged rates integrated with a fixed-step classical
// Runge-Kutta 4 scheme (step 0.25 day by default; the fastest term kept, the Moon's
// half-monthly one, has a period of 13.7 days). Time t is in days, rates per day.
//
// Longitude and semi-major axis (eq. 2, 5, 6): the tesseral field gives the longitudinal
// acceleration lambda2 = d^2L/dt^2, either the paper's series (eq. 5, Choi 1997)
//   lambda2 = [0.14 sin(L - 171 deg) + 2.98 sin 2(L + 15 deg) + 0.42 sin 3(L - 21.1 deg)
//              + 0.04 sin 2 L_H] 1e-5 rad/day^2     (L_H right ascension of the Sun)
// or the J22 term alone (Soop 1994, Handbook of Geostationary Orbits, sec. 3.3)
//   lambda2 = 18 n^2 J22 (R_E/a)^2 sin 2(L - lambda22),
//   J22 = sqrt(C22^2 + S22^2) = 1.8155e-6, lambda22 = atan2(S22, C22)/2 = -14.93 deg
//   (EGM-96 C22 = 1.57446e-6, S22 = -9.0381e-7, unnormalised).
// With L = L0 + D t + lambda2 t^2 / 2 over a cycle, the semi-major axis follows
//   da/dt = -(2 a / (3 n)) lambda2,
// which is eq. 6 (132.7 m/day for the 2.98e-5 term). Eq. 2 as printed, L0 + D0 t + lambda2 t^2,
// would make the acceleration 2 lambda2 and contradict eq. 6 and Fig. 5; that reading is kept
// as a switch (Eq2Reading::kLiteral, da/dt doubled) for the E/W sensitivity study only.
// The mean drift of L is
//   dL/dt = n (1 + 3 J2 (R_E/a)^2) - omega_E  - sum_b (mu_b / (n r_b^3)) (1 - 3 (W.u_b)^2)
// where the last term is the Sun's and Moon's orbit-averaged quadrupole potential
// <R_b> = mu_b a^2 / (4 r_b^3) (1 - 3 (W.u_b)^2) entering Lagrange's equation
// dlambda/dt = n - (2/(n a)) d<R>/da (u_b the body's direction, W the orbit pole).
//
// Eccentricity vector: cannonball solar radiation pressure f = -P C_R (A/m) (1 AU/r_s)^2 u_s,
// P = 4.56e-6 N/m^2, averaged over the orbit in Gauss' equations (eq. 3 with f_r, f_t):
//   d(e_c, e_s)/dt = 3 / (2 n a) (f_y, -f_x),
// whose solution is the circle of radius r_n = 3 P C_R (A/m) / (2 V n_s) with the perigee
// following the Sun (Soop 1994, sec. 4.2). Luni-solar terms on e (a few 1e-6) are not kept.
//
// Inclination vector: the orbit pole W = (W_s, -W_c, cos i) precesses under the Sun's and
// Moon's orbit-averaged (single-averaged) quadrupole potential and the Earth's J2,
//   dW/dt = (1/(n a^2)) W x d<R>/dW
//         = -(3/2) sum_b (mu_b / (n r_b^3)) (W.u_b) (W x u_b)
//           + (3/2) n J2 (R_E/a)^2 (W.z) (W x z),
// with the bodies from the low-precision ephemerides (sun_moon_ephemeris.h); averaging
// u_b u_b^T over the body's orbit gives the doubly averaged form
// dW/dt = (3/4) mu_b / (n r_b^3) (W.k)(W x k) of the spec, and keeping the body's actual
// position keeps the half-yearly and half-monthly long-period terms and the 18.6-year
// modulation by the regressing lunar node.
#pragma once

#include <string>

#include "ocplab/problems/geo/geo_elements.h"

namespace ocplab::problems::geo {

/// Which longitudinal acceleration the mean model uses.
enum class TesseralModel {
  kPaperSeries,  ///< eq. 5 (and eq. 6 through da/dt)
  kJ22,          ///< the J22 term of EGM-96 alone
};

/// "paper-series" or "j22".
std::string ToString(TesseralModel model);
/// Inverse of ToString; throws InvalidInput (field "tesseral") otherwise.
TesseralModel TesseralModelFromString(const std::string& name);

/// How eq. 2's longitude term L0 + D0 t + lambda2 t^2 is read.
enum class Eq2Reading {
  kHalfAcceleration,  ///< lambda2 = d^2L/dt^2 (L = ... + lambda2 t^2 / 2), consistent with eq. 6
  kLiteral,           ///< d^2L/dt^2 = 2 lambda2: eq. 2 as printed (contradicts eq. 6)
};

/// Solar radiation pressure at 1 AU [N/m^2].
inline constexpr double kSolarPressure = 4.56e-6;

/// Unnormalised EGM-96 sectorial coefficients of degree 2.
inline constexpr double kC22 = 1.57446e-6;
inline constexpr double kS22 = -9.0381e-7;

/// Perturbations of the mean-element model and the spacecraft's SRP properties.
struct GeoForceModel {
  TesseralModel tesseral = TesseralModel::kPaperSeries;
  /// Eq. 2 read with lambda2 t^2 / 2 (default) or literally (sensitivity study; mean model only)
  Eq2Reading eq2_reading = Eq2Reading::kHalfAcceleration;
  /// Sun's quadrupole on the pole and on the drift (and the Sun's point mass in the Cowell
  /// model, cowell_propagation.h)
  bool sun = true;
  /// Moon's quadrupole on the pole and on the drift (and its point mass in the Cowell model)
  bool moon = true;
  bool j2_pole = true;  ///< J2 precession of the pole
  bool srp = true;      ///< solar radiation pressure on e (and in the Cowell model)
  /// COMS, public figures: about 25 m^2 of cross-section (body and single solar wing) for
  /// about 1800 kg mid-life mass; an assumption (docs/geo-station-keeping.md), > 0 [m^2/kg].
  double area_to_mass_m2_kg = 0.014;
  double reflectivity = 1.4;  ///< C_R in [1, 2]
  /// Throws InvalidInput naming the field out of range.
  void Validate() const;
};

/// Longitudinal acceleration d^2L/dt^2 [rad/day^2] at mean longitude L [rad] and Sun right
/// ascension [rad], semi-major axis a [km] (used by the J22 form only).
double LongitudinalAcceleration(double mean_longitude_rad, double sun_right_ascension_rad,
                                double semi_major_axis_km, TesseralModel model);

/// Radius of the natural eccentricity circle r_n = 3 P C_R (A/m) / (2 V n_s) [-] at a [km].
double NaturalEccentricityRadius(const GeoForceModel& model, double semi_major_axis_km);

/// Time derivatives per day of (a [km], L [rad], e_c, e_s, W_c, W_s) at Julian date.
struct GeoRates {
  double semi_major_axis_km = 0.0;
  double mean_longitude_rad = 0.0;
  double e_c = 0.0;
  double e_s = 0.0;
  double w_c = 0.0;
  double w_s = 0.0;
};
GeoRates MeanRates(const GeoElements& elements, double julian_date, const GeoForceModel& model);

/// Elements after `days` >= 0 of free mean-element evolution from Julian date jd0, RK4 with
/// steps of at most step_days (> 0); the last step is shortened to land on jd0 + days.
GeoElements PropagateMean(const GeoElements& initial, double jd0, double days,
                          const GeoForceModel& model, double step_days = 0.25);

}  // namespace ocplab::problems::geo
