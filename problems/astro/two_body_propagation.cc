#include "ocplab/problems/astro/two_body_propagation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <boost/numeric/odeint/integrate/integrate_times.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "ocplab/problems/astro/gravity.h"

namespace ocplab::problems::astro {
namespace {

using OdeState = std::vector<double>;  // size 6: (r, v)

void Require(bool ok, const char* field, double value, const char* range) {
  if (ok) return;
  std::ostringstream message;
  message << "PropagationOptions: " << field << " = " << value << " is invalid; valid range "
          << range;
  throw std::invalid_argument(message.str());
}

OdeState ToOde(const CartesianState<double>& state) {
  const Eigen::Vector3d& r = state.position_km;
  const Eigen::Vector3d& v = state.velocity_km_s;
  return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
}

CartesianState<double> FromOde(const OdeState& x) {
  return {.position_km = Eigen::Vector3d(x[0], x[1], x[2]),
          .velocity_km_s = Eigen::Vector3d(x[3], x[4], x[5])};
}

// Right-hand side d/dt (r, v) = (v, a(r, v)).
class Dynamics {
 public:
  explicit Dynamics(const PropagationOptions& options) : options_(options) {}

  void operator()(const OdeState& x, OdeState& dxdt, double /*t*/) const {
    const Eigen::Vector3d r(x[0], x[1], x[2]);
    const Eigen::Vector3d v(x[3], x[4], x[5]);
    Eigen::Vector3d a = PointMassAcceleration(r, options_.mu_km3_s2);
    if (options_.include_j2) {
      a += J2Acceleration(r, options_.mu_km3_s2, kJ2, options_.earth_radius_km);
    }
    if (options_.drag) {
      const DragModel& drag = *options_.drag;
      const double density = drag.density_kg_m3(r.norm() - options_.earth_radius_km);
      a += DragAcceleration(drag.vehicle, drag.mass_kg, density, v);
    }
    dxdt = {v.x(), v.y(), v.z(), a.x(), a.y(), a.z()};
  }

 private:
  const PropagationOptions& options_;
};

}  // namespace

void PropagationOptions::Validate() const {
  Require(mu_km3_s2 > 0.0, "mu_km3_s2", mu_km3_s2, "(0, inf)");
  Require(earth_radius_km > 0.0, "earth_radius_km", earth_radius_km, "(0, inf)");
  Require(absolute_tolerance > 0.0, "absolute_tolerance", absolute_tolerance, "(0, inf)");
  Require(relative_tolerance >= 0.0, "relative_tolerance", relative_tolerance, "[0, inf)");
  Require(initial_step_s > 0.0, "initial_step_s", initial_step_s, "(0, inf)");
  if (drag) {
    Require(drag->mass_kg > 0.0, "drag.mass_kg", drag->mass_kg, "(0, inf)");
    Require(drag->vehicle.drag_coefficient >= 0.0, "drag.vehicle.drag_coefficient",
            drag->vehicle.drag_coefficient, "[0, inf)");
    Require(drag->vehicle.area_m2 >= 0.0, "drag.vehicle.area_m2", drag->vehicle.area_m2,
            "[0, inf)");
    if (!drag->density_kg_m3) {
      throw std::invalid_argument("PropagationOptions: drag.density_kg_m3 is empty");
    }
  }
}

std::vector<CartesianState<double>> PropagateToTimes(const CartesianState<double>& initial,
                                                     const std::vector<double>& times_s,
                                                     const PropagationOptions& options) {
  options.Validate();
  std::vector<double> grid{0.0};
  for (double t : times_s) {
    if (!(t >= grid.back()) || !std::isfinite(t)) {
      std::ostringstream message;
      message << "PropagateToTimes: times_s contains " << t << " after " << grid.back()
              << "; times must be finite, >= 0 and non-decreasing";
      throw std::invalid_argument(message.str());
    }
    grid.push_back(t);
  }

  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                         odeint::runge_kutta_fehlberg78<OdeState>());
  OdeState x = ToOde(initial);
  std::vector<CartesianState<double>> states;
  states.reserve(times_s.size());
  bool at_start = true;  // the first observation is the initial state itself
  odeint::integrate_times(stepper, Dynamics(options), x, grid.begin(), grid.end(),
                          options.initial_step_s, [&](const OdeState& xi, double /*t*/) {
                            if (!at_start) states.push_back(FromOde(xi));
                            at_start = false;
                          });
  return states;
}

CartesianState<double> Propagate(const CartesianState<double>& initial, double duration_s,
                                 const PropagationOptions& options) {
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) {
    std::ostringstream message;
    message << "Propagate: duration_s = " << duration_s << " is invalid; valid range [0, inf)";
    throw std::invalid_argument(message.str());
  }
  return PropagateToTimes(initial, {duration_s}, options).front();
}

}  // namespace ocplab::problems::astro
