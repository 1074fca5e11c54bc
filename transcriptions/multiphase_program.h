// The NLP of a multi-phase problem (core/multiphase_problem.h), by composition: each phase k
// is transcribed by its own method on its own mesh into its own NLP (y_k, c_k, f_k), and the
// multi-phase NLP concatenates them and adds the global variables g (static parameters and
// jump components, each divided by its scale) and the coupling rows:
//
//   variables    x = [y_0 | y_1 | ... | y_{K-1} | g]
//   constraints  [c_0(y_0) | ... | c_{K-1}(y_{K-1}) | r_1 e_1(w_1) | ... ],
//   objective    f = ( sum_k s_k f_k(y_k) + sum_objective terms e_j(w_j) ) / S,
//
// where s_k is phase k's objective scale (its NLP minimises J_k / s_k), S the problem's
// objective scale, e_j an endpoint term (linkage, event, binding, jump cost) evaluated at the
// physical values w_j of its arguments (the phases' t0, tf, x(t0), x(tf), p found through
// TranscribedNlp::layout(), and globals), and r_j its row scales.  The Jacobian and the
// Hessian of the Lagrangian are block diagonal over the phases, by the phases' own patterns
// and values (phase k's Hessian evaluated with sigma s_k / S and its own multipliers), plus
// the terms' entries: for a term, d(r e)/dx_a = r de/dw_a m_a, with m_a the scale of the
// column of argument a, and the lower triangle of sum_i y_i d2e_i/dw_a dw_b m_a m_b (y the
// row multipliers times r, or sigma / S for an objective term); the combined patterns are
// fixed once by record and replay (core/sparse_assembly.h), duplicates merged, with the
// structural zeros of the terms left out (an affine term's own, EndpointFunction::DependsOn;
// for the others the entries that vanish at the starting point and at three points around it).  An output that
// depends on no variable (the time continuity of two phases whose times are both fixed) is
// checked against its bounds once, at construction (InvalidInput when the fixed values
// disagree), and gets no row.
// Costates per phase: phase k's multipliers scaled by S / s_k are the multipliers of its own
// NLP, from which its transcription estimates them.  The NLP has a Hessian when every phase's
// has one (multiple shooting: quasi-Newton), and a least-squares form f = 1/2 sum_k sum_i
// (sqrt(s_k / S) r_k,i)^2 when every phase's objective has one and no term adds to the
// objective.  A single-phase problem (core/multiphase_problem.h, OnePhaseProblem) is the case
// K = 1 with S = s_0: its NLP is the phase's own, in the same order.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "ocplab/core/multiphase_problem.h"
#include "ocplab/core/nlp.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/transcriptions/mesh.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab::transcriptions {

/// How one phase is transcribed: the method and its mesh.
struct PhaseTranscription {
  std::shared_ptr<const Transcription> transcription;
  Mesh mesh;
};

class MultiPhaseProgram final : public Nlp {
 public:
  /// Transcribes each phase of `problem` (which must outlive the program) as `phases` says,
  /// one entry per phase; throws InvalidInput when the count differs, a method is missing or
  /// rejects its mesh.
  MultiPhaseProgram(const MultiPhaseProblem& problem, const std::vector<PhaseTranscription>& phases);

  const MultiPhaseProblem& problem() const { return problem_; }
  int num_phases() const { return static_cast<int>(phases_.size()); }
  const TranscribedNlp& phase(int k) const { return *phases_[k]; }
  /// First column (row) of phase k's block.
  int phase_column(int k) const { return phase_column_[k]; }
  int phase_row(int k) const { return phase_row_[k]; }
  /// NLP row of output `output` of endpoint term `term`: -1 for an objective term and for an
  /// output that depends on no variable (a linkage of two fixed times), which the program
  /// checks once and leaves out.
  int output_row(int term, int output) const { return output_row_[term][output]; }

  bool has_hessian() const override;
  std::unique_ptr<NlpWorkspace> MakeWorkspace() const override;

