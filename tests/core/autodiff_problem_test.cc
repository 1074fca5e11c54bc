#include "ocplab/core/autodiff_problem.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/finite_difference.h"
#include "tests/support/derivative_checks.h"
#include "tests/support/hand_boundary.h"
#include "tests/support/model_setups.h"
#include "tests/support/registered_problems.h"

namespace ocplab {
namespace {

using test::AsMatrix;
using test::RelativeError;

// ---- A hand model with known derivatives ----------------------------------------------------
// z = [x0, x1, u, p, t], k a parameter value (a plain double member):
//   f0 = sin(x0) u^2 + t x0,  f1 = k x1 p - exp(u),  L = u^2 / 2 + x0 x1 / 2.0,
//   g = x0^2 + pow(2.0, u) t.
// w = [t0, a0, a1, tf, b0, b1, p]:  Phi = tf b0^2,  b = b1 - cos(a0) p + t0 tf
// (tests/support/hand_boundary.h).
struct HandModel {
  static constexpr Dimensions kDimensions = test::kEveryKindDimensions;
  static std::vector<ParameterSpec> Parameters() {
    return {ParameterSpec::Real("k", 2.0, 0.0, 10.0, "", "gain")};
  }
  explicit HandModel(const ParameterValues& values) : k(values.Real("k")) {}

  PhaseSetup Setup() const {
    return test::EveryKindSetup(
        {{-kInfinity}, {1.0}}, Bounds::Fixed({0.0}),
        InitialGuess::Linear(0.0, 1.0, {0.0, 0.0}, {1.0, 1.0}, {0.0}, {0.0}, {1.0}));
  }

  template <typename T>
  void Dynamics(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p,
                std::span<T> xdot) const {
    using std::exp;
    using std::sin;
    xdot[0] = sin(x[0]) * u[0] * u[0] + t * x[0];
    xdot[1] = k * x[1] * p[0] - exp(u[0]);
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0] + x[0] * x[1] / 2.0;
  }
  template <typename T>
  void PathConstraints(const T& t, std::span<const T> x, std::span<const T> u,
                       std::span<const T>, std::span<T> g) const {
    using std::pow;
    g[0] = x[0] * x[0] + pow(2.0, u[0]) * t;
  }
  template <typename T>
  T TerminalCost(const T&, std::span<const T>, const T& tf, std::span<const T> xf,
                 std::span<const T>) const {
    return tf * xf[0] * xf[0];
  }
  template <typename T>
  void BoundaryConstraints(const T& t0, std::span<const T> x0, const T& tf, std::span<const T> xf,
                           std::span<const T> p, std::span<T> b) const {
    using std::cos;
    b[0] = xf[1] - cos(x0[0]) * p[0] + t0 * tf;
  }

  double k;
};

/// A model with dynamics only: no costs, no constraints.
struct DynamicsOnly {
  static constexpr Dimensions kDimensions{.states = 1, .controls = 1};
  static std::vector<ParameterSpec> Parameters() { return {}; }
  explicit DynamicsOnly(const ParameterValues&) {}
  PhaseSetup Setup() const {
    return test::FreeSetup({"x"}, {"u"}, {},
                           InitialGuess::Linear(0.0, 1.0, {0.0}, {1.0}, {0.0}, {0.0}));
  }
  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = x[0] * u[0];
  }
};

