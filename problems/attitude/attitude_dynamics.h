// Rigid-body attitude dynamics relative to a circular orbit frame (Oh 1999, eq. 10;
// Hughes 1986, ch. 6 and 9), with the gravity-gradient torque:
//   I omegadot = -omega^x I omega + 3 n^2 c3^x I c3 + u,                      (10-2)
//   omega = omega_rel - n c2      (the orbit frame turns at -n o2),
//   omega_rel' = omegadot + n c2 x omega    (c2' = c2 x omega_rel in body components),
// with I = diag(I1, I2, I3) the principal inertia [kg m^2], n the orbit rate [rad/s], u the
// control torque [N m] and c_i the columns of C_bo (attitude_kinematics.h).
// Conserved without control: for n = 0 the kinetic energy 1/2 omega^T I omega and |I omega|;
// for n > 0 the Jacobi integral (Hughes 1986, sec. 9.2)
//   H = 1/2 omega_rel^T I omega_rel + 3/2 n^2 c3^T I c3 - 1/2 n^2 c2^T I c2.
#pragma once

#include <array>

#include "ocplab/problems/attitude/attitude_kinematics.h"

namespace ocplab::problems::attitude {

/// The body: principal inertia [kg m^2] and the circular orbit rate [rad/s].
struct RigidBody {
  Vec3<double> inertia = {100.0, 80.0, 50.0};  ///< Oh (1999), Table 1.
  double orbit_rate = 0.0;
};

/// I v for the diagonal inertia.
template <typename T>
Vec3<T> InertiaTimes(const RigidBody& body, const Vec3<T>& v) {
  return {body.inertia[0] * v[0], body.inertia[1] * v[1], body.inertia[2] * v[2]};
}

/// Gravity-gradient torque 3 n^2 c3 x I c3 [N m].
template <typename T>
Vec3<T> GravityGradientTorque(const RigidBody& body, const Vec3<T>& c3) {
  const double k = 3.0 * body.orbit_rate * body.orbit_rate;
  const Vec3<T> t = Cross(c3, InertiaTimes(body, c3));
  return {k * t[0], k * t[1], k * t[2]};
}

/// Absolute angular velocity omega = omega_rel - n c2 [rad/s].
template <typename T>
Vec3<T> AbsoluteRate(const RigidBody& body, const Vec3<T>& omega_rel, const Vec3<T>& c2) {
  const double n = body.orbit_rate;
  return {omega_rel[0] - n * c2[0], omega_rel[1] - n * c2[1], omega_rel[2] - n * c2[2]};
}

/// d(omega_rel)/dt [rad/s^2] under the control torque u [N m] (eq. 10-2), given the
/// attitude C_bo.
template <typename T>
Vec3<T> RelativeRateDerivative(const RigidBody& body, const Mat3<T>& c, const Vec3<T>& omega_rel,
                               const Vec3<T>& u) {
  const Vec3<T> c2 = Column(c, 1), c3 = Column(c, 2);
  const Vec3<T> omega = AbsoluteRate(body, omega_rel, c2);
  const Vec3<T> gyro = Cross(omega, InertiaTimes(body, omega));
  const Vec3<T> gravity = GravityGradientTorque(body, c3);
  const Vec3<T> transport = Cross(c2, omega);
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) {
    r[i] = (u[i] - gyro[i] + gravity[i]) / body.inertia[i] + body.orbit_rate * transport[i];
  }
  return r;
}

/// Euler form, x = (theta [rad], omega_rel [rad/s]) with the 2-1-3 angles: xdot.
template <typename T>
std::array<T, 6> EulerStateDerivative(const RigidBody& body, const std::array<T, 6>& x,
                                      const Vec3<T>& u) {
  const Vec3<T> theta = {x[0], x[1], x[2]};
  const Vec3<T> w = {x[3], x[4], x[5]};
  const Vec3<T> rates = EulerRates213(theta, w);
  const Vec3<T> wdot = RelativeRateDerivative(body, DcmFromEuler213(theta), w, u);
  return {rates[0], rates[1], rates[2], wdot[0], wdot[1], wdot[2]};
}

/// Quaternion form, x = (q0..q3, omega_rel [rad/s]): xdot.
template <typename T>
std::array<T, 7> QuaternionStateDerivative(const RigidBody& body, const std::array<T, 7>& x,
                                           const Vec3<T>& u) {
  const std::array<T, 4> q = {x[0], x[1], x[2], x[3]};
  const Vec3<T> w = {x[4], x[5], x[6]};
  const std::array<T, 4> qdot = QuaternionRates(q, w);
  const Vec3<T> wdot = RelativeRateDerivative(body, DcmFromQuaternion(q), w, u);
  return {qdot[0], qdot[1], qdot[2], qdot[3], wdot[0], wdot[1], wdot[2]};
}

/// Jacobi integral H [J] (reduces to the kinetic energy for n = 0).
inline double JacobiIntegral(const RigidBody& body, const Mat3<double>& c,
                             const Vec3<double>& omega_rel) {
  const double n2 = body.orbit_rate * body.orbit_rate;
  const Vec3<double> c2 = Column(c, 1), c3 = Column(c, 2);
  return 0.5 * Dot(omega_rel, InertiaTimes(body, omega_rel)) +
         1.5 * n2 * Dot(c3, InertiaTimes(body, c3)) - 0.5 * n2 * Dot(c2, InertiaTimes(body, c2));
}

}  // namespace ocplab::problems::attitude
