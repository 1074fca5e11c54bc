#include "ocplab/core/dependency_tracer.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/multiphase_problem.h"
#include "tests/support/registered_problems.h"

namespace ocplab {
namespace {

using Tr = sparsity::Tracer<3>;

/// The (j, k) pairs of a traced value's Hessian set, as a 3 x 3 0/1 matrix, row-major.
std::vector<int> Couples(const Tr& t) {
  std::vector<int> m;
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) m.push_back(t.couples[j][k] ? 1 : 0);
  }
  return m;
}

TEST_CASE("Tracer: dependency and Hessian sets of the elementary operations") {
  const Tr a = Tr::Input(0.5, 0), b = Tr::Input(-2.0, 1), c = Tr::Input(3.0, 2);
  SECTION("linear combinations couple nothing") {
    const Tr v = 3.0 * a - b / 2.0 + 1.0;
    CHECK(v.depends.to_ulong() == 0b011);
    CHECK(Couples(v) == std::vector<int>(9, 0));
    CHECK(v.value == Approx(3.0 * 0.5 + 1.0 + 1.0));
  }
  SECTION("a product couples its factors, not each with itself") {
    const Tr v = a * b + c;
    CHECK(v.depends.to_ulong() == 0b111);
    CHECK(Couples(v) == std::vector<int>{0, 1, 0, 1, 0, 0, 0, 0, 0});
  }
  SECTION("a quotient also couples the divisor with itself") {
    const Tr v = a / b;
    CHECK(Couples(v) == std::vector<int>{0, 1, 0, 1, 1, 0, 0, 0, 0});
    CHECK(Couples(2.0 / c) == std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 1});
  }
  SECTION("a curved function of a sum couples every pair of its arguments") {
    using std::exp;
    const Tr v = exp(a + c);
    CHECK(v.depends.to_ulong() == 0b101);
    CHECK(Couples(v) == std::vector<int>{1, 0, 1, 0, 0, 0, 1, 0, 1});
    CHECK(v.value == Approx(std::exp(3.5)));
  }
  SECTION("two-argument functions") {
    CHECK(Couples(atan2(a, b)) == std::vector<int>{1, 1, 0, 1, 1, 0, 0, 0, 0});
    CHECK(Couples(pow(a, 2.0)) == std::vector<int>{1, 0, 0, 0, 0, 0, 0, 0, 0});
    const Tr m = fmax(a, b);  // piecewise linear: depends on both, no curvature
    CHECK(m.depends.to_ulong() == 0b011);
    CHECK(Couples(m) == std::vector<int>(9, 0));
    CHECK(m.value == 0.5);
  }
  SECTION("abs is piecewise linear, floor has no derivative") {
    CHECK(Couples(abs(a * a)) == std::vector<int>{1, 0, 0, 0, 0, 0, 0, 0, 0});
    CHECK(floor(a + b).depends.none());
  }
  SECTION("comparisons and ValueOf see the value") {
    CHECK(a < b * -1.0);
    CHECK(!(a > 1.0));
    CHECK(sparsity::ValueOf(c * c) == 9.0);
  }
}

/// f = [x1 exp(u), sin(x0) x0], L = u^2 / p, g = t x1: every rule of the tracer at once.
struct TracedModel {
  static constexpr Dimensions kDimensions{.states = 2, .controls = 1, .parameters = 1, .path = 1};
  PhaseSetup Setup() const {
    PhaseSetup setup;
    setup.state_names = {"x0", "x1"};
    setup.control_names = {"u"};
    setup.parameter_names = {"p"};
    setup.path_names = {"g"};
    setup.time = {0.0, 0.0, 1.0, 1.0};
    setup.state = Bounds::Free(2);
    setup.control = Bounds::Free(1);
    setup.parameter = Bounds::Free(1);
    setup.path = Bounds::Free(1);
    setup.guess = InitialGuess::Linear(0.0, 1.0, {0.1, 0.2}, {0.3, 0.4}, {0.5}, {0.6}, {2.0});
    return setup;
  }
  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    using std::exp;
    using std::sin;
    xdot[0] = x[1] * exp(u[0]);
    xdot[1] = sin(x[0]) * x[0];
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T> p) const {
    return u[0] * u[0] / p[0];
  }
  template <typename T>
  void PathConstraints(const T& t, std::span<const T> x, std::span<const T>, std::span<const T>,
                       std::span<T> g) const {
    g[0] = t * x[1];
  }
};

