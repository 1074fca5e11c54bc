// Tests of the LEO altitude-maintenance models (problems/leo/leo_altitude.h and
// leo_altitude_averaged.h), Park, Park, Kim, Choi (2008), JASS: units, drag, the T = Drag
// baseline against its closed form, derivatives against finite differences, and solves.
#include "ocplab/problems/leo/leo_altitude.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/verification.h"
#include "ocplab/problems/leo/leo_altitude_averaged.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::problems::leo {
namespace {

ParameterValues Values(const std::vector<std::string>& assignments) {
  ParameterValues values(LeoAltitude::Parameters());
  for (const auto& a : assignments) values.SetAssignment(a);
  return values;
}

template <typename M>
struct Solved {
  explicit Solved(AutoDiffProblem<M> p) : problem(std::move(p)) {}
  AutoDiffProblem<M> problem;
  solvers::SolverResult result;
  Trajectory trajectory;
  std::vector<DerivedValue> derived;
  double Value(const std::string& name) const {
    for (const auto& d : derived) {
      if (d.name == name) return d.value;
    }
    return std::nan("");
  }
};

template <typename M>
Solved<M> Solve(const std::vector<std::string>& assignments, int nodes, int segments) {
  const ParameterValues values = Values(assignments);
  Solved<M> s(AutoDiffProblem<M>("leo", M(values), values));
  const auto& transcription = transcriptions::FindTranscription("lgr");
  auto nlp = transcription.Transcribe(s.problem, transcription.pseudospectral() ? transcription.UniformMesh(segments, nodes)
                                                                 : transcription.UniformMesh(nodes));
  s.result = solvers::MakeSolver("ipopt")->Solve(*nlp, solvers::SolverOptions{});
  s.trajectory = nlp->Recover(AsSpan(s.result.x));
  s.derived = s.problem.Derived(s.trajectory);
  return s;
}

// Max |r_prop - r| / r of an RK4 re-propagation of the control with step h (canonical).
double RadiusError(const Problem& problem, const Trajectory& trajectory, double h) {
  const int nx = problem.dimensions().states, nu = problem.dimensions().controls;
  std::vector<double> x(nx), k1(nx), k2(nx), k3(nx), k4(nx), y(nx), u(nu), ref(nx);
  trajectory.State(trajectory.t0, x);
  const auto f = [&](double t, const std::vector<double>& state, std::vector<double>& out) {
    trajectory.Control(t, u);
    problem.Dynamics(t, state, u, {}, out);
  };
  const int steps = static_cast<int>(std::ceil((trajectory.tf - trajectory.t0) / h));
  const double dt = (trajectory.tf - trajectory.t0) / steps;
  double error = 0.0;
  for (int s = 0; s < steps; ++s) {
    const double t = trajectory.t0 + s * dt;
    f(t, x, k1);
    for (int i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    f(t + 0.5 * dt, y, k2);
    for (int i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    f(t + 0.5 * dt, y, k3);
    for (int i = 0; i < nx; ++i) y[i] = x[i] + dt * k3[i];
    f(t + dt, y, k4);
    for (int i = 0; i < nx; ++i) x[i] += dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    trajectory.State(t + dt, ref);
    error = std::max(error, std::abs(x[0] - ref[0]) / ref[0]);
  }
  return error;
}

TEST_CASE("leo-altitude: canonical units and reference orbit", "[leo]") {
  const LeoAltitude model(Values({"altitude_km=450"}));
  using problems::astro::CanonicalQuantity;
  // TU = sqrt(6378.137^3 / 398600.4418) s = 806.8110 s; force unit 800 kg x DU/TU^2.
  CHECK(model.units().UnitOf(CanonicalQuantity::kTime) == Approx(806.8110).epsilon(1e-6));
  const double force_n = 800.0 * 6378137.0 / (806.81099 * 806.81099);
  CHECK(model.units().UnitOf(CanonicalQuantity::kForce) == Approx(force_n).epsilon(1e-6));
  CHECK(model.reference_radius() == Approx(1.0 + 450.0 / 6378.137).epsilon(1e-14));
  CHECK(model.reference_speed() == Approx(1.0 / std::sqrt(model.reference_radius())));
  CHECK(model.thrust_max() == Approx(12.8e-3 / force_n).epsilon(1e-6));
  // Ve = 1390 s x 9.80665 m/s^2 in VU = DU/TU = 7905.3657 m/s.
  CHECK(model.exhaust_speed() == Approx(1390.0 * 9.80665 / 7905.3657).epsilon(1e-6));
  // tau = 1.03 d; the 450-km orbit (2 pi sqrt(6828.137^3 / mu) = 93.585 min) makes 15.85 revolutions in it.
  CHECK(model.period() == Approx(1.03 * 86400.0 / 806.8110).epsilon(1e-6));
  CHECK(model.RevolutionsPerCycle() == Approx(1.03 * 1440.0 / 93.585).epsilon(1e-4));
}

TEST_CASE("leo-altitude: drag at 400 km, solar max, is about 10 mN", "[leo]") {
  // Hand value: rho(400 km) = 7.1124e-12 kg/m^3 (Table 5), v = sqrt(mu / 6778.137 km) =
  // 7.66856 km/s, D = 0.5 x 3.4 x 7.1124e-12 x 13.6 x 7668.56^2 = 9.670 mN.
  const LeoAltitude model(Values({"altitude_km=400", "solar=max"}));
  CHECK(1e3 * model.ThrustEqualsDragN() == Approx(9.670).epsilon(1e-3));
  CHECK(model.atmosphere().Density(400.0) == Approx(7.112e-12).epsilon(1e-4));
}

TEST_CASE("leo-altitude: T = Drag fuel against D t / (Isp g0)", "[leo]") {
  // 450 km solar max: D = 4.0891 mN, fuel per day = D 86400 / (1390 x 9.80665) = 0.025918 kg;
  // the paper's Table 4 implies 27.187 / 0.957507 = 28.394 kg in 3 years (ours 28.400).
  const LeoAltitude model(Values({"altitude_km=450"}));
  const double d = model.ThrustEqualsDragN();
  CHECK(1e3 * d == Approx(4.0891).epsilon(1e-4));
  CHECK(model.ThrustEqualsDragFuelPerDayKg() == Approx(d * 86400.0 / (1390.0 * 9.80665)));
  // The same model solved with the control fixed to T = D: exactly the closed form.
  const auto s = Solve<LeoAltitude>({"altitude_km=450", "strategy=t-equals-drag"}, 6, 4);
  REQUIRE(solvers::IsSuccess(s.result.status));
  CHECK(s.Value("fuel_per_day_kg") == Approx(model.ThrustEqualsDragFuelPerDayKg()).epsilon(1e-7));
  CHECK(s.Value("fuel_3y_kg") == Approx(28.394).epsilon(1e-3));
  CHECK(s.Value("max_altitude_km") == Approx(450.0).epsilon(1e-8));
}

TEST_CASE("leo-altitude: dynamics derivatives match finite differences", "[leo]") {
  const ParameterValues values = Values({"altitude_km=420", "solar=mean"});
  const AutoDiffProblem<LeoAltitude> problem("leo", LeoAltitude(values), values);
  const LeoAltitude& model = problem.model();
  // z = [r, v, gamma, m, theta, T, alpha, t] off the reference orbit.
  std::vector<double> z = {model.reference_radius() + 1e-4, model.reference_speed() * 0.9999,
                           2e-4, 0.99, 3.0, 0.6 * model.thrust_max(), 0.3, 5.0};
  const int n = problem.point_size(), m = problem.point_outputs();
  std::vector<double> values0(m), jacobian(m * n), plus(m), minus(m);
  problem.PointJacobian(z, values0, jacobian);
  const std::vector<double> step = {1e-7, 1e-7, 1e-7, 1e-7, 1e-6, 1e-12, 1e-6, 1e-4};
  for (int j = 0; j < n; ++j) {
    std::vector<double> zp = z, zm = z;
    zp[j] += step[j];
    zm[j] -= step[j];
    problem.PointValues(zp, plus);
    problem.PointValues(zm, minus);
    for (int i = 0; i < m; ++i) {
      const double fd = (plus[i] - minus[i]) / (2 * step[j]);
      const double exact = jacobian[i * n + j];
      CHECK(exact == Approx(fd).epsilon(1e-5).margin(1e-10 * (1.0 + std::abs(exact))));
    }
  }
}

TEST_CASE("leo-altitude: 1.03-day cycle solved and verified, below T = Drag", "[leo]") {
  // 15.85 revolutions, 2 lgr intervals of 6 nodes per revolution.
  const auto s = Solve<LeoAltitude>({"altitude_km=450", "period_days=1.03"}, 6, 32);
  REQUIRE(solvers::IsSuccess(s.result.status));
  CHECK(RadiusError(s.problem, s.trajectory, 0.01) < 1e-6);
  const VerificationReport report = Verify(s.problem, s.trajectory);
  CHECK(report.max_path_violation < 1e-6);
  CHECK(report.max_boundary_violation < 1e-6);
  // Paper Table 4: objective (fuel ratio to T = Drag) 0.996023, 28.281 kg in 3 y,
  // max altitude 450.497 km.
  const double ratio = s.Value("ratio_to_t_equals_drag");
  CHECK(ratio < 0.998);
  CHECK(ratio == Approx(0.996023).epsilon(1e-3));
  CHECK(s.Value("fuel_3y_kg") == Approx(28.281).epsilon(2e-3));
  CHECK(s.Value("max_altitude_km") == Approx(450.5).epsilon(1e-4));
  CHECK(s.Value("min_altitude_km") > 450.0 - 0.01);
}

TEST_CASE("leo-altitude-averaged: trends with period, altitude and solar activity", "[leo]") {
  const auto ratio = [](const std::vector<std::string>& a) {
    const auto s = Solve<LeoAltitudeAveraged>(a, 8, 20);
    REQUIRE(solvers::IsSuccess(s.result.status));
    CHECK(RadiusError(s.problem, s.trajectory, 0.05) < 1e-6);
    return std::pair{s.Value("ratio_to_t_equals_drag"), s.Value("fuel_per_day_kg")};
  };
  const auto [r450_1, f450_1] = ratio({"altitude_km=450", "period_days=1.03"});
  const auto [r450_10, f450_10] = ratio({"altitude_km=450", "period_days=10.34"});
  const auto [r400_10, f400_10] = ratio({"altitude_km=400", "period_days=10.23"});
  const auto [r400_min, f400_min] = ratio({"altitude_km=400", "period_days=10.23", "solar=min"});
  CHECK(r450_1 < 1.0);
  CHECK(r450_10 < r450_1);            // longer cycles save more
  CHECK(f400_10 > f450_10);           // fuel falls with altitude
  CHECK(f400_10 > 3.0 * f400_min);    // and rises with solar activity
  // Paper Table 4, 10.34 d: 0.957507 (the full model gives 0.95617).
  CHECK(r450_10 == Approx(0.9575).epsilon(3e-3));
}

TEST_CASE("leo-altitude: the climb-coast guess is the orbit-averaged optimum", "[leo]") {
  const std::vector<std::string> a = {"altitude_km=450", "period_days=10.34"};
  const LeoAltitude model(Values(a));
  const auto profile = model.ClimbCoast(200);
  // One switch inside the cycle, back on the reference radius at tau.
  CHECK(profile.switch_time > 0.0);
  CHECK(profile.switch_time < model.period());
  CHECK(profile.samples.back()[0] == Approx(model.period()).epsilon(1e-12));
  CHECK(profile.samples.back()[1] == Approx(model.reference_radius()).epsilon(1e-10));
  // Its fuel, T_max t_s / Ve (RK4 is exact for the linear mass; 1 - m loses 4 of the 16
  // digits), is the averaged problem's optimum (one switch, full thrust first;
  // problems/leo/leo_altitude_averaged.h), solved independently by collocation.
  const double profile_fuel = 1.0 - profile.samples.back()[2];
  CHECK(profile_fuel ==
        Approx(model.thrust_max() * profile.switch_time / model.exhaust_speed()).epsilon(1e-10));
  const auto averaged = Solve<LeoAltitudeAveraged>(a, 8, 20);
  REQUIRE(solvers::IsSuccess(averaged.result.status));
  const double mass_kg = model.units().UnitOf(problems::astro::CanonicalQuantity::kMass);
  CHECK(averaged.Value("fuel_per_cycle_kg") == Approx(profile_fuel * mass_kg).epsilon(1e-4));
  // As a guess of the full model: thrust on the climb, off on the coast, on the orbit.
  std::vector<double> x(5), u(2);
  profile.At(0.5 * profile.switch_time, x, u);
  CHECK(u[0] == model.thrust_max());
  CHECK(x[1] == Approx(std::sqrt(1.0 / x[0])).epsilon(1e-14));
  profile.At(0.5 * (profile.switch_time + model.period()), x, u);
  CHECK(u[0] == 0.0);
  CHECK(x[0] > model.reference_radius());
}

}  // namespace
}  // namespace ocplab::problems::leo
