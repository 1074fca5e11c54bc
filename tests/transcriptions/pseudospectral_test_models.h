// Test models and checks shared by the pseudospectral transcription tests (lgl, lgr):
//   PolynomialRates  x0' = u, x1' = s^k with s = (t - 1.25) / 0.75 on [0.5, tf], tf free, whose
//                    exact solution has a chosen polynomial degree (PolynomialSolution), so
//                    that a method's defects vanish up to its degree of exactness and no
//                    further;
//   Everything       nonlinear f, L, g, Phi and b in x, u, p and t, free t0 and tf and
//                    non-unit scales: every term the NLP derivatives touch, checked against
//                    central differences (CheckNlpDerivatives);
// and the objective error |J - J_ref| of an Ipopt solution of a registered problem: exponential
// convergence on lq-scalar as the points of one interval grow, and the references reached on
// meshes of a few intervals (with breaks at Bryson-Denham's junctions, where its control has
// kinks, the exact solution is piecewise polynomial).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/finite_difference.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/collocation_program.h"
#include "ocplab/transcriptions/transcription.h"
#include "tests/support/derivative_checks.h"
#include "tests/support/model_setups.h"
#include "tests/support/registered_problems.h"

namespace ocplab::test {

/// x0' = u, x1' = s^k with s = (t - 1.25) / 0.75 on [0.5, tf], tf free: x0 is whatever
/// polynomial u integrates to and x1 = 0.75 s^(k+1) / (k+1), so that the exact solution has a
/// chosen degree; s in [-1, 1] for tf = 2 keeps the values of order one.
struct PolynomialRates {
  static constexpr Dimensions kDimensions{.states = 2, .controls = 1};
  static std::vector<ParameterSpec> Parameters() {
    return {ParameterSpec::Integer("k", 1, 0, 30, "degree of x1'")};
  }
  explicit PolynomialRates(const ParameterValues& values) : k(values.Integer("k")) {}
  PhaseSetup Setup() const {
    return FreeSetup({"x0", "x1"}, {"u"}, {0.5, 0.5, 1.0, 3.0},
                     InitialGuess::Linear(0.5, 2.0, {0.0, 0.0}, {1.0, 1.0}, {0.0}, {0.0}));
  }
  template <typename T>
  void Dynamics(const T& t, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
    xdot[1] = T{} + 1.0;
    for (int i = 0; i < k; ++i) xdot[1] *= (t - 1.25) / 0.75;
  }
  int k;
};

/// The exact solution of PolynomialRates with x0 of degree d at time t: (x0, x1, u).
inline std::array<double, 3> PolynomialSolution(int d, int k, double t) {
  const double s = (t - 1.25) / 0.75;
  return {std::pow(s, d) - 2.0 * t, 0.75 * std::pow(s, k + 1) / (k + 1),
          d * std::pow(s, d - 1) / 0.75 - 2.0};
}

/// Every feature the NLP derivatives touch: nonlinear f, L, g, Phi, b in x, u, p and t, free
/// t0 and tf, and non-unit scales.
struct Everything {
  static constexpr Dimensions kDimensions = kEveryKindDimensions;
  static std::vector<ParameterSpec> Parameters() { return {}; }
  explicit Everything(const ParameterValues&) {}
  PhaseSetup Setup() const {
    PhaseSetup setup = EveryKindSetup(
        {{-10.0}, {10.0}}, {{-10.0}, {10.0}},
        InitialGuess::Linear(0.2, 2.0, {0.5, -0.3}, {1.2, 0.4}, {0.3}, {-0.6}, {0.8}));
    setup.scales = {{2.0, 0.5}, {3.0}, {1.5}, 2.0, 4.0};
    return setup;
  }
  template <typename T>
  void Dynamics(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p,
                std::span<T> xdot) const {
    using std::cos;
    using std::sin;
    xdot[0] = x[1] * sin(u[0]) + p[0] * t;
    xdot[1] = -x[0] * x[1] + cos(t * u[0]);
  }
  template <typename T>
  T RunningCost(const T& t, std::span<const T> x, std::span<const T> u,
                std::span<const T> p) const {
    using std::exp;
    return x[0] * x[0] * u[0] + exp(0.3 * x[1]) + p[0] * t * t;
  }
  template <typename T>
  void PathConstraints(const T& t, std::span<const T> x, std::span<const T> u,
                       std::span<const T>, std::span<T> g) const {
    g[0] = x[0] * u[0] + t * t;
  }
  template <typename T>
  T TerminalCost(const T& t0, std::span<const T> x0, const T& tf, std::span<const T> xf,
                 std::span<const T> p) const {
    return tf * xf[0] * xf[0] + p[0] * p[0] + t0 * x0[1];
  }
  template <typename T>
  void BoundaryConstraints(const T&, std::span<const T> x0, const T& tf, std::span<const T> xf,
                           std::span<const T>, std::span<T> b) const {
    b[0] = x0[0] + xf[1] * tf;
  }
};

/// The model M as a problem, with the parameter k (PolynomialRates) set to `k`.
template <typename M>
AutoDiffProblem<M> MakeProblem(int k = 0) {
  ParameterValues values(M::Parameters());
  if (!M::Parameters().empty()) values.Set("k", std::to_string(k));
  return AutoDiffProblem<M>("test", M(values), values);
}

/// The NLP point of PolynomialSolution(d, k, t) at the nodes, tf = 2 (unit scales).
inline Eigen::VectorXd PolynomialPoint(const transcriptions::CollocationProgram& nlp, int d,
                                       int k) {
  Eigen::VectorXd x(nlp.num_variables());
  int column = 0;
  for (int j = 0; j < nlp.scheme().num_nodes(); ++j) {
    const auto [x0, x1, u] = PolynomialSolution(d, k, 0.5 + 1.5 * nlp.scheme().tau[j]);
    x[column++] = x0;
    x[column++] = x1;
    if (nlp.scheme().evaluated[j]) x[column++] = u;
  }
  x[column++] = 2.0;
  REQUIRE(column == nlp.num_variables());
  return x;
}

/// The largest defect |c|_inf of the NLP at x.
inline double MaxDefect(const transcriptions::CollocationProgram& nlp, const Eigen::VectorXd& x) {
  auto work = nlp.MakeWorkspace();
  Eigen::VectorXd c(nlp.num_constraints());
  REQUIRE(nlp.Constraints(AsSpan(x), *work, AsSpan(c)));
  return c.lpNorm<Eigen::Infinity>();
}

/// |J - J_ref|: the objective of the Ipopt solution (REQUIREd to converge) of `problem`
/// transcribed by `method` on `mesh`, against the problem's reference.
inline double ObjectiveError(const transcriptions::Transcription& method, const Problem& problem,
                             const transcriptions::Mesh& mesh) {
  const auto nlp = method.Transcribe(problem, mesh);
  const solvers::SolverResult result = solvers::MakeSolver("ipopt")->Solve(*nlp, {});
  REQUIRE(solvers::IsSuccess(result.status));
  return std::abs(result.objective * problem.setup().scales.objective -
                  problem.setup().reference->objective);
}

/// Checks the convergence of lq-scalar by `method` on one interval of n points: for
/// n = first_n..first_n + 4 the error exceeds `first_error` at first and then falls by more
/// than `factor` per point; at n = 8, 12 and 20 it is below 1e-13 (rounding).
inline void CheckExponentialConvergence(const transcriptions::Transcription& method, int first_n,
                                        double factor, double first_error) {
  using transcriptions::Mesh;
  const auto problem = MakeRegisteredProblem("lq-scalar");
  std::vector<double> errors;
  for (int n = first_n; n <= first_n + 4; ++n) {
    errors.push_back(ObjectiveError(method, *problem, Mesh::Uniform(1, n)));
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    INFO("n = " << i + first_n);
    CHECK(errors[i] < errors[i - 1] / factor);
  }
  CHECK(errors.front() > first_error);
  for (int n : {8, 12, 20}) {
    INFO("n = " << n);
    CHECK(ObjectiveError(method, *problem, Mesh::Uniform(1, n)) < 1e-13);
  }
}

/// Bounds on |J - J_ref| for CheckMultiIntervalReferences, one per problem and mesh.
struct MultiIntervalTolerances {
  double lq_scalar;                   ///< Breaks {0, 0.3, 1}, degrees {5, 8}.
  double brachistochrone;             ///< Breaks {0, 0.4, 1}, degrees {8, 12}.
  double bryson_denham_at_junctions;  ///< Breaks {0, 1/3, 2/3, 1}, degrees {6, 4, 6}.
  double bryson_denham_uniform;       ///< 8 uniform intervals of 6 points.
};

/// Checks that lq-scalar, brachistochrone and Bryson-Denham (l = 1/9, J = 4) transcribed by
/// `method` on multi-interval meshes reach their references within `tolerances`.
inline void CheckMultiIntervalReferences(const transcriptions::Transcription& method,
                                         const MultiIntervalTolerances& tolerances) {
  using transcriptions::Mesh;
  CHECK(ObjectiveError(method, *MakeRegisteredProblem("lq-scalar"),
                       Mesh{{0.0, 0.3, 1.0}, {5, 8}}) < tolerances.lq_scalar);
  CHECK(ObjectiveError(method, *MakeRegisteredProblem("brachistochrone"),
                       Mesh{{0.0, 0.4, 1.0}, {8, 12}}) < tolerances.brachistochrone);
  const auto bryson = MakeRegisteredProblem("bryson-denham");
  CHECK(ObjectiveError(method, *bryson, Mesh{{0.0, 1.0 / 3, 2.0 / 3, 1.0}, {6, 4, 6}}) <
        tolerances.bryson_denham_at_junctions);
  CHECK(ObjectiveError(method, *bryson, Mesh::Uniform(8, 6)) < tolerances.bryson_denham_uniform);
}

/// Checks the gradient, Jacobian and Hessian of Everything transcribed by `method` against
/// central differences at a perturbed initial point, on one interval of 6 nodes and on two of
/// 4 and 5: |D - D_fd|_inf < tol max(1, |D|_inf) with tol 1e-8 (1e-7 for the Hessian).
inline void CheckNlpDerivatives(const transcriptions::Transcription& method) {
  using transcriptions::Mesh;
  const auto problem = MakeProblem<Everything>();
  for (const Mesh& mesh : {Mesh::Uniform(1, 6), Mesh{{0.0, 0.4, 1.0}, {4, 5}}}) {
    INFO("intervals = " << mesh.intervals());
    const auto nlp = method.Transcribe(problem, mesh);
    const int m = nlp->num_constraints();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-0.2, 0.2);
    Eigen::VectorXd x = nlp->initial_point(), lambda(m);
    for (double& v : x) v += uniform(random);
    for (double& v : lambda) v = 5.0 * uniform(random);
    auto work = nlp->MakeWorkspace();
    const NlpDerivatives d = EvaluateWithFiniteDifferences(*nlp, AsSpan(x), 0.7, AsSpan(lambda),
                                                           *work);
    CHECK((d.gradient - d.fd_gradient).lpNorm<Eigen::Infinity>() <
          1e-8 * std::max(1.0, d.gradient.lpNorm<Eigen::Infinity>()));
    CHECK((d.jacobian - d.fd_jacobian).lpNorm<Eigen::Infinity>() <
          1e-8 * std::max(1.0, d.jacobian.lpNorm<Eigen::Infinity>()));
    CHECK((d.hessian - d.fd_hessian).lpNorm<Eigen::Infinity>() <
          1e-7 * std::max(1.0, d.hessian.lpNorm<Eigen::Infinity>()));
  }
}

}  // namespace ocplab::test
