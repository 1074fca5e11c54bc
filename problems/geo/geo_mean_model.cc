#include "ocplab/problems/geo/geo_mean_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/sun_moon_ephemeris.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::geo {
namespace {

using astro::Vector3;

constexpr double kDay = astro::kSecondsPerDay;
// Mean motion of the Sun [rad/s] (one tropical year of 365.2422 days).
constexpr double kSunMeanMotion = 2.0 * std::numbers::pi / (365.2422 * kDay);

Vector3<double> Pole(const GeoElements& e) {
  const double s2 = e.w_c * e.w_c + e.w_s * e.w_s;
  return Vector3<double>(e.w_s, -e.w_c, std::sqrt(1.0 - s2));
}

GeoElements Add(const GeoElements& e, const GeoRates& r, double h) {
  GeoElements out = e;
  out.semi_major_axis_km += h * r.semi_major_axis_km;
  out.mean_longitude_rad += h * r.mean_longitude_rad;
  out.e_c += h * r.e_c;
  out.e_s += h * r.e_s;
  out.w_c += h * r.w_c;
  out.w_s += h * r.w_s;
  return out;
}

}  // namespace

std::string ToString(TesseralModel model) {
  return model == TesseralModel::kPaperSeries ? "paper-series" : "j22";
}

TesseralModel TesseralModelFromString(const std::string& name) {
  if (name == "paper-series") return TesseralModel::kPaperSeries;
  if (name == "j22") return TesseralModel::kJ22;
  throw InvalidInput("tesseral", name, "paper-series, j22");
}

void GeoForceModel::Validate() const {
  if (!(area_to_mass_m2_kg > 0.0 && area_to_mass_m2_kg < 1.0)) {
    throw InvalidInput("area_to_mass_m2_kg", FormatNumber(area_to_mass_m2_kg), "(0, 1)");
  }
  if (!(reflectivity >= 1.0 && reflectivity <= 2.0)) {
    throw InvalidInput("reflectivity", FormatNumber(reflectivity), "[1, 2]");
  }
}

double LongitudinalAcceleration(double mean_longitude_rad, double sun_right_ascension_rad,
                                double semi_major_axis_km, TesseralModel model) {
  const double l = mean_longitude_rad;
  if (model == TesseralModel::kPaperSeries) {
    return (0.14 * std::sin(l - 171.0 * kDegree) + 2.98 * std::sin(2.0 * (l + 15.0 * kDegree)) +
            0.42 * std::sin(3.0 * (l - 21.1 * kDegree)) +
            0.04 * std::sin(2.0 * sun_right_ascension_rad)) *
           1e-5;
  }
  const double j22 = std::hypot(kC22, kS22);
  const double lambda22 = 0.5 * std::atan2(kS22, kC22);
  const double n = MeanMotion(semi_major_axis_km) * kDay;
  const double ratio = astro::kEarthRadiusKm / semi_major_axis_km;
  return 18.0 * n * n * j22 * ratio * ratio * std::sin(2.0 * (l - lambda22));
}

double NaturalEccentricityRadius(const GeoForceModel& model, double semi_major_axis_km) {
  const double pressure_km_s2 =
      kSolarPressure * model.reflectivity * model.area_to_mass_m2_kg * 1e-3;
  const double speed = MeanMotion(semi_major_axis_km) * semi_major_axis_km;
  return 3.0 * pressure_km_s2 / (2.0 * speed * kSunMeanMotion);
}

GeoRates MeanRates(const GeoElements& elements, double julian_date,
                   const GeoForceModel& model) {
  const double a = elements.semi_major_axis_km;
  const double n = MeanMotion(a);
  const Vector3<double> pole = Pole(elements);
  const Vector3<double> sun = astro::SunPosition(julian_date);
  GeoRates rates;

  const double lambda2 =
      LongitudinalAcceleration(elements.mean_longitude_rad, std::atan2(sun.y(), sun.x()), a,
                               model.tesseral);
  const double reading = model.eq2_reading == Eq2Reading::kLiteral ? 2.0 : 1.0;
  rates.semi_major_axis_km = -(2.0 * a / (3.0 * n * kDay)) * reading * lambda2;
  double drift = LongitudeDriftRate(a);

  Vector3<double> pole_rate = Vector3<double>::Zero();
  const auto third_body = [&](const Vector3<double>& r_b, double mu_b) {
    const double r = astro::Norm(r_b);
    const Vector3<double> u = r_b / r;
    const double k = mu_b / (n * r * r * r);
    const double wu = astro::Dot(pole, u);
    drift -= k * (1.0 - 3.0 * wu * wu);
    pole_rate += -1.5 * k * wu * pole.cross(u);
  };
  if (model.sun) third_body(sun, astro::kMuSun);
  if (model.moon) third_body(astro::MoonPosition(julian_date), astro::kMuMoon);
  if (model.j2_pole) {
    const double ratio = astro::kEarthRadiusKm / a;
    const Vector3<double> z(0.0, 0.0, 1.0);
    pole_rate += 1.5 * n * astro::kJ2 * ratio * ratio * pole.z() * pole.cross(z);
  }
  rates.mean_longitude_rad = drift * kDay;
  rates.w_s = pole_rate.x() * kDay;
  rates.w_c = -pole_rate.y() * kDay;

  if (model.srp) {
    const double r_s = astro::Norm(sun);
    const double scale = astro::kAstronomicalUnitKm / r_s;
    const double p = kSolarPressure * model.reflectivity * model.area_to_mass_m2_kg * 1e-3 *
                     scale * scale;
    const Vector3<double> f = -p * sun / r_s;
    const double factor = 3.0 / (2.0 * n * a);
    rates.e_c = factor * f.y() * kDay;
    rates.e_s = -factor * f.x() * kDay;
  }
  return rates;
}

GeoElements PropagateMean(const GeoElements& initial, double jd0, double days,
                          const GeoForceModel& model, double step_days) {
  OCPLAB_ASSERT(days >= 0.0 && step_days > 0.0);
  GeoElements x = initial;
  double t = 0.0;
  while (t < days) {
    const double h = std::min(step_days, days - t);
    const double jd = jd0 + t;
    const GeoRates k1 = MeanRates(x, jd, model);
    const GeoRates k2 = MeanRates(Add(x, k1, 0.5 * h), jd + 0.5 * h, model);
    const GeoRates k3 = MeanRates(Add(x, k2, 0.5 * h), jd + 0.5 * h, model);
    const GeoRates k4 = MeanRates(Add(x, k3, h), jd + h, model);
    x = Add(x, k1, h / 6.0);
    x = Add(x, k2, h / 3.0);
    x = Add(x, k3, h / 3.0);
    x = Add(x, k4, h / 6.0);
    t = (days - t <= step_days) ? days : t + h;
  }
  return x;
}

}  // namespace ocplab::problems::geo
