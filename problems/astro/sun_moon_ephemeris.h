// Low-precision geocentric positions of the Sun and the Moon, mean equator and equinox of
// date, from the Astronomical Almanac's low-precision formulas as given by Vallado (2013),
// Fundamentals of Astrodynamics and Applications, 4th ed., Algorithm 29 (Sun, about 0.01 deg)
// and Algorithm 31 (Moon, about 0.3 deg in longitude, 0.2 deg in latitude), with T in Julian
// centuries from J2000.0 and angles in degrees:
//
//   Sun:  lambda_M = 280.460 + 36000.771 T,   M = 357.5291092 + 35999.05034 T,
//         lambda = lambda_M + 1.914666471 sin M + 0.019994643 sin 2M,
//         r = 1.000140612 - 0.016708617 cos M - 0.000139589 cos 2M  [AU],
//         r_sun = r (cos lambda, cos eps sin lambda, sin eps sin lambda),
//   eps = 23.439291 - 0.0130042 T  (mean obliquity),
//   Moon: lambda = 218.32 + 481267.8813 T + 6.29 sin(134.9 + 477198.85 T)
//                  - 1.27 sin(259.2 - 413335.38 T) + 0.66 sin(235.7 + 890534.23 T)
//                  + 0.21 sin(269.9 + 954397.70 T) - 0.19 sin(357.5 + 35999.05 T)
//                  - 0.11 sin(186.6 + 966404.05 T),
//         beta = 5.13 sin(93.3 + 483202.03 T) + 0.28 sin(228.2 + 960400.87 T)
//                - 0.28 sin(318.3 + 6003.18 T) - 0.17 sin(217.6 - 407332.20 T),
//         parallax = 0.9508 + 0.0518 cos(134.9 + 477198.85 T) + 0.0095 cos(259.2 - 413335.38 T)
//                  + 0.0078 cos(235.7 + 890534.23 T) + 0.0028 cos(269.9 + 954397.70 T),
//         r = R_E / sin(parallax),
//         r_moon = r (cos b cos l, cos eps cos b sin l - sin eps sin b,
//                     sin eps cos b sin l + cos eps sin b).
// The mean ascending node of the lunar orbit on the ecliptic, Omega_M = 125.04452
// - 1934.136261 T deg (Meeus 1998, Astronomical Algorithms, 2nd ed., eq. 47.7, leading
// terms), regresses with the 18.6-year period that drives the yearly N/S cost of a GEO
// satellite. Gravitational parameters: Sun 1.32712440018e11 km^3/s^2, Moon 4902.800066
// km^3/s^2 (DE405 values, Vallado 2013, App. D); 1 AU = 149597870.7 km (IAU 2012 B2).
#pragma once

#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Astronomical unit [km].
inline constexpr double kAstronomicalUnitKm = 149597870.7;

/// Gravitational parameter of the Sun [km^3/s^2].
inline constexpr double kMuSun = 1.32712440018e11;

/// Gravitational parameter of the Moon [km^3/s^2].
inline constexpr double kMuMoon = 4902.800066;

/// Mean obliquity of the ecliptic [rad] at Julian date (low-precision, linear in T).
double MeanObliquity(double julian_date);

/// Geocentric position of the Sun [km], mean equator and equinox of date, at Julian date.
Vector3<double> SunPosition(double julian_date);

/// Geocentric position of the Moon [km], mean equator and equinox of date, at Julian date.
Vector3<double> MoonPosition(double julian_date);

/// Ecliptic longitude of the Sun [rad] in [0, 2 pi) at Julian date.
double SunEclipticLongitude(double julian_date);

/// Ecliptic longitude and latitude of the Moon [rad] and its distance [km] at Julian date.
struct EclipticCoordinates {
  double longitude_rad = 0.0;  ///< in [0, 2 pi)
  double latitude_rad = 0.0;
  double distance_km = 0.0;
};
EclipticCoordinates MoonEclipticCoordinates(double julian_date);

/// Mean longitude of the ascending node of the Moon's orbit on the ecliptic [rad] in
/// [0, 2 pi) at Julian date.
double MoonAscendingNode(double julian_date);

}  // namespace ocplab::problems::astro
