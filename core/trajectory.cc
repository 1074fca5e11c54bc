#include "ocplab/core/trajectory.h"

#include <algorithm>
#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/core/lagrange_interpolation.h"

namespace ocplab {

void PiecewisePolynomial::AddPiece(std::vector<double> times, Eigen::MatrixXd values) {
  OCPLAB_ASSERT(!times.empty() && values.rows() == static_cast<int>(times.size()));
  OCPLAB_ASSERT(values.cols() == dimension_);
  OCPLAB_ASSERT(pieces_.empty() || times.front() >= pieces_.back().times.back());
  if (times.size() > 1 && times.front() == times.back()) {
    // A piece of zero length (a phase whose duration is free and ends at 0) is its one
    // point: the collocation conditions D x = h f with h = 0 leave its nodes alike.
    times = {times.front()};
    values.conservativeResize(1, Eigen::NoChange);
  }
  Eigen::VectorXd weights = BarycentricWeights(times);
  pieces_.push_back({std::move(times), std::move(weights), std::move(values)});
}

double PiecewisePolynomial::start() const { return pieces_.front().times.front(); }
double PiecewisePolynomial::end() const { return pieces_.back().times.back(); }

std::vector<double> PiecewisePolynomial::Breaks() const {
  std::vector<double> breaks;
  for (const auto& piece : pieces_) breaks.push_back(piece.times.front());
  breaks.push_back(end());
  return breaks;
}

int PiecewisePolynomial::PieceIndex(double t) const {
  // The last piece whose start is <= t.
  const auto after = std::upper_bound(
      pieces_.begin(), pieces_.end(), t,
      [](double value, const Piece& piece) { return value < piece.times.front(); });
  return std::max(0, static_cast<int>(after - pieces_.begin()) - 1);
}

void PiecewisePolynomial::Evaluate(double t, std::span<double> out) const {
  OCPLAB_ASSERT(!pieces_.empty());
  EvaluatePiece(PieceIndex(t), t, out);
}

void PiecewisePolynomial::EvaluatePiece(int k, double t, std::span<double> out) const {
  OCPLAB_ASSERT(k >= 0 && k < num_pieces() && static_cast<int>(out.size()) == dimension_);
  const Piece& piece = pieces_[k];
  if (piece.times.size() == 1) {
    for (int i = 0; i < dimension_; ++i) out[i] = piece.values(0, i);
    return;
  }
  const Eigen::VectorXd basis = LagrangeBasis(piece.times, piece.weights, t);
  for (int i = 0; i < dimension_; ++i) out[i] = basis.dot(piece.values.col(i));
}

SampledStates SampleStates(const Trajectory& trajectory, std::span<const double> times,
                           int num_states) {
  SampledStates sampled{std::vector<std::vector<double>>(times.size(),
                                                         std::vector<double>(num_states)),
                        std::vector<double>(num_states, 0.0)};
  for (size_t s = 0; s < times.size(); ++s) {
    trajectory.State(times[s], sampled.states[s]);
    for (int i = 0; i < num_states; ++i) {
      sampled.magnitude[i] = std::max(sampled.magnitude[i], std::abs(sampled.states[s][i]));
    }
  }
  return sampled;
}

}  // namespace ocplab
