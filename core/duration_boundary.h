// A phase whose boundary constraint is its duration, b = tf - t0, within bounds (tf - t0 >= 0
// unless given): in a multi-phase problem with free junction times (core/multiphase_problem.h)
// it keeps a phase from running backwards in time.  A model derives from DurationBoundary,
// counts the row in its kDimensions (.boundary = 1) and names and bounds it in its setup with
// SetDurationBounds.
#pragma once

#include <span>
#include <utility>

#include "ocplab/core/phase_setup.h"

namespace ocplab {

/// b = tf - t0, the boundary constraints of a model that has no other.
struct DurationBoundary {
  template <typename T>
  void BoundaryConstraints(const T& t0, std::span<const T>, const T& tf, std::span<const T>,
                           std::span<const T>, std::span<T> b) const {
    b[0] = tf - t0;
  }
};

/// Names the boundary row "duration" and bounds it by `bounds`.
inline void SetDurationBounds(PhaseSetup& setup, Bounds bounds = {{0.0}, {kInfinity}}) {
  setup.boundary_names = {"duration"};
  setup.boundary = std::move(bounds);
}

}  // namespace ocplab
