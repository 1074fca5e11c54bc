// ocplab as a library, without the command line: the lander solved by Hermite-Simpson with
// mesh refinement, the result read from the SolveResult, the hanging chain by LGL, and the
// two-phase waypoint problem with a method per phase.
#include <cstdio>

#include <ocplab/solve/solve.h>
#include <ocplab/transcriptions/registry.h>

#include "hanging_chain.h"
#include "lander.h"
#include "waypoint.h"

int main() {
  ocplab::ParameterValues values(examples::Lander::Parameters());
  values.Set("v_max", "0.5");
  const examples::Lander lander(values);

  ocplab::SolveOptions options;
  options.intervals = 20;  // Hermite-Simpson, refined until the estimate is below 1e-7
  options.refinement = ocplab::MeshRefinementOptions{};
  options.refinement->tolerance = 1e-7;
  const ocplab::SolveResult result = ocplab::Solve(lander, options, "lander");
  std::printf("lander: %s, tf = %.9f (exact %.9f), state error %.2e, %d intervals\n",
              std::string(ocplab::solvers::ToString(result.status())).c_str(),
              result.objective(), lander.OptimalTime(),
              result.verification().max_relative_state_error, result.mesh().intervals());

  ocplab::ParameterValues chain_values(examples::HangingChain::Parameters());
  const examples::HangingChain chain(chain_values);
  ocplab::SolveOptions lgl;
  lgl.transcription = ocplab::transcriptions::MakeTranscription("lgl");
  lgl.intervals = 10;
  lgl.points_per_interval = 8;
  const ocplab::SolveResult hanging = ocplab::Solve(chain, lgl, "chain");
  std::printf("hanging chain: %s, J = %.9f (exact %.9f), state error %.2e\n",
              std::string(ocplab::solvers::ToString(hanging.status())).c_str(),
              hanging.objective(), chain.Setup().reference->objective,
              hanging.verification().max_relative_state_error);

  ocplab::ParameterValues waypoint_values(examples::Waypoint::Parameters());
  waypoint_values.Set("d", 2.0);
  const auto waypoint =
      std::make_shared<ocplab::MultiPhaseProblem>(examples::Waypoint(waypoint_values).Setup());
  ocplab::SolveOptions per_phase;
  per_phase.phases = {{.transcription = ocplab::transcriptions::MakeTranscription("lgr"),
                       .intervals = 1, .points_per_interval = 4},
                      {.intervals = 4}};  // the second leg by the common Hermite-Simpson
  const ocplab::SolveResult legs = ocplab::Solve(waypoint, per_phase);
  std::printf("waypoint: %s, J = %.9f (exact %.9f), %s, x(1) = %.9f\n",
              std::string(ocplab::solvers::ToString(legs.status())).c_str(), legs.objective(),
              waypoint->reference->objective, legs.verdict().verified ? "verified" : "unverified",
              legs.trajectory(0).nodes.states(legs.trajectory(0).nodes.times.size() - 1, 0));
  const bool all = ocplab::solvers::IsSuccess(result.status()) &&
                   ocplab::solvers::IsSuccess(hanging.status()) && legs.verdict().verified;
  return all ? 0 : 1;
}
