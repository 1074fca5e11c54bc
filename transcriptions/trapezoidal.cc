#include "ocplab/transcriptions/trapezoidal.h"

namespace ocplab::transcriptions {
namespace {

void InterpolateTrapezoidal(const CollocationScheme& scheme, const CollocationSolution& s,
                            Trajectory& trajectory) {
  for (const auto& [k, next] : scheme.intervals) {
    const double h = s.times[next] - s.times[k];
    Eigen::MatrixXd states(3, s.states.cols());
    states.row(0) = s.states.row(k);
    states.row(1) = s.states.row(k) + h / 8.0 * (3.0 * s.rates.row(k) + s.rates.row(next));
    states.row(2) = s.states.row(next);
    trajectory.state.AddPiece({s.times[k], s.times[k] + h / 2, s.times[next]}, states);
    Eigen::MatrixXd controls(2, s.controls.cols());
    controls.row(0) = s.controls.row(k);
    controls.row(1) = s.controls.row(next);
    trajectory.control.AddPiece({s.times[k], s.times[next]}, controls);
  }
}

}  // namespace

CollocationScheme Trapezoidal::Scheme(const Mesh& mesh) const {
  CollocationScheme scheme;
  const int intervals = mesh.intervals();
  scheme.tau = mesh.breaks;
  scheme.evaluated.assign(intervals + 1, 1);
  scheme.path.assign(intervals + 1, 1);
  scheme.quadrature.assign(intervals + 1, 0.0);
  scheme.num_defect_rows = intervals;
  for (int k = 0; k < intervals; ++k) {
    const double h = mesh.breaks[k + 1] - mesh.breaks[k];
    scheme.state_coefficients.push_back({k, k, -1.0});
    scheme.state_coefficients.push_back({k, k + 1, 1.0});
    scheme.rate_coefficients.push_back({k, k, h / 2});
    scheme.rate_coefficients.push_back({k, k + 1, h / 2});
    scheme.quadrature[k] += h / 2;
    scheme.quadrature[k + 1] += h / 2;
    scheme.intervals.push_back({k, k + 1});
  }
  scheme.interpolate = InterpolateTrapezoidal;
  return scheme;
}

SchemeShape Trapezoidal::Shape(const Mesh& mesh) const {
  const double k = mesh.intervals();
  return {.nodes = k + 1, .evaluated = k + 1, .defect_rows = k, .state_coefficients = 2 * k,
          .rate_coefficients = 2 * k, .largest_interval = 2, .block_sum_squares = 4 * k};
}

}  // namespace ocplab::transcriptions
