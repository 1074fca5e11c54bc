// core/multiphase_problem.h, core/linkage.h, core/endpoint_function.h: bad input refused as
// it is added, with a one-line message naming the item; the endpoint functions' derivatives
// (automatic differentiation and the closed forms) against central differences.
#include "ocplab/core/multiphase_problem.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/problem_registry.h"
#include "ocplab/problems/formation/impulse_multiphase.h"
#include "ocplab/problems/geo/ns_targeting_multiphase.h"
#include "ocplab/problems/validation/launch_ascent.h"
#include "ocplab/problems/validation/validation_problems.h"
#include "tests/support/derivative_checks.h"
#include "tests/support/refusal.h"

namespace ocplab {
namespace {

using test::CheckNamesOnOneLine;
using test::Refusal;

/// x' = u on [0, 1] with nx states.
template <int Nx>
class Integrator {
 public:
  static constexpr Dimensions kDimensions{.states = Nx, .controls = 1};
  PhaseSetup Setup() const {
    PhaseSetup setup;
    for (int i = 0; i < Nx; ++i) {
      setup.state_names.push_back("x");
      setup.state_names.back() += std::to_string(i);
    }
    setup.control_names = {"u"};
    setup.state = Bounds::Free(Nx);
    setup.control = Bounds::Free(1);
    setup.guess = InitialGuess::Linear(0.0, 1.0, std::vector<double>(Nx, 0.0),
                                       std::vector<double>(Nx, 0.0), {0.0}, {0.0});
    return setup;
  }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    for (int i = 0; i < Nx; ++i) xdot[i] = u[0];
  }
};

/// A linkage declared for 3 states on each side.
class ThreeStateLinkage {
 public:
  static constexpr LinkageDimensions kDimensions{
      .states_before = 3, .states_after = 3, .statics = 1, .constraints = 1};
  template <typename T>
  void Linkage(const T&, std::span<const T> x_a, const T&, std::span<const T> x_b,
               std::span<const T> s, std::span<const T>, std::span<T> c) const {
    c[0] = x_b[0] - x_a[0] * s[0];
  }
};

class OneStateEvent {
 public:
  static constexpr EventDimensions kDimensions{.states = 1, .constraints = 1};
  template <typename T>
  void Event(const T&, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    c[0] = x[0];
  }
};

MultiPhaseProblem TwoPhases() {
  MultiPhaseProblem problem;
  problem.AddPhase("first", Integrator<2>{});
  problem.AddPhase("second", Integrator<2>{});
  problem.AddPhase("wide", Integrator<3>{});
  return problem;
}

/// Jacobian and Hessian of weights . c of an endpoint function against central differences
/// (step 1e-6 max(1, |w|), and second differences of the Jacobian for the Hessian).
void CheckDerivatives(const EndpointFunction& f, const std::vector<double>& w, double tolerance) {
  const int n = f.inputs(), m = f.outputs();
  std::vector<double> c(m), jacobian(m * n), weights(m), gradient(n), hessian(n * n);
  for (int i = 0; i < m; ++i) weights[i] = 0.3 + 0.4 * i;
  f.Jacobian(w, c, jacobian);
  f.Hessian(w, weights, gradient, hessian);
  std::vector<double> values(m);
  f.Values(w, values);
  for (int i = 0; i < m; ++i) CHECK(values[i] == Approx(c[i]).margin(1e-14));
  Eigen::MatrixXd fd_jacobian(m, n), fd_hessian(n, n);
  for (int a = 0; a < n; ++a) {
    const double h = 1e-6 * std::max(1.0, std::abs(w[a]));
    std::vector<double> plus = w, minus = w, cp(m), cm(m), jp(m * n), jm(m * n);
    plus[a] += h;
    minus[a] -= h;
    f.Jacobian(plus, cp, jp);
    f.Jacobian(minus, cm, jm);
    for (int i = 0; i < m; ++i) fd_jacobian(i, a) = (cp[i] - cm[i]) / (2 * h);
    for (int b = 0; b < n; ++b) {
      double s = 0.0;
      for (int i = 0; i < m; ++i) s += weights[i] * (jp[i * n + b] - jm[i * n + b]) / (2 * h);
      fd_hessian(a, b) = s;
    }
  }
  for (int a = 0; a < n; ++a) {
    double g = 0.0;
    for (int i = 0; i < m; ++i) g += weights[i] * jacobian[i * n + a];
    CHECK(gradient[a] == Approx(g).margin(1e-12 * (1.0 + std::abs(g))));
  }
  CAPTURE(n, m);
  CHECK(test::RelativeError(test::AsMatrix(jacobian, m, n), fd_jacobian) < tolerance);
  CHECK(test::RelativeError(test::AsMatrix(hessian, n, n), fd_hessian) < tolerance);
}

}  // namespace

