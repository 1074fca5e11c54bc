// `ocplab reproduce formation-keeping`: Mok, Choi, Cho, Bang (2010), "Optimal impulsive
// maneuver for satellite formation keeping with fuel balancing", KSAS: Table 2 (fuel of the
// scenario-1 impulse for five weight pairs), the energy-matched ydot0 of eq. (21) and the
// scenario-2 summary (fuel per satellite per impulse, semi-major-axis difference just after
// each impulse, along-track drift at the end with and without control), from
// problems/formation. The impulse problem is solved four ways, compared to each other and
// timed (median time per solve): the Lagrange-multiplier root (impulse_problem.h), the
// ImpulseNlp through Ipopt, NLopt SLSQP and Ceres (its least-squares mode: the objective is
// the sum of squares of the NLP's residual form), all through the solver registry; NLopt AUGLAG on the ImpulseNlp is reported beside them (its L-BFGS
// subproblems stop on the change in f, which leaves x about sqrt(1e-16) = 1e-8 off).
// The same impulse is also solved as a multi-phase optimal-control problem, two coasts with
// velocity jumps and the energy matching as an event (problems/formation/impulse_multiphase.h),
// beside the closed form for the five weight pairs, and with the impulse time free within half
// an orbit of the paper's, which shows what the paper's fixed time costs.
#pragma once

#include <string>
#include <vector>

#include "ocplab/papers/paper_registry.h"
#include "ocplab/problems/formation/impulse_problem.h"

namespace ocplab::papers {

/// The ways of solving the impulse problem, in display order: analytic, ipopt, nlopt-slsqp,
/// ceres (the four compared), then nlopt-auglag.
std::vector<std::string> ImpulseMethods();

/// One solve of the impulse problem by `method` (one of ImpulseMethods()).
struct ImpulseMethodResult {
  std::string method;
  std::string status;  ///< "solved" for the analytic root; the solver status otherwise
  problems::formation::ImpulseSolution solution;
  int iterations = 0;
  double seconds = 0.0;  ///< wall time of the solve (NLP construction included)
};

/// Solves `problem` with `method`; InvalidInput for an unknown method. Solver tolerances:
/// 1e-13 (optimality and constraint, on the scaled NLPs). Ceres's status is "inadmissible"
/// if it ends at a root with lambda outside (-2 beta, 2 alpha).
ImpulseMethodResult SolveImpulseWith(const std::string& method,
                                     const problems::formation::ImpulseProblem& problem);

/// |dv - dv_ref| / |dv_ref| over the six impulse components.
double ImpulseRelativeDifference(const problems::formation::ImpulseSolution& solution,
                                 const problems::formation::ImpulseSolution& reference);

/// The scenario-1 impulse solved as the multi-phase problem: LGR with 16 intervals of 8 nodes
/// on the coast before the impulse and 2 of 8 after (12 with a free impulse time), Ipopt
/// (tolerance 1e-10).
struct MultiPhaseImpulse {
  double alpha = 0.5, beta = 0.5;
  bool free_impulse_time = false;
  problems::formation::ImpulseSolution solution;  ///< The jumps (lambda NaN).
  double impulse_time_s = 0.0;
  double chief_fuel_g = 0.0, deputy_fuel_g = 0.0;
  std::string status;
  int iterations = 0;
  double seconds = 0.0;
  double verification_error = 0.0;  ///< Largest relative state error (phases and junction).
  bool verified = false;
};
MultiPhaseImpulse SolveImpulseMultiPhase(double alpha, double beta, bool free_impulse_time);

/// The registry entry: computes the rows, the comparisons and timings; writes the figures
/// (CSV, gnuplot script, PNG) into options.out_directory when it is not empty.
bench::PaperReproduction ReproduceFormationKeeping(const bench::PaperRunOptions& options);

}  // namespace ocplab::papers
