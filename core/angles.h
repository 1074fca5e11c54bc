// Angles: the problems state them in degrees, as their papers print them, and compute in
// radians.
#pragma once

#include <numbers>

namespace ocplab {

/// One degree in radians, pi / 180.
inline constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace ocplab
