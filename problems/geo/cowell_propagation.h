// Osculating (Cowell) propagation of a GEO satellite, the numerical check of the mean-element
// model (geo_mean_model.h): the inertial state (mean equator of date) obeys
//
//   d^2r/dt^2 = -mu r/r^3 + a_J2 + a_22 + a_Sun + a_Moon + a_SRP,
//
//   a_22  = grad U22 rotated from the Earth-fixed frame (angle theta_G), with
//           U22 = 3 mu R_E^2 [C22 (x^2 - y^2) + 2 S22 x y] / r^5 in Earth-fixed x, y, z
//           (degree-2 order-2 term of the geopotential, EGM-96 C22, S22 unnormalised),
//   a_3   = grad U3, the degree-3 tesseral terms (m = 1, 2, 3) that give eq. 5's
//           sin(L - 171 deg) and sin 3(L - 21.1 deg) terms, from the solid harmonics
//           r^3 P_3m(sin phi) (cos m lambda, sin m lambda):
//           U3 = mu R_E^3 / r^7 [ (3/2) (5 z^2 - r^2) (C31 x + S31 y)
//                                + 15 z (C32 (x^2 - y^2) + 2 S32 x y)
//                                + 15 (C33 (x^3 - 3 x y^2) + S33 (3 x^2 y - y^3)) ]
//           (EGM-96 normalised C3m, S3m times sqrt(2 (2n+1) (n-m)! / (n+m)!)); used when the
//           mean model uses eq. 5 (TesseralModel::kPaperSeries), left out with kJ22, so that
//           both models have the same tesseral terms,
//   a_b   = mu_b [(r_b - r)/|r_b - r|^3 - r_b/r_b^3]   (third body, direct and indirect),
//   a_SRP = P C_R (A/m) (1 AU / |r - r_s|)^2 (r - r_s)/|r - r_s|  (cannonball, no shadow),
//
// a_J2 from gravity.h and the Sun and Moon from sun_moon_ephemeris.h. Integrated with
// The initial osculating state of a mean state adds the semi-diurnal short-period term of the
// semi-major axis from the body's quadrupole R_p = (3 mu_b a^2 / (4 r_b^3)) cos^2(delta_b)
// cos 2(lambda - alpha_b) in da/dt = (2/(n a)) dR/dlambda (delta_b, alpha_b the body's
// declination and right ascension):
//   a_osc = a + sum_b 3 mu_b a cos^2(delta_b) cos 2(lambda - alpha_b) / (2 n r_b^3 (n - alpha_b')),
// about 0.9 km for the Moon and 0.4 km for the Sun; left out, it shifts the numerical drift by
// up to 0.01 deg/day. J2 adds the osculating eccentricity (3/2) J2 (R_E/a)^2 = 3.7e-5 of the
// mean circular orbit, with the satellite at the pericentre (its speed is the J2 circular
// speed, (3/4) J2 (R_E/a)^2 above the two-body one); without it the longitude shows a daily
// libration of 0.004 deg. The smaller short-period terms (luni-solar: longitude 0.001 deg,
// e 1e-5) are not added. Integrated with Boost.Odeint's Runge-Kutta-Fehlberg 7(8) in a controlled stepper (absolute and relative
// tolerances 1e-10); impulses are added to the velocity at their epochs in the local
// radial / along-track / normal frame. Earth shadow is not modelled here nor in the mean
// model (eclipses of at most 72 min a day around the equinoxes).
#pragma once

#include <vector>

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/geo/geo_mean_model.h"
#include "ocplab/problems/geo/impulse.h"

namespace ocplab::problems::geo {

/// An impulse at a time [days after the reference epoch].
struct TimedImpulse {
  double time_days = 0.0;
  Impulse impulse;
};

/// The degree-2 order-2 potential U22 [km^2/s^2] at an inertial position [km] and Julian date.
double SectorialPotential(const astro::Vector3<double>& position_km, double julian_date);

/// Its gradient a_22 = grad U22 [km/s^2] (inertial components).
astro::Vector3<double> SectorialAcceleration(const astro::Vector3<double>& position_km,
                                             double julian_date);

/// The degree-3 tesseral potential U3 [km^2/s^2] at an inertial position [km] and Julian date.
double TesseralDegree3Potential(const astro::Vector3<double>& position_km, double julian_date);

/// Its gradient a_3 = grad U3 [km/s^2] (inertial components).
astro::Vector3<double> TesseralDegree3Acceleration(const astro::Vector3<double>& position_km,
                                                   double julian_date);

/// Perturbing accelerations of the numerical model [km/s^2] (everything but -mu r/r^3) at
/// position [km] and Julian date: J2 and the sectorial term always, the degree-3 tesseral
/// terms with TesseralModel::kPaperSeries, the Sun, the Moon and SRP as switched on in
/// `model` (the same switches as the mean model).
astro::Vector3<double> CowellPerturbation(const astro::Vector3<double>& position_km,
                                          double julian_date, const GeoForceModel& model);

/// States at sample_days (non-decreasing, >= 0, days after jd0) from `initial` at jd0,
/// applying `impulses` (sorted by time, within the samples' span) at their times; an impulse
/// at the time of a sample is applied after the sample.
std::vector<astro::CartesianState<double>> PropagateCowell(
    const astro::CartesianState<double>& initial, double jd0,
    const std::vector<double>& sample_days, const std::vector<TimedImpulse>& impulses,
    const GeoForceModel& model);

/// Osculating inertial state [km, km/s] of mean elements at Julian date: the semi-major axis
/// gets the Sun's and Moon's semi-diurnal short-period term and the eccentricity vector the
/// J2 one (header), then the elements are converted as osculating (StateFromGeoElements).
astro::CartesianState<double> OsculatingStateFromMean(const GeoElements& elements,
                                                      double julian_date,
                                                      const GeoForceModel& model);

/// Velocity change [km/s] in the inertial frame of an impulse at a state.
astro::Vector3<double> InertialDeltaV(const astro::CartesianState<double>& state,
                                      const Impulse& impulse);

}  // namespace ocplab::problems::geo
