#include "ocplab/problems/attitude/attitude_kinematics.h"

#include <algorithm>
#include <cmath>

namespace ocplab::problems::attitude {

std::array<double, 4> QuaternionFromDcm(const Mat3<double>& c) {
  // Shepperd (1978): take the largest of 4 q_i^2 to divide by.
  const double trace = c[0][0] + c[1][1] + c[2][2];
  const std::array<double, 4> four_sq = {1.0 + trace, 1.0 + 2.0 * c[0][0] - trace,
                                         1.0 + 2.0 * c[1][1] - trace, 1.0 + 2.0 * c[2][2] - trace};
  const int k = static_cast<int>(std::max_element(four_sq.begin(), four_sq.end()) -
                                 four_sq.begin());
  const double s = 2.0 * std::sqrt(four_sq[k]);  // 4 |q_k|
  std::array<double, 4> q{};
  // Off-diagonal relations of DcmFromQuaternion.
  const double d01 = c[0][1] - c[1][0], d12 = c[1][2] - c[2][1], d20 = c[2][0] - c[0][2];
  const double s01 = c[0][1] + c[1][0], s12 = c[1][2] + c[2][1], s20 = c[2][0] + c[0][2];
  switch (k) {
    case 0: q = {s / 4.0, d12 / s, d20 / s, d01 / s}; break;
    case 1: q = {d12 / s, s / 4.0, s01 / s, s20 / s}; break;
    case 2: q = {d20 / s, s01 / s, s / 4.0, s12 / s}; break;
    default: q = {d01 / s, s20 / s, s12 / s, s / 4.0}; break;
  }
  if (q[0] < 0.0) {
    for (double& v : q) v = -v;
  }
  return q;
}

Vec3<double> EulerFromDcm213(const Mat3<double>& c) {
  return {std::asin(std::clamp(-c[2][1], -1.0, 1.0)), std::atan2(c[2][0], c[2][2]),
          std::atan2(c[0][1], c[1][1])};
}

double RotationAngleBetween(const Mat3<double>& a, const Mat3<double>& b) {
  double trace = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) trace += a[i][k] * b[i][k];
  }
  return std::acos(std::clamp(0.5 * (trace - 1.0), -1.0, 1.0));
}

}  // namespace ocplab::problems::attitude
