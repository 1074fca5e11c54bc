// Attitude of the body frame b relative to the orbit frame o (Oh 1999, eq. 10-1), as
// 2-1-3 Euler angles and as a unit quaternion.
//
// Orbit frame (Hughes 1986, ch. 6): o1 along the velocity, o3 towards the Earth's centre
// (nadir), o2 = o3 x o1 opposite the orbit normal, so that the frame turns at -n o2.
// C = C_bo maps orbit-frame components to body components; its i-th column c_i is the
// orbit axis o_i in body components (c3 enters the gravity-gradient torque, eq. 10-2).
//
// Euler sequence 2-1-3: theta = (theta1 roll, theta2 pitch, theta3 yaw),
//   C_bo = R3(theta3) R1(theta1) R2(theta2)      (Ri the elementary frame rotations),
// chosen so that the kinematic singularity is at roll = +-90 deg, away from the paper's
// delta-V attitude (pitch 80 deg), where a 1-2-3 sequence would be within 10 deg of it.
//   omega_rel = B(theta) thetadot,
//   B = [ c3  s3 c1  0 ;  -s3  c3 c1  0 ;  0  -s1  1 ],   det B = cos(theta1),
//   thetadot = B^-1 omega_rel:  theta1' = c3 w1 - s3 w2,
//     theta2' = (s3 w1 + c3 w2) / c1,  theta3' = w3 + s1 theta2'.
//
// Quaternion q = (q0, qv) of C_bo (Hughes 1986, ch. 2):
//   C = (q0^2 - qv.qv) 1 + 2 qv qv^T - 2 q0 qv^x,
//   q0' = -1/2 qv.omega_rel,   qv' = 1/2 (q0 omega_rel + qv x omega_rel),
// free of the Euler singularity.  All functions are templates on the scalar type.
#pragma once

#include <array>
#include <cmath>

namespace ocplab::problems::attitude {

template <typename T>
using Vec3 = std::array<T, 3>;
/// Row-major 3x3 matrix, m[row][col].
template <typename T>
using Mat3 = std::array<std::array<T, 3>, 3>;

template <typename T>
Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

template <typename T>
T Dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <typename T>
Vec3<T> Multiply(const Mat3<T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

/// Column i of m.
template <typename T>
Vec3<T> Column(const Mat3<T>& m, int i) {
  return {m[0][i], m[1][i], m[2][i]};
}

/// C_bo of the 2-1-3 Euler angles theta [rad].
template <typename T>
Mat3<T> DcmFromEuler213(const Vec3<T>& theta) {
  using std::cos;
  using std::sin;
  const T c1 = cos(theta[0]), s1 = sin(theta[0]);
  const T c2 = cos(theta[1]), s2 = sin(theta[1]);
  const T c3 = cos(theta[2]), s3 = sin(theta[2]);
  // R1(theta1) R2(theta2):
  const Mat3<T> a = {{{c2, T{}, -s2}, {s1 * s2, c1, s1 * c2}, {c1 * s2, -s1, c1 * c2}}};
  // R3(theta3) applied on the left.
  Mat3<T> c;
  for (int j = 0; j < 3; ++j) {
    c[0][j] = c3 * a[0][j] + s3 * a[1][j];
    c[1][j] = -s3 * a[0][j] + c3 * a[1][j];
    c[2][j] = a[2][j];
  }
  return c;
}

/// (cos theta1, sin theta1, cos theta3, sin theta3): what B(theta) of the 2-1-3 sequence and
/// its inverse depend on.
template <typename T>
std::array<T, 4> RollYawCosSin(const Vec3<T>& theta) {
  using std::cos;
  using std::sin;
  return {cos(theta[0]), sin(theta[0]), cos(theta[2]), sin(theta[2])};
}

/// B(theta) of omega_rel = B thetadot for the 2-1-3 sequence.
template <typename T>
Mat3<T> EulerRateMatrix213(const Vec3<T>& theta) {
  const auto [c1, s1, c3, s3] = RollYawCosSin(theta);
  return {{{c3, s3 * c1, T{}}, {-s3, c3 * c1, T{}}, {T{}, -s1, T{} + 1.0}}};
}

/// thetadot = B^-1(theta) omega_rel [rad/s]; singular at cos(theta1) = 0.
template <typename T>
Vec3<T> EulerRates213(const Vec3<T>& theta, const Vec3<T>& omega_rel) {
  const auto [c1, s1, c3, s3] = RollYawCosSin(theta);
  const T pitch_rate = (s3 * omega_rel[0] + c3 * omega_rel[1]) / c1;
  return {c3 * omega_rel[0] - s3 * omega_rel[1], pitch_rate, omega_rel[2] + s1 * pitch_rate};
}

/// B^-T(theta) v, the map of the Euler-angle gradient to body torque in the control law.
template <typename T>
Vec3<T> InverseTransposeRateMatrix213(const Vec3<T>& theta, const Vec3<T>& v) {
  const auto [c1, s1, c3, s3] = RollYawCosSin(theta);
  // B^-1 = [ c3  -s3  0 ;  s3/c1  c3/c1  0 ;  s1 s3/c1  s1 c3/c1  1 ]; transpose times v.
  const T w = (v[1] + s1 * v[2]) / c1;
  return {c3 * v[0] + s3 * w, -s3 * v[0] + c3 * w, v[2]};
}

/// C_bo of the unit quaternion q = (q0, q1, q2, q3).
template <typename T>
Mat3<T> DcmFromQuaternion(const std::array<T, 4>& q) {
  const T q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  const T d = q0 * q0 - q1 * q1 - q2 * q2 - q3 * q3;
  return {{{d + 2.0 * q1 * q1, 2.0 * (q1 * q2 + q0 * q3), 2.0 * (q1 * q3 - q0 * q2)},
           {2.0 * (q1 * q2 - q0 * q3), d + 2.0 * q2 * q2, 2.0 * (q2 * q3 + q0 * q1)},
           {2.0 * (q1 * q3 + q0 * q2), 2.0 * (q2 * q3 - q0 * q1), d + 2.0 * q3 * q3}}};
}

/// qdot of the quaternion of C_bo under the relative angular velocity omega_rel [rad/s].
template <typename T>
std::array<T, 4> QuaternionRates(const std::array<T, 4>& q, const Vec3<T>& omega_rel) {
  const Vec3<T> qv = {q[1], q[2], q[3]};
  const Vec3<T> cross = Cross(qv, omega_rel);
  return {-0.5 * Dot(qv, omega_rel), 0.5 * (q[0] * omega_rel[0] + cross[0]),
          0.5 * (q[0] * omega_rel[1] + cross[1]), 0.5 * (q[0] * omega_rel[2] + cross[2])};
}

/// The quaternion (q0 >= 0) of a rotation matrix, by Shepperd's method (double only).
std::array<double, 4> QuaternionFromDcm(const Mat3<double>& c);

/// The 2-1-3 Euler angles [rad] of C_bo (double only): theta1 = asin(-C32),
/// theta2 = atan2(C31, C33), theta3 = atan2(C12, C22) (1-based indices).
Vec3<double> EulerFromDcm213(const Mat3<double>& c);

/// Principal rotation angle [rad] between two attitudes: acos((trace(A B^T) - 1) / 2).
double RotationAngleBetween(const Mat3<double>& a, const Mat3<double>& b);

}  // namespace ocplab::problems::attitude
