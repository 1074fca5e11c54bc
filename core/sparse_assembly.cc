#include "ocplab/core/sparse_assembly.h"

#include <algorithm>
#include <numeric>

namespace ocplab {

SparsityPattern PatternRecorder::Finish(std::vector<int>& slots) const {
  std::vector<int> order(entries_.size());
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](int a, int b) {
    return entries_[a].row != entries_[b].row ? entries_[a].row < entries_[b].row
                                              : entries_[a].col < entries_[b].col;
  };
  std::stable_sort(order.begin(), order.end(), less);
  SparsityPattern pattern;
  slots.assign(entries_.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) {
    const Entry& entry = entries_[order[k]];
    if (k == 0 || less(order[k - 1], order[k])) {
      pattern.rows.push_back(entry.row);
      pattern.cols.push_back(entry.col);
    }
    slots[order[k]] = pattern.nonzeros() - 1;
  }
  return pattern;
}

ValueAccumulator::ValueAccumulator(std::span<const int> slots, std::span<double> values)
    : slots_(slots), values_(values) {
  std::fill(values_.begin(), values_.end(), 0.0);
}

}  // namespace ocplab
