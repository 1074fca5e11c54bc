#include "ocplab/transcriptions/hermite_simpson.h"

namespace ocplab::transcriptions {
namespace {

void InterpolateHermiteSimpson(const CollocationScheme& scheme, const CollocationSolution& s,
                               Trajectory& trajectory) {
  for (const auto& [k, next] : scheme.intervals) {
    const int mid = k + 1;
    const double h = s.times[next] - s.times[k];
    // Samples of the cubic Hermite polynomial at s = 0, 1/3, 2/3, 1.
    Eigen::MatrixXd states(4, s.states.cols());
    std::vector<double> times;
    for (int i = 0; i < 4; ++i) {
      const double f = i / 3.0;
      const double h00 = 2 * f * f * f - 3 * f * f + 1, h10 = f * f * f - 2 * f * f + f;
      const double h01 = -2 * f * f * f + 3 * f * f, h11 = f * f * f - f * f;
      states.row(i) = h00 * s.states.row(k) + h10 * h * s.rates.row(k) +
                      h01 * s.states.row(next) + h11 * h * s.rates.row(next);
      times.push_back(s.times[k] + f * h);
    }
    times.back() = s.times[next];
    trajectory.state.AddPiece(times, states);
    Eigen::MatrixXd controls(3, s.controls.cols());
    controls.row(0) = s.controls.row(k);
    controls.row(1) = s.controls.row(mid);
    controls.row(2) = s.controls.row(next);
    trajectory.control.AddPiece({s.times[k], s.times[mid], s.times[next]}, controls);
  }
}

}  // namespace

CollocationScheme HermiteSimpson::Scheme(const Mesh& mesh) const {
  CollocationScheme scheme;
  const int intervals = mesh.intervals();
  const int nodes = 2 * intervals + 1;
  for (int k = 0; k < intervals; ++k) {
    scheme.tau.push_back(mesh.breaks[k]);
    scheme.tau.push_back(0.5 * (mesh.breaks[k] + mesh.breaks[k + 1]));
  }
  scheme.tau.push_back(1.0);
  scheme.evaluated.assign(nodes, 1);
  scheme.path.assign(nodes, 1);
  scheme.quadrature.assign(nodes, 0.0);
  scheme.num_defect_rows = 2 * intervals;
  for (int k = 0; k < intervals; ++k) {
    const double h = mesh.breaks[k + 1] - mesh.breaks[k];
    const int left = 2 * k, mid = left + 1, right = left + 2;
    const int hermite = 2 * k, simpson = 2 * k + 1;
    scheme.state_coefficients.push_back({hermite, left, -0.5});
    scheme.state_coefficients.push_back({hermite, mid, 1.0});
    scheme.state_coefficients.push_back({hermite, right, -0.5});
    scheme.rate_coefficients.push_back({hermite, left, h / 8});
    scheme.rate_coefficients.push_back({hermite, right, -h / 8});
    scheme.state_coefficients.push_back({simpson, left, -1.0});
    scheme.state_coefficients.push_back({simpson, right, 1.0});
    scheme.rate_coefficients.push_back({simpson, left, h / 6});
    scheme.rate_coefficients.push_back({simpson, mid, 4 * h / 6});
    scheme.rate_coefficients.push_back({simpson, right, h / 6});
    scheme.quadrature[left] += h / 6;
    scheme.quadrature[mid] += 4 * h / 6;
    scheme.quadrature[right] += h / 6;
    scheme.intervals.push_back({left, right});
  }
  scheme.interpolate = InterpolateHermiteSimpson;
  return scheme;
}

SchemeShape HermiteSimpson::Shape(const Mesh& mesh) const {
  const double k = mesh.intervals();
  return {.nodes = 2 * k + 1, .evaluated = 2 * k + 1, .defect_rows = 2 * k,
          .state_coefficients = 5 * k, .rate_coefficients = 5 * k, .largest_interval = 3,
          .block_sum_squares = 9 * k};
}

}  // namespace ocplab::transcriptions
