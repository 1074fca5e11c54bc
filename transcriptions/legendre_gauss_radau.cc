#include "ocplab/transcriptions/legendre_gauss_radau.h"

#include <algorithm>
#include <span>
#include <utility>

#include "ocplab/core/lagrange_interpolation.h"
#include "ocplab/transcriptions/legendre_points.h"
#include "ocplab/transcriptions/pseudospectral_shape.h"

namespace ocplab::transcriptions {
namespace {

/// State through the n + 1 support points; control through the n collocation points,
/// sampled also at the interval end by extrapolation.
void InterpolateRadau(const CollocationScheme& scheme, const CollocationSolution& s,
                      Trajectory& trajectory) {
  for (const auto& [first, last] : scheme.intervals) {
    const int n = last - first;
    const std::vector<double> times(s.times.begin() + first, s.times.begin() + last + 1);
    trajectory.state.AddPiece(times, s.states.middleRows(first, n + 1));
    const std::span<const double> collocation(times.data(), n);
    const Eigen::RowVectorXd end =
        LagrangeBasis(collocation, BarycentricWeights(collocation), times.back()).transpose() *
        s.controls.middleRows(first, n);
    Eigen::MatrixXd controls(n + 1, s.controls.cols());
    controls << s.controls.middleRows(first, n), end;
    trajectory.control.AddPiece(times, std::move(controls));
    if (!scheme.evaluated[last]) trajectory.nodes.controls.row(last) = end;
  }
}

}  // namespace

CollocationScheme RadauPseudospectral::Scheme(const Mesh& mesh) const {
  CollocationScheme scheme;
  for (int k = 0; k < mesh.intervals(); ++k) {
    const int n = mesh.degrees[k];
    const double start = mesh.breaks[k], h = mesh.breaks[k + 1] - start;
    const CollocationPoints points = LegendreGaussRadau(n);
    const Eigen::MatrixXd d = RadauDifferentiationMatrix(points.nodes);
    const int first = scheme.num_nodes(), row = scheme.num_defect_rows;
    for (int i = 0; i < n; ++i) {
      scheme.tau.push_back(start + (points.nodes[i] + 1) * h / 2);
      scheme.quadrature.push_back(h / 2 * points.weights[i]);
      for (int j = 0; j <= n; ++j) {
        scheme.state_coefficients.push_back({row + i, first + j, d(i, j)});
      }
      scheme.rate_coefficients.push_back({row + i, first + i, h / 2});
    }
    scheme.num_defect_rows += n;
    scheme.intervals.push_back({first, first + n});
  }
  scheme.tau.push_back(1.0);
  scheme.quadrature.push_back(0.0);
  scheme.evaluated.assign(scheme.tau.size(), 1);
  scheme.evaluated.back() = 0;
  scheme.path = scheme.evaluated;
  scheme.interpolate = InterpolateRadau;
  return scheme;
}

SchemeShape RadauPseudospectral::Shape(const Mesh& mesh) const {
  return PseudospectralShape(mesh, [](SchemeShape& s, double n) {
    s.nodes += n;
    s.evaluated += n;
    s.defect_rows += n;
    s.state_coefficients += n * (n + 1);
    s.rate_coefficients += n;
    s.largest_interval = std::max(s.largest_interval, n + 1);
    s.block_sum_squares += (n + 1) * (n + 1);
  });
}

}  // namespace ocplab::transcriptions
