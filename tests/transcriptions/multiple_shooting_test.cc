#include "ocplab/transcriptions/multiple_shooting.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/error.h"
#include "ocplab/core/finite_difference.h"
#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/core/verification.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"
#include "tests/support/model_setups.h"

namespace ocplab::transcriptions {
namespace {

// x' = -x + u on the fixed horizon [0.5, 2.5], minimise integral x dt.  With a constant
// control u on an interval starting at (t_a, x_a): x(t) = u + (x_a - u) exp(-(t - t_a)) and
// integral_{t_a}^{t} x = u (t - t_a) + (x_a - u)(1 - exp(-(t - t_a))).
// State scale 2 and control scale 3, so that the NLP's scaling is part of every check.
constexpr double kT0 = 0.5, kTf = 2.5, kStateScale = 2.0, kControlScale = 3.0;

struct Decay {
  static constexpr Dimensions kDimensions{.states = 1, .controls = 1};
  static std::vector<ParameterSpec> Parameters() { return {}; }
  explicit Decay(const ParameterValues&) {}
  PhaseSetup Setup() const {
    PhaseSetup setup = test::FreeSetup({"x"}, {"u"}, {kT0, kT0, kTf, kTf},
                                       InitialGuess::Linear(kT0, kTf, {0.0}, {1.0}, {0.0}, {0.0}));
    setup.scales.states = {kStateScale};
    setup.scales.controls = {kControlScale};
    return setup;
  }
  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = -x[0] + u[0];
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T> x, std::span<const T>, std::span<const T>) const {
    return x[0];
  }
};

AutoDiffProblem<Decay> DecayProblem() {
  const ParameterValues values({});
  return AutoDiffProblem<Decay>("decay", Decay(values), values);
}

std::unique_ptr<Problem> Make(const std::string& name) {
  return problems::validation::ValidationProblems().Find(name).MakePhase();
}

/// The closed-form node states of Decay for per-interval controls, and the exact cost.
struct Exact {
  Eigen::VectorXd point;  ///< Scaled NLP point: x_0, u_0, x_1, u_1, ..., x_K.
  double cost = 0.0;
};

Exact DecayExact(const Mesh& mesh, const std::vector<double>& controls, double x0) {
  const int intervals = mesh.intervals();
  Exact exact{Eigen::VectorXd(2 * intervals + 1), 0.0};
  double x = x0;
  for (int k = 0; k < intervals; ++k) {
    const double h = (mesh.breaks[k + 1] - mesh.breaks[k]) * (kTf - kT0);
    const double u = controls[k];
    exact.point[2 * k] = x / kStateScale;
    exact.point[2 * k + 1] = u / kControlScale;
    exact.cost += u * h + (x - u) * (1.0 - std::exp(-h));
    x = u + (x - u) * std::exp(-h);
  }
  exact.point[2 * intervals] = x / kStateScale;
  return exact;
}

/// Decay on an uneven mesh with a different constant control per interval, and its exact
/// solution from x(t0) = 0.75: the case whose defects are the stepper's error.
struct UnevenCase {
  AutoDiffProblem<Decay> problem = DecayProblem();
  Mesh mesh{{0.0, 0.1, 0.35, 0.6, 1.0}, {}};
  Exact exact = DecayExact(mesh, {1.5, -0.5, 2.0, 0.25}, 0.75);
};

TEST_CASE("MultipleShooting: layout, registry name and option validation") {
  const AutoDiffProblem<Decay> problem = DecayProblem();
  const auto nlp = MultipleShooting().Transcribe(problem, Mesh::Uniform(5));
  CHECK(nlp->num_variables() == 11);
  CHECK(nlp->num_constraints() == 5);
  CHECK_FALSE(nlp->has_hessian());
  CHECK(nlp->hessian_pattern().nonzeros() == 0);
  CHECK(FindTranscription("multiple-shooting").name() == "multiple-shooting");
  CHECK_THROWS_AS(MultipleShooting(MultipleShootingOptions{.substeps = 0}), InvalidInput);
}

TEST_CASE("MultipleShooting: the defects of the exact solution are RK4's error") {
  // Uneven mesh, a different constant control per interval.  RK4's global error on
  // x' = -x + u is O(h^4): measured max defects 2.42e-7, 1.45e-8, 9.1e-10 and cost errors
  // 2.31e-7, 1.38e-8, 8.3e-10 at M = 8, 16, 32 (h <= 0.1 at M = 8): order 4 in M.
  const UnevenCase uneven;
  const auto& [problem, mesh, exact] = uneven;
  std::vector<double> defect_norms, cost_errors;
  for (const int substeps : {8, 16, 32}) {
    const auto nlp = MultipleShooting(MultipleShootingOptions{.substeps = substeps})
                         .Transcribe(problem, mesh);
    auto work = nlp->MakeWorkspace();
    Eigen::VectorXd c(nlp->num_constraints());
    double f = 0.0;
    REQUIRE(nlp->Constraints(AsSpan(exact.point), *work, AsSpan(c)));
    REQUIRE(nlp->Objective(AsSpan(exact.point), *work, f));
    defect_norms.push_back((c * kStateScale).cwiseAbs().maxCoeff());
    cost_errors.push_back(std::abs(f - exact.cost));
  }
  CAPTURE(defect_norms, cost_errors);
  CHECK(defect_norms[0] < 3e-7);
  CHECK(cost_errors[0] < 3e-7);
  for (int i = 0; i < 2; ++i) {
    CHECK(std::log2(defect_norms[i] / defect_norms[i + 1]) == Approx(4.0).margin(0.2));
    CHECK(std::log2(cost_errors[i] / cost_errors[i + 1]) == Approx(4.0).margin(0.2));
  }
}

/// The NLP Jacobian and gradient against central finite differences at a perturbed point.
void CheckDerivatives(const Problem& problem, int intervals, double tolerance,
                      MultipleShootingOptions options = {}) {
  const auto nlp = MultipleShooting(options).Transcribe(problem, Mesh::Uniform(intervals));
  auto work = nlp->MakeWorkspace();
  Eigen::VectorXd x = nlp->initial_point();
  for (int c = 0; c < x.size(); ++c) x[c] += 0.05 * std::sin(1.0 + 3.0 * c);
  Eigen::MatrixXd analytic, numeric;
  REQUIRE(EvaluateDenseJacobian(*nlp, AsSpan(x), *work, analytic));
  REQUIRE(FiniteDifferenceJacobian(*nlp, AsSpan(x), *work, numeric));
  const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
  CAPTURE(problem.name(), (analytic - numeric).cwiseAbs().maxCoeff(), scale);
  CHECK((analytic - numeric).cwiseAbs().maxCoeff() < tolerance * scale);
  // Every non-zero of the finite differences is inside the pattern.
  CHECK(((analytic.array() == 0.0) && (numeric.array().abs() > 1e-8)).count() == 0);
  Eigen::VectorXd gradient(nlp->num_variables()), numeric_gradient;
  REQUIRE(nlp->Gradient(AsSpan(x), *work, AsSpan(gradient)));
  REQUIRE(FiniteDifferenceGradient(*nlp, AsSpan(x), *work, numeric_gradient));
  CHECK((gradient - numeric_gradient).cwiseAbs().maxCoeff() <
        tolerance * std::max(1.0, numeric_gradient.cwiseAbs().maxCoeff()));
}

TEST_CASE("MultipleShooting: Jacobian and gradient agree with finite differences") {
  const AutoDiffProblem<Decay> decay = DecayProblem();
  CheckDerivatives(decay, 4, 1e-8);
  CheckDerivatives(*Make("lq-scalar"), 6, 1e-8);
  CheckDerivatives(*Make("brachistochrone"), 6, 1e-7);  // Free tf.
  CheckDerivatives(*Make("bryson-denham"), 6, 1e-8);    // Path constraint.
}

TEST_CASE("MultipleShooting: RKF78 and linear-control derivatives agree with finite differences") {
  const MultipleShootingOptions rkf78{.stepper = ShootingStepper::kRkf78, .substeps = 2};
  const MultipleShootingOptions linear{.control = ShootingControl::kPiecewiseLinear};
  const MultipleShootingOptions both{.stepper = ShootingStepper::kRkf78,
                                     .substeps = 2,
                                     .control = ShootingControl::kPiecewiseLinear};
  const AutoDiffProblem<Decay> decay = DecayProblem();
  for (const MultipleShootingOptions& options : {rkf78, linear, both}) {
    CheckDerivatives(decay, 4, 1e-8, options);
    CheckDerivatives(*Make("brachistochrone"), 6, 1e-7, options);  // Free tf.
    CheckDerivatives(*Make("bryson-denham"), 6, 1e-8, options);    // Path constraint.
  }
}

TEST_CASE("MultipleShooting: the defects of the exact solution are RKF78's order-8 error") {
  // The mesh and controls of the RK4 case above.  Measured max defects 3.99e-8 and 1.04e-10
  // at M = 1 and 2 steps per interval (h up to 0.8): log2 ratio 8.58, between the global
  // order 8 and the local order 9 that dominates with so few steps (M = 4 reaches round-off).
  const UnevenCase uneven;
  const auto& [problem, mesh, exact] = uneven;
  std::vector<double> defect_norms;
  for (const int substeps : {1, 2}) {
    const auto nlp = MultipleShooting(MultipleShootingOptions{.stepper = ShootingStepper::kRkf78,
                                                              .substeps = substeps})
                         .Transcribe(problem, mesh);
    auto work = nlp->MakeWorkspace();
    Eigen::VectorXd c(nlp->num_constraints());
    REQUIRE(nlp->Constraints(AsSpan(exact.point), *work, AsSpan(c)));
    defect_norms.push_back((c * kStateScale).cwiseAbs().maxCoeff());
  }
  CAPTURE(defect_norms);
  CHECK(defect_norms[0] < 5e-8);
  CHECK(std::log2(defect_norms[0] / defect_norms[1]) > 7.8);
  CHECK(std::log2(defect_norms[0] / defect_norms[1]) < 9.2);
}

/// A problem solved by Ipopt (limited-memory Hessian) on K uniform shooting intervals.
struct Solved {
  std::unique_ptr<Problem> problem;
  std::unique_ptr<TranscribedNlp> nlp;
  solvers::SolverResult result;
  Trajectory trajectory;
  double error = 0.0;  ///< objective - reference
};

Solved Solve(const std::string& name, int intervals, bool exact_hessian = false,
             MultipleShootingOptions transcription = {}) {
  Solved s;
  s.problem = Make(name);
  s.nlp = MultipleShooting(transcription).Transcribe(*s.problem, Mesh::Uniform(intervals));
  solvers::SolverOptions options;
  options.tolerance = 1e-10;
  options.constraint_tolerance = 1e-10;
  options.exact_hessian = exact_hessian;
  s.result = solvers::MakeSolver("ipopt")->Solve(*s.nlp, options);
  s.trajectory = s.nlp->Recover(AsSpan(s.result.x));
  REQUIRE(s.problem->setup().reference.has_value());
  s.error = s.result.objective - s.problem->setup().reference->objective;
  return s;
}

TEST_CASE("MultipleShooting: second-order objective convergence on lq-scalar") {
  // J = tanh(1)/2 (Riccati).  The control is piecewise constant, so u and x converge at first
  // order, but J is stationary in u at the optimum: its error is the square of the control's
  // L2 error, O(h^2) (RK4's O(h^4 / M^4) integration error is far below).  Measured errors
  // 6.1545e-5 and 1.5385e-5 at 20 and 40 intervals: order 2.000.  (The 1e-6 needs
  // about 160 intervals with constant controls.)
  std::vector<double> errors;
  for (const int intervals : {20, 40}) {
    const Solved s = Solve("lq-scalar", intervals);
    REQUIRE(solvers::IsSuccess(s.result.status));
    CHECK(s.result.max_constraint_violation < 1e-9);
    errors.push_back(std::abs(s.error));
  }
  CAPTURE(errors);
  CHECK(errors[0] == Approx(6.1545e-5).epsilon(1e-3));
  CHECK(errors[1] == Approx(1.5385e-5).epsilon(1e-3));
  const double order = std::log2(errors[0] / errors[1]);
  CHECK(order == Approx(2.0).margin(0.05));
}

TEST_CASE("MultipleShooting: an exact-Hessian request falls back to limited-memory") {
  // The NLP has no Hessian, so Ipopt runs its L-BFGS even with exact_hessian = true.
  const Solved s = Solve("lq-scalar", 20, /*exact_hessian=*/true);
  REQUIRE(solvers::IsSuccess(s.result.status));
  CHECK(std::abs(s.error) == Approx(6.1545e-5).epsilon(1e-3));
}

TEST_CASE("MultipleShooting: the recovered trajectory is the re-integrated one") {
  const Solved s = Solve("lq-scalar", 10);
  const NodeValues& nodes = s.trajectory.nodes;
  REQUIRE(nodes.times.size() == 11);
  CHECK(nodes.costates.size() == 0);
  CHECK(s.trajectory.state.num_pieces() == 10 * 8);
  CHECK(s.trajectory.control.num_pieces() == 10);
  std::vector<double> x(1), u(1);
  for (int k = 0; k < 10; ++k) {
    const double h = nodes.times[k + 1] - nodes.times[k];
    // x' = u is integrated exactly: the state is linear with slope u_k on the interval.
    s.trajectory.Control(nodes.times[k] + 0.37 * h, u);
    CHECK(u[0] == Approx(nodes.controls(k, 0)).epsilon(1e-14));
    s.trajectory.State(nodes.times[k] + 0.37 * h, x);
    CHECK(x[0] == Approx(nodes.states(k, 0) + 0.37 * h * u[0]).epsilon(1e-12));
    s.trajectory.State(nodes.times[k], x);
    CHECK(x[0] == Approx(nodes.states(k, 0)).epsilon(1e-12));
  }
}

TEST_CASE("MultipleShooting: the validation problems reach their references") {
  // Tolerances about 1.5 times the measured errors, which are second order in K (measured
  // with the CLI at 25, 50, 100 intervals: bryson-denham J - 4 = 1.38e-2, 3.44e-3, 8.87e-4;
  // brachistochrone tf - 1.8016031 = 3.70e-4, 9.24e-5, 2.31e-5).
  struct Case {
    std::string name;
    int intervals;
    double objective_tolerance;
  };
  const std::vector<Case> cases{
      {"bryson-denham", 50, 5e-3},
      {"brachistochrone", 50, 1.4e-4},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const Solved s = Solve(c.name, c.intervals);
    CAPTURE(s.error, s.result.iterations);
    CHECK(solvers::IsSuccess(s.result.status));
    CHECK(s.result.max_constraint_violation < 1e-8);
    CHECK(std::abs(s.error) < c.objective_tolerance);
    CHECK(s.error > 0.0);  // Constant controls on a coarse mesh cannot beat the optimum.
  }
}

TEST_CASE("MultipleShooting: lq-scalar with linear controls reaches tanh(1)/2 within 1e-6") {
  // J = tanh(1) x0^2 / 2 (Riccati, x0 = 1).  20 intervals, piecewise-linear control; RK4 with
  // 8 steps and RKF78 with 2 steps per interval; measured relative errors 1.96e-9 and 1.95e-9
  // (the control is now second order: J's error is O(h^4); with constant controls the same
  // mesh gives 1.6e-4, see above).
  const double reference = std::tanh(1.0) / 2.0;
  for (const auto& options :
       {MultipleShootingOptions{.control = ShootingControl::kPiecewiseLinear},
        MultipleShootingOptions{.stepper = ShootingStepper::kRkf78,
                                .substeps = 2,
                                .control = ShootingControl::kPiecewiseLinear}}) {
    const Solved s = Solve("lq-scalar", 20, false, options);
    REQUIRE(solvers::IsSuccess(s.result.status));
    const double relative = std::abs(s.result.objective - reference) / reference;
    CHECK(relative < 1e-6);
  }
}

TEST_CASE("MultipleShooting: orbit-raising within 1e-4 of r(tf) = 1.5252777") {
  // Bryson and Ho (1975), sec. 2.5.  60 intervals, RK4 with 8 steps, piecewise-constant
  // control; measured relative error 4.45e-5 (it is O(h^2) from the constant control).
  const Solved s = Solve("orbit-raising", 60);
  REQUIRE(solvers::IsSuccess(s.result.status));
  const double relative = std::abs(s.error / s.problem->setup().reference->objective);
  CHECK(relative < 1e-4);
}

}  // namespace
}  // namespace ocplab::transcriptions
