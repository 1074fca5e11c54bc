#include "ocplab/core/finite_difference.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/hermite_simpson.h"
#include "tests/support/derivative_checks.h"
#include "tests/support/hand_boundary.h"
#include "tests/support/model_setups.h"
#include "tests/support/registered_problems.h"

namespace ocplab {
namespace {

using Catch::Matchers::Contains;

using test::AsMatrix;
using test::RelativeError;

// ---- A hand NLP with analytic derivatives ------------------------------------------------
//   f = x0^2 x1 + exp(x2) sin(x0)
//   c0 = x0 x1 x2,  c1 = x0^2 + cos(x1) x2^2
// The Jacobian pattern is dense (row-major); the Hessian pattern is the lower triangle with the
// (2, 0) entry emitted twice (once for f, once for c), to exercise duplicate summing.
class HandNlp : public Nlp {
 public:
  HandNlp() {
    variable_lower_ = Eigen::VectorXd::Constant(3, -10.0);
    variable_upper_ = Eigen::VectorXd::Constant(3, 10.0);
    constraint_lower_ = Eigen::VectorXd::Zero(2);
    constraint_upper_ = Eigen::VectorXd::Zero(2);
    initial_point_ = Eigen::Vector3d(0.7, -1.3, 0.4);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 3; ++c) {
        jacobian_pattern_.rows.push_back(r);
        jacobian_pattern_.cols.push_back(c);
      }
    }
    hessian_pattern_.rows = {0, 1, 1, 2, 2, 2, 2};
    hessian_pattern_.cols = {0, 0, 1, 0, 1, 2, 0};
  }

  static Eigen::Vector3d ExactGradient(const Eigen::Vector3d& x) {
    return {2 * x[0] * x[1] + std::exp(x[2]) * std::cos(x[0]), x[0] * x[0],
            std::exp(x[2]) * std::sin(x[0])};
  }
  static Eigen::MatrixXd ExactJacobian(const Eigen::Vector3d& x) {
    Eigen::MatrixXd j(2, 3);
    j << x[1] * x[2], x[0] * x[2], x[0] * x[1],  //
        2 * x[0], -std::sin(x[1]) * x[2] * x[2], 2 * std::cos(x[1]) * x[2];
    return j;
  }
  static Eigen::MatrixXd ExactHessian(const Eigen::Vector3d& x, double sigma,
                                      const Eigen::Vector2d& lambda) {
    Eigen::Matrix3d hf, h0, h1;
    const double e = std::exp(x[2]);
    hf << 2 * x[1] - e * std::sin(x[0]), 2 * x[0], e * std::cos(x[0]),  //
        2 * x[0], 0, 0,                                                 //
        e * std::cos(x[0]), 0, e * std::sin(x[0]);
    h0 << 0, x[2], x[1],  //
        x[2], 0, x[0],    //
        x[1], x[0], 0;
    h1 << 2, 0, 0,                                                   //
        0, -std::cos(x[1]) * x[2] * x[2], -2 * std::sin(x[1]) * x[2],  //
        0, -2 * std::sin(x[1]) * x[2], 2 * std::cos(x[1]);
    return sigma * hf + lambda[0] * h0 + lambda[1] * h1;
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = x[0] * x[0] * x[1] + std::exp(x[2]) * std::sin(x[0]);
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&,
                  std::span<double> gradient) const override {
    const Eigen::Vector3d g = ExactGradient(Eigen::Vector3d(x[0], x[1], x[2]));
    for (int i = 0; i < 3; ++i) gradient[i] = g[i];
    return true;
  }
  bool DoConstraints(std::span<const double> x, NlpWorkspace&,
                     std::span<double> c) const override {
    c[0] = x[0] * x[1] * x[2];
    c[1] = x[0] * x[0] + std::cos(x[1]) * x[2] * x[2];
    return true;
  }
  bool DoJacobianValues(std::span<const double> x, NlpWorkspace&,
                        std::span<double> values) const override {
    const Eigen::MatrixXd j = ExactJacobian(Eigen::Vector3d(x[0], x[1], x[2]));
    for (int k = 0; k < 6; ++k) values[k] = j(k / 3, k % 3);
    return true;
  }
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace&, std::span<double> values) const override {
    const Eigen::Vector3d p(x[0], x[1], x[2]);
    const Eigen::MatrixXd h = ExactHessian(p, sigma, Eigen::Vector2d(lambda[0], lambda[1]));
    // Entry (2, 0) split into the objective part (slot 3) and the constraint part (slot 6).
    const double objective_20 = sigma * std::exp(x[2]) * std::cos(x[0]);
    const double values_in_order[] = {h(0, 0), h(1, 0), h(1, 1), objective_20,
                                      h(2, 1), h(2, 2), h(2, 0) - objective_20};
    for (int k = 0; k < 7; ++k) values[k] = values_in_order[k];
    return true;
  }
};

