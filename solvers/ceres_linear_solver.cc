#include "ocplab/solvers/ceres_linear_solver.h"

namespace ocplab::solvers {

void ChooseLinearSolver(ceres::Solver::Options& options) {
  options.linear_solver_type = ceres::DENSE_QR;
  for (const ceres::SparseLinearAlgebraLibraryType library :
       {ceres::SUITE_SPARSE, ceres::EIGEN_SPARSE}) {
    if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(library)) {
      options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      options.sparse_linear_algebra_library_type = library;
      return;
    }
  }
}

}  // namespace ocplab::solvers
