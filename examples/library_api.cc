// ocplab as a library, without the command line: the lander solved by Hermite-Simpson with
// mesh refinement, the result read from the SolveResult, and the hanging chain by LGL.
#include <cstdio>

#include <ocplab/solve/solve.h>
#include <ocplab/transcriptions/registry.h>

#include "hanging_chain.h"
#include "lander.h"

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
  return ocplab::solvers::IsSuccess(result.status()) && ocplab::solvers::IsSuccess(hanging.status())
             ? 0
             : 1;
}
