#include "ocplab/problems/astro/sun_moon_ephemeris.h"

#include <cmath>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/astro/constants.h"

namespace ocplab::problems::astro {
namespace {

double SinDeg(double degrees) { return std::sin(degrees * kDegree); }
double CosDeg(double degrees) { return std::cos(degrees * kDegree); }

}  // namespace

double MeanObliquity(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  return (23.439291 - 0.0130042 * t) * kDegree;
}

double SunEclipticLongitude(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  const double mean_longitude = 280.460 + 36000.771 * t;
  const double mean_anomaly = 357.5291092 + 35999.05034 * t;
  const double longitude = mean_longitude + 1.914666471 * SinDeg(mean_anomaly) +
                           0.019994643 * SinDeg(2.0 * mean_anomaly);
  return WrapTwoPi(longitude * kDegree);
}

Vector3<double> SunPosition(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  const double mean_anomaly = 357.5291092 + 35999.05034 * t;
  const double distance_au = 1.000140612 - 0.016708617 * CosDeg(mean_anomaly) -
                             0.000139589 * CosDeg(2.0 * mean_anomaly);
  const double longitude = SunEclipticLongitude(julian_date);
  const double obliquity = MeanObliquity(julian_date);
  const double r = distance_au * kAstronomicalUnitKm;
  return Vector3<double>(r * std::cos(longitude), r * std::cos(obliquity) * std::sin(longitude),
                         r * std::sin(obliquity) * std::sin(longitude));
}

EclipticCoordinates MoonEclipticCoordinates(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  const double longitude = 218.32 + 481267.8813 * t + 6.29 * SinDeg(134.9 + 477198.85 * t) -
                           1.27 * SinDeg(259.2 - 413335.38 * t) +
                           0.66 * SinDeg(235.7 + 890534.23 * t) +
                           0.21 * SinDeg(269.9 + 954397.70 * t) -
                           0.19 * SinDeg(357.5 + 35999.05 * t) -
                           0.11 * SinDeg(186.6 + 966404.05 * t);
  const double latitude = 5.13 * SinDeg(93.3 + 483202.03 * t) +
                          0.28 * SinDeg(228.2 + 960400.87 * t) -
                          0.28 * SinDeg(318.3 + 6003.18 * t) -
                          0.17 * SinDeg(217.6 - 407332.20 * t);
  const double parallax = 0.9508 + 0.0518 * CosDeg(134.9 + 477198.85 * t) +
                          0.0095 * CosDeg(259.2 - 413335.38 * t) +
                          0.0078 * CosDeg(235.7 + 890534.23 * t) +
                          0.0028 * CosDeg(269.9 + 954397.70 * t);
  EclipticCoordinates coordinates;
  coordinates.longitude_rad = WrapTwoPi(longitude * kDegree);
  coordinates.latitude_rad = latitude * kDegree;
  coordinates.distance_km = kEarthRadiusKm / SinDeg(parallax);
  return coordinates;
}

Vector3<double> MoonPosition(double julian_date) {
  const EclipticCoordinates c = MoonEclipticCoordinates(julian_date);
  const double obliquity = MeanObliquity(julian_date);
  const double cl = std::cos(c.longitude_rad), sl = std::sin(c.longitude_rad);
  const double cb = std::cos(c.latitude_rad), sb = std::sin(c.latitude_rad);
  const double ce = std::cos(obliquity), se = std::sin(obliquity);
  return c.distance_km * Vector3<double>(cb * cl, ce * cb * sl - se * sb, se * cb * sl + ce * sb);
}

double MoonAscendingNode(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  return WrapTwoPi((125.04452 - 1934.136261 * t) * kDegree);
}

}  // namespace ocplab::problems::astro
