// The cost of one factorisation of an interior-point method's KKT matrix, alone: the lower
// limit of the cost of one Ipopt iteration, which factorises this matrix at least once.
//
// Ipopt's primal-dual step (Waechter and Biegler, Math. Program. 106 (2006), eq. 13, the
// "augmented system") solves, with a slack s_i for every inequality row d_i (d(x) - s = 0,
// d_L <= s <= d_U) and the equality rows c,
//   [ W + Sigma_x + delta_w I   0        J_c^T       J_d^T     ] [dx ]
//   [ 0                         Sigma_s  0           -I        ] [ds ]   = - [residuals],
//   [ J_c                       0        -delta_c I  0         ] [dl_c]
//   [ J_d                       -I       0           -delta_c I] [dl_d]
// W the Hessian of the Lagrangian sigma f + lambda^T c, J the constraint Jacobian, Sigma the
// diagonal of the bound multipliers over the bound distances, z_L/(x - x_L) + z_U/(x_U - x)
// (and the same for s).  The matrix is assembled at a given point from the NLP's own Jacobian and Hessian patterns
// and values, and factorised by the MUMPS that Ipopt links, with Ipopt 3.11's settings for it
// (IpMumpsSolverInterface.cpp): symmetric indefinite (SYM = 2), ICNTL(6) = 7, ICNTL(7) = the
// ordering, ICNTL(8) = 77, ICNTL(10) = 0, ICNTL(13) = 1, ICNTL(14) = 1000, CNTL(1) = 1e-6.
// Sigma is not an output of the NLP solve; it is taken as mu / d_i^2, d_i the distance of x_i
// (or s_i = d_i(x)) to its nearer finite bound (at least 1e-8) and mu = 1e-8, what it
// approaches near the end of a solve for an inactive bound (z = mu / d); delta_w = delta_c = 0
// (the constraint block's diagonal is in the pattern, as in Ipopt).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ocplab/core/nlp.h"

namespace ocplab::solvers {

/// What to time.
struct KktFactorisationOptions {
  int ordering = 7;  ///< MUMPS ICNTL(7): 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD, 7 auto.
  int repeats = 5;   ///< Numerical factorisations timed; the median is reported.

  /// Throws InvalidInput for an ordering outside [0, 7] or repeats outside [1, 1000].
  void Validate() const;
};

/// Sizes and times of the factorisation.
struct KktFactorisation {
  bool ok = false;            ///< MUMPS succeeded (INFOG(1) >= 0).
  int mumps_error = 0;        ///< INFOG(1) when not ok.
  int dimension = 0;          ///< n + (inequality rows) + m.
  int matrix_nonzeros = 0;    ///< Lower-triangle entries of the KKT matrix.
  long long factor_entries = 0;  ///< Entries in the factors (INFOG(29)).
  double factor_flops = 0.0;     ///< Operations of the elimination (RINFOG(3)).
  int negative_eigenvalues = 0;  ///< INFOG(12): m for a step in the right inertia.
  double analysis_seconds = 0.0;       ///< Ordering and symbolic analysis (JOB = 1), once.
  double factorisation_seconds = 0.0;  ///< Numerical factorisation (JOB = 2), median.
  double solve_seconds = 0.0;          ///< One solve with the factors (JOB = 3), median.
  std::vector<double> factorisation_samples;  ///< Every timed factorisation.
};

/// Assembles the KKT matrix of `nlp` at x with multipliers lambda (L = f + lambda^T c) as in
/// the header comment and times its MUMPS factorisation.  Sizes must match the NLP.
KktFactorisation TimeKktFactorisation(const Nlp& nlp, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& lambda,
                                      const KktFactorisationOptions& options = {});

}  // namespace ocplab::solvers
