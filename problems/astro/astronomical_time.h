// Civil time to Julian date and Greenwich mean sidereal time.
//
//   JD = 367 Y - floor(7 (Y + floor((M + 9)/12)) / 4) + floor(275 M / 9) + D + 1721013.5
//        + ((s/60 + min)/60 + h)/24                        (Vallado 2013, Algorithm 14;
//                                                            valid for 1900 Mar 1 - 2100 Feb 28)
//   T = (JD - 2451545.0) / 36525                           (Julian centuries from J2000.0)
//   GMST = 67310.54841 s + (876600 h + 8640184.812866 s) T + 0.093104 s T^2 - 6.2e-6 s T^3
//                                                          (IAU 1982, Aoki et al. 1982;
//                                                            Vallado 2013, eq. 3-47)
// UT1 is taken equal to UTC and TDB equal to UTC (|UT1 - UTC| < 0.9 s, TT - UTC = 65-66 s in
// 2008-2026); both errors are far below what the low-precision ephemerides and the
// mean-element models of the GEO planner resolve.
#pragma once

namespace ocplab::problems::astro {

/// Julian date of J2000.0 (2000 January 1, 12:00 TT) [days].
inline constexpr double kJulianDateJ2000 = 2451545.0;

/// Seconds per day [s].
inline constexpr double kSecondsPerDay = 86400.0;

/// A UTC calendar epoch.
struct CalendarEpoch {
  int year = 2000;   ///< 1901 ... 2099
  int month = 1;     ///< 1 ... 12
  int day = 1;       ///< 1 ... 31
  int hour = 0;      ///< 0 ... 23
  int minute = 0;    ///< 0 ... 59
  double second = 0.0;  ///< [0, 61)
};

/// Julian date [days] of a calendar epoch (Vallado Algorithm 14). Throws InvalidInput for a
/// field outside the ranges of CalendarEpoch.
double JulianDate(const CalendarEpoch& epoch);

/// Julian centuries of 36525 days from J2000.0 [-].
double JulianCenturiesSinceJ2000(double julian_date);

/// Greenwich mean sidereal angle (IAU 1982) [rad] in [0, 2 pi) at Julian date (UT1).
double GreenwichMeanSiderealAngle(double julian_date);

}  // namespace ocplab::problems::astro
