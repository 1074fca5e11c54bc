#include "ocplab/problems/attitude/closed_loop.h"

#include <algorithm>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <limits>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"

namespace ocplab::problems::attitude {
namespace {

constexpr double kStandardGravity = 9.80665;  // m/s^2

using State = std::array<double, 7>;  // q0..q3, omega_rel

Vec3<double> Radians(const Vec3<double>& deg) {
  return {deg[0] * kDegree, deg[1] * kDegree, deg[2] * kDegree};
}

}  // namespace

Vec3<double> OuterLawTorque(const RigidBody& body, const Vec3<double>& theta,
                            const Vec3<double>& omega_rel, const Vec3<double>& target,
                            const Vec3<double>& k1, const Vec3<double>& k3) {
  const Mat3<double> c = DcmFromEuler213(theta);
  const Vec3<double> c2 = Column(c, 1), c3 = Column(c, 2);
  const Vec3<double> omega = AbsoluteRate(body, omega_rel, c2);
  const Vec3<double> gyro = Cross(omega, InertiaTimes(body, omega));
  const Vec3<double> gravity = GravityGradientTorque(body, c3);
  const Vec3<double> transport = InertiaTimes(body, Cross(c2, omega));
  const Vec3<double> k1e = {k1[0] * (theta[0] - target[0]), k1[1] * (theta[1] - target[1]),
                            k1[2] * (theta[2] - target[2])};
  const Vec3<double> stiffness = InverseTransposeRateMatrix213(theta, k1e);
  Vec3<double> u;
  for (int i = 0; i < 3; ++i) {
    u[i] = gyro[i] - gravity[i] - body.orbit_rate * transport[i] - stiffness[i] -
           k3[i] * omega_rel[i];
  }
  return u;
}

void ClosedLoopOptions::Validate() const {
  pulse.Validate();
  for (int i = 0; i < 3; ++i) {
    if (!(body.inertia[i] > 0.0)) {
      throw InvalidInput("inertia", FormatNumber(body.inertia[i]), "> 0 kg m^2");
    }
    if (!(k1[i] > 0.0) || !(k3[i] > 0.0)) {
      throw InvalidInput("gains", FormatNumber(std::min(k1[i], k3[i])), "K1, K3 > 0");
    }
    if (!std::isfinite(initial_angles_deg[i]) || !std::isfinite(initial_rate[i]) ||
        !std::isfinite(target_angles_deg[i])) {
      throw InvalidInput("initial state", "non-finite", "finite angles and rates");
    }
  }
  if (!(body.orbit_rate >= 0.0)) {
    throw InvalidInput("orbit_rate", FormatNumber(body.orbit_rate), ">= 0 rad/s");
  }
  if (!(duration_s >= pulse.period_s) || !std::isfinite(duration_s)) {
    throw InvalidInput("duration_s", FormatNumber(duration_s), ">= one control period");
  }
  if (!(specific_impulse_s > 0.0)) {
    throw InvalidInput("specific_impulse_s", FormatNumber(specific_impulse_s), "> 0 s");
  }
  if (!(settle_fraction > 0.0 && settle_fraction < 1.0)) {
    throw InvalidInput("settle_fraction", FormatNumber(settle_fraction), "in (0, 1)");
  }
  if (!(steady_window > 0.0 && steady_window <= 1.0)) {
    throw InvalidInput("steady_window", FormatNumber(steady_window), "in (0, 1]");
  }
}

ClosedLoopResult SimulateClosedLoop(const ClosedLoopOptions& options, const Allocator& allocator) {
  options.Validate();
  const ThrusterSet& thrusters = allocator.thrusters();
  if (std::abs(thrusters.thrust_limit() - options.pulse.limit_n) > 1e-12) {
    throw InvalidInput("limit_n", FormatNumber(options.pulse.limit_n),
                       "the thrusters' limit " + FormatNumber(thrusters.thrust_limit()));
  }
  const int n = thrusters.size();
  const double t_s = options.pulse.period_s;
  const int periods = static_cast<int>(std::floor(options.duration_s / t_s + 1e-9));
  const double duration = periods * t_s;
  const double limit = thrusters.thrust_limit();
  const RigidBody& body = options.body;
  const Vec3<double> target = Radians(options.target_angles_deg);
  const Mat3<double> target_dcm = DcmFromEuler213(target);

  // Initial state: omega_rel = omega + n c2.
  const Mat3<double> c0 = DcmFromEuler213(Radians(options.initial_angles_deg));
  const std::array<double, 4> q0 = QuaternionFromDcm(c0);
  const Vec3<double> c2 = Column(c0, 1);
  State x = {q0[0], q0[1], q0[2], q0[3], options.initial_rate[0] + body.orbit_rate * c2[0],
             options.initial_rate[1] + body.orbit_rate * c2[1],
             options.initial_rate[2] + body.orbit_rate * c2[2]};

  ClosedLoopResult r;
  r.on_time_s = Eigen::MatrixXd::Zero(periods, n);
  OffModulator modulator(options.pulse, n);
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_controlled(options.integrator_tolerance,
                                         options.integrator_tolerance,
                                         odeint::runge_kutta_dopri5<State>());
  const auto record = [&](double t) {
    const std::array<double, 4> q = {x[0], x[1], x[2], x[3]};
    const Mat3<double> c = DcmFromQuaternion(q);
    const Vec3<double> angles = EulerFromDcm213(c);
    r.time_s.push_back(t);
    r.angles_deg.push_back({angles[0] / kDegree, angles[1] / kDegree, angles[2] / kDegree});
    r.error_deg.push_back(RotationAngleBetween(c, target_dcm) / kDegree);
  };
  double axial_impulse = 0.0, impulse = 0.0;
  for (int k = 0; k < periods; ++k) {
    const double t0 = k * t_s;
    record(t0);
    const Mat3<double> c = DcmFromQuaternion(std::array<double, 4>{x[0], x[1], x[2], x[3]});
    const Vec3<double> theta = EulerFromDcm213(c);
    const Vec3<double> u =
        OuterLawTorque(body, theta, {x[4], x[5], x[6]}, target, options.k1, options.k3);
    const bool reversed = options.law == OffModulationLaw::kReversedTorque;
    const Eigen::Vector3d demand = Eigen::Vector3d(u[0], u[1], u[2]) * (reversed ? -1.0 : 1.0);
    const Allocation a = allocator.Allocate(demand);
    if (!a.solved) ++r.failed_allocations;
    r.max_torque_error = std::max(r.max_torque_error, a.torque_error);
    const Eigen::VectorXd pulses = modulator.Step(a.delta);
    const Eigen::VectorXd on =
        reversed ? Eigen::VectorXd(Eigen::VectorXd::Constant(n, t_s) - pulses) : pulses;
    r.on_time_s.row(k) = on.transpose();
    axial_impulse += limit * thrusters.axial_thrust().dot(on);
    impulse += limit * on.sum();
    // Piecewise-constant torque: thruster i on during [t0 + start_i, t0 + start_i + on_i).
    const bool centred = options.placement == PulsePlacement::kCentred;
    const Eigen::VectorXd start_of = centred ? Eigen::VectorXd((t_s - on.array()) / 2.0)
                                             : Eigen::VectorXd::Zero(n);
    std::vector<double> edges = {0.0, t_s};
    for (int i = 0; i < n; ++i) {
      edges.push_back(start_of(i));
      edges.push_back(start_of(i) + on(i));
    }
    std::sort(edges.begin(), edges.end());
    for (size_t e = 0; e + 1 < edges.size(); ++e) {
      const double a_edge = edges[e], b_edge = edges[e + 1];
      if (b_edge - a_edge <= 1e-12) continue;
      const double middle = 0.5 * (a_edge + b_edge);
      Eigen::Vector3d torque = Eigen::Vector3d::Zero();
      for (int i = 0; i < n; ++i) {
        if (middle > start_of(i) && middle < start_of(i) + on(i)) {
          torque += limit * thrusters.torque_matrix().col(i);
        }
      }
      const Vec3<double> tq = {torque(0), torque(1), torque(2)};
      const auto rhs = [&](const State& s, State& dsdt, double) {
        dsdt = QuaternionStateDerivative(body, s, tq);
      };
      odeint::integrate_adaptive(stepper, rhs, x, t0 + a_edge, t0 + b_edge,
                                 (b_edge - a_edge) / 4.0);
    }
    double norm = 0.0;
    for (int i = 0; i < 4; ++i) norm += x[i] * x[i];
    norm = std::sqrt(norm);
    for (int i = 0; i < 4; ++i) x[i] /= norm;
  }
  record(duration);

  // Figures of merit.
  const double band = options.settle_fraction * r.error_deg.front();
  r.settling_time_s = std::numeric_limits<double>::quiet_NaN();
  if (r.error_deg.back() <= band) {
    int last_out = -1;
    for (int k = 0; k < static_cast<int>(r.error_deg.size()); ++k) {
      if (r.error_deg[k] > band) last_out = k;
    }
    r.settling_time_s = r.time_s[last_out + 1];
  }
  r.steady_error_deg = 0.0;
  for (size_t k = 0; k < r.time_s.size(); ++k) {
    if (r.time_s[k] >= (1.0 - options.steady_window) * duration) {
      r.steady_error_deg = std::max(r.steady_error_deg, r.error_deg[k]);
    }
  }
  r.off_duty_percent = 100.0 * (duration - r.on_time_s.colwise().sum().transpose().array()) /
                       duration;
  r.dv_efficiency = axial_impulse / (duration * limit * thrusters.axial_thrust().sum());
  r.fuel_kg = impulse / (options.specific_impulse_s * kStandardGravity);
  return r;
}

}  // namespace ocplab::problems::attitude
