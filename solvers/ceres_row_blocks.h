// How the Ceres adapters (internal to solvers/, included by .cc files only) hand Ceres the rows
// of the NLP's sparse matrices.  Every variable x_j is a parameter block of one value; a row of
// a pattern becomes one residual block (RowCostFunction) over the blocks of its columns, each
// Jacobian value
// added into the block of its column (a column listed twice adds up, as in the NLP's
// triplets); a variable in some block is held constant where its bounds are equal and gets a
// bound block where it has a finite bound.
#pragma once

#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/nlp.h"

namespace ocplab::solvers {

/// A Jacobian value of a row and the parameter block of its column.
struct RowTerm {
  int value;  ///< Index into the Jacobian values.
  int block;  ///< Parameter block of the value's column.
};

/// The residual block of one row: one residual over `blocks` one-value parameter blocks.
class RowCostFunction : public ceres::CostFunction {
 protected:
  RowCostFunction(int blocks, std::vector<RowTerm> terms)
      : blocks_(blocks), terms_(std::move(terms)) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(blocks, 1);
  }

  /// The Jacobian blocks Ceres asks for: zero, then, where the row is `active`, `factor`
  /// times the row's Jacobian values (`values`, indexed as the pattern).
  void SetJacobian(bool active, double factor, const double* values, double** jacobians) const {
    for (int block = 0; block < blocks_; ++block) {
      if (jacobians[block]) jacobians[block][0] = 0.0;
    }
    if (!active) return;
    for (const RowTerm& term : terms_) {
      if (jacobians[term.block]) jacobians[term.block][0] += factor * values[term.value];
    }
  }

 private:
  const int blocks_;
  const std::vector<RowTerm> terms_;
};

/// Adds one residual block per row of `pattern` (rows < `rows`) that has a column and passes
/// `keep`, built by `make(row, blocks, terms)`; `residuals` owns them.
template <typename Keep, typename Make>
void AddRowBlocks(const SparsityPattern& pattern, int rows, std::vector<double>& x,
                  ceres::Problem& problem,
                  std::vector<std::unique_ptr<ceres::CostFunction>>& residuals, Keep&& keep,
                  Make&& make) {
  std::vector<std::vector<int>> values_of_row(rows);
  for (int k = 0; k < pattern.nonzeros(); ++k) {
    OCPLAB_ASSERT(pattern.rows[k] >= 0 && pattern.rows[k] < rows);
    OCPLAB_ASSERT(pattern.cols[k] >= 0 && pattern.cols[k] < static_cast<int>(x.size()));
    values_of_row[pattern.rows[k]].push_back(k);
  }
  std::vector<int> block_of_column(x.size(), -1);
  for (int row = 0; row < rows; ++row) {
    if (!keep(row) || values_of_row[row].empty()) continue;
    std::vector<double*> blocks;
    std::vector<RowTerm> terms;
    for (const int k : values_of_row[row]) {
      int& block = block_of_column[pattern.cols[k]];
      if (block < 0) {
        block = static_cast<int>(blocks.size());
        blocks.push_back(&x[pattern.cols[k]]);
      }
      terms.push_back({k, block});
    }
    for (const int k : values_of_row[row]) block_of_column[pattern.cols[k]] = -1;
    residuals.push_back(make(row, static_cast<int>(blocks.size()), std::move(terms)));
    problem.AddResidualBlock(residuals.back().get(), nullptr, blocks);
  }
}

/// For each x_j in some residual block: constant where x_L,j = x_U,j, else, where a bound is
/// finite, the block make(j, x_L,j, x_U,j).  A variable in no block stays at its start.
template <typename Make>
void AddBoundBlocks(const Nlp& nlp, std::vector<double>& x, ceres::Problem& problem,
                    std::vector<std::unique_ptr<ceres::CostFunction>>& residuals, Make&& make) {
  for (int j = 0; j < nlp.num_variables(); ++j) {
    if (!problem.HasParameterBlock(&x[j])) continue;
    const double lower = nlp.variable_lower()[j];
    const double upper = nlp.variable_upper()[j];
    if (lower == upper) {
      problem.SetParameterBlockConstant(&x[j]);
    } else if (std::isfinite(lower) || std::isfinite(upper)) {
      residuals.push_back(make(j, lower, upper));
      problem.AddResidualBlock(residuals.back().get(), nullptr, &x[j]);
    }
  }
}

}  // namespace ocplab::solvers
