#include "ocplab/core/verification.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/problems/leo/leo_altitude.h"
#include "ocplab/problems/validation/brachistochrone.h"
#include "tests/support/registered_problems.h"

namespace ocplab {
namespace {

using Catch::Matchers::Contains;
using Function = std::function<std::vector<double>(double)>;

/// `pieces` equal pieces on [t0, tf], each interpolating f at `samples` equispaced points.
PiecewisePolynomial Sampled(double t0, double tf, int pieces, int samples, int dimension,
                            const Function& f) {
  PiecewisePolynomial poly(dimension);
  for (int k = 0; k < pieces; ++k) {
    const double a = t0 + (tf - t0) * k / pieces, b = t0 + (tf - t0) * (k + 1) / pieces;
    std::vector<double> times(samples);
    Eigen::MatrixXd values(samples, dimension);
    for (int i = 0; i < samples; ++i) {
      times[i] = i + 1 == samples ? b : a + (b - a) * i / (samples - 1);
      const std::vector<double> v = f(times[i]);
      for (int d = 0; d < dimension; ++d) values(i, d) = v[d];
    }
    poly.AddPiece(times, values);
  }
  return poly;
}

/// The trajectory of x and u sampled as Sampled does, its nodes at the sample times.
Trajectory Build(double t0, double tf, int pieces, int samples, int nx, const Function& x,
                 int nu, const Function& u) {
  Trajectory trajectory;
  trajectory.t0 = t0;
  trajectory.tf = tf;
  trajectory.state = Sampled(t0, tf, pieces, samples, nx, x);
  trajectory.control = Sampled(t0, tf, pieces, samples, nu, u);
  NodeValues& nodes = trajectory.nodes;
  const int count = pieces * (samples - 1) + 1;
  nodes.states.resize(count, nx);
  nodes.controls.resize(count, nu);
  for (int j = 0; j < count; ++j) {
    const double t = j + 1 == count ? tf : t0 + (tf - t0) * j / (count - 1);
    nodes.times.push_back(t);
    const std::vector<double> xj = x(t), uj = u(t);
    for (int i = 0; i < nx; ++i) nodes.states(j, i) = xj[i];
    for (int i = 0; i < nu; ++i) nodes.controls(j, i) = uj[i];
  }
  return trajectory;
}

/// The brachistochrone's descent (problems/validation/brachistochrone.h) stated with lengths
/// in units of `unit` metres (1: metres, 0.3048: feet): x and y in length units, v in length
/// units per second, g = 9.81 / unit, with a speed limit v <= 6 m/s (a path constraint) and
/// the end point (10 m, -5 m) as boundary constraints.  The same motion in two units is the
/// same problem.
ParameterValues Gravity(double unit) {
  ParameterValues values(problems::validation::Brachistochrone::Parameters());
  values.Set("g", 9.81 / unit);
  return values;
}
struct Descent : problems::validation::Brachistochrone {
  static constexpr Dimensions kDimensions{.states = 3, .controls = 1, .path = 1, .boundary = 2};
  explicit Descent(double unit) : Brachistochrone(Gravity(unit)), unit(unit) {}
  double unit;
  PhaseSetup Setup() const {
    PhaseSetup setup;
    setup.state_names = {"x", "y", "v"};
    setup.control_names = {"theta"};
    setup.path_names = {"speed"};
    setup.boundary_names = {"x_end", "y_end"};
    setup.time = {0.0, 0.0, 0.1, 10.0};
    setup.state = Bounds::Free(3);
    setup.initial_state = Bounds::Fixed({0.0, 0.0, 0.0});
    setup.control = {{0.0}, {3.2}};
    setup.path = {{-kInfinity}, {6.0 / unit}};
    setup.boundary = Bounds::Fixed({0.0, 0.0});
    setup.guess = InitialGuess::Linear(0.0, 1.6, {0.0, 0.0, 0.0}, {10.0 / unit, -5.0 / unit, 6.0 / unit},
                                       {1.0}, {1.0});
    return setup;
  }
  template <typename T>
  void PathConstraints(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                       std::span<T> g) const {
    g[0] = x[2];
  }
  template <typename T>
  void BoundaryConstraints(const T&, std::span<const T>, const T&, std::span<const T> xf,
                           std::span<const T>, std::span<T> b) const {
    b[0] = xf[0] - 10.0 / unit;
    b[1] = xf[1] + 5.0 / unit;
  }
};

// lq-scalar, x0 = 1: x(t) = cosh(1 - t)/cosh(1), u(t) = -tanh(1 - t) x(t).
double LqState(double t) { return std::cosh(1.0 - t) / std::cosh(1.0); }
double LqControl(double t) { return -std::tanh(1.0 - t) * LqState(t); }

TEST_CASE("Verify: the exact lq-scalar solution re-propagates to its own state") {
  const auto problem = test::MakeRegisteredProblem("lq-scalar");
  // 20 pieces of degree 5: interpolation error ~ (1/20)^6 / 6! ~ 2e-11.
  const Trajectory trajectory =
      Build(0.0, 1.0, 20, 6, 1, [](double t) { return std::vector<double>{LqState(t)}; }, 1,
            [](double t) { return std::vector<double>{LqControl(t)}; });
  VerificationOptions options;
  options.samples_per_piece = 16;  // 16 parts per piece (more than twice the 6 samples)
  const VerificationReport report = Verify(*problem, trajectory, options);
  CHECK(report.max_relative_state_error < 1e-8);
  CHECK(report.max_path_violation == 0.0);
  CHECK(report.max_boundary_violation < 1e-15);
  CHECK(report.samples == 20 * 16 + 1);
  CHECK_THAT(report.integrator, Contains("runge_kutta_fehlberg78") && Contains("1e-11"));
}

TEST_CASE("Verify: a perturbed control gives the state error it should") {
  // u + delta with the state left unchanged: x' = u, so the propagated state drifts by
  // delta t, at most delta at t = 1, relative to max |x| = x(0) = 1.
  const auto problem = test::MakeRegisteredProblem("lq-scalar");
  for (const double delta : {1e-3, -0.05}) {
    CAPTURE(delta);
    const Trajectory trajectory =
        Build(0.0, 1.0, 20, 6, 1, [](double t) { return std::vector<double>{LqState(t)}; }, 1,
              [delta](double t) { return std::vector<double>{LqControl(t) + delta}; });
    const VerificationReport report = Verify(*problem, trajectory);
    CHECK(report.max_relative_state_error == Approx(std::abs(delta)).epsilon(1e-6));
  }
}

// Bryson-Denham, l = 1/9: x' = v, v' = u, x(0) = 0, v(0) = 1, x(1) = 0, v(1) = -1, x <= l.
TEST_CASE("Verify: Bryson-Denham's unconstrained arc exceeds l by 1/4 - 1/9") {
  const auto problem = test::MakeRegisteredProblem("bryson-denham");
  // The unconstrained optimum u = -2: x = t - t^2 peaks at x(1/2) = 1/4 (a sample point).
  const Trajectory trajectory = Build(
      0.0, 1.0, 10, 3, 2, [](double t) { return std::vector<double>{t - t * t, 1 - 2 * t}; }, 1,
      [](double) { return std::vector<double>{-2.0}; });
  const VerificationReport report = Verify(*problem, trajectory);
  CHECK(report.samples == 10 * 8 + 1);  // 8 parts per piece: t = 1/2 is sample 40
  // t = 1/2 is a node, so the violation is one at the nodes, and on the dense grid too: the
  // excess 1/4 - 1/9 over x's normaliser max(max |x|, e_x) = max(1/4, l) = 1/4.
  CHECK(report.max_path_violation == Approx((0.25 - 1.0 / 9.0) / 0.25).epsilon(1e-12));
  CHECK(report.max_interpolation_overshoot == Approx((0.25 - 1.0 / 9.0) / 0.25).epsilon(1e-12));
  CHECK(report.max_boundary_violation < 1e-12);
  CHECK(report.max_relative_state_error < 1e-10);
}

TEST_CASE("Verify: a control that jumps at a break acts on each piece up to its end") {
  // x'' = u with u = +1 on [0, 1/2] and -1 on [1/2, 1]: v = t then 1 - t, x = t^2/2 then
  // 1/8 + (t - 1/2) - (t^2 - 1/4)/2, quadratics that three samples per piece hold exactly.
  const Function x = [](double t) {
    return t <= 0.5 ? std::vector<double>{t * t / 2, t}
                    : std::vector<double>{0.125 + (t - 0.5) - (t * t - 0.25) / 2, 1 - t};
  };
  const auto problem = test::MakeRegisteredProblem("bryson-denham");
  Trajectory trajectory =
      Build(0.0, 1.0, 2, 3, 2, x, 1, [](double) { return std::vector<double>{0.0}; });
  trajectory.control = PiecewisePolynomial(1);
  trajectory.control.AddPiece({0.0, 0.25, 0.5}, Eigen::MatrixXd::Constant(3, 1, 1.0));
  trajectory.control.AddPiece({0.5, 0.75, 1.0}, Eigen::MatrixXd::Constant(3, 1, -1.0));
  const VerificationReport report = Verify(*problem, trajectory);
  // The steps that end at t = 1/2 take the first piece's u = +1 there, not the second's -1
  // (which made the relative state error 1.2e-2).
  CHECK(report.max_relative_state_error < 1e-12);
}

TEST_CASE("Verify: Bryson-Denham's optimum with its boundary arc meets every constraint") {
  // Bryson and Ho (1975), sec. 3.11, l = 1/9 (3l = 1/3): cubic x on [0, 1/3], x = l on
  // [1/3, 2/3], mirrored on [2/3, 1].  Pieces break at 1/3 and 2/3, so cubic samples are exact.
  const double l = 1.0 / 9.0;
  const Function x = [l](double t) {
    const double s = t <= 1.0 / 3.0 ? 1 - t / (3 * l) : t >= 2.0 / 3.0 ? 1 - (1 - t) / (3 * l) : 0;
    const double sign = t >= 2.0 / 3.0 ? -1.0 : 1.0;
    return std::vector<double>{l * (1 - s * s * s), sign * s * s};
  };
  const Function u = [l](double t) {
    const double s = t <= 1.0 / 3.0 ? 1 - t / (3 * l) : t >= 2.0 / 3.0 ? 1 - (1 - t) / (3 * l) : 0;
    return std::vector<double>{-2.0 / (3 * l) * s};
  };
  const auto problem = test::MakeRegisteredProblem("bryson-denham");
  const Trajectory trajectory = Build(0.0, 1.0, 3, 4, 2, x, 1, u);
  const VerificationReport report = Verify(*problem, trajectory);
  CHECK(report.max_path_violation < 1e-15);
  CHECK(report.max_boundary_violation < 1e-10);
  CHECK(report.max_relative_state_error < 1e-10);
}

TEST_CASE("Verify: a wrong end state is a boundary violation") {
  // u = -1.9: x = t - 0.95 t^2, v = 1 - 1.9 t end at (0.05, -0.9) instead of (0, -1): x's
  // excess 0.05 over its normaliser max |x| = x(1/1.9) = 1/3.8 is 0.19, v's 0.1 over
  // max(max |v|, 1) = 1 is 0.1.
  const auto problem = test::MakeRegisteredProblem("bryson-denham");
  const Trajectory trajectory = Build(
      0.0, 1.0, 10, 3, 2,
      [](double t) { return std::vector<double>{t - 0.95 * t * t, 1 - 1.9 * t}; }, 1,
      [](double) { return std::vector<double>{-1.9}; });
  const VerificationReport report = Verify(*problem, trajectory);
  // (the grid samples x near its peak: t = 42/80 = 0.525 for 1/1.9 = 0.5263)
  CHECK(report.max_boundary_violation == Approx(0.05 * 3.8).epsilon(1e-5));
  CHECK(report.max_relative_state_error < 1e-10);
}

TEST_CASE("Verify: a control outside its bounds is a path violation") {
  // Goddard thrust in [0, 3.5]; T = 4 everywhere, state inside its bounds: the excess 0.5
  // over the control's normaliser max(max |T|, the bound width 3.5) = 4.
  const auto problem = test::MakeRegisteredProblem("goddard");
  const Trajectory trajectory =
      Build(0.0, 0.2, 4, 2, 3, [](double) { return std::vector<double>{1.01, 0.1, 0.8}; }, 1,
            [](double) { return std::vector<double>{4.0}; });
  const VerificationReport report = Verify(*problem, trajectory);
  CHECK(report.max_path_violation == Approx(0.5 / 4.0).epsilon(1e-12));
  CHECK(report.max_interpolation_overshoot == Approx(0.5 / 4.0).epsilon(1e-12));
}

TEST_CASE("Verify: an interpolated control that overshoots between exact nodes is not a node "
          "violation") {
  // Goddard thrust in [0, 3.5], one quadratic piece through (0, 3.5), (0.1, 3.5), (0.2, 0):
  // every node on the bounds, the polynomial 3.5 - 7 s (s - 1/2) (s = t / 0.2) peaks at
  // s = 1/4 (a grid sample) with 3.5 + 7/16, as a bang-bang switch between nodes does: 7/16
  // over the control's normaliser max(max_nodes |T|, the bound width) = 3.5.
  const auto problem = test::MakeRegisteredProblem("goddard");
  Trajectory trajectory =
      Build(0.0, 0.2, 1, 3, 3, [](double) { return std::vector<double>{1.01, 0.1, 0.8}; }, 1,
            [](double t) { return std::vector<double>{t < 0.15 ? 3.5 : 0.0}; });
  const VerificationReport report = Verify(*problem, trajectory);
  CHECK(report.max_path_violation == 0.0);
  CHECK(report.max_interpolation_overshoot == Approx(7.0 / 16.0 / 3.5).epsilon(1e-12));
}

TEST_CASE("Verify: each state's error with its time, scale and the propagated end state") {
  // lq-scalar with u + delta: x_prop - x = delta t, largest at t = 1, relative to
  // max(max |x|, e) = max(1, |x0| = 1) = 1.
  const auto problem = test::MakeRegisteredProblem("lq-scalar");
  constexpr double kDelta = 1e-3;
  const Trajectory trajectory =
      Build(0.0, 1.0, 20, 6, 1, [](double t) { return std::vector<double>{LqState(t)}; }, 1,
            [](double t) { return std::vector<double>{LqControl(t) + kDelta}; });
  const VerificationReport report = Verify(*problem, trajectory);
  REQUIRE(report.state_errors.size() == 1);
  const StateError& e = report.state_errors[0];
  CHECK(e.name == "x");
  CHECK(e.error == Approx(kDelta).epsilon(1e-6));
  CHECK(e.absolute_error == Approx(kDelta).epsilon(1e-6));
  CHECK(e.time == Approx(1.0));
  CHECK(e.scale == Approx(1.0));
  CHECK(report.worst_state == 0);
  CHECK(report.complete);
  REQUIRE(report.propagated_final_state.size() == 1);
  CHECK(report.propagated_final_state[0] == Approx(LqState(1.0) + kDelta).epsilon(1e-8));
}

TEST_CASE("Verify: a state's error scale floors its normaliser") {
  // leo-altitude's circular reference orbit with T = D is an exact solution (r' = v' =
  // gamma' = 0, problems/leo/leo_altitude.h).  The reported flight-path angle is off by
  // 1e-7 t / tf rad; its error scale is 1 rad (the velocity's direction), so E_gamma =
  // 1e-7 at tf, where the NLP scale 1e-5 would have made it 1e-2.
  ParameterValues values(problems::leo::LeoAltitude::Parameters());
  const problems::leo::LeoAltitude model(values);
  const auto problem = test::MakeRegisteredProblem("leo-altitude");
  REQUIRE(problem->setup().scales.state_errors.at(2) == 1.0);
  const double r = model.reference_radius(), v = model.reference_speed(), n = model.MeanMotion();
  const double d = model.reference_drag(), ve = model.exhaust_speed(), tf = model.period();
  const Trajectory trajectory = Build(
      0.0, tf, 4, 2, 5,
      [=](double t) { return std::vector<double>{r, v, 1e-7 * t / tf, 1.0 - d * t / ve, n * t}; },
      2, [=](double) { return std::vector<double>{d, 0.0}; });
  const VerificationReport report = Verify(*problem, trajectory);
  const StateError& gamma = report.state_errors[2];
  CHECK(gamma.name == "gamma");
  CHECK(gamma.scale == 1.0);
  CHECK(gamma.error == Approx(1e-7).epsilon(1e-4));
  CHECK(gamma.time == Approx(tf));
  CHECK(report.state_errors[0].error < 1e-10);  // the radius stays on the orbit
  CHECK(report.worst_state == 2);
}

TEST_CASE("Verify: a problem stated in feet and in metres gets the same figures") {
  // Not an exact solution: the constant angle 1 rad for 1.6 s, a speed that exceeds the
  // limit, an end point that misses (10 m, -5 m).  The same trajectory in feet: every state
  // divided by 0.3048.  The state errors are relative, and the violations are measured in the
  // problem's own scales (core/verification.h, item 2), so the figures agree to rounding.
  const auto in_units = [](double unit) {
    return std::make_shared<AutoDiffProblem<Descent>>("descent", Descent(unit), ParameterValues({}));
  };
  const auto motion = [](double unit) {
    return [unit](double t) {
      const double v = 9.81 * std::cos(1.0) * t;
      return std::vector<double>{0.5 * v * std::sin(1.0) * t / unit * 1.01,
                                 -0.5 * v * std::cos(1.0) * t / unit, v / unit};
    };
  };
  const auto angle = [](double) { return std::vector<double>{1.0}; };
  const Trajectory metres = Build(0.0, 1.6, 8, 4, 3, motion(1.0), 1, angle);
  const Trajectory feet = Build(0.0, 1.6, 8, 4, 3, motion(0.3048), 1, angle);
  const VerificationReport m = Verify(*in_units(1.0), metres);
  const VerificationReport f = Verify(*in_units(0.3048), feet);
  REQUIRE(m.max_relative_state_error > 1e-3);  // the x of the trajectory is 1 % off
  REQUIRE(m.max_boundary_violation > 1e-2);
  REQUIRE(m.max_path_violation > 1e-2);  // v(1.6) = 8.5 m/s above the limit 6 m/s
  CHECK(f.max_relative_state_error == Approx(m.max_relative_state_error).epsilon(1e-9));
  CHECK(f.max_path_violation == Approx(m.max_path_violation).epsilon(1e-9));
  CHECK(f.max_interpolation_overshoot == Approx(m.max_interpolation_overshoot).epsilon(1e-9));
  CHECK(f.max_boundary_violation == Approx(m.max_boundary_violation).epsilon(1e-9));
  // The end point missed by 10 - x(1.6) = 0.74 m of x's normaliser max |x| = 9.26 m.
  const double x_end = motion(1.0)(1.6)[0];
  CHECK(m.max_boundary_violation >= (10.0 - x_end) / x_end * (1 - 1e-9));
}

}  // namespace
}  // namespace ocplab
