// Physical constants of the Earth used by the astrodynamics library.
//
//   mu  = G M_earth          = 398600.4418 km^3/s^2   WGS 84 (NIMA TR8350.2, 3rd ed., 2000,
//                                                     Table 3.1; also the EGM-96 value)
//   R_E = equatorial radius  = 6378.137 km            WGS 84 semi-major axis (same table)
//   J2  = -C20 (unnormalised) = 1.0826267e-3          EGM-96 (Lemoine et al. 1998), as listed
//                                                     in Vallado (2013), Fundamentals of
//                                                     Astrodynamics and Applications, 4th ed.,
//                                                     App. D
//   g0  = standard gravity   = 9.80665 m/s^2          3rd CGPM (1901), BIPM SI Brochure
//
// Both source papers (Park et al. 2008, JASS; Mok et al. 2010, KSAS) use mu and R_E in km;
// the LEO paper uses Isp g0 for the exhaust velocity.
#pragma once

namespace ocplab::problems::astro {

/// Earth gravitational parameter G M [km^3/s^2].
inline constexpr double kMuEarth = 398600.4418;

/// Earth equatorial radius [km].
inline constexpr double kEarthRadiusKm = 6378.137;

/// Second zonal harmonic of the Earth's gravity field [-].
inline constexpr double kJ2 = 1.0826267e-3;

/// Standard acceleration of gravity, used in Ve = Isp g0 [m/s^2].
inline constexpr double kStandardGravity = 9.80665;

}  // namespace ocplab::problems::astro