  /// Phase k's entries of a point (or of the constraint multipliers).
  std::span<const double> PhaseVariables(int k, std::span<const double> x) const;
  std::span<const double> PhaseRows(int k, std::span<const double> rows) const;
  /// Each phase's trajectory at x; with the constraint multipliers, its costate estimate.
  std::vector<Trajectory> Recover(std::span<const double> x,
                                  std::span<const double> multipliers = {}) const;
  /// The physical values of the global variables at x (MultiPhaseProblem::globals()).
  std::vector<double> Globals(std::span<const double> x) const;
  /// The NLP's scaling, as TranscribedNlp's: variable c is the problem's quantity divided by
  /// variable_scales()[c] (the phases' own, then the globals' scales) and constraint row r the
  /// problem's row times constraint_scales()[r] (the phases' own, then the terms' row scales).
  const Eigen::VectorXd& variable_scales() const { return variable_scales_; }
  const Eigen::VectorXd& constraint_scales() const { return constraint_scales_; }
  /// Restarts from one guess per phase and physical global values (a warm start).
  void StartFrom(const std::vector<InitialGuess>& guesses, std::span<const double> globals);

 private:
  class Workspace;
  /// Where argument a of a term lives: NLP column (-1: a fixed time, `fixed`), and scale.
  struct ArgumentColumn {
    int column = -1;
    double scale = 1.0;
    double fixed = 0.0;
  };

  bool DoObjective(std::span<const double> x, NlpWorkspace& work, double& f) const override;
  bool DoGradient(std::span<const double> x, NlpWorkspace& work,
                  std::span<double> gradient) const override;
  bool DoConstraints(std::span<const double> x, NlpWorkspace& work,
                     std::span<double> c) const override;
  bool DoJacobianValues(std::span<const double> x, NlpWorkspace& work,
                        std::span<double> values) const override;
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace& work, std::span<double> values) const override;
  bool DoResiduals(std::span<const double> x, NlpWorkspace& work,
                   std::span<double> r) const override;
  bool DoResidualJacobianValues(std::span<const double> x, NlpWorkspace& work,
                                std::span<double> values) const override;

  void BuildColumns();
  void BuildPatterns();
  void BuildResidualForm();
  void SetInitialPointFromPhases();
  /// The physical arguments of term t at x, into work.w.
  void Gather(int t, std::span<const double> x, Workspace& work) const;
  double Weight(int k) const;  ///< s_k / S.
  template <typename Sink>
  void EmitCouplingJacobian(std::span<const double> x, Workspace& work, bool structural,
                            Sink& sink) const;
  template <typename Sink>
  void EmitHessian(std::span<const double> x, double sigma, std::span<const double> lambda,
                   Workspace& work, bool structural, Sink& sink) const;

  const MultiPhaseProblem& problem_;
  std::vector<std::unique_ptr<TranscribedNlp>> phases_;
  std::vector<int> phase_column_, phase_row_, phase_jacobian_;  ///< Offsets per phase.
  int global_column_ = 0;
  std::vector<std::vector<int>> output_row_;  ///< Per term and output.
  /// Per term, outputs x inputs: the output depends on the input (structurally).
  std::vector<std::vector<char>> depends_;
  std::vector<std::vector<ArgumentColumn>> arguments_;  ///< Per term.
  int coupling_row_ = 0;           ///< First row of the terms.
  std::vector<double> row_scale_;  ///< Per row of the terms, from coupling_row_.
  int coupling_jacobian_ = 0;      ///< First Jacobian value of the terms.
  std::vector<int> coupling_jacobian_slots_, hessian_slots_;
  Eigen::VectorXd variable_scales_, constraint_scales_;
  /// With a least-squares form: first residual and first residual-Jacobian value per phase.
  std::vector<int> phase_residual_, phase_residual_jacobian_;
};

}  // namespace ocplab::transcriptions