TEST_CASE("AutoDiffProblem derivatives of a hand model equal the analytic ones") {
  ParameterValues values(HandModel::Parameters());
  values.Set("k", "1.5");
  const AutoDiffProblem<HandModel> problem("hand", HandModel(values), values);
  CHECK(problem.has_running_cost());
  CHECK(problem.has_terminal_cost());
  REQUIRE(problem.point_size() == 5);
  REQUIRE(problem.point_outputs() == 4);
  REQUIRE(problem.boundary_size() == 7);
  REQUIRE(problem.boundary_outputs() == 2);

  const double k = 1.5, x0 = 0.7, x1 = -1.2, u = 0.9, p = 2.3, t = 0.4;
  const std::vector<double> z{x0, x1, u, p, t};
  const double two_u = std::pow(2.0, u), ln2 = std::numbers::ln2;
  const std::vector<double> exact_values{std::sin(x0) * u * u + t * x0,
                                         k * x1 * p - std::exp(u), 0.5 * u * u + x0 * x1 / 2,
                                         x0 * x0 + two_u * t};
  const std::vector<double> exact_jacobian{
      std::cos(x0) * u * u + t, 0, 2 * std::sin(x0) * u, 0, x0,  // f0
      0, k * p, -std::exp(u), k * x1, 0,                         // f1
      x1 / 2, x0 / 2, u, 0, 0,                                   // L
      2 * x0, 0, ln2 * two_u * t, 0, two_u};                     // g
  std::vector<double> v(4), j(20);
  problem.PointValues(z, v);
  CHECK(RelativeError(AsMatrix(v, 1, 4), AsMatrix(exact_values, 1, 4)) < 1e-15);
  problem.PointJacobian(z, v, j);
  CHECK(RelativeError(AsMatrix(v, 1, 4), AsMatrix(exact_values, 1, 4)) < 1e-15);
  CHECK(RelativeError(AsMatrix(j, 4, 5), AsMatrix(exact_jacobian, 4, 5)) < 1e-15);

  // Hessian of w . F, assembled from the upper triangle of each output's Hessian.
  const std::vector<double> w{0.3, -1.7, 0.8, 2.1};
  Eigen::Matrix<double, 5, 5> upper = Eigen::Matrix<double, 5, 5>::Zero();
  upper(0, 0) = w[0] * -std::sin(x0) * u * u + w[3] * 2;
  upper(0, 2) = w[0] * 2 * std::cos(x0) * u;
  upper(0, 4) = w[0];
  upper(2, 2) = w[0] * 2 * std::sin(x0) - w[1] * std::exp(u) + w[2] + w[3] * ln2 * ln2 * two_u * t;
  upper(1, 3) = w[1] * k;
  upper(0, 1) = w[2] * 0.5;
  upper(2, 4) = w[3] * ln2 * two_u;
  Eigen::MatrixXd exact_hessian = upper + upper.transpose();
  exact_hessian.diagonal() = upper.diagonal();
  const Eigen::MatrixXd exact_gradient =
      Eigen::Map<const Eigen::RowVector4d>(w.data()) * AsMatrix(exact_jacobian, 4, 5);
  std::vector<double> gradient(5), hessian(25);
  problem.PointHessian(z, w, gradient, hessian);
  CHECK(RelativeError(AsMatrix(gradient, 1, 5), exact_gradient) < 1e-15);
  CHECK(RelativeError(AsMatrix(hessian, 5, 5), exact_hessian) < 1e-15);

  const double t0 = 0.2, a0 = 0.9, a1 = -0.4, tf = 1.6, b0 = -1.2, b1 = 0.8;
  const std::vector<double> bw{t0, a0, a1, tf, b0, b1, p};
  const std::vector<double> exact_boundary = test::HandBoundaryValues(bw);
  const std::vector<double> exact_boundary_jacobian = test::HandBoundaryJacobian(bw);
  std::vector<double> bv(2), bj(14);
  problem.BoundaryValues(bw, bv);
  CHECK(RelativeError(AsMatrix(bv, 1, 2), AsMatrix(exact_boundary, 1, 2)) < 1e-15);
  problem.BoundaryJacobian(bw, bv, bj);
  CHECK(RelativeError(AsMatrix(bj, 2, 7), AsMatrix(exact_boundary_jacobian, 2, 7)) < 1e-15);
  const std::vector<double> weights{1.5, -0.6};
  const Eigen::MatrixXd exact_boundary_hessian = test::HandBoundaryHessian(bw, weights);
  std::vector<double> bg(7), bh(49);
  problem.BoundaryHessian(bw, weights, bg, bh);
  const Eigen::MatrixXd exact_boundary_gradient =
      Eigen::Map<const Eigen::RowVector2d>(weights.data()) * AsMatrix(exact_boundary_jacobian, 2, 7);
  CHECK(RelativeError(AsMatrix(bg, 1, 7), exact_boundary_gradient) < 1e-15);
  CHECK(RelativeError(AsMatrix(bh, 7, 7), exact_boundary_hessian) < 1e-15);
}

