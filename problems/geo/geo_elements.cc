#include "ocplab/problems/geo/geo_elements.h"

#include <cmath>
#include <numbers>

#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::geo {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Wrap(double angle) { return angle - kTwoPi * std::floor(angle / kTwoPi); }

// True anomaly of mean anomaly M for eccentricity e < 1 (Newton on Kepler's equation).
double TrueAnomaly(double mean_anomaly, double e) {
  double eccentric = mean_anomaly;
  for (int k = 0; k < 30; ++k) {
    const double step = (eccentric - e * std::sin(eccentric) - mean_anomaly) /
                        (1.0 - e * std::cos(eccentric));
    eccentric -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(0.5 * eccentric),
                          std::sqrt(1.0 - e) * std::cos(0.5 * eccentric));
}

double MeanAnomalyOfTrue(double true_anomaly, double e) {
  const double eccentric = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * true_anomaly),
                                            std::sqrt(1.0 + e) * std::cos(0.5 * true_anomaly));
  return eccentric - e * std::sin(eccentric);
}

}  // namespace

double MeanMotion(double semi_major_axis_km) {
  return std::sqrt(astro::kMuEarth / (semi_major_axis_km * semi_major_axis_km *
                                      semi_major_axis_km));
}

double LongitudeDriftRate(double semi_major_axis_km) {
  const double ratio = astro::kEarthRadiusKm / semi_major_axis_km;
  return MeanMotion(semi_major_axis_km) * (1.0 + 3.0 * astro::kJ2 * ratio * ratio) -
         kEarthRotationRate;
}

double SynchronousSemiMajorAxis() {
  double a = std::cbrt(astro::kMuEarth / (kEarthRotationRate * kEarthRotationRate));
  for (int k = 0; k < 20; ++k) {
    // dD/da = -(3/2) n / a (the J2 factor changes it by 1e-4 relative).
    a += LongitudeDriftRate(a) / (1.5 * MeanMotion(a) / a);
  }
  return a;
}

double Eccentricity(const GeoElements& elements) { return std::hypot(elements.e_c, elements.e_s); }

double Inclination(const GeoElements& elements) {
  return std::asin(std::hypot(elements.w_c, elements.w_s));
}

double MeanRightAscension(const GeoElements& elements, double julian_date) {
  return Wrap(elements.mean_longitude_rad + astro::GreenwichMeanSiderealAngle(julian_date));
}

GeoElements ElementsFromClassical(double a_km, double e, double i_rad, double raan_rad,
                                  double argp_rad, double mean_anomaly_rad,
                                  double julian_date) {
  GeoElements elements;
  elements.semi_major_axis_km = a_km;
  elements.e_c = e * std::cos(argp_rad + raan_rad);
  elements.e_s = e * std::sin(argp_rad + raan_rad);
  elements.w_c = std::sin(i_rad) * std::cos(raan_rad);
  elements.w_s = std::sin(i_rad) * std::sin(raan_rad);
  elements.mean_longitude_rad = std::remainder(
      raan_rad + argp_rad + mean_anomaly_rad - astro::GreenwichMeanSiderealAngle(julian_date),
      kTwoPi);
  return elements;
}

astro::CartesianState<double> StateFromGeoElements(const GeoElements& elements,
                                                   double julian_date) {
  const double e = Eccentricity(elements);
  const double i = Inclination(elements);
  const double raan = std::atan2(elements.w_s, elements.w_c);
  const double perigee_longitude = std::atan2(elements.e_s, elements.e_c);
  const double lambda = MeanRightAscension(elements, julian_date);
  astro::ClassicalElements classical;
  classical.semi_major_axis_km = elements.semi_major_axis_km;
  classical.eccentricity = e;
  classical.inclination_rad = i;
  classical.raan_rad = Wrap(raan);
  classical.argument_of_periapsis_rad = Wrap(perigee_longitude - raan);
  classical.true_anomaly_rad = Wrap(TrueAnomaly(Wrap(lambda - perigee_longitude), e));
  return astro::StateFromElements(classical);
}

GeoElements GeoElementsFromState(const astro::CartesianState<double>& state,
                                 double julian_date) {
  const astro::ClassicalElements c = astro::ElementsFromState(state);
  const double mean_anomaly = MeanAnomalyOfTrue(c.true_anomaly_rad, c.eccentricity);
  return ElementsFromClassical(c.semi_major_axis_km, c.eccentricity, c.inclination_rad,
                               c.raan_rad, c.argument_of_periapsis_rad, mean_anomaly,
                               julian_date);
}

GeographicPosition GeographicFromInertial(const astro::Vector3<double>& position_km,
                                          double julian_date) {
  GeographicPosition p;
  p.longitude_rad = std::remainder(std::atan2(position_km.y(), position_km.x()) -
                                       astro::GreenwichMeanSiderealAngle(julian_date),
                                   kTwoPi);
  p.latitude_rad = std::asin(position_km.z() / astro::Norm(position_km));
  return p;
}

}  // namespace ocplab::problems::geo
