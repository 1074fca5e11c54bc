// Test model and checks shared by the tests of the local collocation methods (trapezoidal,
// Hermite-Simpson):
//   Ramp  x' = u on the fixed horizon [kT0, kTf] = [0.5, 2.5], minimise integral u dt, which
//         is x(tf) - x(t0) exactly; state scale 2 and control scale 3, so that the NLP's
//         scaling is part of every check.  For a chosen x(t) with u = x' the defects and the
//         quadrature error are the method's truncation errors, known in closed form.
// and the registered problems solved by Ipopt on uniform meshes: objective error against the
// reference, convergence order p from errors e(K) at K = 10, 20, 40, 80 intervals as
// log2(e(K) / e(2K)), and the independent verification of the trajectory (core/verification.h).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/verification.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/transcription.h"
#include "tests/support/integrator.h"
#include "tests/support/model_setups.h"
#include "tests/support/registered_problems.h"

namespace ocplab::test {

inline constexpr double kT0 = 0.5, kTf = 2.5, kStateScale = 2.0, kControlScale = 3.0;

/// x' = u on [kT0, kTf], L = u; scales kStateScale and kControlScale.
struct Ramp : IntegratorDynamics {
  static std::vector<ParameterSpec> Parameters() { return {}; }
  explicit Ramp(const ParameterValues&) {}
  PhaseSetup Setup() const {
    PhaseSetup setup = FreeSetup({"x"}, {"u"}, {kT0, kT0, kTf, kTf},
                                 InitialGuess::Linear(kT0, kTf, {0.0}, {1.0}, {0.0}, {0.0}));
    setup.scales.states = {kStateScale};
    setup.scales.controls = {kControlScale};
    return setup;
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return u[0];
  }
};

/// Ramp transcribed by a method on an uneven mesh of four intervals (built in place: the NLP
/// refers to the problem).
struct RampOnUnevenMesh {
  explicit RampOnUnevenMesh(const transcriptions::Transcription& method)
      : problem("ramp", Ramp(ParameterValues({})), ParameterValues({})),
        nlp(method.Transcribe(problem, mesh)) {}

