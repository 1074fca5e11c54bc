#include "ocplab/transcriptions/legendre_gauss_lobatto.h"

#include <algorithm>

#include "ocplab/core/lagrange_interpolation.h"
#include "ocplab/core/nlp.h"  // AsSpan
#include "ocplab/transcriptions/legendre_points.h"
#include "ocplab/transcriptions/pseudospectral_shape.h"

namespace ocplab::transcriptions {
namespace {

/// State and control: the Lagrange polynomial through each interval's nodes.
void InterpolateLobatto(const CollocationScheme& scheme, const CollocationSolution& s,
                        Trajectory& trajectory) {
  for (const auto& [first, last] : scheme.intervals) {
    const int n = last - first + 1;
    const std::vector<double> times(s.times.begin() + first, s.times.begin() + last + 1);
    trajectory.state.AddPiece(times, s.states.middleRows(first, n));
    trajectory.control.AddPiece(times, s.controls.middleRows(first, n));
  }
}

}  // namespace

CollocationScheme LobattoPseudospectral::Scheme(const Mesh& mesh) const {
  CollocationScheme scheme;
  scheme.tau = {0.0};
  scheme.quadrature = {0.0};
  int first = 0;  // The interval's first node, shared with the previous interval.
  for (int k = 0; k < mesh.intervals(); ++k) {
    const int n = mesh.degrees[k];
    const double start = mesh.breaks[k], h = mesh.breaks[k + 1] - start;
    const CollocationPoints points = LegendreGaussLobatto(n);
    const Eigen::MatrixXd d = DifferentiationMatrix(AsSpan(points.nodes));
    for (int i = 1; i < n - 1; ++i) scheme.tau.push_back(start + (points.nodes[i] + 1) * h / 2);
    scheme.tau.push_back(mesh.breaks[k + 1]);
    scheme.quadrature.resize(scheme.tau.size(), 0.0);
    const int row = scheme.num_defect_rows;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        scheme.state_coefficients.push_back({row + i, first + j, d(i, j)});
      }
      scheme.rate_coefficients.push_back({row + i, first + i, h / 2});
      scheme.quadrature[first + i] += h / 2 * points.weights[i];
    }
    scheme.num_defect_rows += n;
    scheme.intervals.push_back({first, first + n - 1});
    first += n - 1;
  }
  scheme.evaluated.assign(scheme.tau.size(), 1);
  scheme.path = scheme.evaluated;
  scheme.interpolate = InterpolateLobatto;
  return scheme;
}

SchemeShape LobattoPseudospectral::Shape(const Mesh& mesh) const {
  SchemeShape shape = PseudospectralShape(mesh, [](SchemeShape& s, double n) {
    s.nodes += n - 1;
    s.defect_rows += n;
    s.state_coefficients += n * n;
    s.rate_coefficients += n;
    s.largest_interval = std::max(s.largest_interval, n);
    s.block_sum_squares += n * n;
  });
  shape.evaluated = shape.nodes;
  return shape;
}

}  // namespace ocplab::transcriptions