TEST_CASE("AutoDiffProblem traces the patterns of its model, derived by hand") {
  const AutoDiffProblem<TracedModel> problem("traced", TracedModel{}, ParameterValues({}));
  const DerivativePattern& pattern = problem.point_pattern();
  // z = [x0, x1, u, p, t]; outputs [f0, f1, L, g].
  CHECK(std::vector<int>(pattern.JacobianRow(0).begin(), pattern.JacobianRow(0).end()) ==
        std::vector<int>{1, 2});
  CHECK(std::vector<int>(pattern.JacobianRow(1).begin(), pattern.JacobianRow(1).end()) ==
        std::vector<int>{0});
  CHECK(std::vector<int>(pattern.JacobianRow(2).begin(), pattern.JacobianRow(2).end()) ==
        std::vector<int>{2, 3});
  CHECK(std::vector<int>(pattern.JacobianRow(3).begin(), pattern.JacobianRow(3).end()) ==
        std::vector<int>{1, 4});
  // Hessian: f0 (x1, u), (u, u); f1 (x0, x0); L (u, u), (u, p), (p, p); g (x1, t).
  std::vector<std::pair<int, int>> lower;
  for (const auto& [j, k] : pattern.HessianEntries()) {
    if (j >= k) lower.push_back({j, k});
  }
  CHECK(lower == std::vector<std::pair<int, int>>{{0, 0}, {2, 1}, {2, 2}, {3, 2}, {3, 3}, {4, 1}});
  CHECK(pattern.hessian_lower_nonzeros() == 6);
  CHECK(pattern.jacobian_nonzeros() == 7);
  // No terminal cost or boundary function: B = [0] has no derivative at all.
  CHECK(problem.boundary_pattern().jacobian_nonzeros() == 0);
  CHECK(problem.boundary_pattern().HessianEntries().empty());
}

/// The entries of a Jacobian (row-major, outputs x inputs) and a Hessian (inputs x inputs) that
/// are non-zero outside `pattern`.
int NonZerosOutside(const DerivativePattern& pattern, const std::vector<double>& jacobian,
                    const std::vector<double>& hessian) {
  const int m = pattern.outputs(), n = pattern.inputs();
  int outside = 0;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) outside += !pattern.jacobian(i, j) && jacobian[i * n + j] != 0.0;
  }
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < n; ++k) outside += !pattern.hessian(j, k) && hessian[j * n + k] != 0.0;
  }
  return outside;
}

TEST_CASE("Every registered problem's derivatives vanish outside its traced patterns") {
  // At random points around the guess, the dense AD Jacobian of F and Hessian of w . F (random
  // w) are exactly zero outside the patterns: the patterns hold every entry that is non-zero.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const ProblemRegistry registry = test::AllProblems();
  // A multi-phase problem's phases are problems of their own, each with its patterns.
  std::vector<std::pair<std::string, std::shared_ptr<const Problem>>> problems;
  for (const auto& entry : registry.entries()) {
    if (!entry.multiphase()) {
      problems.emplace_back(entry.name, std::shared_ptr<const Problem>(entry.MakePhase()));
      continue;
    }
    const std::shared_ptr<const MultiPhaseProblem> phases = entry.Make();
    for (int k = 0; k < phases->num_phases(); ++k) {
      problems.emplace_back(entry.name + " phase " + std::to_string(k),
                            std::shared_ptr<const Problem>(phases, &phases->phase(k)));
    }
  }
  for (const auto& [name, problem] : problems) {
    CAPTURE(name);
    const DerivativePattern& point = problem->point_pattern();
    const DerivativePattern& boundary = problem->boundary_pattern();
    const int n = problem->point_size(), m = problem->point_outputs();
    const int nw = problem->boundary_size(), mb = problem->boundary_outputs();
    const InitialGuess& guess = problem->setup().guess;
    const int nx = problem->dimensions().states, nu = problem->dimensions().controls;
    int outside = 0;
    for (int sample = 0; sample < 5; ++sample) {
      const double t = guess.t0 + (0.5 + 0.5 * unit(rng)) * (guess.tf - guess.t0);
      std::vector<double> z(n, 0.0);
      guess.at(t, std::span<double>(z.data(), nx), std::span<double>(z.data() + nx, nu));
      std::copy(guess.parameters.begin(), guess.parameters.end(), z.begin() + nx + nu);
      z[n - 1] = t;
      for (double& v : z) v *= 1.0 + 0.01 * unit(rng);
      std::vector<double> values(m), jacobian(m * n), weights(m), gradient(n), hessian(n * n);
      problem->PointJacobian(z, values, jacobian);
      for (double& w : weights) w = unit(rng);
      problem->PointHessian(z, weights, gradient, hessian);
      outside += NonZerosOutside(point, jacobian, hessian);
      std::vector<double> w(nw), b(mb), bj(mb * nw), bw(mb), bg(nw), bh(nw * nw);
      for (double& v : w) v = unit(rng) + 1.5;
      w[0] = 0.1;
      w[1 + nx] = 1.9;
      problem->BoundaryJacobian(w, b, bj);
      for (double& v : bw) v = unit(rng);
      problem->BoundaryHessian(w, bw, bg, bh);
      outside += NonZerosOutside(boundary, bj, bh);
    }
    CHECK(outside == 0);
    // And the patterns are structural, not dense (every registered problem has some zero).
    CHECK(point.jacobian_nonzeros() < m * n);
  }
}

}  // namespace
}  // namespace ocplab