TEST_CASE("AutoDiffProblem fills absent costs and constraints with zeros") {
  const ParameterValues values(DynamicsOnly::Parameters());
  const AutoDiffProblem<DynamicsOnly> problem("dynamics-only", DynamicsOnly(values), values);
  CHECK_FALSE(problem.has_running_cost());
  CHECK_FALSE(problem.has_terminal_cost());
  REQUIRE(problem.point_outputs() == 2);
  REQUIRE(problem.boundary_outputs() == 1);
  const std::vector<double> z{3.0, -2.0, 0.5};
  std::vector<double> v(2, 7.0), j(6, 7.0);
  problem.PointJacobian(z, v, j);
  CHECK(v == std::vector<double>{-6.0, 0.0});
  CHECK(j == std::vector<double>{-2.0, 3.0, 0.0, 0.0, 0.0, 0.0});
  std::vector<double> g(3), h(9);
  problem.PointHessian(z, std::vector<double>{2.0, 5.0}, g, h);
  CHECK(g == std::vector<double>{-4.0, 6.0, 0.0});
  CHECK(h == std::vector<double>{0, 2, 0, 2, 0, 0, 0, 0, 0});
  std::vector<double> bv(1, 7.0), bj(4, 7.0);
  problem.BoundaryJacobian(std::vector<double>{0.0, 1.0, 2.0, 3.0}, bv, bj);
  CHECK(bv == std::vector<double>{0.0});
  CHECK(bj == std::vector<double>(4, 0.0));
}

// ---- Validation problems against finite differences ------------------------------------------

/// Random points inside a problem's bounds, near its initial guess.
class Sampler {
 public:
  explicit Sampler(const Problem& problem, unsigned seed) : problem_(problem), rng_(seed) {}

  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

  /// A value inside [lower, upper]: uniform in the inner 90% of a finite box, otherwise
  /// `center` +- 30% of max(|center|, scale) kept a margin inside a one-sided bound.
  double Inside(double center, double scale, double lower, double upper) {
    if (std::isfinite(lower) && std::isfinite(upper)) {
      return lower + (upper - lower) * Uniform(0.05, 0.95);
    }
    const double spread = 0.3 * std::max(std::abs(center), scale);
    double value = center + spread * Uniform(-1.0, 1.0);
    if (std::isfinite(lower)) value = std::max(value, lower + 1e-3 * std::max(1.0, std::abs(lower)));
    if (std::isfinite(upper)) value = std::min(value, upper - 1e-3 * std::max(1.0, std::abs(upper)));
    return value;
  }

  /// State and control near the guess at time t.
  void StateControl(double t, std::span<double> x, std::span<double> u) {
    const PhaseSetup& setup = problem_.setup();
    std::vector<double> xg(x.size()), ug(u.size());
    setup.guess.at(t, xg, ug);
    for (size_t i = 0; i < x.size(); ++i) {
      const double scale = setup.scales.states.empty() ? 1.0 : setup.scales.states[i];
      x[i] = Inside(xg[i], scale, setup.state.lower[i], setup.state.upper[i]);
    }
    for (size_t i = 0; i < u.size(); ++i) {
      const double scale = setup.scales.controls.empty() ? 1.0 : setup.scales.controls[i];
      u[i] = Inside(ug[i], scale, setup.control.lower[i], setup.control.upper[i]);
    }
  }

  std::vector<double> Parameters() {
    const PhaseSetup& setup = problem_.setup();
    std::vector<double> p(setup.guess.parameters.size());
    for (size_t i = 0; i < p.size(); ++i) {
      p[i] = Inside(setup.guess.parameters[i], 1.0, setup.parameter.lower[i],
                    setup.parameter.upper[i]);
    }
    return p;
  }

