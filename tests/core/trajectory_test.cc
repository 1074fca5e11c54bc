#include "ocplab/core/trajectory.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

// Two pieces of a 2-dimensional function, a different polynomial on each, discontinuous at
// the break t = 1:
//   [0, 1]: (1 + 2t - t^2, 3 - t)                   3 samples (quadratic)
//   [1, 3]: (t^3 - 2t + 0.5, 0.25 t^2 + t)          4 samples (cubic), uneven spacing
double P0(double t) { return 1 + 2 * t - t * t; }
double Q0(double t) { return 3 - t; }
double P1(double t) { return t * t * t - 2 * t + 0.5; }
double Q1(double t) { return 0.25 * t * t + t; }

PiecewisePolynomial TwoPieces() {
  PiecewisePolynomial poly(2);
  const std::vector<double> t0{0.0, 0.4, 1.0}, t1{1.0, 1.5, 2.7, 3.0};
  Eigen::MatrixXd v0(3, 2), v1(4, 2);
  for (int i = 0; i < 3; ++i) v0.row(i) << P0(t0[i]), Q0(t0[i]);
  for (int i = 0; i < 4; ++i) v1.row(i) << P1(t1[i]), Q1(t1[i]);
  poly.AddPiece(t0, v0);
  poly.AddPiece(t1, v1);
  return poly;
}

std::vector<double> At(const PiecewisePolynomial& poly, double t) {
  std::vector<double> out(poly.dimension());
  poly.Evaluate(t, out);
  return out;
}

TEST_CASE("PiecewisePolynomial reproduces each piece's polynomial exactly") {
  const PiecewisePolynomial poly = TwoPieces();
  CHECK(poly.num_pieces() == 2);
  CHECK(poly.dimension() == 2);
  for (int i = 0; i < 50; ++i) {
    const double t = 0.99 * i / 49.0;  // inside the first piece, before the break
    const std::vector<double> v = At(poly, t);
    CHECK(v[0] == Approx(P0(t)).epsilon(1e-14).margin(1e-14));
    CHECK(v[1] == Approx(Q0(t)).epsilon(1e-14).margin(1e-14));
  }
  for (int i = 0; i < 50; ++i) {
    const double t = 1.0 + 1e-3 + (2.0 - 1e-3) * i / 49.0;
    const std::vector<double> v = At(poly, t);
    CHECK(v[0] == Approx(P1(t)).epsilon(1e-13).margin(1e-13));
    CHECK(v[1] == Approx(Q1(t)).epsilon(1e-13).margin(1e-13));
  }
}

TEST_CASE("PiecewisePolynomial breaks, ends and values at the breaks") {
  const PiecewisePolynomial poly = TwoPieces();
  CHECK(poly.Breaks() == std::vector<double>{0.0, 1.0, 3.0});
  CHECK(poly.start() == 0.0);
  CHECK(poly.end() == 3.0);
  // At a sample the value is the sample itself (exactly).
  CHECK(At(poly, 0.0) == std::vector<double>{P0(0.0), Q0(0.0)});
  CHECK(At(poly, 0.4) == std::vector<double>{P0(0.4), Q0(0.4)});
  CHECK(At(poly, 2.7) == std::vector<double>{P1(2.7), Q1(2.7)});
  CHECK(At(poly, 3.0) == std::vector<double>{P1(3.0), Q1(3.0)});
  // At an interior break the later piece applies (right-continuous).
  CHECK(At(poly, 1.0) == std::vector<double>{P1(1.0), Q1(1.0)});
  CHECK(At(poly, std::nextafter(1.0, 0.0))[0] == Approx(P0(1.0)).epsilon(1e-14));
}

TEST_CASE("PiecewisePolynomial extends the end pieces outside its interval") {
  const PiecewisePolynomial poly = TwoPieces();
  for (const double t : {-0.5, -2.0}) {
    const std::vector<double> v = At(poly, t);
    CHECK(v[0] == Approx(P0(t)).epsilon(1e-13));
    CHECK(v[1] == Approx(Q0(t)).epsilon(1e-13));
  }
  for (const double t : {3.25, 4.0}) {
    const std::vector<double> v = At(poly, t);
    CHECK(v[0] == Approx(P1(t)).epsilon(1e-12));
    CHECK(v[1] == Approx(Q1(t)).epsilon(1e-12));
  }
}

TEST_CASE("A one-sample piece is constant") {
  PiecewisePolynomial poly(1);
  poly.AddPiece({2.0}, Eigen::MatrixXd::Constant(1, 1, 7.5));
  CHECK(At(poly, 2.0)[0] == 7.5);
  CHECK(At(poly, -10.0)[0] == 7.5);
  CHECK(poly.Breaks() == std::vector<double>{2.0, 2.0});
}

TEST_CASE("AddPiece and Evaluate check their arguments") {
  PiecewisePolynomial poly(2);
  CHECK_THROWS_AS(poly.AddPiece({0.0, 1.0}, Eigen::MatrixXd::Zero(3, 2)), InternalError);
  CHECK_THROWS_AS(poly.AddPiece({0.0, 1.0}, Eigen::MatrixXd::Zero(2, 1)), InternalError);
  CHECK_THROWS_AS(poly.AddPiece({}, Eigen::MatrixXd::Zero(0, 2)), InternalError);
  std::vector<double> out(2);
  CHECK_THROWS_AS(poly.Evaluate(0.0, out), InternalError);  // no pieces yet
  poly.AddPiece({0.0, 1.0}, Eigen::MatrixXd::Zero(2, 2));
  CHECK_THROWS_AS(poly.AddPiece({0.5, 2.0}, Eigen::MatrixXd::Zero(2, 2)), InternalError);
  std::vector<double> wrong(3);
  CHECK_THROWS_AS(poly.Evaluate(0.5, wrong), InternalError);
}

TEST_CASE("Trajectory evaluates its state and control pieces") {
  Trajectory trajectory;
  trajectory.t0 = 0.0;
  trajectory.tf = 3.0;
  trajectory.state = TwoPieces();
  trajectory.control = PiecewisePolynomial(1);
  trajectory.control.AddPiece({0.0, 3.0}, (Eigen::MatrixXd(2, 1) << 1.0, 4.0).finished());
  std::vector<double> x(2), u(1);
  trajectory.State(2.0, x);
  trajectory.Control(2.0, u);
  CHECK(x[0] == Approx(P1(2.0)).epsilon(1e-14));
  CHECK(x[1] == Approx(Q1(2.0)).epsilon(1e-14));
  CHECK(u[0] == Approx(3.0).epsilon(1e-15));
}

TEST_CASE("PiecewisePolynomial keeps a piece of zero length as its one point") {
  // A phase whose free duration ends at 0 has all its nodes at one time.
  PiecewisePolynomial poly(2);
  Eigen::MatrixXd values(3, 2);
  values << 1.0, -2.0, 1.0, -2.0, 1.0, -2.0;
  poly.AddPiece({0.5, 0.5, 0.5}, values);
  CHECK(poly.piece_samples(0) == 1);
  for (const double t : {0.5, 0.0, 2.0}) {
    const std::vector<double> v = At(poly, t);
    CHECK(v[0] == 1.0);
    CHECK(v[1] == -2.0);
  }
}

}  // namespace
}  // namespace ocplab
