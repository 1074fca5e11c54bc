// The climb/coast initial guess of the LEO model, the message for a thrust that cannot beat
// the drag, and compile-time checks of the LEO models' members (CheckModel,
// core/model_checks.h).
#include "ocplab/problems/leo/leo_altitude.h"

#include <cmath>
#include <string>
#include <vector>

#include "ocplab/core/model_checks.h"
#include "ocplab/problems/leo/leo_altitude_averaged.h"

namespace ocplab::problems::leo {
namespace {

using Sample = std::array<double, 4>;  // t, a, m, theta

}  // namespace

void LeoAltitude::ThrowThrustNotAboveDrag(const ParameterValues& values) const {
  const std::string drag_mn = FormatNumber(1e3 * drag_ref_ * force_n_) + " mN";
  const std::vector<std::string> drag_inputs = {"altitude_km", "solar", "f107", "ap",
                                                "cd",          "area_m2", "mass_kg"};
  std::vector<std::string> set;
  for (const auto& name : drag_inputs) {
    if (values.IsSet(name)) set.push_back(name);
  }
  if (values.IsSet("thrust_max_mN") || set.empty()) {
    throw InvalidInput("parameter thrust_max_mN", FormatNumber(1e3 * thrust_max_n_),
                       "more than the drag at the reference orbit, " + drag_mn + ", of " +
                           values.Describe(set.empty() ? drag_inputs : set));
  }
  std::string field = "parameters ", value;
  for (size_t i = 0; i < set.size(); ++i) {
    if (i > 0) {
      field += ",";
      value += ",";
    }
    field += set[i];
    value += values.Text(set[i]);
  }
  throw InvalidInput(field, value,
                     "settings whose drag at the reference orbit (here " + drag_mn +
                         ") is below " + values.Describe({"thrust_max_mN"}));
}

LeoAltitude::ClimbCoastProfile LeoAltitude::ClimbCoast(int steps) const {
  // y = [t, a, m, theta] under constant thrust T along the velocity.
  const auto rate = [this](const Sample& y, double thrust) {
    const double a = y[1], speed = std::sqrt(1.0 / a);
    return Sample{1.0, 2.0 * a * a * speed * (thrust - Drag(a, speed)) / y[2],
                  -thrust / exhaust_speed_, std::pow(a, -1.5)};
  };
  const auto integrate = [&](Sample y, double duration, double thrust,
                             std::vector<Sample>* samples) {
    const double h = duration / steps;
    const auto axpy = [](const Sample& y, double c, const Sample& k) {
      return Sample{y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2], y[3] + c * k[3]};
    };
    for (int s = 0; s < steps; ++s) {
      if (samples) samples->push_back(y);
      const Sample k1 = rate(y, thrust), k2 = rate(axpy(y, 0.5 * h, k1), thrust);
      const Sample k3 = rate(axpy(y, 0.5 * h, k2), thrust), k4 = rate(axpy(y, h, k3), thrust);
      for (int i = 0; i < 4; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    if (samples) samples->push_back(y);
    return y;
  };
  const Sample start{0.0, r_ref_, 1.0, 0.0};
  const auto final_radius = [&](double switch_time, std::vector<Sample>* samples) {
    const Sample climbed = integrate(start, switch_time, thrust_max_, samples);
    return integrate(climbed, tau_ - switch_time, 0.0, samples)[1];
  };
  // a(tau) grows with t_s: below r_ref for t_s = 0 (coast only), above it for t_s = tau
  // since T_max > D (checked by the constructor).
  double lo = 0.0, hi = tau_;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (final_radius(mid, nullptr) < r_ref_ ? lo : hi) = mid;
  }
  ClimbCoastProfile profile;
  profile.switch_time = 0.5 * (lo + hi);
  profile.thrust = thrust_max_;
  final_radius(profile.switch_time, &profile.samples);
  return profile;
}

void LeoAltitude::ClimbCoastProfile::At(double t, std::span<double> x,
                                        std::span<double> u) const {
  auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                [](double time, const Sample& s) { return time < s[0]; });
  if (after == samples.begin()) ++after;
  if (after == samples.end()) --after;
  const Sample& p = *(after - 1);
  const Sample& q = *after;
  const double w = q[0] > p[0] ? std::clamp((t - p[0]) / (q[0] - p[0]), 0.0, 1.0) : 0.0;
  const double a = p[1] + w * (q[1] - p[1]);
  x[0] = a;
  x[1] = std::sqrt(1.0 / a);
  x[2] = 0.0;
  x[3] = p[2] + w * (q[2] - p[2]);
  x[4] = p[3] + w * (q[3] - p[3]);
  u[0] = t < switch_time ? thrust : 0.0;
  u[1] = 0.0;
}

static_assert(CheckModel<LeoAltitude>());
static_assert(HasTerminalCost<LeoAltitude> && HasBoundaryConstraints<LeoAltitude> &&
              HasDerived<LeoAltitude>);
static_assert(CheckModel<LeoAltitudeAveraged>());
static_assert(HasTerminalCost<LeoAltitudeAveraged> &&
              HasBoundaryConstraints<LeoAltitudeAveraged> && HasDerived<LeoAltitudeAveraged>);

}  // namespace ocplab::problems::leo
