// Non-singular mean elements of a geostationary satellite (Kim et al. 2006, JASS 23(4),
// eq. 1):
//
//   a,  e_c = e cos(omega + Omega),  e_s = e sin(omega + Omega),
//   W_c = sin i cos Omega,  W_s = sin i sin Omega,  lambda = omega + Omega + M,
//
// with the mean geographic longitude L = lambda - theta_G(t) (theta_G the Greenwich mean
// sidereal angle) in place of lambda, so that L stays near the station longitude. The pole
// of the orbit is W = (W_s, -W_c, cos i). The mean drift rate of L for the mean semi-major
// axis a under J2 (first-order secular rates of Omega, omega and M for e = i = 0,
// Vallado 2013, eqs. 9-41):
//
//   dL/dt = n (1 + 3 J2 (R_E/a)^2) - omega_E,   n = sqrt(mu / a^3),
//
// which vanishes at the synchronous radius a_s = 42166.26 km. The same elements are
// converted to and from an inertial Cartesian state through the classical elements
// (orbital_elements.h), treating the mean elements as osculating.
#pragma once

#include "ocplab/problems/astro/cartesian_state.h"

namespace ocplab::problems::geo {

/// Rotation rate of the Earth [rad/s] (IERS, also WGS 84).
inline constexpr double kEarthRotationRate = 7.292115e-5;

/// Mean non-singular GEO elements (eq. 1) with the mean geographic longitude.
struct GeoElements {
  double semi_major_axis_km = 42166.26;  ///< a [km]
  double e_c = 0.0;                      ///< e cos(omega + Omega) [-]
  double e_s = 0.0;                      ///< e sin(omega + Omega) [-]
  double w_c = 0.0;                      ///< sin i cos Omega [-]
  double w_s = 0.0;                      ///< sin i sin Omega [-]
  double mean_longitude_rad = 0.0;       ///< L = lambda - theta_G, east positive [rad]
};

/// Mean motion sqrt(mu / a^3) [rad/s] for a [km].
double MeanMotion(double semi_major_axis_km);

/// Mean drift of the geographic longitude dL/dt [rad/s] under J2 (header formula).
double LongitudeDriftRate(double semi_major_axis_km);

/// Semi-major axis [km] at which LongitudeDriftRate is zero.
double SynchronousSemiMajorAxis();

/// Eccentricity |e| [-].
double Eccentricity(const GeoElements& elements);

/// Inclination i = asin |W| [rad].
double Inclination(const GeoElements& elements);

/// Mean right ascension lambda = L + theta_G [rad] at Julian date.
double MeanRightAscension(const GeoElements& elements, double julian_date);

/// Elements from classical elements (Table 1 form): a [km], e, i, Omega, omega, M [rad] at
/// Julian date; the mean longitude follows from lambda = Omega + omega + M.
GeoElements ElementsFromClassical(double a_km, double e, double i_rad, double raan_rad,
                                  double argp_rad, double mean_anomaly_rad,
                                  double julian_date);

/// Inertial state (mean equator of date) [km, km/s] of the elements at Julian date.
astro::CartesianState<double> StateFromGeoElements(const GeoElements& elements,
                                                   double julian_date);

/// Elements of an inertial state at Julian date (inverse of StateFromGeoElements); the
/// state must be elliptic and neither exactly circular nor exactly equatorial.
GeoElements GeoElementsFromState(const astro::CartesianState<double>& state,
                                 double julian_date);

/// Geographic longitude [rad] (east, in (-pi, pi]) and latitude [rad] of an inertial
/// position [km] at Julian date (spherical Earth, Greenwich mean sidereal angle).
struct GeographicPosition {
  double longitude_rad = 0.0;
  double latitude_rad = 0.0;
};
GeographicPosition GeographicFromInertial(const astro::Vector3<double>& position_km,
                                          double julian_date);

}  // namespace ocplab::problems::geo
