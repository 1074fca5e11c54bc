#include "ocplab/core/derivative_pattern.h"

#include "ocplab/core/error.h"

namespace ocplab {

DerivativePattern::DerivativePattern(int outputs, int inputs, std::vector<char> jacobian,
                                     std::vector<char> hessian)
    : outputs_(outputs),
      inputs_(inputs),
      jacobian_(std::move(jacobian)),
      hessian_(std::move(hessian)),
      rows_(outputs) {
  OCPLAB_ASSERT(outputs >= 0 && inputs >= 0);
  OCPLAB_ASSERT(static_cast<int>(jacobian_.size()) == outputs * inputs);
  OCPLAB_ASSERT(static_cast<int>(hessian_.size()) == inputs * inputs);
  for (int i = 0; i < outputs; ++i) {
    for (int j = 0; j < inputs; ++j) {
      if (jacobian_[i * inputs + j] != 0) rows_[i].push_back(j);
    }
  }
  for (int j = 0; j < inputs; ++j) {
    for (int k = 0; k < j; ++k) {
      const char entry = hessian_[j * inputs + k] != 0 || hessian_[k * inputs + j] != 0;
      hessian_[j * inputs + k] = hessian_[k * inputs + j] = entry;
    }
  }
  for (int j = 0; j < inputs; ++j) {
    for (int k = 0; k < inputs; ++k) {
      if (hessian_[j * inputs + k] != 0) hessian_entries_.push_back({j, k});
    }
  }
}

DerivativePattern DerivativePattern::Dense(int outputs, int inputs) {
  return DerivativePattern(outputs, inputs, std::vector<char>(outputs * inputs, 1),
                           std::vector<char>(inputs * inputs, 1));
}

std::vector<int> DerivativePattern::JacobianUnion(int first, int last) const {
  std::vector<int> inputs;
  for (int j = 0; j < inputs_; ++j) {
    for (int i = first; i < last; ++i) {
      if (jacobian(i, j)) {
        inputs.push_back(j);
        break;
      }
    }
  }
  return inputs;
}

int DerivativePattern::jacobian_nonzeros() const {
  int count = 0;
  for (const auto& row : rows_) count += static_cast<int>(row.size());
  return count;
}

int DerivativePattern::hessian_lower_nonzeros() const {
  int count = 0;
  for (const auto& [j, k] : hessian_entries_) count += j >= k ? 1 : 0;
  return count;
}

}  // namespace ocplab
