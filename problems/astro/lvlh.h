// The chief's local-vertical local-horizontal (LVLH, Hill) frame and the deputy's state
// relative to it, Mok, Choi, Cho, Bang (2010), KSAS, Fig. 1 and eqs. (5), (7):
//
//   x = r_c/|r_c| (radial),  z = h_c/|h_c| (orbit normal, h_c = r_c x v_c),  y = z x x
//   C = [x y z]^T (inertial -> LVLH),  r_c = |r_c|,  rdot_c = r_c.v_c / r_c,
//   thetadot_c = |h_c| / r_c^2,  frame rate w = thetadot_c z
//   rho = C (r_d - r_c),                 rhodot = C (v_d - v_c) - w x rho
//   r_d = r_c + C^T rho,                 v_d = v_c + C^T (rhodot + w x rho)
//   C v_d = [xdot - thetadot_c y + rdot_c, ydot + thetadot_c (x + r_c), zdot]      (5)
//   |r_d| = sqrt((r_c + x)^2 + y^2 + z^2)                                          (7)
//
// (5) follows from C v_c = [rdot_c, r_c thetadot_c, 0]. The frame rate: dx/dt =
// thetadot_c y holds for any chief motion, but z also turns, at w_x = r_c (a_c.z)/|h_c|, when
// the chief's acceleration a_c leaves the orbit plane. w_x is zero for two-body motion and
// for drag in a non-rotating atmosphere, and it is neglected here as in eq. (5); with J2 on
// the chief the relative velocity is then the one seen in a frame without that roll.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Orientation and kinematics of the chief's LVLH frame; T is double or a (nested)
/// ceres::Jet, as for every function below.
template <typename T>
struct LvlhFrame {
  Matrix3<T> inertial_to_lvlh;  ///< C, rows are the x, y, z axes [-]
  T radius_km;                  ///< r_c [km]
  T radial_rate_km_s;           ///< rdot_c [km/s]
  T angular_rate_rad_s;         ///< thetadot_c [rad/s]
};

/// LVLH frame of a chief inertial state (r [km], v [km/s]); requires r x v != 0.
template <typename T>
LvlhFrame<T> MakeLvlhFrame(const CartesianState<T>& chief) {
  const Vector3<T>& r = chief.position_km;
  const Vector3<T> h = r.cross(chief.velocity_km_s);
  const T r_norm = Norm(r);
  const Vector3<T> x_axis = r / r_norm;
  const Vector3<T> z_axis = h / Norm(h);
  Matrix3<T> c;
  c.row(0) = x_axis.transpose();
  c.row(1) = z_axis.cross(x_axis).transpose();
  c.row(2) = z_axis.transpose();
  return {.inertial_to_lvlh = c,
          .radius_km = r_norm,
          .radial_rate_km_s = Dot(r, chief.velocity_km_s) / r_norm,
          .angular_rate_rad_s = Norm(h) / (r_norm * r_norm)};
}

/// w x rho for w = thetadot_c z, in LVLH components [km/s].
template <typename T>
Vector3<T> LvlhFrameRateCross(const LvlhFrame<T>& frame, const Vector3<T>& rho_km) {
  return Vector3<T>(-frame.angular_rate_rad_s * rho_km.y(),
                    frame.angular_rate_rad_s * rho_km.x(), T{});
}

/// Deputy position [km] and velocity [km/s] relative to the chief, resolved in and
/// differentiated in the rotating LVLH frame, from two inertial states.
template <typename T>
CartesianState<T> RelativeStateInLvlh(const CartesianState<T>& chief,
                                      const CartesianState<T>& deputy) {
  const LvlhFrame<T> frame = MakeLvlhFrame(chief);
  const Vector3<T> rho =
      Apply(frame.inertial_to_lvlh, Vector3<T>(deputy.position_km - chief.position_km));
  const Vector3<T> rho_dot =
      Apply(frame.inertial_to_lvlh, Vector3<T>(deputy.velocity_km_s - chief.velocity_km_s)) -
      LvlhFrameRateCross(frame, rho);
  return {.position_km = rho, .velocity_km_s = rho_dot};
}

/// Deputy inertial state (r [km], v [km/s]) from the chief's inertial state and the
/// deputy's LVLH relative state; inverse of RelativeStateInLvlh.
template <typename T>
CartesianState<T> DeputyStateFromLvlh(const CartesianState<T>& chief,
                                      const CartesianState<T>& relative) {
  const LvlhFrame<T> frame = MakeLvlhFrame(chief);
  const Matrix3<T> lvlh_to_inertial = frame.inertial_to_lvlh.transpose();
  const Vector3<T> rotating_velocity =
      relative.velocity_km_s + LvlhFrameRateCross(frame, relative.position_km);
  return {.position_km = chief.position_km + Apply(lvlh_to_inertial, relative.position_km),
          .velocity_km_s = chief.velocity_km_s + Apply(lvlh_to_inertial, rotating_velocity)};
}

/// Deputy inertial velocity in LVLH components, eq. (5) [km/s].
template <typename T>
Vector3<T> DeputyVelocityInLvlh(const LvlhFrame<T>& frame, const CartesianState<T>& relative) {
  const Vector3<T>& rho = relative.position_km;
  const Vector3<T>& rho_dot = relative.velocity_km_s;
  return Vector3<T>(rho_dot.x() - frame.angular_rate_rad_s * rho.y() + frame.radial_rate_km_s,
                    rho_dot.y() + frame.angular_rate_rad_s * (rho.x() + frame.radius_km),
                    rho_dot.z());
}

/// Deputy distance from the Earth's centre, eq. (7) [km].
template <typename T>
T DeputyRadius(const LvlhFrame<T>& frame, const CartesianState<T>& relative) {
  using std::sqrt;
  const Vector3<T>& rho = relative.position_km;
  const T x = frame.radius_km + rho.x();
  return sqrt(x * x + rho.y() * rho.y() + rho.z() * rho.z());
}

}  // namespace ocplab::problems::astro
