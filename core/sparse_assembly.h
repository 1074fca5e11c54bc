// Record-and-replay assembly of a sparse matrix from contributions.
//
// A generator emits (row, col, value) contributions in a fixed order.  The first pass,
// with a PatternRecorder, fixes the pattern: duplicates are merged, entries sorted by
// (row, col), and each contribution gets the index of its entry (its slot).  Later passes,
// with a ValueAccumulator, replay the same generator and add each value into its slot:
// no search and no allocation in the hot loop.  For a symmetric matrix the generator emits
// the lower triangle only (row >= col).
#pragma once

#include <span>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/nlp.h"

namespace ocplab {

class PatternRecorder {
 public:
  void Add(int row, int col, double /*value*/) { entries_.push_back({row, col}); }

  /// Merges duplicates; returns the pattern and writes each contribution's slot.
  SparsityPattern Finish(std::vector<int>& slots) const;

 private:
  struct Entry {
    int row, col;
  };
  std::vector<Entry> entries_;
};

class ValueAccumulator {
 public:
  /// Zeroes `values` and prepares to replay `slots`.
  ValueAccumulator(std::span<const int> slots, std::span<double> values);

  void Add(int /*row*/, int /*col*/, double value) {
    OCPLAB_ASSERT(next_ < slots_.size());
    values_[slots_[next_++]] += value;
  }

  /// Checks that the replay emitted exactly as many contributions as the recording.
  void Finish() const { OCPLAB_ASSERT(next_ == slots_.size()); }

 private:
  std::span<const int> slots_;
  std::span<double> values_;
  size_t next_ = 0;
};

}  // namespace ocplab