/// The hand NLP whose objective cannot be evaluated for x0 > 1.
class PartlyDefinedNlp final : public HandNlp {
 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace& work, double& f) const override {
    if (x[0] > 1.0) return false;
    return HandNlp::DoObjective(x, work, f);
  }
};

const Eigen::Vector3d kPoint(0.7, -1.3, 0.4);
const double kSigma = 0.7;
const Eigen::Vector2d kLambda(1.3, -0.4);

std::span<const double> Span(const Eigen::VectorXd& v) {
  return {v.data(), static_cast<size_t>(v.size())};
}

TEST_CASE("DifferenceStep is r max(1, |x|), exactly representable as (x + h) - x") {
  for (const double x : {0.0, 0.3, -1.0, 7.123456789, -1234.5, 1e8}) {
    const double h = DifferenceStep(x, 1e-5);
    CHECK((x + h) - x == h);
    CHECK(h == Approx(1e-5 * std::max(1.0, std::abs(x))).epsilon(1e-9));
  }
}

TEST_CASE("FiniteDifferenceOptions accepts steps only in 0 < step <= 0.1") {
  CHECK_NOTHROW(FiniteDifferenceOptions{}.Validate());
  CHECK(FiniteDifferenceOptions{}.first_step == Approx(6.0555e-6).epsilon(1e-4));
  CHECK(FiniteDifferenceOptions{}.second_step == Approx(1.2207e-4).epsilon(1e-4));
  FiniteDifferenceOptions bad;
  bad.first_step = 0.0;
  CHECK_THROWS_WITH(bad.Validate(), Contains("first_step") && Contains("(0, 0.1]"));
  bad.first_step = 1e-6;
  bad.second_step = std::nan("");
  CHECK_THROWS_WITH(bad.Validate(), Contains("second_step"));
  bad.second_step = 0.5;
  CHECK_THROWS_AS(bad.Validate(), InvalidInput);
}

TEST_CASE("NLP gradient and Jacobian by central differences match the analytic ones") {
  const HandNlp nlp;
  auto work = nlp.MakeWorkspace();
  const Eigen::VectorXd x = kPoint;
  Eigen::VectorXd gradient;
  REQUIRE(FiniteDifferenceGradient(nlp, Span(x), *work, gradient));
  REQUIRE(gradient.size() == 3);
  CHECK(RelativeError(gradient, HandNlp::ExactGradient(kPoint)) < 1e-10);
  Eigen::MatrixXd jacobian;
  REQUIRE(FiniteDifferenceJacobian(nlp, Span(x), *work, jacobian));
  CHECK(RelativeError(jacobian, HandNlp::ExactJacobian(kPoint)) < 1e-10);

  // Plain central differences (no extrapolation): eps^(2/3) ~ 4e-11 times the third
  // derivative scale, still far below 1e-8.
  FiniteDifferenceOptions plain;
  plain.richardson = false;
  REQUIRE(FiniteDifferenceGradient(nlp, Span(x), *work, gradient, plain));
  CHECK(RelativeError(gradient, HandNlp::ExactGradient(kPoint)) < 1e-8);
  REQUIRE(FiniteDifferenceJacobian(nlp, Span(x), *work, jacobian, plain));
  CHECK(RelativeError(jacobian, HandNlp::ExactJacobian(kPoint)) < 1e-8);
}

