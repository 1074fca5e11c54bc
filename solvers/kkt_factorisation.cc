#include "ocplab/solvers/kkt_factorisation.h"

#include <dmumps_c.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"
#include "ocplab/solvers/mumps_mutex.h"

namespace ocplab::solvers {
namespace {

constexpr double kMu = 1e-8;
constexpr double kMinimumDistance = 1e-8;

/// mu / d^2 for the distance d of v to its nearer finite bound; 0 without a finite bound.
double BarrierDiagonal(double v, double lower, double upper) {
  double distance = std::numeric_limits<double>::infinity();
  if (std::isfinite(lower)) distance = std::min(distance, v - lower);
  if (std::isfinite(upper)) distance = std::min(distance, upper - v);
  if (!std::isfinite(distance)) return 0.0;
  distance = std::max(distance, kMinimumDistance);
  return kMu / (distance * distance);
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// The lower triangle of the augmented system in 1-based triplets (MUMPS' input).
struct Triplets {
  std::vector<MUMPS_INT> rows, cols;
  std::vector<double> values;
  void Add(int row, int col, double value) {
    rows.push_back(row + 1);
    cols.push_back(col + 1);
    values.push_back(value);
  }
};

}  // namespace

void KktFactorisationOptions::Validate() const {
  if (ordering < 0 || ordering > 7) {
    throw InvalidInput("ordering", std::to_string(ordering), "an integer in [0, 7]");
  }
  if (repeats < 1 || repeats > 1000) {
    throw InvalidInput("repeats", std::to_string(repeats), "an integer in [1, 1000]");
  }
}

KktFactorisation TimeKktFactorisation(const Nlp& nlp, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& lambda,
                                      const KktFactorisationOptions& options) {
  options.Validate();
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  OCPLAB_ASSERT(x.size() == n && lambda.size() == m);
  KktFactorisation result;
  auto work = nlp.MakeWorkspace();
  const std::span<const double> xs(x.data(), n);
  std::vector<double> jacobian(nlp.jacobian_pattern().nonzeros());
  std::vector<double> hessian(nlp.hessian_pattern().nonzeros());
  Eigen::VectorXd c(m);
  if (!nlp.JacobianValues(xs, *work, jacobian) ||
      !nlp.HessianValues(xs, 1.0, std::span<const double>(lambda.data(), m), *work, hessian) ||
      !nlp.Constraints(xs, *work, std::span<double>(c.data(), m))) {
    return result;
  }
  // Columns: x (n), slacks of the inequality rows, then one row per constraint.
  std::vector<int> slack(m, -1);
  int slacks = 0;
  for (int r = 0; r < m; ++r) {
    if (nlp.constraint_lower()[r] < nlp.constraint_upper()[r]) slack[r] = n + slacks++;
  }
  const int constraint_offset = n + slacks;
  result.dimension = constraint_offset + m;

  Triplets k;
  std::vector<double> diagonal(n, 0.0);
  for (int i = 0; i < n; ++i) {
    diagonal[i] = BarrierDiagonal(x[i], nlp.variable_lower()[i], nlp.variable_upper()[i]);
  }
  for (int e = 0; e < nlp.hessian_pattern().nonzeros(); ++e) {
    const int row = nlp.hessian_pattern().rows[e], col = nlp.hessian_pattern().cols[e];
    double value = hessian[e];
    if (row == col) {
      value += diagonal[row];
      diagonal[row] = 0.0;  // added once
    }
    k.Add(row, col, value);
  }
  for (int i = 0; i < n; ++i) k.Add(i, i, diagonal[i]);  // Sigma where W has no diagonal
  for (int r = 0; r < m; ++r) {
    if (slack[r] < 0) continue;
    k.Add(slack[r], slack[r],
          BarrierDiagonal(c[r], nlp.constraint_lower()[r], nlp.constraint_upper()[r]));
    k.Add(constraint_offset + r, slack[r], -1.0);
  }
  for (int e = 0; e < nlp.jacobian_pattern().nonzeros(); ++e) {
    k.Add(constraint_offset + nlp.jacobian_pattern().rows[e], nlp.jacobian_pattern().cols[e],
          jacobian[e]);
  }
  for (int r = 0; r < m; ++r) k.Add(constraint_offset + r, constraint_offset + r, 0.0);
  result.matrix_nonzeros = static_cast<int>(k.values.size());

  const auto lock = LockMumps();
  DMUMPS_STRUC_C mumps{};
  mumps.job = -1;  // initialise
  mumps.par = 1;
  mumps.sym = 2;   // general symmetric (indefinite)
  mumps.comm_fortran = -987654;  // MPI_COMM_WORLD of the sequential library
  dmumps_c(&mumps);
  const auto icntl = [&](int index, int value) { mumps.icntl[index - 1] = value; };
  icntl(1, -1);  // no output
  icntl(2, -1);
  icntl(3, -1);
  icntl(4, 0);
  icntl(6, 7);
  icntl(7, options.ordering);
  icntl(8, 77);
  icntl(10, 0);
  icntl(13, 1);
  icntl(14, 1000);
  mumps.cntl[0] = 1e-6;
  mumps.n = result.dimension;
  mumps.nz = static_cast<MUMPS_INT>(k.values.size());
  mumps.irn = k.rows.data();
  mumps.jcn = k.cols.data();
  mumps.a = k.values.data();
  std::vector<double> rhs(result.dimension, 1.0);
  mumps.rhs = rhs.data();
  mumps.nrhs = 1;
  mumps.lrhs = result.dimension;

  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point start) {
    return SecondsSince(start);
  };
  const auto run = [&](int job) {
    mumps.job = job;
    const auto start = Clock::now();
    dmumps_c(&mumps);
    return seconds(start);
  };
  result.analysis_seconds = run(1);
  std::vector<double> solves;
  for (int repeat = 0; repeat < options.repeats && mumps.infog[0] >= 0; ++repeat) {
    result.factorisation_samples.push_back(run(2));
    if (mumps.infog[0] < 0) break;
    std::fill(rhs.begin(), rhs.end(), 1.0);
    solves.push_back(run(3));
  }
  result.ok = mumps.infog[0] >= 0 && !result.factorisation_samples.empty() && !solves.empty();
  result.mumps_error = mumps.infog[0];
  if (result.ok) {
    result.factorisation_seconds = Median(result.factorisation_samples);
    result.solve_seconds = Median(solves);
    // INFOG(29) entries in the factors (negative: that many millions), INFOG(12) negative
    // pivots, RINFOG(3) the elimination's operation count.
    const MUMPS_INT entries = mumps.infog[28];
    result.factor_entries = entries >= 0 ? entries : -1000000LL * entries;
    result.negative_eigenvalues = mumps.infog[11];
    result.factor_flops = mumps.rinfog[2];
  }
  mumps.job = -2;  // release
  dmumps_c(&mumps);
  return result;
}

}  // namespace ocplab::solvers