  /// z = [x, u, p, t].
  std::vector<double> Point() {
    const Dimensions& d = problem_.dimensions();
    const InitialGuess& guess = problem_.setup().guess;
    std::vector<double> z(problem_.point_size());
    const double t = Uniform(guess.t0, guess.tf);
    StateControl(t, std::span<double>(z).subspan(0, d.states),
                 std::span<double>(z).subspan(d.states, d.controls));
    const std::vector<double> p = Parameters();
    std::copy(p.begin(), p.end(), z.begin() + d.states + d.controls);
    z.back() = t;
    return z;
  }

  /// w = [t0, x0, tf, xf, p].
  std::vector<double> BoundaryPoint() {
    const Dimensions& d = problem_.dimensions();
    const PhaseSetup& setup = problem_.setup();
    std::vector<double> w(problem_.boundary_size()), u(d.controls);
    const double t0 = setup.time.t0_free() ? Uniform(setup.time.t0_lower, setup.time.t0_upper)
                                           : setup.time.t0_lower;
    const double tf = setup.time.tf_free() ? setup.guess.tf * Uniform(0.8, 1.2)
                                           : setup.time.tf_lower;
    w[0] = t0;
    StateControl(setup.guess.t0, std::span<double>(w).subspan(1, d.states), u);
    w[1 + d.states] = tf;
    StateControl(setup.guess.tf, std::span<double>(w).subspan(2 + d.states, d.states), u);
    const std::vector<double> p = Parameters();
    std::copy(p.begin(), p.end(), w.begin() + 2 + 2 * d.states);
    return w;
  }

  std::vector<double> Weights(int n) {
    std::vector<double> weights(n);
    for (double& w : weights) w = Uniform(-1.0, 1.0);
    return weights;
  }

 private:
  const Problem& problem_;
  std::mt19937 rng_;
};

/// Largest errors over the sampled points.
struct Errors {
  double jacobian = 0, gradient = 0, hessian = 0, asymmetry = 0, consistency = 0;
  double boundary_jacobian = 0, boundary_gradient = 0, boundary_hessian = 0;
};

Errors CompareWithFiniteDifferences(const std::string& name, int samples) {
  const std::shared_ptr<const Problem> ad = test::MakeRegisteredProblem(name);
  const FiniteDifferenceProblem fd(ad);
  Sampler sampler(*ad, 20240611u);
  const int n = ad->point_size(), m = ad->point_outputs();
  const int nb = ad->boundary_size(), mb = ad->boundary_outputs();
  Errors e;
  for (int s = 0; s < samples; ++s) {
    const std::vector<double> z = sampler.Point();
    std::vector<double> v(m), v_ad(m), j_ad(m * n), v_fd(m), j_fd(m * n);
    ad->PointValues(z, v);
    ad->PointJacobian(z, v_ad, j_ad);
    fd.PointJacobian(z, v_fd, j_fd);
    // Jet division is f * (1 / g): the values agree with the double pass to rounding only.
    CHECK(RelativeError(AsMatrix(v_ad, 1, m), AsMatrix(v, 1, m)) < 1e-15);
    const Eigen::MatrixXd jacobian = AsMatrix(j_ad, m, n);
    e.jacobian = std::max(e.jacobian, RelativeError(AsMatrix(j_fd, m, n), jacobian));

    const std::vector<double> w = sampler.Weights(m);
    std::vector<double> g_ad(n), h_ad(n * n), g_fd(n), h_fd(n * n);
    ad->PointHessian(z, w, g_ad, h_ad);
    fd.PointHessian(z, w, g_fd, h_fd);
    const Eigen::Map<const Eigen::VectorXd> weights(w.data(), m), values(v.data(), m);
    const double s_scale = std::max(1.0, std::abs(weights.dot(values)));
    const Eigen::MatrixXd hessian = AsMatrix(h_ad, n, n);
    e.gradient = std::max(e.gradient, RelativeError(AsMatrix(g_fd, 1, n), AsMatrix(g_ad, 1, n)));
    e.hessian = std::max(e.hessian, RelativeError(AsMatrix(h_fd, n, n), hessian, s_scale));
    e.asymmetry = std::max(e.asymmetry, RelativeError(hessian.transpose(), hessian));
    // The Hessian pass's gradient is the Jacobian pass's w^T J.
    e.consistency = std::max(
        e.consistency, RelativeError(AsMatrix(g_ad, 1, n), weights.transpose() * jacobian));

    const std::vector<double> bw = sampler.BoundaryPoint();
    std::vector<double> bv_ad(mb), bj_ad(mb * nb), bv_fd(mb), bj_fd(mb * nb);
    ad->BoundaryJacobian(bw, bv_ad, bj_ad);
    fd.BoundaryJacobian(bw, bv_fd, bj_fd);
    e.boundary_jacobian =
        std::max(e.boundary_jacobian, RelativeError(AsMatrix(bj_fd, mb, nb), AsMatrix(bj_ad, mb, nb)));
    const std::vector<double> bweights = sampler.Weights(mb);
    std::vector<double> bg_ad(nb), bh_ad(nb * nb), bg_fd(nb), bh_fd(nb * nb);
    ad->BoundaryHessian(bw, bweights, bg_ad, bh_ad);
    fd.BoundaryHessian(bw, bweights, bg_fd, bh_fd);
    const double bs_scale = std::max(
        1.0, std::abs(Eigen::Map<const Eigen::VectorXd>(bweights.data(), mb)
                          .dot(Eigen::Map<const Eigen::VectorXd>(bv_ad.data(), mb))));
    e.boundary_gradient = std::max(e.boundary_gradient,
                                   RelativeError(AsMatrix(bg_fd, 1, nb), AsMatrix(bg_ad, 1, nb)));
    e.boundary_hessian = std::max(
        e.boundary_hessian, RelativeError(AsMatrix(bh_fd, nb, nb), AsMatrix(bh_ad, nb, nb), bs_scale));
    e.asymmetry = std::max(e.asymmetry, RelativeError(AsMatrix(bh_ad, nb, nb).transpose(),
                                                      AsMatrix(bh_ad, nb, nb)));
  }
  return e;
}

