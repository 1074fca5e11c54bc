#include "ocplab/core/problem.h"

#include <algorithm>

#include "ocplab/core/error.h"

namespace ocplab {

Problem::Problem(std::string name, Dimensions dims, PhaseSetup setup, ParameterValues parameters)
    : name_(std::move(name)),
      dims_(dims),
      setup_(std::move(setup)),
      parameters_(std::move(parameters)),
      point_pattern_(DerivativePattern::Dense(point_outputs(), point_size())),
      boundary_pattern_(DerivativePattern::Dense(boundary_outputs(), boundary_size())) {
  setup_.Validate(dims_);
}

void Problem::SetDerivativePatterns(DerivativePattern point, DerivativePattern boundary) {
  OCPLAB_ASSERT(point.outputs() == point_outputs() && point.inputs() == point_size());
  OCPLAB_ASSERT(boundary.outputs() == boundary_outputs() && boundary.inputs() == boundary_size());
  point_pattern_ = std::move(point);
  boundary_pattern_ = std::move(boundary);
}

std::vector<DerivedValue> Problem::Derived(const Trajectory&) const { return {}; }

void Problem::RunningResidualJacobian(std::span<const double>, std::span<double>,
                                      std::span<double>) const {
  throw InternalError("RunningResidualJacobian called on a problem without running residuals");
}

void Problem::Dynamics(double t, std::span<const double> x, std::span<const double> u,
                       std::span<const double> p, std::span<double> xdot) const {
  OCPLAB_ASSERT(static_cast<int>(x.size()) == dims_.states);
  std::vector<double> z(point_size()), values(point_outputs());
  std::copy(x.begin(), x.end(), z.begin());
  std::copy(u.begin(), u.end(), z.begin() + dims_.states);
  std::copy(p.begin(), p.end(), z.begin() + dims_.states + dims_.controls);
  z[point_time_index()] = t;
  PointValues(z, values);
  std::copy_n(values.begin(), dims_.states, xdot.begin());
}

}  // namespace ocplab