TEST_CASE("The finite-difference oracle detects a wrong derivative") {
  // A gradient off by 1e-6 in one entry is seen: the oracle's error is far below that.
  const HandNlp nlp;
  auto work = nlp.MakeWorkspace();
  const Eigen::VectorXd x = kPoint;
  Eigen::VectorXd gradient;
  REQUIRE(FiniteDifferenceGradient(nlp, Span(x), *work, gradient));
  Eigen::Vector3d wrong = HandNlp::ExactGradient(kPoint);
  wrong[1] += 1e-6;
  CHECK(RelativeError(gradient, wrong) > 5e-7);
}

TEST_CASE("NLP Hessian of the Lagrangian by differences matches the analytic one") {
  const HandNlp nlp;
  auto work = nlp.MakeWorkspace();
  const Eigen::VectorXd x = kPoint, lambda = kLambda;
  const Eigen::MatrixXd exact = HandNlp::ExactHessian(kPoint, kSigma, kLambda);
  Eigen::MatrixXd hessian;
  REQUIRE(FiniteDifferenceHessian(nlp, Span(x), kSigma, Span(lambda), *work, hessian));
  CHECK(RelativeError(hessian, exact) < 1e-10);
  CHECK(hessian == hessian.transpose());
  // From function values only: second differences, rounding ~ eps^(1/2).
  REQUIRE(SecondDifferenceHessian(nlp, Span(x), kSigma, Span(lambda), *work, hessian));
  CHECK(RelativeError(hessian, exact) < 1e-7);
  CHECK(hessian == hessian.transpose());
  FiniteDifferenceOptions plain;
  plain.richardson = false;
  REQUIRE(SecondDifferenceHessian(nlp, Span(x), kSigma, Span(lambda), *work, hessian, plain));
  CHECK(RelativeError(hessian, exact) < 1e-6);
  // sigma = 0 leaves only the constraint curvature.
  REQUIRE(FiniteDifferenceHessian(nlp, Span(x), 0.0, Span(lambda), *work, hessian));
  CHECK(RelativeError(hessian, HandNlp::ExactHessian(kPoint, 0.0, kLambda)) < 1e-10);
}

TEST_CASE("Sparse values expand to dense matrices, duplicates summed") {
  const HandNlp nlp;
  auto work = nlp.MakeWorkspace();
  const Eigen::VectorXd x = kPoint, lambda = kLambda;
  Eigen::MatrixXd jacobian, hessian;
  REQUIRE(EvaluateDenseJacobian(nlp, Span(x), *work, jacobian));
  CHECK(RelativeError(jacobian, HandNlp::ExactJacobian(kPoint)) < 1e-15);
  REQUIRE(EvaluateDenseHessian(nlp, Span(x), kSigma, Span(lambda), *work, hessian));
  CHECK(RelativeError(hessian, HandNlp::ExactHessian(kPoint, kSigma, kLambda)) < 1e-15);
  CHECK(hessian == hessian.transpose());

  const SparsityPattern pattern{{0, 1, 0, 1}, {2, 0, 2, 1}};
  const std::vector<double> values{1.0, 2.0, 3.0, 4.0};
  const Eigen::MatrixXd dense = ExpandSparse(pattern, values, 2, 3);
  Eigen::MatrixXd expected(2, 3);
  expected << 0, 0, 4, 2, 4, 0;
  CHECK(dense == expected);

  const SparsityPattern lower{{0, 2, 2, 2}, {0, 0, 2, 0}};
  const Eigen::MatrixXd symmetric = ExpandSymmetricLower(lower, values, 3);
  Eigen::Matrix3d expected_symmetric;
  expected_symmetric << 1, 0, 6, 0, 0, 0, 6, 0, 3;
  CHECK(symmetric == Eigen::MatrixXd(expected_symmetric));
  const SparsityPattern upper{{0}, {1}};
  CHECK_THROWS_AS(ExpandSymmetricLower(upper, std::vector<double>{1.0}, 2), InternalError);
  CHECK_THROWS_AS(ExpandSparse(pattern, values, 2, 2), InternalError);
}

