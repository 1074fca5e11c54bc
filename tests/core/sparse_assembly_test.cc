#include "ocplab/core/sparse_assembly.h"

#include <catch2/catch.hpp>

#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

/// A generator as the transcriptions write them: a fixed sequence of contributions, some of
/// them to the same entry, in no particular order.
template <typename Sink>
void Emit(Sink& sink, double scale) {
  sink.Add(2, 1, 1.0 * scale);
  sink.Add(0, 0, 2.0 * scale);
  sink.Add(2, 1, 3.0 * scale);
  sink.Add(1, 3, 4.0 * scale);
  sink.Add(0, 0, 5.0 * scale);
  sink.Add(1, 0, 6.0 * scale);
  sink.Add(0, 2, 7.0 * scale);
}

TEST_CASE("PatternRecorder merges duplicates and sorts by (row, col)") {
  PatternRecorder recorder;
  Emit(recorder, 1.0);
  std::vector<int> slots;
  const SparsityPattern pattern = recorder.Finish(slots);
  CHECK(pattern.nonzeros() == 5);
  CHECK(pattern.rows == std::vector<int>{0, 0, 1, 1, 2});
  CHECK(pattern.cols == std::vector<int>{0, 2, 0, 3, 1});
  // Each contribution's slot is the index of its entry.
  CHECK(slots == std::vector<int>{4, 0, 4, 3, 0, 2, 1});
}

TEST_CASE("ValueAccumulator replays the slots, summing duplicates") {
  PatternRecorder recorder;
  Emit(recorder, 1.0);
  std::vector<int> slots;
  const SparsityPattern pattern = recorder.Finish(slots);
  std::vector<double> values(pattern.nonzeros(), 99.0);  // zeroed by the accumulator
  {
    ValueAccumulator sink(slots, values);
    Emit(sink, 1.0);
    sink.Finish();
  }
  CHECK(values == std::vector<double>{7.0, 7.0, 6.0, 4.0, 4.0});
  // A second replay starts from zero again.
  ValueAccumulator sink(slots, values);
  Emit(sink, -0.5);
  sink.Finish();
  CHECK(values == std::vector<double>{-3.5, -3.5, -3.0, -2.0, -2.0});
}

TEST_CASE("ValueAccumulator::Finish asserts that the replay was complete") {
  PatternRecorder recorder;
  Emit(recorder, 1.0);
  std::vector<int> slots;
  const SparsityPattern pattern = recorder.Finish(slots);
  std::vector<double> values(pattern.nonzeros());
  ValueAccumulator sink(slots, values);
  sink.Add(2, 1, 1.0);
  sink.Add(0, 0, 1.0);
  CHECK_THROWS_AS(sink.Finish(), InternalError);
  for (int k = 2; k < static_cast<int>(slots.size()); ++k) sink.Add(0, 0, 0.0);
  CHECK_NOTHROW(sink.Finish());
}

TEST_CASE("An empty recording gives an empty pattern") {
  const PatternRecorder recorder;
  std::vector<int> slots{1, 2, 3};
  const SparsityPattern pattern = recorder.Finish(slots);
  CHECK(pattern.nonzeros() == 0);
  CHECK(slots.empty());
  std::vector<double> values;
  const ValueAccumulator sink(slots, values);
  CHECK_NOTHROW(sink.Finish());
}

TEST_CASE("Entries in one row keep column order, the lower triangle stays lower") {
  PatternRecorder recorder;
  for (int row = 3; row >= 0; --row) {
    for (int col = row; col >= 0; --col) recorder.Add(row, col, 0.0);
  }
  std::vector<int> slots;
  const SparsityPattern pattern = recorder.Finish(slots);
  REQUIRE(pattern.nonzeros() == 10);
  for (int k = 0; k < pattern.nonzeros(); ++k) {
    CHECK(pattern.rows[k] >= pattern.cols[k]);
    if (k > 0) {
      const bool ordered = pattern.rows[k - 1] < pattern.rows[k] ||
                           (pattern.rows[k - 1] == pattern.rows[k] &&
                            pattern.cols[k - 1] < pattern.cols[k]);
      CHECK(ordered);
    }
  }
  // The first contribution was (3, 3), the last entry in (row, col) order.
  CHECK(slots.front() == 9);
  CHECK(slots.back() == 0);
}

}  // namespace
}  // namespace ocplab