TEST_CASE("multiphase_problem: a linkage naming a phase that does not exist is refused") {
  MultiPhaseProblem problem = TwoPhases();
  CheckNamesOnOneLine(Refusal([&] { problem.Link("first", "third"); }),
               {"linkage to", "'third'", "first, second, wide"});
  CheckNamesOnOneLine(Refusal([&] { problem.Link(0, 7); }), {"linkage to", "phase 7", "[0, 2]"});
  CheckNamesOnOneLine(Refusal([&] { problem.Link(-1, 1); }), {"linkage from", "phase -1"});
  CheckNamesOnOneLine(Refusal([&] { problem.AddEvent("none", PhaseEnd::kStart, OneStateEvent{},
                                              Bounds::Fixed({0.0})); }),
               {"event", "'none'"});
  CheckNamesOnOneLine(Refusal([&] { problem.Link("first", "first"); }), {"itself"});
  CHECK(problem.linkages().empty());
}

TEST_CASE("multiphase_problem: inconsistent dimensions are refused") {
  MultiPhaseProblem problem = TwoPhases();
  CheckNamesOnOneLine(Refusal([&] { problem.Link("second", "wide"); }),
               {"linkage second -> wide", "2 states -> 3 states"});
  CheckNamesOnOneLine(Refusal([&] {
                 problem.Link("first", "second", ThreeStateLinkage{}, Bounds::Fixed({0.0}), {},
                              {0});
               }),
               {"kDimensions states 3 -> 3", "2 -> 2"});
  CheckNamesOnOneLine(Refusal([&] {
                 problem.AddEvent("first", PhaseEnd::kEnd, OneStateEvent{}, Bounds::Fixed({0.0}));
               }),
               {"event at the end of first", "kDimensions states 1", "2 states"});
  CheckNamesOnOneLine(Refusal([&] {
                 problem.Link("first", "second", {Jump{.name = "dv", .components = {2}}});
               }),
               {"jump dv components", "2", "[0, 1]"});
  CheckNamesOnOneLine(Refusal([&] {
                 problem.Link("first", "second",
                              {Jump{.name = "dv", .components = {1}, .bounds = Bounds::Free(2)}});
               }),
               {"jump dv bounds", "2 entries", "1 entries"});
  CheckNamesOnOneLine(Refusal([&] { problem.Start("first", {0.0, 0.0, 0.0}, {}); }),
               {"start of first state", "3 entries", "2"});
  CheckNamesOnOneLine(Refusal([&] { problem.BindParameter("first", 0, 0); }),
               {"parameter binding of phase first", "it has none"});
  CheckNamesOnOneLine(Refusal([&] { problem.AddStatic({.name = "s", .lower = 2.0, .upper = 1.0}); }),
               {"static parameter s", "lower <= upper"});
  CheckNamesOnOneLine(Refusal([&] { problem.AddPhase("first", Integrator<1>{}); }),
               {"phase name", "first"});
  // Counts that do not match what a linkage declares.
  MultiPhaseProblem wide;
  wide.AddPhase("a", Integrator<3>{});
  wide.AddPhase("b", Integrator<3>{});
  CheckNamesOnOneLine(Refusal([&] { wide.Link("a", "b", ThreeStateLinkage{}, Bounds::Fixed({0.0})); }),
               {"statics", "0 indices", "1"});
  wide.AddStatic({.name = "gain", .guess = 1.0});
  CheckNamesOnOneLine(Refusal([&] {
                 wide.Link("a", "b", ThreeStateLinkage{}, Bounds::Fixed({0.0, 0.0}), {}, {0});
               }),
               {"bounds", "2 entries", "1 entries"});
  CheckNamesOnOneLine(Refusal([&] {
                 wide.Link("a", "b", ThreeStateLinkage{}, Bounds::Fixed({0.0}),
                           {Jump{.name = "dv", .components = {0}}}, {0});
               }),
               {"jumps", "1 components", "0"});
  CheckNamesOnOneLine(Refusal([&] { wide.Link("a", "b", ThreeStateLinkage{}, Bounds::Fixed({0.0}), {},
                                       {3}); }),
               {"statics", "3", "[0, 0]"});
  CHECK_NOTHROW(wide.Link("a", "b", ThreeStateLinkage{}, Bounds::Fixed({0.0}), {}, {0}));
  CHECK(wide.linkages().size() == 1);
}

TEST_CASE("multiphase_problem: continuity with jumps is t_b = t_a, x_b = x_a + E dv") {
  MultiPhaseProblem problem = TwoPhases();
  Jump jump{.name = "dv", .components = {1}, .cost = JumpCost::kSquaredNorm, .weight = 2.0};
  problem.Link("first", "second", {jump});
  REQUIRE(problem.linkages().size() == 1);
  REQUIRE(problem.jumps().size() == 1);
  REQUIRE(problem.globals().size() == 1);
  CHECK(problem.globals()[0].name == "dv.x1");
  // Terms: the linkage (3 rows), the jump's cost.
  REQUIRE(problem.terms().size() == 2);
  const EndpointTerm& linkage = problem.terms()[0];
  CHECK(linkage.function->affine());
  // w = [t_a, x_a0, x_a1, t_b, x_b0, x_b1, dv].
  const std::vector<double> w = {0.5, 1.0, 2.0, 0.5, 1.0, 2.25, 0.25};
  std::vector<double> c(3);
  linkage.function->Values(w, c);
  CHECK(c == std::vector<double>{0.0, 0.0, 0.0});
  std::vector<double> cost(1);
  problem.terms()[1].function->Values(std::vector<double>{0.25}, cost);
  CHECK(cost[0] == Approx(2.0 * 0.0625));
  CHECK(problem.terms()[1].objective);
}