TEST_CASE("A failed evaluation makes the finite differences return false") {
  const PartlyDefinedNlp nlp;
  auto work = nlp.MakeWorkspace();
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  const Eigen::VectorXd lambda = kLambda;
  const Eigen::VectorXd inside = Eigen::Vector3d(0.5, -1.3, 0.4);
  CHECK(FiniteDifferenceGradient(nlp, Span(inside), *work, gradient));
  CHECK(SecondDifferenceHessian(nlp, Span(inside), kSigma, Span(lambda), *work, hessian));
  // At x0 = 1 the forward step leaves the domain.
  const Eigen::VectorXd edge = Eigen::Vector3d(1.0, -1.3, 0.4);
  CHECK_FALSE(FiniteDifferenceGradient(nlp, Span(edge), *work, gradient));
  CHECK_FALSE(SecondDifferenceHessian(nlp, Span(edge), kSigma, Span(lambda), *work, hessian));
}

TEST_CASE("Richardson extrapolation rescues a function with a short length scale") {
  // f = exp(-500 x): the Goddard drag's height dependence.  With h = eps^(1/3) the plain
  // central difference has relative truncation error (500 h)^2 / 6 ~ 1.5e-6; one Richardson
  // step leaves (500 h)^4 / 120-ish, below rounding.
  class Exponential final : public HandNlp {
   protected:
    bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
      f = std::exp(-500.0 * (x[0] - 1.0));
      return true;
    }
  };
  const Exponential nlp;
  auto work = nlp.MakeWorkspace();
  const Eigen::VectorXd x = Eigen::Vector3d(1.001, 0.0, 0.0);
  const double exact = -500.0 * std::exp(-0.5);
  Eigen::VectorXd gradient;
  FiniteDifferenceOptions plain;
  plain.richardson = false;
  REQUIRE(FiniteDifferenceGradient(nlp, Span(x), *work, gradient, plain));
  const double plain_error = std::abs(gradient[0] / exact - 1.0);
  CHECK(plain_error == Approx(std::pow(500.0 * 6.0555e-6 * 1.001, 2) / 6).epsilon(0.01));
  REQUIRE(FiniteDifferenceGradient(nlp, Span(x), *work, gradient));
  CHECK(std::abs(gradient[0] / exact - 1.0) < 1e-9);
  CHECK(gradient[1] == 0.0);
}

// ---- A hand problem with analytic derivatives ---------------------------------------------
// z = [x0, x1, u, p, t]:  F = [f0; f1; L; g] with
//   f0 = x1 p,  f1 = sin(x0) u^2 + t x0,  L = x0 x1 + u^2 p / 2,  g = x0^2 + x1^3 t.
// w = [t0, a0, a1, tf, b0, b1, p]:  B = [Phi; b] with
//   Phi = tf b0^2,  b = b1 - cos(a0) p + t0 tf  (tests/support/hand_boundary.h).
class HandProblem : public Problem {
 public:
  HandProblem()
      : Problem("hand", test::kEveryKindDimensions,
                test::EveryKindSetup(
                    {{-kInfinity}, {1.0}}, Bounds::Fixed({0.0}),
                    InitialGuess::Linear(0.0, 1.0, {0.0, 0.0}, {1.0, 1.0}, {0.0}, {0.0}, {1.0})),
                ParameterValues({})) {}

  bool has_running_cost() const override { return true; }
  bool has_terminal_cost() const override { return true; }

