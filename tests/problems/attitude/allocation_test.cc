#include "ocplab/problems/attitude/allocation.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/papers/thruster_attitude_reproduction.h"
#include "ocplab/problems/attitude/allocation_nlp.h"

namespace ocplab::problems::attitude {
namespace {

Eigen::VectorXd FirstColumn(int n) {
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(n);
  beta(0) = 1.0;
  return beta;
}

// Brute-force LP optimum: every vertex of {D delta = u, 0 <= delta <= lim} has n - 3
// components at a bound; enumerate them, solve for the other three, keep the best feasible.
double BruteForceBestBurn(const ThrusterSet& set, const Eigen::Vector3d& u) {
  const int n = set.size();
  const double lim = set.thrust_limit();
  double best = -1.0;
  for (int mask = 0; mask < (1 << n); ++mask) {  // the three basic components
    if (__builtin_popcount(mask) != 3) continue;
    std::vector<int> basic, fixed;
    for (int i = 0; i < n; ++i) ((mask >> i) & 1 ? basic : fixed).push_back(i);
    const int m = static_cast<int>(fixed.size());
    for (int bounds = 0; bounds < (1 << m); ++bounds) {
      Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
      for (int k = 0; k < m; ++k) delta(fixed[k]) = ((bounds >> k) & 1) ? lim : 0.0;
      Eigen::Matrix3d b;
      for (int k = 0; k < 3; ++k) b.col(k) = set.torque_matrix().col(basic[k]);
      if (std::abs(b.determinant()) < 1e-12) continue;
      const Eigen::Vector3d rest = b.partialPivLu().solve(u - set.torque_matrix() * delta);
      bool feasible = true;
      for (int k = 0; k < 3; ++k) {
        feasible = feasible && rest(k) >= -1e-12 && rest(k) <= lim + 1e-12;
        delta(basic[k]) = rest(k);
      }
      if (feasible) best = std::max(best, set.BurnEfficiency(delta));
    }
  }
  return best;
}

ThrusterSet FiveThrusters() {
  std::vector<Thruster> t = PaperThrusters().thrusters();
  t.push_back({Eigen::Vector3d(0.05, -0.10, -0.50), 90.0 * kDegree, 75.0 * kDegree});
  return ThrusterSet(t, 1.0);
}

// Four thrusters at the corners of a square, canted alternately by +-20 deg in longitude so
// that they have yaw authority: all on is torque free.
ThrusterSet SymmetricThrusters() {
  std::vector<Thruster> t;
  for (int k = 0; k < 4; ++k) {
    const double corner = (45.0 + 90.0 * k) * kDegree;
    t.push_back({Eigen::Vector3d(0.1 * std::cos(corner), 0.1 * std::sin(corner), -0.5),
                 corner + (k % 2 == 0 ? 20.0 : -20.0) * kDegree, 80.0 * kDegree});
  }
  return ThrusterSet(t, 1.0);
}

const std::vector<Eigen::Vector3d> kDemands = {
    {0.0, 0.0, 0.0}, {2e-3, 0.0, 0.0}, {0.0, 2e-3, 0.0}, {0.0, 0.0, -2e-3}, {1e-2, -1e-2, 5e-3}};

TEST_CASE("torque matrix follows eq. 1 of the paper") {
  const ThrusterSet set = PaperThrusters();
  const double lambda[4] = {181, 0, 1, 179}, phi[4] = {77, 79, 78, 80};
  const double x[4] = {0.13, -0.12, -0.11, 0.10}, y[4] = {0.08, 0.06, -0.09, -0.07},
               z[4] = {-0.51, -0.52, -0.49, -0.48};
  for (int i = 0; i < 4; ++i) {
    const double sl = std::sin(lambda[i] * kDegree), cl = std::cos(lambda[i] * kDegree);
    const double sp = std::sin(phi[i] * kDegree), cp = std::cos(phi[i] * kDegree);
    CHECK(set.torque_matrix()(0, i) == Approx(y[i] * sp - z[i] * cp * sl).margin(1e-15));
    CHECK(set.torque_matrix()(1, i) == Approx(z[i] * cp * cl - x[i] * sp).margin(1e-15));
    CHECK(set.torque_matrix()(2, i) == Approx(x[i] * cp * sl - y[i] * cp * cl).margin(1e-15));
  }
  // All four fire roughly along +z body: the burn axis.
  CHECK(set.burn_axis()(2) > 0.99);
  CHECK(set.BurnEfficiency(Eigen::VectorXd::Ones(4)) == Approx(1.0));
}

TEST_CASE("paper's null-space rule: exact torque, limits, maximal burn") {
  const ThrusterSet set = PaperThrusters();
  const NullSpaceAllocator allocator(set, FirstColumn(4));
  CHECK((set.torque_matrix() * allocator.null_vector()).norm() < 1e-15);
  CHECK(allocator.null_vector().minCoeff() > 0.0);
  for (const auto& u : kDemands) {
    const Eigen::VectorXd positive = allocator.PositiveSolution(u);
    CHECK(positive.minCoeff() == Approx(0.0).margin(1e-15));  // alpha_1: one thruster at 0
    const Allocation a = allocator.Allocate(u);
    CHECK(a.torque_error < 1e-14);
    CHECK(a.delta.maxCoeff() == Approx(1.0));  // alpha_2: one thruster at delta_lim
    CHECK(a.delta.minCoeff() >= 0.0);
    CHECK(a.burn_efficiency == Approx(BruteForceBestBurn(set, u)).epsilon(1e-12));
  }
  CHECK_THROWS_AS(NullSpaceAllocator(set, Eigen::VectorXd::Zero(3)), InvalidInput);
}

TEST_CASE("LP and QP through the solver layer agree with the paper where it is exact") {
  const ThrusterSet set = PaperThrusters();
  const NullSpaceAllocator paper(set, FirstColumn(4));
  for (const char* solver : {"nlopt-slsqp", "ipopt"}) {
    const NlpAllocator lp(set, AllocationObjective::kMaximumBurn,
                          papers::MakeNlpSolveFunction(solver), FirstColumn(4));
    const NlpAllocator qp(set, AllocationObjective::kNearestAllOn,
                          papers::MakeNlpSolveFunction(solver), FirstColumn(4));
    for (const auto& u : kDemands) {
      const Allocation p = paper.Allocate(u), l = lp.Allocate(u), q = qp.Allocate(u);
      INFO(solver << " u = " << u.transpose());
      REQUIRE(l.solved);
      REQUIRE(q.solved);
      CHECK(l.torque_error < 1e-9);
      CHECK(q.torque_error < 1e-9);
      CHECK((l.delta - p.delta).cwiseAbs().maxCoeff() < 1e-6);
      CHECK((q.delta - p.delta).cwiseAbs().maxCoeff() < 1e-6);
    }
  }
}

TEST_CASE("LP beats the null-space rule with a two-dimensional null space") {
  const ThrusterSet set = FiveThrusters();
  const NlpAllocator lp(set, AllocationObjective::kMaximumBurn,
                        papers::MakeNlpSolveFunction("ipopt"), Eigen::VectorXd::Ones(5));
  // beta = 1 gives delta_n = P 1, positive for this layout (no column of P is).
  const NullSpaceAllocator paper(set, Eigen::VectorXd::Ones(5));
  for (const auto& u : kDemands) {
    const Allocation l = lp.Allocate(u), p = paper.Allocate(u);
    const double best = BruteForceBestBurn(set, u);
    INFO("u = " << u.transpose());
    CHECK(l.torque_error < 1e-9);
    CHECK(l.burn_efficiency == Approx(best).epsilon(1e-7));
    CHECK(p.burn_efficiency <= best + 1e-12);
  }
  CHECK(paper.Allocate(kDemands[0]).burn_efficiency < BruteForceBestBurn(set, kDemands[0]) - 1e-3);
}

TEST_CASE("redistributed pseudo-inverse: exact for a symmetric layout, not for Table 1") {
  const ThrusterSet symmetric = SymmetricThrusters();
  const RedistributedPseudoInverseAllocator rpi(symmetric);
  const Allocation all_on = rpi.Allocate(Eigen::Vector3d::Zero());
  CHECK(all_on.torque_error < 1e-14);
  CHECK(all_on.burn_efficiency == Approx(1.0));
  // Table 1: the first pass from all-on pushes more than one thruster over the limit; the
  // remaining columns have rank < 3 and the all-on disturbance torque is not cancelled.
  const ThrusterSet paper = PaperThrusters();
  const RedistributedPseudoInverseAllocator rpi_paper(paper);
  const Allocation a = rpi_paper.Allocate(Eigen::Vector3d::Zero());
  CHECK(a.delta.minCoeff() >= 0.0);
  CHECK(a.delta.maxCoeff() <= 1.0);
  CHECK(a.torque_error > 1e-3);
}

TEST_CASE("allocation NLP with an unreachable torque returns the least torque error") {
  const ThrusterSet set = PaperThrusters();
  // Ipopt: SLSQP stalls on this degenerate LP at a vertex (all on but thruster 1).
  const NlpAllocator lp(set, AllocationObjective::kMaximumBurn, papers::MakeNlpSolveFunction("ipopt"),
                        FirstColumn(4));
  const Eigen::Vector3d u(0.0, -1.0, 0.0);  // beyond |D| delta_lim
  const Allocation a = lp.Allocate(u);
  REQUIRE(a.solved);
  // The best achievable pitch torque with 0 <= delta <= 1 fires the thrusters with d_i,y < 0.
  Eigen::VectorXd best = (set.torque_matrix().row(1).array() < 0.0).cast<double>();
  // |.|_2 <= |.|_1, and the L1 penalty (w = 1e3) trades at most 1 / w of torque error for burn.
  CHECK(a.torque_error <= (set.torque_matrix() * best - u).lpNorm<1>() + 1e-3);
  CHECK(a.torque_error < 0.99 * u.norm());
}

}  // namespace
}  // namespace ocplab::problems::attitude
