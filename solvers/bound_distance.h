// The signed distance of a value from its bounds, by which the Ceres solvers write a bound
// or a constraint as a residual: d = v - P(v), for P the projection onto [lower, upper].
#pragma once

#include <algorithm>

namespace ocplab::solvers {

/// v - P(v), and whether the bound is active: `value` on or outside a bound (always, for an
/// equality), so that Gauss-Newton linearises it there.
inline double BoundDistance(double value, double lower, double upper, bool& active) {
  active = !(value > lower && value < upper);
  return value - std::clamp(value, lower, upper);
}

}  // namespace ocplab::solvers
