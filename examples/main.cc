// A researcher's own command line: `list`, `solve`, `validate`, `sweep` and `bench` (with
// every output format) for the example problems, one of them multi-phase, beside ocplab's
// validation problems.
#include <ocplab/app/cli.h>

#include "hanging_chain.h"
#include "lander.h"
#include "waypoint.h"

int main(int argc, char** argv) {
  ocplab::ProblemRegistry mine;
  mine.Add<examples::Lander>("lander", "minimum-time vertical landing with a speed limit");
  mine.Add<examples::HangingChain>("hanging-chain", "catenary of given length (COPS 1)");
  mine.Add<examples::Waypoint>("waypoint", "rest to rest through a waypoint, two phases");
  return ocplab::RunCli(argc, argv, mine);
}