TEST_CASE("AD derivatives of the validation problems match finite differences") {
  // Entrywise errors relative to max(1, |AD entry|); the Hessians relative to the size of
  // s = w . F as well (the rounding scale of second differences, core/finite_difference.h).
  for (const std::string name :
       {"bryson-denham", "brachistochrone", "lq-scalar", "orbit-raising", "goddard"}) {
    CAPTURE(name);
    const Errors e = CompareWithFiniteDifferences(name, 20);
    CHECK(e.jacobian < 1e-6);
    CHECK(e.gradient < 1e-6);
    CHECK(e.hessian < 1e-6);
    CHECK(e.boundary_jacobian < 1e-6);
    CHECK(e.boundary_gradient < 1e-6);
    CHECK(e.boundary_hessian < 1e-6);
    CHECK(e.asymmetry < 1e-14);
    CHECK(e.consistency < 1e-14);
  }
}

/// A model whose Dynamics uses a different constant for the Jet types than for double, as a
/// hand-written derivative with a slip would: the Jacobian check must fail it.
struct Slipped {
  static constexpr Dimensions kDimensions{.states = 1, .controls = 1};
  static std::vector<ParameterSpec> Parameters() { return {}; }
  explicit Slipped(const ParameterValues&) {}
  PhaseSetup Setup() const { return DynamicsOnly(ParameterValues({})).Setup(); }
  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    const double c = std::is_same_v<T, double> ? 1.0 : 1.0 + 1e-5;
    xdot[0] = c * x[0] * u[0];
  }
};

TEST_CASE("The comparison with finite differences detects a wrong derivative") {
  const ParameterValues values({});
  const auto ad = std::make_shared<const AutoDiffProblem<Slipped>>("slipped", Slipped(values), values);
  const FiniteDifferenceProblem fd(ad);
  const std::vector<double> z{0.8, -1.1, 0.3};
  std::vector<double> v(2), j_ad(6), j_fd(6);
  ad->PointJacobian(z, v, j_ad);
  fd.PointJacobian(z, v, j_fd);
  CHECK(RelativeError(AsMatrix(j_fd, 2, 3), AsMatrix(j_ad, 2, 3)) > 5e-6);
}

