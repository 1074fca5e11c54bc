// core/model_checks.h, core/linkage.h's CheckLinkage and CheckEvent, core/multiphase_problem.h's
// CheckMultiPhaseModel: which members count as declared by name, and that the correct models
// the checks must accept are evaluated as written.  The mistakes that must not compile, with their messages, are
// tests/compile_failures/ (ctest -R model_checks).
#include "ocplab/core/model_checks.h"

#include <catch2/catch.hpp>

#include <span>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/integral_constraints.h"
#include "ocplab/core/linkage.h"
#include "ocplab/core/multiphase_problem.h"
#include "tests/support/integrator.h"
#include "tests/support/model_setups.h"

namespace ocplab {
namespace {

using namespace model_checks;

PhaseSetup IntegratorSetup() {
  return test::FreeSetup({"x"}, {"u"}, {0.0, 0.0, 1.0, 1.0},
                         InitialGuess::Linear(0.0, 1.0, {0.0}, {1.0}, {0.0}, {0.0}));
}

/// x' = u, L = u^2 / 2 const, beside a non-const overload L = 100 u that a const model never
/// calls: an overload set with the expected signature is accepted.
struct ConstBesideNonConstCost : test::IntegratorDynamics {
  PhaseSetup Setup() const { return IntegratorSetup(); }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) {
    return 100 * u[0];
  }
};

/// x' = u and nothing else.
struct DynamicsOnly : test::IntegratorDynamics {
  PhaseSetup Setup() const { return IntegratorSetup(); }
};

// The kinds of declaration that count as a member named RunningCost or Derived.
struct NonConstTemplate {
  template <typename T>
  T RunningCost(const T& t, std::span<const T>, std::span<const T>, std::span<const T>) {
    return t;
  }
};
struct NonTemplate {
  double RunningCost(double t) const { return t; }
};
struct GenericNonConst final {
  auto RunningCost(const auto& t, auto, auto, auto) { return t; }
};
struct DataMember {
  double RunningCost = 0.0;
};
struct NonConstDerived {
  std::vector<DerivedValue> Derived(const Trajectory&) { return {}; }
};
struct NonStaticParameters {
  std::vector<ParameterSpec> Parameters() const { return {}; }
};

TEST_CASE("model_checks: a member of the name in any form counts as declared") {
  STATIC_REQUIRE(NamesRunningCost<NonConstTemplate>);
  STATIC_REQUIRE(NamesRunningCost<NonTemplate>);
  STATIC_REQUIRE(NamesRunningCost<GenericNonConst>);
  STATIC_REQUIRE(NamesRunningCost<DataMember>);
  STATIC_REQUIRE(NamesRunningCost<ConstBesideNonConstCost>);
  STATIC_REQUIRE(NamesDerived<NonConstDerived>);
  STATIC_REQUIRE(NamesParameters<NonStaticParameters>);
  // ... and none of them has the expected signature.
  STATIC_REQUIRE_FALSE(RunningCostFor<NonConstTemplate, double>);
  STATIC_REQUIRE_FALSE(RunningCostFor<NonTemplate, double>);
  STATIC_REQUIRE_FALSE(RunningCostFor<GenericNonConst, double>);
  STATIC_REQUIRE_FALSE(RunningCostFor<DataMember, double>);
  STATIC_REQUIRE_FALSE(HasDerived<NonConstDerived>);
  STATIC_REQUIRE_FALSE(ParametersFor<NonStaticParameters>);
  STATIC_REQUIRE_FALSE(NamesRunningCost<DynamicsOnly>);
  STATIC_REQUIRE_FALSE(NamesDerived<DynamicsOnly>);
  STATIC_REQUIRE_FALSE(NamesParameters<DynamicsOnly>);
}

TEST_CASE("model_checks: a const member beside a non-const overload is the one evaluated") {
  STATIC_REQUIRE(CheckModel<ConstBesideNonConstCost>());
  const AutoDiffProblem<ConstBesideNonConstCost> problem("overloads", ConstBesideNonConstCost{},
                                                         ParameterValues({}));
  REQUIRE(problem.has_running_cost());
  const std::vector<double> z{0.5, 3.0, 0.25};  // x, u, t
  std::vector<double> values(2);
  problem.PointValues(z, values);
  CHECK(values[0] == 3.0);  // x' = u
  CHECK(values[1] == 4.5);  // L = u^2 / 2, not 100 u
}

TEST_CASE("model_checks: members a wrapper's requires-clauses leave out count as absent") {
  using Wrapped = WithIntegrals<DynamicsOnly, test::AreaUnderX>;
  STATIC_REQUIRE_FALSE(NamesRunningCost<Wrapped>);
  STATIC_REQUIRE_FALSE(NamesPathConstraints<Wrapped>);
  STATIC_REQUIRE_FALSE(NamesTerminalCost<Wrapped>);
  STATIC_REQUIRE_FALSE(NamesBoundaryConstraints<Wrapped>);
  STATIC_REQUIRE_FALSE(NamesDerived<Wrapped>);
  STATIC_REQUIRE(CheckModel<Wrapped>());
  const AutoDiffProblem<Wrapped> problem(
      "area", Wrapped(DynamicsOnly{}, test::AreaUnderX{}, Bounds::Fixed({0.5})), ParameterValues({}));
  CHECK_FALSE(problem.has_running_cost());
  CHECK_FALSE(problem.has_terminal_cost());
  const std::vector<double> z{0.5, 0.0, 3.0, 0.25};  // x, q, u, t
  std::vector<double> values(3);
  problem.PointValues(z, values);
  CHECK(values[0] == 3.0);  // x' = u
  CHECK(values[1] == 0.5);  // q' = x
  CHECK(values[2] == 0.0);  // no running cost
}

/// c = x_b - x_a, and an event c = x: both const, as CheckLinkage and CheckEvent expect.
struct Continuity {
  static constexpr LinkageDimensions kDimensions{
      .states_before = 1, .states_after = 1, .constraints = 1};
  template <typename T>
  void Linkage(const T&, std::span<const T> x_a, const T&, std::span<const T> x_b,
               std::span<const T>, std::span<const T>, std::span<T> c) const {
    c[0] = x_b[0] - x_a[0];
  }
};
struct AtZero {
  static constexpr EventDimensions kDimensions{.states = 1, .constraints = 1};
  template <typename T>
  void Event(const T&, std::span<const T> x, std::span<const T>, std::span<T> c) const {
    c[0] = x[0];
  }
};
struct NonConstAtZero {
  static constexpr EventDimensions kDimensions{.states = 1, .constraints = 1};
  template <typename T>
  void Event(const T&, std::span<const T> x, std::span<const T>, std::span<T> c) {
    c[0] = x[0];
  }
};

TEST_CASE("model_checks: a linkage and an event of the expected signatures are accepted") {
  STATIC_REQUIRE(CheckLinkage<Continuity>());
  STATIC_REQUIRE(CheckEvent<AtZero>());
  STATIC_REQUIRE_FALSE(linkage_checks::EventFor<NonConstAtZero, double>);
  const std::vector<double> w{0.0, 1.5, 0.0, 4.0};  // t_a, x_a, t_b, x_b
  std::vector<double> c(1);
  MakeLinkageFunction(Continuity{})->Values(w, c);
  CHECK(c[0] == 2.5);
}

/// A multi-phase model of one phase.
struct OnePhase {
  MultiPhaseProblem Setup() const {
    MultiPhaseProblem problem;
    problem.AddPhase("only", DynamicsOnly{});
    return problem;
  }
};

TEST_CASE("model_checks: a model and a multi-phase model are told apart by kDimensions") {
  STATIC_REQUIRE(Model<DynamicsOnly>);
  STATIC_REQUIRE_FALSE(MultiPhaseModel<DynamicsOnly>);
  STATIC_REQUIRE(MultiPhaseModel<OnePhase>);
  STATIC_REQUIRE_FALSE(Model<OnePhase>);
  STATIC_REQUIRE(CheckMultiPhaseModel<OnePhase>());
  CHECK(OnePhase{}.Setup().num_phases() == 1);
}

}  // namespace
}  // namespace ocplab
