// Costate estimates from the NLP multipliers (the covector mapping of
// transcriptions/collocation_program.h) against the closed form of lq-scalar:
// lambda(t) = tanh(1 - t) x(t), x(t) = cosh(1 - t)/cosh(1) (Riccati, see lq_scalar.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <tuple>

#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::transcriptions {
namespace {

/// `nodes` intervals of a local method, `segments` intervals of `nodes` points otherwise.
Mesh MeshOf(const Transcription& transcription, int nodes, int segments) {
  return transcription.pseudospectral() ? transcription.UniformMesh(segments, nodes)
                                        : transcription.UniformMesh(nodes);
}

double ExactCostate(double t) { return std::tanh(1.0 - t) * std::cosh(1.0 - t) / std::cosh(1.0); }

/// Largest |lambda_j - lambda(t_j)| over the nodes with an estimate, and how many have none.
std::pair<double, int> CostateError(const std::string& method, int nodes, int segments,
                                    bool interior_only = false) {
  const auto problem = problems::validation::ValidationProblems().Find("lq-scalar").MakePhase();
  const Transcription& transcription = FindTranscription(method);
  const auto nlp = transcription.Transcribe(*problem, MeshOf(transcription, nodes, segments));
  solvers::SolverOptions options;
  options.tolerance = 1e-12;
  const auto result = solvers::MakeSolver("ipopt")->Solve(*nlp, options);
  REQUIRE(result.status == solvers::SolverStatus::kConverged);
  const Trajectory trajectory = nlp->Recover(AsSpan(result.x), AsSpan(result.constraint_multipliers));
  const NodeValues& n = trajectory.nodes;
  REQUIRE(n.costates.rows() == static_cast<int>(n.times.size()));
  double error = 0.0;
  int missing = 0;
  for (size_t j = 0; j < n.times.size(); ++j) {
    if (interior_only && (j == 0 || j + 1 == n.times.size())) continue;
    if (std::isnan(n.costates(j, 0))) {
      ++missing;
      continue;
    }
    error = std::max(error, std::abs(n.costates(j, 0) - ExactCostate(n.times[j])));
  }
  return {error, missing};
}

}  // namespace

TEST_CASE("costate_estimate: pseudospectral costates are spectrally accurate on lq-scalar") {
  // Measured 3e-15 (LGL) and 1.4e-15 (LGR) at 16 nodes.
  CHECK(CostateError("lgl", 16, 1).first < 1e-10);
  const auto [lgr_error, lgr_missing] = CostateError("lgr", 16, 1);
  CHECK(lgr_error < 1e-10);
  CHECK(lgr_missing == 1);  // the non-collocated final node has no quadrature weight
  CHECK(CostateError("lgr", 6, 4).first < 1e-6);
}

TEST_CASE("costate_estimate: local methods converge to the costate") {
  // Hermite-Simpson, 50 intervals: measured 2.5e-5 (within 1e-4 as the issue asks).
  CHECK(CostateError("hermite-simpson", 50, 1).first < 1e-4);
  // Trapezoidal: interior nodes average the two adjacent interval multipliers (second
  // order); the end nodes see one interval only (first order, about h/2 |lambda'|).
  const double coarse = CostateError("trapezoidal", 25, 1, true).first;
  const double fine = CostateError("trapezoidal", 50, 1, true).first;
  CHECK(fine < 1e-3);
  CHECK(std::log2(coarse / fine) > 1.8);
  CHECK(CostateError("trapezoidal", 50, 1).first < 2e-2);
}

// Bryson-Denham, l = 1/9 (Bryson and Ho 1975, sec. 3.11): on the first unconstrained arc
// [0, 3l] the Hamiltonian u^2/2 + lambda_x v + lambda_v u gives lambda_v = -u =
// (2/(3l))(1 - t/(3l)) = 6 (1 - 3t) and lambda_x = 2/(9 l^2) = 18.
TEST_CASE("costate_estimate: Bryson-Denham costates on the unconstrained arc") {
  const auto problem = problems::validation::ValidationProblems().Find("bryson-denham").MakePhase();
  // Measured: Hermite-Simpson 100 intervals 1.0e-3 / 1.9e-4; LGR 10 x 10 2.2e-3 / 3.6e-4.
  for (const auto& [method, nodes, segments, tol_x, tol_v] :
       {std::tuple{"hermite-simpson", 100, 1, 3e-3, 6e-4}, std::tuple{"lgr", 10, 10, 6e-3, 1e-3}}) {
    INFO(method);
    const Transcription& transcription = FindTranscription(method);
    const auto nlp = transcription.Transcribe(*problem, MeshOf(transcription, nodes, segments));
    const auto result = solvers::MakeSolver("ipopt")->Solve(*nlp, {});
    REQUIRE(result.status == solvers::SolverStatus::kConverged);
    const NodeValues n =
        nlp->Recover(AsSpan(result.x), AsSpan(result.constraint_multipliers)).nodes;
    double error_x = 0.0, error_v = 0.0;
    for (size_t j = 0; j < n.times.size(); ++j) {
      const double t = n.times[j];
      if (t <= 0.02 || t >= 0.3) continue;
      error_x = std::max(error_x, std::abs(n.costates(j, 0) - 18.0));
      error_v = std::max(error_v, std::abs(n.costates(j, 1) - 6.0 * (1.0 - 3.0 * t)));
    }
    CHECK(error_x < tol_x);
    CHECK(error_v < tol_v);
  }
}

TEST_CASE("costate_estimate: no multipliers, no costates") {
  const auto problem = problems::validation::ValidationProblems().Find("lq-scalar").MakePhase();
  const Transcription& transcription = FindTranscription("trapezoidal");
  const auto nlp = transcription.Transcribe(*problem, transcription.UniformMesh(10));
  CHECK(nlp->Recover(AsSpan(nlp->initial_point())).nodes.costates.rows() == 0);
}

}  // namespace ocplab::transcriptions
