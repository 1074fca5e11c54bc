#include "ocplab/problems/attitude/attitude_dynamics.h"

#include <Eigen/Dense>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <catch2/catch.hpp>
#include <cmath>

namespace ocplab::problems::attitude {
namespace {

namespace odeint = boost::numeric::odeint;
using Euler = std::array<double, 6>;
using Quat = std::array<double, 7>;

constexpr Vec3<double> kNoTorque = {0.0, 0.0, 0.0};

Euler IntegrateEuler(const RigidBody& body, Euler x, double t_end) {
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<Euler>()),
      [&](const Euler& s, Euler& d, double) { d = EulerStateDerivative(body, s, kNoTorque); }, x,
      0.0, t_end, 0.1);
  return x;
}

Quat IntegrateQuaternion(const RigidBody& body, Quat x, double t_end) {
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<Quat>()),
      [&](const Quat& s, Quat& d, double) { d = QuaternionStateDerivative(body, s, kNoTorque); },
      x, 0.0, t_end, 0.1);
  return x;
}

Quat FromEuler(const Euler& e) {
  const auto q = QuaternionFromDcm(DcmFromEuler213<double>({e[0], e[1], e[2]}));
  return {q[0], q[1], q[2], q[3], e[3], e[4], e[5]};
}

double MaxDcmDifference(const Mat3<double>& a, const Mat3<double>& b) {
  double m = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m = std::max(m, std::abs(a[i][j] - b[i][j]));
  }
  return m;
}

const Euler kStart = {0.2, 0.9, -0.3, 0.01, -0.02, 0.015};

TEST_CASE("torque-free body without orbit conserves energy and angular momentum") {
  const RigidBody body{{100.0, 80.0, 50.0}, 0.0};
  const Quat x0 = FromEuler(kStart);
  const Quat x1 = IntegrateQuaternion(body, x0, 600.0);
  const Vec3<double> w0 = {x0[4], x0[5], x0[6]}, w1 = {x1[4], x1[5], x1[6]};
  const double energy0 = 0.5 * Dot(w0, InertiaTimes(body, w0));
  const double energy1 = 0.5 * Dot(w1, InertiaTimes(body, w1));
  CHECK(energy1 == Approx(energy0).epsilon(1e-9));
  // Inertial angular momentum C^T I omega is constant (n = 0: orbit frame inertial).
  const auto inertial = [&](const Quat& x) {
    const Mat3<double> c = DcmFromQuaternion(std::array<double, 4>{x[0], x[1], x[2], x[3]});
    const Vec3<double> h = InertiaTimes(body, Vec3<double>{x[4], x[5], x[6]});
    Vec3<double> hi{};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) hi[i] += c[k][i] * h[k];
    }
    return hi;
  };
  const Vec3<double> h0 = inertial(x0), h1 = inertial(x1);
  for (int i = 0; i < 3; ++i) CHECK(h1[i] == Approx(h0[i]).margin(1e-9));
  CHECK(w1[0] != Approx(w0[0]).margin(1e-4));  // the rates did change (not a trivial run)
}

TEST_CASE("uncontrolled body in a circular orbit conserves the Jacobi integral") {
  const RigidBody body{{100.0, 80.0, 50.0}, 1.1e-3};
  const Quat x0 = FromEuler(kStart);
  const Quat x1 = IntegrateQuaternion(body, x0, 3000.0);
  const auto jacobi = [&](const Quat& x) {
    return JacobiIntegral(body, DcmFromQuaternion(std::array<double, 4>{x[0], x[1], x[2], x[3]}),
                          {x[4], x[5], x[6]});
  };
  CHECK(jacobi(x1) == Approx(jacobi(x0)).epsilon(1e-8));
}

TEST_CASE("orbit-frame alignment at rest is an equilibrium of eq. 10") {
  const RigidBody body{{100.0, 80.0, 50.0}, 1.1e-3};
  const Euler d = EulerStateDerivative(body, Euler{}, kNoTorque);
  for (double v : d) CHECK(v == Approx(0.0).margin(1e-15));
  // A pitched body feels the gravity-gradient pitch torque 3 n^2 (I1 - I3) s c (Hughes 1986,
  // eq. 9.1): theta2'' = -3 n^2 (I1 - I3) / I2 sin(theta2) cos(theta2).
  const double pitch = 0.3;
  const Euler dp = EulerStateDerivative(body, Euler{0.0, pitch, 0.0, 0.0, 0.0, 0.0}, kNoTorque);
  const double n2 = 1.1e-3 * 1.1e-3;
  CHECK(dp[4] == Approx(-3.0 * n2 * (100.0 - 50.0) / 80.0 * std::sin(pitch) * std::cos(pitch)));
}

TEST_CASE("Euler-angle and quaternion forms give the same attitude") {
  const RigidBody body{{100.0, 80.0, 50.0}, 1.1e-3};
  const Euler e = IntegrateEuler(body, kStart, 400.0);
  const Quat q = IntegrateQuaternion(body, FromEuler(kStart), 400.0);
  const Mat3<double> ce = DcmFromEuler213<double>({e[0], e[1], e[2]});
  const Mat3<double> cq = DcmFromQuaternion(std::array<double, 4>{q[0], q[1], q[2], q[3]});
  CHECK(MaxDcmDifference(ce, cq) < 1e-8);
  for (int i = 0; i < 3; ++i) CHECK(e[3 + i] == Approx(q[4 + i]).margin(1e-10));
}

TEST_CASE("Euler angles, B^-1 and B^-T are consistent") {
  const Vec3<double> theta = {0.3, 1.2, -0.7};
  const Vec3<double> back = EulerFromDcm213(DcmFromEuler213(theta));
  for (int i = 0; i < 3; ++i) CHECK(back[i] == Approx(theta[i]).margin(1e-14));
  const auto q = QuaternionFromDcm(DcmFromEuler213(theta));
  CHECK(MaxDcmDifference(DcmFromQuaternion(q), DcmFromEuler213(theta)) < 1e-14);
  const Mat3<double> b = EulerRateMatrix213(theta);
  Eigen::Matrix3d bm;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) bm(i, j) = b[i][j];
  }
  const Vec3<double> v = {0.4, -0.2, 0.9};
  const Eigen::Vector3d ev(v[0], v[1], v[2]);
  const Eigen::Vector3d rates = bm.inverse() * ev, inv_t = bm.inverse().transpose() * ev;
  const Vec3<double> r = EulerRates213(theta, v), it = InverseTransposeRateMatrix213(theta, v);
  for (int i = 0; i < 3; ++i) {
    CHECK(r[i] == Approx(rates(i)).margin(1e-14));
    CHECK(it[i] == Approx(inv_t(i)).margin(1e-14));
  }
  // C' = -omega_rel^x C: finite difference along thetadot = B^-1 omega_rel.
  const double h = 1e-6;
  Vec3<double> tp, tm;
  for (int i = 0; i < 3; ++i) {
    tp[i] = theta[i] + h * r[i];
    tm[i] = theta[i] - h * r[i];
  }
  const Mat3<double> cp = DcmFromEuler213(tp), cm = DcmFromEuler213(tm), c = DcmFromEuler213(theta);
  for (int j = 0; j < 3; ++j) {
    const Vec3<double> col = Column(c, j);
    const Vec3<double> expected = Cross(col, v);  // -omega x c
    for (int i = 0; i < 3; ++i) {
      CHECK((cp[i][j] - cm[i][j]) / (2.0 * h) == Approx(expected[i]).margin(1e-8));
    }
  }
}

}  // namespace
}  // namespace ocplab::problems::attitude