TEST_CASE("multiphase_problem: linkage and event derivatives against finite differences") {
  // The launch's stage separation, formation keeping's impulse and energy matching, GEO's
  // right-ascension burn: automatic differentiation through core/linkage.h.
  const auto separation = MakeLinkageFunction(problems::validation::StageSeparation(13680.0));
  std::vector<double> w(separation->inputs());
  for (size_t a = 0; a < w.size(); ++a) w[a] = 1.0 + 0.37 * a;
  // c holds the dry mass (1.4e4): rounding of the differences is about eps 1.4e4 / h = 2e-7.
  CheckDerivatives(*separation, w, 1e-6);

  const auto impulse = MakeLinkageFunction(problems::formation::ImpulseLinkage{});
  std::vector<double> v(impulse->inputs());
  for (size_t a = 0; a < v.size(); ++a) v[a] = std::sin(1.0 + a);
  CheckDerivatives(*impulse, v, 1e-8);

  const auto energy = MakeEventFunction(problems::formation::EnergyMatchingEvent{});
  // Chief at 8000 km, deputy 8 km away: w = [t, r_c, v_c, rho, rho'].
  const std::vector<double> state = {0.0,  6000.0, 4000.0, 3000.0, -4.0, 5.0, 2.0,
                                     3.0,  -2.0,   5.0,    1e-3,   2e-3, -4e-3};
  // Central differences on positions of 6000 km (steps of 6 m): truncation about 1e-7.
  CheckDerivatives(*energy, state, 1e-6);

  const auto burn = MakeLinkageFunction(problems::geo::NormalBurnLinkage(0.3, 6.3, 0.01));
  CheckDerivatives(*burn, {0.4, 0.1, -0.2, 0.4, 0.11, -0.19, 1.5}, 1e-8);
}

TEST_CASE("multiphase_problem: the jump costs' closed forms against finite differences") {
  const std::vector<double> dv = {0.3, -0.4, 1.2};
  CheckDerivatives(JumpCostFunction(3, JumpCost::kSquaredNorm, 0.7, 1e-9), dv, 1e-8);
  CheckDerivatives(JumpCostFunction(3, JumpCost::kNorm, 0.7, 1e-9), dv, 1e-8);
  std::vector<double> c(1);
  JumpCostFunction(3, JumpCost::kNorm, 2.0, 1e-9).Values(dv, c);
  CHECK(c[0] == Approx(2.0 * 1.3).epsilon(1e-15));  // |(0.3, -0.4, 1.2)| = 1.3
  const AffineEndpointFunction affine(2, {1.0, -2.0, 0.5, 0.0}, {3.0, -1.0});
  CheckDerivatives(affine, {0.2, 0.7}, 1e-9);
  CHECK(affine.DependsOn(0, 1));
  CHECK_FALSE(affine.DependsOn(1, 1));
}

TEST_CASE("multiphase_problem: the registry builds multi-phase entries and tells them apart") {
  const ProblemRegistry registry = problems::validation::ValidationProblems();
  const ProblemEntry& three = registry.Find("bryson-denham-3-phase");
  REQUIRE(three.multiphase());
  const auto problem = three.Make({"l=0.1"});
  CHECK(problem->name() == "bryson-denham-3-phase");
  CHECK(problem->num_phases() == 3);
  CHECK(problem->phase_name(1) == "boundary-arc");
  // 4/(9 l), Bryson and Ho (1975), sec. 3.11.
  CHECK(problem->reference->objective == Approx(4.0 / 0.9));
  CheckNamesOnOneLine(Refusal([&] { three.MakePhase(); }), {"problem", "bryson-denham-3-phase"});
  // A single-phase entry is its one-phase problem: its name, parameters, reference and
  // objective scale.
  const auto single = registry.Find("bryson-denham").Make({"l=0.1"});
  CHECK(single->num_phases() == 1);
  CHECK(single->name() == "bryson-denham");
  CHECK(single->phase_name(0) == "bryson-denham");
  CHECK(single->parameters().Real("l") == 0.1);
  CHECK(single->reference->objective == Approx(4.0 / 0.9));
  CHECK(single->objective_scale == single->phase(0).setup().scales.objective);
  CHECK(single->terms().empty());
  CheckNamesOnOneLine(Refusal([&] { three.Make({"l=0.5"}); }), {"parameter l", "0.5"});
}

}  // namespace ocplab
