#include "ocplab/problems/geo/cowell_propagation.h"

#include <Eigen/Geometry>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <numbers>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/gravity.h"
#include "ocplab/problems/astro/sun_moon_ephemeris.h"

namespace ocplab::problems::geo {
namespace {

using astro::Vector3;
using Ode = std::vector<double>;

Vector3<double> ThirdBody(const Vector3<double>& r, const Vector3<double>& r_b, double mu_b) {
  const Vector3<double> d = r_b - r;
  const double dn = astro::Norm(d);
  const double rb = astro::Norm(r_b);
  return mu_b * (d / (dn * dn * dn) - r_b / (rb * rb * rb));
}

// EGM-96 normalised degree-3 tesseral coefficients (Lemoine et al. 1998, NASA/TP-1998-206861).
constexpr double kC31Normalised = 2.030462010478640e-6;
constexpr double kS31Normalised = 2.482004158568720e-7;
constexpr double kC32Normalised = 9.047878948095281e-7;
constexpr double kS32Normalised = -6.190054751776180e-7;
constexpr double kC33Normalised = 7.213217571215680e-7;
constexpr double kS33Normalised = 1.414349261929410e-6;

// Unnormalised C3m, S3m: times sqrt(2 (2n+1) (n-m)! / (n+m)!) with n = 3.
struct Degree3 {
  double c1, s1, c2, s2, c3, s3;
};
Degree3 UnnormalisedDegree3() {
  const double f1 = std::sqrt(14.0 * 2.0 / 24.0);
  const double f2 = std::sqrt(14.0 * 1.0 / 120.0);
  const double f3 = std::sqrt(14.0 * 1.0 / 720.0);
  return {kC31Normalised * f1, kS31Normalised * f1, kC32Normalised * f2,
          kS32Normalised * f2, kC33Normalised * f3, kS33Normalised * f3};
}

// Earth-fixed components of an inertial position (rotation by theta_G about z).
Vector3<double> EarthFixed(const Vector3<double>& r, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Vector3<double>(c * r.x() + s * r.y(), -s * r.x() + c * r.y(), r.z());
}

}  // namespace

double TesseralDegree3Potential(const Vector3<double>& r_inertial, double julian_date) {
  const Vector3<double> p =
      EarthFixed(r_inertial, astro::GreenwichMeanSiderealAngle(julian_date));
  const double x = p.x(), y = p.y(), z = p.z();
  const double r2 = x * x + y * y + z * z;
  const double r7 = r2 * r2 * r2 * std::sqrt(r2);
  const Degree3 k = UnnormalisedDegree3();
  const double h = 1.5 * (5.0 * z * z - r2) * (k.c1 * x + k.s1 * y) +
                   15.0 * z * (k.c2 * (x * x - y * y) + 2.0 * k.s2 * x * y) +
                   15.0 * (k.c3 * (x * x * x - 3.0 * x * y * y) + k.s3 * (3.0 * x * x * y - y * y * y));
  const double re3 = astro::kEarthRadiusKm * astro::kEarthRadiusKm * astro::kEarthRadiusKm;
  return astro::kMuEarth * re3 * h / r7;
}

Vector3<double> TesseralDegree3Acceleration(const Vector3<double>& r_inertial,
                                            double julian_date) {
  const double theta = astro::GreenwichMeanSiderealAngle(julian_date);
  const Vector3<double> p = EarthFixed(r_inertial, theta);
  const double x = p.x(), y = p.y(), z = p.z();
  const double r2 = x * x + y * y + z * z;
  const double r7 = r2 * r2 * r2 * std::sqrt(r2);
  const Degree3 k = UnnormalisedDegree3();
  // H = A (C31 x + S31 y) + 15 z Q2 + 15 Q3, A = (3/2)(5 z^2 - r^2) = (3/2)(4 z^2 - x^2 - y^2).
  const double a1 = 1.5 * (4.0 * z * z - x * x - y * y);
  const double q1 = k.c1 * x + k.s1 * y;
  const double q2 = k.c2 * (x * x - y * y) + 2.0 * k.s2 * x * y;
  const double q3 = k.c3 * (x * x * x - 3.0 * x * y * y) + k.s3 * (3.0 * x * x * y - y * y * y);
  const double h = a1 * q1 + 15.0 * z * q2 + 15.0 * q3;
  const double hx = a1 * k.c1 - 3.0 * x * q1 + 30.0 * z * (k.c2 * x + k.s2 * y) +
                    45.0 * (k.c3 * (x * x - y * y) + 2.0 * k.s3 * x * y);
  const double hy = a1 * k.s1 - 3.0 * y * q1 + 30.0 * z * (k.s2 * x - k.c2 * y) +
                    45.0 * (k.s3 * (x * x - y * y) - 2.0 * k.c3 * x * y);
  const double hz = 12.0 * z * q1 + 15.0 * q2;
  const double re3 = astro::kEarthRadiusKm * astro::kEarthRadiusKm * astro::kEarthRadiusKm;
  const double m = astro::kMuEarth * re3 / r7;
  const double ax = m * (hx - 7.0 * x * h / r2);
  const double ay = m * (hy - 7.0 * y * h / r2);
  const double az = m * (hz - 7.0 * z * h / r2);
  const double c = std::cos(theta), s = std::sin(theta);
  return Vector3<double>(c * ax - s * ay, s * ax + c * ay, az);
}

double SectorialPotential(const Vector3<double>& r_inertial, double julian_date) {
  const double theta = astro::GreenwichMeanSiderealAngle(julian_date);
  const double c = std::cos(theta), s = std::sin(theta);
  const double x = c * r_inertial.x() + s * r_inertial.y();
  const double y = -s * r_inertial.x() + c * r_inertial.y();
  const double r2 = astro::SquaredNorm(r_inertial);
  const double r5 = r2 * r2 * std::sqrt(r2);
  return 3.0 * astro::kMuEarth * astro::kEarthRadiusKm * astro::kEarthRadiusKm *
         (kC22 * (x * x - y * y) + 2.0 * kS22 * x * y) / r5;
}

Vector3<double> SectorialAcceleration(const Vector3<double>& r_inertial, double julian_date) {
  const double theta = astro::GreenwichMeanSiderealAngle(julian_date);
  const double c = std::cos(theta), s = std::sin(theta);
  const double x = c * r_inertial.x() + s * r_inertial.y();
  const double y = -s * r_inertial.x() + c * r_inertial.y();
  const double z = r_inertial.z();
  const double r2 = x * x + y * y + z * z;
  const double r5 = r2 * r2 * std::sqrt(r2);
  const double k = 3.0 * astro::kMuEarth * astro::kEarthRadiusKm * astro::kEarthRadiusKm;
  const double q = kC22 * (x * x - y * y) + 2.0 * kS22 * x * y;
  const double ax = k * ((2.0 * kC22 * x + 2.0 * kS22 * y) / r5 - 5.0 * x * q / (r5 * r2));
  const double ay = k * ((-2.0 * kC22 * y + 2.0 * kS22 * x) / r5 - 5.0 * y * q / (r5 * r2));
  const double az = k * (-5.0 * z * q / (r5 * r2));
  return Vector3<double>(c * ax - s * ay, s * ax + c * ay, az);
}

Vector3<double> CowellPerturbation(const Vector3<double>& position_km, double julian_date,
                                   const GeoForceModel& model) {
  Vector3<double> a = astro::J2Acceleration(position_km) +
                      SectorialAcceleration(position_km, julian_date);
  if (model.tesseral == TesseralModel::kPaperSeries) {
    a += TesseralDegree3Acceleration(position_km, julian_date);
  }
  const Vector3<double> sun = astro::SunPosition(julian_date);
  if (model.sun) a += ThirdBody(position_km, sun, astro::kMuSun);
  if (model.moon) a += ThirdBody(position_km, astro::MoonPosition(julian_date), astro::kMuMoon);
  if (model.srp) {
    const Vector3<double> from_sun = position_km - sun;
    const double d = astro::Norm(from_sun);
    const double scale = astro::kAstronomicalUnitKm / d;
    a += kSolarPressure * model.reflectivity * model.area_to_mass_m2_kg * 1e-3 * scale *
         scale * from_sun / d;
  }
  return a;
}

astro::CartesianState<double> OsculatingStateFromMean(const GeoElements& elements,
                                                      double julian_date,
                                                      const GeoForceModel& model) {
  GeoElements osculating = elements;
  const double a = elements.semi_major_axis_km;
  const double n = MeanMotion(a);
  const double lambda = MeanRightAscension(elements, julian_date);
  const auto add = [&](Vector3<double> (*position)(double), double mu_b) {
    const Vector3<double> r_b = position(julian_date);
    const double r = astro::Norm(r_b);
    const double cos2_delta = (r_b.x() * r_b.x() + r_b.y() * r_b.y()) / (r * r);
    const double alpha = std::atan2(r_b.y(), r_b.x());
    const Vector3<double> later = position(julian_date + 0.01);
    const double alpha_rate =
        std::remainder(std::atan2(later.y(), later.x()) - alpha, 2.0 * std::numbers::pi) /
        (0.01 * astro::kSecondsPerDay);
    osculating.semi_major_axis_km += 3.0 * mu_b * a * cos2_delta *
                                     std::cos(2.0 * (lambda - alpha)) /
                                     (2.0 * n * r * r * r * (n - alpha_rate));
  };
  if (model.sun) add(astro::SunPosition, astro::kMuSun);
  if (model.moon) add(astro::MoonPosition, astro::kMuMoon);
  // J2: the mean circular orbit is, osculating, at the pericentre of e = (3/2) J2 (R/a)^2
  // (its speed exceeds the two-body circular speed by (3/4) J2 (R/a)^2).
  const double ratio = astro::kEarthRadiusKm / a;
  const double e_j2 = 1.5 * astro::kJ2 * ratio * ratio;
  osculating.e_c += e_j2 * std::cos(lambda);
  osculating.e_s += e_j2 * std::sin(lambda);
  return StateFromGeoElements(osculating, julian_date);
}

Vector3<double> InertialDeltaV(const astro::CartesianState<double>& state,
                               const Impulse& impulse) {
  const Vector3<double> radial = state.position_km / astro::Norm(state.position_km);
  const Vector3<double> h = state.position_km.cross(state.velocity_km_s);
  const Vector3<double> normal = h / astro::Norm(h);
  const Vector3<double> along = normal.cross(radial);
  return impulse.radial_km_s * radial + impulse.along_track_km_s * along +
         impulse.normal_km_s * normal;
}

std::vector<astro::CartesianState<double>> PropagateCowell(
    const astro::CartesianState<double>& initial, double jd0,
    const std::vector<double>& sample_days, const std::vector<TimedImpulse>& impulses,
    const GeoForceModel& model) {
  namespace odeint = boost::numeric::odeint;
  const auto rhs = [&](const Ode& x, Ode& dxdt, double t_s) {
    const Vector3<double> r(x[0], x[1], x[2]);
    const Vector3<double> a = astro::PointMassAcceleration(r) +
                              CowellPerturbation(r, jd0 + t_s / astro::kSecondsPerDay, model);
    dxdt[0] = x[3];
    dxdt[1] = x[4];
    dxdt[2] = x[5];
    dxdt[3] = a.x();
    dxdt[4] = a.y();
    dxdt[5] = a.z();
  };
  Ode x = {initial.position_km.x(),   initial.position_km.y(),   initial.position_km.z(),
           initial.velocity_km_s.x(), initial.velocity_km_s.y(), initial.velocity_km_s.z()};
  std::vector<astro::CartesianState<double>> out;
  out.reserve(sample_days.size());
  double t = 0.0;  // [s]
  size_t next_impulse = 0;
  const auto advance = [&](double t_to) {
    if (t_to > t) {
      auto stepper = odeint::make_controlled(1e-10, 1e-10,
                                             odeint::runge_kutta_fehlberg78<Ode>());
      odeint::integrate_adaptive(stepper, rhs, x, t, t_to, 60.0);
      t = t_to;
    }
  };
  for (double sample : sample_days) {
    OCPLAB_ASSERT(sample >= t / astro::kSecondsPerDay - 1e-12);
    while (next_impulse < impulses.size() &&
           impulses[next_impulse].time_days < sample) {
      advance(impulses[next_impulse].time_days * astro::kSecondsPerDay);
      astro::CartesianState<double> s;
      s.position_km = Vector3<double>(x[0], x[1], x[2]);
      s.velocity_km_s = Vector3<double>(x[3], x[4], x[5]);
      const Vector3<double> dv = InertialDeltaV(s, impulses[next_impulse].impulse);
      x[3] += dv.x();
      x[4] += dv.y();
      x[5] += dv.z();
      ++next_impulse;
    }
    advance(sample * astro::kSecondsPerDay);
    astro::CartesianState<double> s;
    s.position_km = Vector3<double>(x[0], x[1], x[2]);
    s.velocity_km_s = Vector3<double>(x[3], x[4], x[5]);
    out.push_back(s);
  }
  return out;
}

}  // namespace ocplab::problems::geo
