// Angles: the problems state them in degrees, as their papers print them, and compute in
// radians.
#pragma once

#include <cmath>
#include <numbers>

namespace ocplab {

/// One degree in radians, pi / 180.
inline constexpr double kDegree = std::numbers::pi / 180.0;

/// `angle` [rad] brought into [0, 2 pi) by whole turns.
inline double WrapTwoPi(double angle) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  return angle - kTurn * std::floor(angle / kTurn);
}

}  // namespace ocplab