  void PointValues(std::span<const double> z, std::span<double> v) const override {
    const double x0 = z[0], x1 = z[1], u = z[2], p = z[3], t = z[4];
    v[0] = x1 * p;
    v[1] = std::sin(x0) * u * u + t * x0;
    v[2] = x0 * x1 + 0.5 * u * u * p;
    v[3] = x0 * x0 + x1 * x1 * x1 * t;
  }
  void PointJacobian(std::span<const double> z, std::span<double> v,
                     std::span<double> j) const override {
    PointValues(z, v);
    const double x0 = z[0], x1 = z[1], u = z[2], p = z[3], t = z[4];
    const double rows[4][5] = {{0, p, 0, x1, 0},
                               {std::cos(x0) * u * u + t, 0, 2 * std::sin(x0) * u, 0, x0},
                               {x1, x0, u * p, 0.5 * u * u, 0},
                               {2 * x0, 3 * x1 * x1 * t, 0, 0, x1 * x1 * x1}};
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 5; ++k) j[i * 5 + k] = rows[i][k];
    }
  }
  void PointHessian(std::span<const double> z, std::span<const double> w,
                    std::span<double> gradient, std::span<double> hessian) const override {
    std::vector<double> v(4), j(20);
    PointJacobian(z, v, j);
    for (int k = 0; k < 5; ++k) {
      gradient[k] = 0.0;
      for (int i = 0; i < 4; ++i) gradient[k] += w[i] * j[i * 5 + k];
    }
    const double x0 = z[0], x1 = z[1], u = z[2], p = z[3], t = z[4];
    Eigen::Matrix<double, 5, 5> h = Eigen::Matrix<double, 5, 5>::Zero();
    h(1, 3) += w[0];
    h(0, 0) += w[1] * -std::sin(x0) * u * u;
    h(0, 2) += w[1] * 2 * std::cos(x0) * u;
    h(0, 4) += w[1];
    h(2, 2) += w[1] * 2 * std::sin(x0) + w[2] * p;
    h(0, 1) += w[2];
    h(2, 3) += w[2] * u;
    h(0, 0) += w[3] * 2;
    h(1, 1) += w[3] * 6 * x1 * t;
    h(1, 4) += w[3] * 3 * x1 * x1;
    Eigen::Matrix<double, 5, 5> full = h + h.transpose();
    full.diagonal() = h.diagonal();
    for (int k = 0; k < 25; ++k) hessian[k] = full(k / 5, k % 5);
  }

  void BoundaryValues(std::span<const double> w, std::span<double> v) const override {
    const std::vector<double> values = test::HandBoundaryValues(w);
    std::copy(values.begin(), values.end(), v.begin());
  }
  void BoundaryJacobian(std::span<const double> w, std::span<double> v,
                        std::span<double> j) const override {
    BoundaryValues(w, v);
    const std::vector<double> jacobian = test::HandBoundaryJacobian(w);
    std::copy(jacobian.begin(), jacobian.end(), j.begin());
  }
  void BoundaryHessian(std::span<const double> w, std::span<const double> weights,
                       std::span<double> gradient, std::span<double> hessian) const override {
    const std::vector<double> j = test::HandBoundaryJacobian(w);
    for (int k = 0; k < 7; ++k) gradient[k] = weights[0] * j[k] + weights[1] * j[7 + k];
    const Eigen::MatrixXd h = test::HandBoundaryHessian(w, weights);
    for (int k = 0; k < 49; ++k) hessian[k] = h(k / 7, k % 7);
  }
};

/// The hand problem without derivatives: what a non-template model provides.
class ValuesOnlyProblem final : public HandProblem {
 public:
  void PointJacobian(std::span<const double>, std::span<double>,
                     std::span<double>) const override {
    throw std::logic_error("no PointJacobian");
  }
  void PointHessian(std::span<const double>, std::span<const double>, std::span<double>,
                    std::span<double>) const override {
    throw std::logic_error("no PointHessian");
  }
  void BoundaryJacobian(std::span<const double>, std::span<double>,
                        std::span<double>) const override {
    throw std::logic_error("no BoundaryJacobian");
  }
  void BoundaryHessian(std::span<const double>, std::span<const double>, std::span<double>,
                       std::span<double>) const override {
    throw std::logic_error("no BoundaryHessian");
  }
};

