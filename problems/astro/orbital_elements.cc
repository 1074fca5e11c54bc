#include "ocplab/problems/astro/orbital_elements.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "ocplab/core/angles.h"

namespace ocplab::problems::astro {
namespace {

// Angle in [0, 2 pi) from direction p to direction w, positive about unit vector h_hat.
double AngleAbout(const Eigen::Vector3d& p, const Eigen::Vector3d& w,
                  const Eigen::Vector3d& h_hat) {
  return WrapTwoPi(std::atan2(h_hat.dot(p.cross(w)), p.dot(w)));
}

[[noreturn]] void ThrowInvalid(const char* field, double value, const char* range) {
  std::ostringstream message;
  message << "StateFromElements: " << field << " = " << value << " is invalid; valid range "
          << range;
  throw std::invalid_argument(message.str());
}

}  // namespace

ClassicalElements ElementsFromState(const CartesianState<double>& state, double mu_km3_s2) {
  const Eigen::Vector3d& r = state.position_km;
  const Eigen::Vector3d& v = state.velocity_km_s;
  const double r_norm = r.norm();
  if (!(r_norm > 0.0)) throw std::domain_error("ElementsFromState: position is zero");
  const Eigen::Vector3d h = r.cross(v);
  const double h_norm = h.norm();
  if (!(h_norm > 1e-12 * r_norm * v.norm())) {
    throw std::domain_error("ElementsFromState: rectilinear orbit (r x v = 0)");
  }
  const Eigen::Vector3d h_hat = h / h_norm;
  const Eigen::Vector3d node(-h.y(), h.x(), 0.0);  // z x h
  const Eigen::Vector3d e_vec = ((v.squaredNorm() - mu_km3_s2 / r_norm) * r - r.dot(v) * v) /
                                mu_km3_s2;
  const double e = e_vec.norm();
  if (std::abs(1.0 - e) < kElementSingularityTolerance) {
    std::ostringstream message;
    message << "ElementsFromState: parabolic orbit (e = " << e
            << ") has no finite semi-major axis";
    throw std::domain_error(message.str());
  }

  ClassicalElements elements;
  elements.semi_major_axis_km = SemiMajorAxis(state, mu_km3_s2);
  elements.eccentricity = e;
  elements.inclination_rad = std::atan2(std::hypot(h.x(), h.y()), h.z());
  const bool circular = e < kElementSingularityTolerance;
  const bool equatorial = node.norm() < kElementSingularityTolerance * h_norm;
  const Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX();
  if (!equatorial) {
    elements.raan_rad = WrapTwoPi(std::atan2(node.y(), node.x()));
    if (!circular) {
      elements.argument_of_periapsis_rad = AngleAbout(node, e_vec, h_hat);
      elements.true_anomaly_rad = AngleAbout(e_vec, r, h_hat);
    } else {
      elements.true_anomaly_rad = AngleAbout(node, r, h_hat);  // argument of latitude
    }
  } else if (!circular) {
    elements.argument_of_periapsis_rad = AngleAbout(x_axis, e_vec, h_hat);  // longitude
    elements.true_anomaly_rad = AngleAbout(e_vec, r, h_hat);
  } else {
    elements.true_anomaly_rad = AngleAbout(x_axis, r, h_hat);  // true longitude
  }
  return elements;
}

CartesianState<double> StateFromElements(const ClassicalElements& elements, double mu_km3_s2) {
  const double a = elements.semi_major_axis_km;
  const double e = elements.eccentricity;
  if (!(e >= 0.0) || !std::isfinite(e)) ThrowInvalid("eccentricity", e, "[0, 1) or (1, inf)");
  if (std::abs(1.0 - e) < kElementSingularityTolerance) {
    ThrowInvalid("eccentricity", e, "[0, 1) or (1, inf); parabolic orbits are not supported");
  }
  const double p = a * (1.0 - e * e);
  if (!(p > 0.0) || !std::isfinite(p)) {
    ThrowInvalid("semi_major_axis_km", a, "(0, inf) for e < 1 and (-inf, 0) for e > 1");
  }
  const double i = elements.inclination_rad;
  if (!(i >= 0.0 && i <= std::numbers::pi)) ThrowInvalid("inclination_rad", i, "[0, pi]");
  const double nu = elements.true_anomaly_rad;
  const double cos_nu = std::cos(nu);
  const double sin_nu = std::sin(nu);
  if (!(1.0 + e * cos_nu > 0.0)) {
    ThrowInvalid("true_anomaly_rad", nu, "|nu| < acos(-1/e) for a hyperbolic orbit");
  }

  const double radius = p / (1.0 + e * cos_nu);
  const double speed_scale = std::sqrt(mu_km3_s2 / p);
  const Eigen::Vector3d r_pqw(radius * cos_nu, radius * sin_nu, 0.0);
  const Eigen::Vector3d v_pqw(-speed_scale * sin_nu, speed_scale * (e + cos_nu), 0.0);
  // R3(-RAAN) R1(-i) R3(-argp): active rotations about z, x, z.
  const Eigen::Matrix3d pqw_to_inertial =
      (Eigen::AngleAxisd(elements.raan_rad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(i, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(elements.argument_of_periapsis_rad, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  return {.position_km = pqw_to_inertial * r_pqw, .velocity_km_s = pqw_to_inertial * v_pqw};
}

}  // namespace ocplab::problems::astro
