// Which entries of the derivatives of a vector function F: R^n -> R^m can be non-zero:
//   Jacobian pattern  J = {(i, j) : dF_i/dz_j may be non-zero},
//   Hessian pattern   H = {(j, k) : d2F_i/dz_j dz_k may be non-zero for some i},
// H being the union over the outputs, hence the pattern of the Hessian of w . F for every
// weight vector w.  H is symmetric.  A transcription assembles the NLP's Jacobian and Hessian
// of the Lagrangian from these patterns only (transcriptions/collocation_program.h), so an
// entry outside them is never stored and never reaches the solver's factorisation.
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace ocplab {

class DerivativePattern {
 public:
  /// The pattern of a function without outputs or inputs.
  DerivativePattern() = default;
  /// From row-major masks: jacobian (outputs x inputs) and hessian (inputs x inputs, made
  /// symmetric here); non-zero char = possibly non-zero entry.
  DerivativePattern(int outputs, int inputs, std::vector<char> jacobian,
                    std::vector<char> hessian);
  /// Every entry: the pattern of a function whose structure is unknown.
  static DerivativePattern Dense(int outputs, int inputs);

  int outputs() const { return outputs_; }
  int inputs() const { return inputs_; }
  bool jacobian(int output, int input) const { return jacobian_[output * inputs_ + input] != 0; }
  bool hessian(int j, int k) const { return hessian_[j * inputs_ + k] != 0; }

  /// The inputs output i may depend on, increasing.
  std::span<const int> JacobianRow(int output) const { return rows_[output]; }
  /// The inputs any of outputs [first, last) may depend on, increasing.
  std::vector<int> JacobianUnion(int first, int last) const;
  /// Every (j, k) of H, both triangles, in row-major order.
  std::span<const std::pair<int, int>> HessianEntries() const { return hessian_entries_; }

  int jacobian_nonzeros() const;
  /// Entries of H in its lower triangle (j >= k).
  int hessian_lower_nonzeros() const;

 private:
  int outputs_ = 0, inputs_ = 0;
  std::vector<char> jacobian_, hessian_;
  std::vector<std::vector<int>> rows_;
  std::vector<std::pair<int, int>> hessian_entries_;
};

}  // namespace ocplab