TEST_CASE("FiniteDifferenceProblem forwards the wrapped problem's data and values") {
  auto inner = std::make_shared<const HandProblem>();
  const FiniteDifferenceProblem fd(inner);
  CHECK(fd.name() == "hand");
  CHECK(&fd.inner() == inner.get());
  CHECK(fd.dimensions().states == 2);
  CHECK(fd.dimensions().path == 1);
  CHECK(fd.setup().time.tf_upper == 3.0);
  CHECK(fd.has_running_cost());
  CHECK(fd.has_terminal_cost());
  const std::vector<double> z{0.3, -0.8, 1.7, 0.9, 0.6};
  std::vector<double> a(4), b(4);
  inner->PointValues(z, a);
  fd.PointValues(z, b);
  CHECK(a == b);
  CHECK_THROWS_AS(FiniteDifferenceProblem(nullptr), InternalError);
  FiniteDifferenceOptions bad;
  bad.first_step = -1.0;
  CHECK_THROWS_AS(FiniteDifferenceProblem(inner, bad), InvalidInput);
}

TEST_CASE("FiniteDifferenceProblem derivatives match the hand problem's analytic ones") {
  const HandProblem exact;
  // Only values are used: the wrapped problem's derivative functions throw.
  const FiniteDifferenceProblem fd(std::make_shared<const ValuesOnlyProblem>());
  const std::vector<std::vector<double>> points{{0.3, -0.8, 1.7, 0.9, 0.6},
                                                {-2.1, 1.4, -0.6, 3.2, 2.5},
                                                {12.0, 0.05, 4.0, -7.0, 0.01}};
  const std::vector<double> weights{0.4, -1.1, 0.7, 2.3};
  // Errors are relative to the magnitude of the differenced function (header: rounding
  // ~1e-10 |F| for first and up to 3e-7 |s| for second differences); the third point has
  // |F| up to 144 and |s| = 302, where a plain max(1, |H_ij|) measure would see 6e-5.
  for (const auto& z : points) {
    CAPTURE(z);
    std::vector<double> v_exact(4), j_exact(20), v_fd(4), j_fd(20);
    exact.PointJacobian(z, v_exact, j_exact);
    fd.PointJacobian(z, v_fd, j_fd);
    CHECK(v_fd == v_exact);
    const Eigen::Map<const Eigen::Vector4d> values(v_exact.data());
    const double f_scale = std::max(1.0, values.cwiseAbs().maxCoeff());
    CHECK(RelativeError(AsMatrix(j_fd, 4, 5), AsMatrix(j_exact, 4, 5), f_scale) < 1e-9);

    std::vector<double> g_exact(5), h_exact(25), g_fd(5), h_fd(25);
    exact.PointHessian(z, weights, g_exact, h_exact);
    fd.PointHessian(z, weights, g_fd, h_fd);
    const double s_scale =
        std::max(1.0, std::abs(values.dot(Eigen::Map<const Eigen::Vector4d>(weights.data()))));
    CHECK(RelativeError(AsMatrix(g_fd, 1, 5), AsMatrix(g_exact, 1, 5), s_scale) < 1e-9);
    const Eigen::MatrixXd h = AsMatrix(h_fd, 5, 5);
    CHECK(RelativeError(h, AsMatrix(h_exact, 5, 5), s_scale) < 4e-7);
    CHECK(h == h.transpose());
  }
  const std::vector<double> w{0.2, 0.9, -0.4, 1.6, -1.2, 0.8, 2.5};
  const std::vector<double> boundary_weights{1.5, -0.6};
  std::vector<double> v_exact(2), j_exact(14), v_fd(2), j_fd(14);
  exact.BoundaryJacobian(w, v_exact, j_exact);
  fd.BoundaryJacobian(w, v_fd, j_fd);
  CHECK(v_fd == v_exact);
  CHECK(RelativeError(AsMatrix(j_fd, 2, 7), AsMatrix(j_exact, 2, 7)) < 1e-9);
  std::vector<double> g_exact(7), h_exact(49), g_fd(7), h_fd(49);
  exact.BoundaryHessian(w, boundary_weights, g_exact, h_exact);
  fd.BoundaryHessian(w, boundary_weights, g_fd, h_fd);
  const double s_scale =
      std::max(1.0, std::abs(boundary_weights[0] * v_exact[0] + boundary_weights[1] * v_exact[1]));
  CHECK(RelativeError(AsMatrix(g_fd, 1, 7), AsMatrix(g_exact, 1, 7), s_scale) < 1e-9);
  CHECK(RelativeError(AsMatrix(h_fd, 7, 7), AsMatrix(h_exact, 7, 7), s_scale) < 4e-7);
}