// ---- Dual numbers with plain doubles ----------------------------------------------------------

TEST_CASE("Dual numbers mix with doubles: values, first and second derivatives") {
  // x seeded as in AutoDiffProblem: value 0.7, dx = 1, second derivative seed 0.
  const double a = 0.7;
  const Dual2<1> x = autodiff_internal::SeedSecond<1>(a, 0);
  const Dual<1> y = autodiff_internal::SeedFirst<1>(a, 0);
  struct Expected {
    const char* name;
    Dual2<1> value;
    Dual<1> first;
    double f, df, d2f;
  };
  using std::pow;
  const double ln2 = std::numbers::ln2;
  const std::vector<Expected> cases{
      {"0.5 * x", 0.5 * x, 0.5 * y, 0.5 * a, 0.5, 0.0},
      {"x * 3.0", x * 3.0, y * 3.0, 3 * a, 3.0, 0.0},
      {"x / 2.0", x / 2.0, y / 2.0, a / 2, 0.5, 0.0},
      {"2.0 / x", 2.0 / x, 2.0 / y, 2 / a, -2 / (a * a), 4 / (a * a * a)},
      {"1.0 - x", 1.0 - x, 1.0 - y, 1 - a, -1.0, 0.0},
      {"x + 4.0", x + 4.0, y + 4.0, a + 4, 1.0, 0.0},
      {"pow(2.0, x)", pow(2.0, x), pow(2.0, y), std::pow(2.0, a), ln2 * std::pow(2.0, a),
       ln2 * ln2 * std::pow(2.0, a)},
      {"pow(x, 3.0)", pow(x, 3.0), pow(y, 3.0), a * a * a, 3 * a * a, 6 * a},
      {"0.5 * x * x", 0.5 * x * x, 0.5 * y * y, 0.5 * a * a, a, 1.0},
      {"fmax(x, 1.0)", fmax(x, 1.0), fmax(y, 1.0), 1.0, 0.0, 0.0},
      {"fmin(x, 1.0)", fmin(x, 1.0), fmin(y, 1.0), a, 1.0, 0.0},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    CHECK(ValueOf(c.value) == Approx(c.f).epsilon(1e-15));
    CHECK(c.value.a.v[0] == Approx(c.df).epsilon(1e-15).margin(1e-300));  // first, outer pass
    CHECK(c.value.v[0].a == Approx(c.df).epsilon(1e-15).margin(1e-300));  // first, inner pass
    CHECK(c.value.v[0].v[0] == Approx(c.d2f).epsilon(1e-15).margin(1e-300));
    CHECK(ValueOf(c.first) == Approx(c.f).epsilon(1e-15));
    CHECK(c.first.v[0] == Approx(c.df).epsilon(1e-15).margin(1e-300));
  }
  // Comparisons look at the value only.
  CHECK(x < 1.0);
  CHECK(x <= 0.7);
  CHECK(x >= 0.7);
  CHECK_FALSE(x > 0.7);
  CHECK(1.0 > x);
  CHECK(0.5 < x);
  CHECK_FALSE(0.7 < x);
  CHECK(x == 0.7);
  CHECK(x != 0.71);
  CHECK(y < 1.0);
  CHECK(0.5 < y);
  CHECK(ValueOf(2.5) == 2.5);
}

template <typename T>
constexpr bool kCompoundAssignmentWithDouble = requires(T x) {
  x += 1.0;
  x -= 1.0;
  x *= 2.0;
  x /= 2.0;
};

// core/dual_numbers.h adds the compound assignments with a double for the nested Jet.
TEST_CASE("autodiff_problem: Dual2 accepts compound assignment with a double, as double and Dual do") {
  STATIC_REQUIRE(kCompoundAssignmentWithDouble<double>);
  STATIC_REQUIRE(kCompoundAssignmentWithDouble<Dual<3>>);
  CHECK(kCompoundAssignmentWithDouble<Dual2<3>>);
}

}  // namespace
}  // namespace ocplab