  const AutoDiffProblem<Ramp> problem;
  const transcriptions::Mesh mesh{{0.0, 0.1, 0.35, 0.6, 1.0}, {}};
  const std::unique_ptr<transcriptions::TranscribedNlp> nlp;
};

/// The scaled NLP point of Ramp with x_j = x(t_j), u_j = u(t_j) at the node times t_j.
inline Eigen::VectorXd PointAt(const Nlp& nlp, const std::vector<double>& times,
                               const std::function<double(double)>& x,
                               const std::function<double(double)>& u) {
  Eigen::VectorXd point(nlp.num_variables());
  for (size_t j = 0; j < times.size(); ++j) {
    point[2 * j] = x(times[j]) / kStateScale;
    point[2 * j + 1] = u(times[j]) / kControlScale;
  }
  return point;
}

/// The objective and the defects of an NLP point.
struct Evaluated {
  double objective;
  Eigen::VectorXd defects;  ///< Physical units (times kStateScale).
};

/// The objective and defects at `point` (both REQUIREd to evaluate).
inline Evaluated Evaluate(const Nlp& nlp, const Eigen::VectorXd& point) {
  auto work = nlp.MakeWorkspace();
  Evaluated e{0.0, Eigen::VectorXd(nlp.num_constraints())};
  REQUIRE(nlp.Objective(AsSpan(point), *work, e.objective));
  REQUIRE(nlp.Constraints(AsSpan(point), *work, AsSpan(e.defects)));
  e.defects *= kStateScale;
  return e;
}

/// Checks the trajectory's state and control against x(t) and u(t) at 41 equispaced times of
/// [kT0, kTf], each to a relative 1e-14.
inline void CheckTrajectoryFollows(const Trajectory& trajectory,
                                   const std::function<double(double)>& x,
                                   const std::function<double(double)>& u) {
  std::vector<double> xs(1), us(1);
  for (int i = 0; i <= 40; ++i) {
    const double t = kT0 + (kTf - kT0) * i / 40.0;
    trajectory.State(t, xs);
    trajectory.Control(t, us);
    CHECK(xs[0] == Approx(x(t)).epsilon(1e-14));
    CHECK(us[0] == Approx(u(t)).epsilon(1e-14));
  }
}

/// A registered problem solved by Ipopt on a uniform mesh, with its trajectory and report.
struct Solved {
  std::unique_ptr<Problem> problem;
  std::unique_ptr<transcriptions::TranscribedNlp> nlp;
  solvers::SolverResult result;
  Trajectory trajectory;
  VerificationReport report;
  double error = 0.0;  ///< objective - reference
};

/// The registered problem `name` transcribed by `method` on `intervals` uniform intervals and
/// solved by Ipopt to `tolerance` (also the constraint tolerance).
inline Solved Solve(const transcriptions::Transcription& method, const std::string& name,
                    int intervals, double tolerance = 1e-8) {
  Solved s;
  s.problem = MakeRegisteredProblem(name);
  s.nlp = method.Transcribe(*s.problem, transcriptions::Mesh::Uniform(intervals));
  solvers::SolverOptions options;
  options.tolerance = tolerance;
  options.constraint_tolerance = tolerance;
  s.result = solvers::MakeSolver("ipopt")->Solve(*s.nlp, options);
  s.trajectory = s.nlp->Recover(AsSpan(s.result.x));
  s.report = Verify(*s.problem, s.trajectory);
  REQUIRE(s.problem->setup().reference.has_value());
  s.error = s.result.objective - s.problem->setup().reference->objective;
  return s;
}

/// Checks the convergence of the lq-scalar objective under `method`: the error at 10
/// intervals is `first_error` (to 0.2%) and each observed order lies in (low, high).
inline void CheckLqScalarOrder(const transcriptions::Transcription& method, double first_error,
                               double low, double high) {
  std::vector<double> errors;
  for (const int intervals : {10, 20, 40, 80}) {
    const Solved s = Solve(method, "lq-scalar", intervals, 1e-10);
    REQUIRE(solvers::IsSuccess(s.result.status));
    errors.push_back(std::abs(s.error));
  }
  CHECK(errors[0] == Approx(first_error).epsilon(2e-3));
  for (size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    CAPTURE(i, order);
    CHECK(order > low);
    CHECK(order < high);
  }
}

/// A validation problem, its mesh and the tolerances it must meet.
struct ReferenceCase {
  std::string name;
  int intervals;
  /// overshoot: the interpolated solution's violation on the dense grid (between nodes).
  double objective_tolerance, state_tolerance, overshoot_tolerance, boundary_tolerance;
};

/// Checks each case solved by `method` (Solve, tolerance 1e-8): converged, constraint and
/// node violations within Ipopt's bound relaxation, |J - J_ref| and the verification report
/// within the case's bounds.
inline void CheckReferences(const transcriptions::Transcription& method,
                            const std::vector<ReferenceCase>& cases) {
  for (const ReferenceCase& c : cases) {
    CAPTURE(c.name);
    const Solved s = Solve(method, c.name, c.intervals);
    CHECK(s.result.status == solvers::SolverStatus::kConverged);
    // At the nodes, at most Ipopt's bound relaxation: it relaxes each bound by
    // bound_relax_factor max(1, |bound|) = 1e-8 max(1, |bound|) (the largest active bound
    // here is Goddard's T_max = 3.5) and returns the point it converged on; the verification
    // judges it relative to the bounded quantity's normaliser (core/verification.h), the
    // smallest of which is Bryson-Denham's x <= l: 1e-8 / l = 9e-8.
    constexpr double kRelaxation = 1e-8 * 3.5 * 1.001;
    CHECK(s.result.max_constraint_violation <= kRelaxation);
    CHECK(s.report.max_path_violation <= 1e-8 * 9.0 * 1.001);
    CHECK(std::abs(s.error) < c.objective_tolerance);
    CHECK(s.report.max_relative_state_error < c.state_tolerance);
    CHECK(s.report.max_interpolation_overshoot < c.overshoot_tolerance);
    CHECK(s.report.max_boundary_violation < c.boundary_tolerance);
  }
}

}  // namespace ocplab::test