TEST_CASE("FiniteDifferenceProblem Hessian with zero weights is exactly zero") {
  const FiniteDifferenceProblem fd(std::make_shared<const ValuesOnlyProblem>());
  const std::vector<double> z{0.3, -0.8, 1.7, 0.9, 0.6}, weights(4, 0.0);
  std::vector<double> gradient(5, 1.0), hessian(25, 1.0);
  fd.PointHessian(z, weights, gradient, hessian);
  CHECK(gradient == std::vector<double>(5, 0.0));
  CHECK(hessian == std::vector<double>(25, 0.0));
}

TEST_CASE("FiniteDifferenceProblem as a drop-in: same NLP derivatives and optimum as AD") {
  // Brachistochrone (free tf, state scales) by Hermite-Simpson on 25 intervals: the NLP built
  // on finite differences matches the AD one, and Ipopt reaches the same optimum from it.
  const std::shared_ptr<const Problem> ad = test::MakeRegisteredProblem("brachistochrone");
  const FiniteDifferenceProblem fd(ad);
  const transcriptions::HermiteSimpson method;
  const auto ad_nlp = method.Transcribe(*ad, transcriptions::Mesh::Uniform(25));
  const auto fd_nlp = method.Transcribe(fd, transcriptions::Mesh::Uniform(25));
  REQUIRE(fd_nlp->jacobian_pattern().rows == ad_nlp->jacobian_pattern().rows);
  REQUIRE(fd_nlp->hessian_pattern().cols == ad_nlp->hessian_pattern().cols);
  auto work = ad_nlp->MakeWorkspace();
  auto fd_work = fd_nlp->MakeWorkspace();
  const Eigen::VectorXd x = ad_nlp->initial_point();
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(ad_nlp->num_constraints(), -1, 1);
  Eigen::MatrixXd ja, jf, ha, hf;
  REQUIRE(EvaluateDenseJacobian(*ad_nlp, Span(x), *work, ja));
  REQUIRE(EvaluateDenseJacobian(*fd_nlp, Span(x), *fd_work, jf));
  CHECK(RelativeError(jf, ja) < 1e-9);
  REQUIRE(EvaluateDenseHessian(*ad_nlp, Span(x), 1.0, Span(lambda), *work, ha));
  REQUIRE(EvaluateDenseHessian(*fd_nlp, Span(x), 1.0, Span(lambda), *fd_work, hf));
  CHECK(RelativeError(hf, ha) < 1e-6);

  const auto solver = solvers::MakeSolver("ipopt");
  const solvers::SolverResult with_ad = solver->Solve(*ad_nlp, {});
  const solvers::SolverResult with_fd = solver->Solve(*fd_nlp, {});
  REQUIRE(with_ad.status == solvers::SolverStatus::kConverged);
  REQUIRE(with_fd.status == solvers::SolverStatus::kConverged);
  CHECK(with_fd.objective == Approx(with_ad.objective).epsilon(1e-9));
  CHECK(with_fd.objective == Approx(ad->setup().reference->objective).epsilon(1e-7));
}

}  // namespace
}  // namespace ocplab
