// A solution of the optimal-control problem as functions of time.
//
// States and controls are piecewise polynomials: on each piece [t_k, t_{k+1}] the Lagrange
// polynomial through the piece's samples (barycentric form, core/lagrange_interpolation.h).
// Each transcription chooses samples that reproduce the interpolation its method implies
// (trapezoidal: quadratic state, linear control; Hermite-Simpson: cubic state, quadratic
// control; pseudospectral: the collocation polynomial).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

namespace ocplab {

class PiecewisePolynomial {
 public:
  explicit PiecewisePolynomial(int dimension = 0) : dimension_(dimension) {}

  /// Appends a piece with sample times (increasing; the first equal to the previous piece's
  /// end) and values (one row per sample, `dimension` columns).
  void AddPiece(std::vector<double> times, Eigen::MatrixXd values);

  int dimension() const { return dimension_; }
  int num_pieces() const { return static_cast<int>(pieces_.size()); }
  /// Number of samples (polynomial degree + 1) of piece k.
  int piece_samples(int k) const { return static_cast<int>(pieces_[k].times.size()); }
  /// The sample times of piece k.
  const std::vector<double>& piece_times(int k) const { return pieces_[k].times; }
  /// The sample values of piece k (one row per sample).
  const Eigen::MatrixXd& piece_values(int k) const { return pieces_[k].values; }
  double start() const;
  double end() const;
  /// The piece boundaries t_0 < t_1 < ... < t_K.
  std::vector<double> Breaks() const;
  /// Value at t; outside [start, end] the first or last polynomial is extended.
  void Evaluate(double t, std::span<double> out) const;
  /// Value at t of piece k's polynomial, extended beyond the piece (at its end break, the
  /// piece's own limit where Evaluate takes the next piece's value).
  void EvaluatePiece(int k, double t, std::span<double> out) const;

 private:
  struct Piece {
    std::vector<double> times;
    Eigen::VectorXd weights;
    Eigen::MatrixXd values;
  };
  int PieceIndex(double t) const;

  int dimension_;
  std::vector<Piece> pieces_;
};

/// The discrete solution at the transcription's nodes, as written to CSV.
struct NodeValues {
  std::vector<double> times;
  Eigen::MatrixXd states;    ///< One row per node.
  Eigen::MatrixXd controls;  ///< One row per node (interpolated where the method has none).
  Eigen::MatrixXd costates;  ///< One row per node when estimated from multipliers, else empty.
  /// Per node: whether the NLP imposes the control bounds and path constraints there (a
  /// Radau end node carries no control); empty: at every node.
  std::vector<char> enforced;
};

struct Trajectory {
  double t0 = 0.0;
  double tf = 0.0;
  PiecewisePolynomial state;
  PiecewisePolynomial control;
  std::vector<double> parameters;
  NodeValues nodes;

  void State(double t, std::span<double> x) const { state.Evaluate(t, x); }
  void Control(double t, std::span<double> u) const { control.Evaluate(t, u); }
  /// Control at t of control piece k (its own polynomial up to its end break, where Control
  /// takes the next piece's value); Control(t) when the control has no pieces.
  void PieceControl(int k, double t, std::span<double> u) const {
    if (control.num_pieces() > 0) {
      control.EvaluatePiece(k, t, u);
    } else {
      Control(t, u);
    }
  }
};

/// A trajectory's states at sample times, with each state's largest magnitude over them.
struct SampledStates {
  std::vector<std::vector<double>> states;  ///< x(t_s), one per time.
  std::vector<double> magnitude;            ///< max_s |x_i(t_s)|, one per state i.
};

/// The `num_states` states of `trajectory` at each of `times`.
SampledStates SampleStates(const Trajectory& trajectory, std::span<const double> times,
                           int num_states);

}  // namespace ocplab
