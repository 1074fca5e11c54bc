// A researcher's own command line: `list`, `solve`, `validate` and `bench` (with every output
// format) for the two example problems, beside ocplab's validation problems.
#include <ocplab/app/cli.h>

#include "hanging_chain.h"
#include "lander.h"

int main(int argc, char** argv) {
  ocplab::ProblemRegistry mine;
  mine.Add<examples::Lander>("lander", "minimum-time vertical landing with a speed limit");
  mine.Add<examples::HangingChain>("hanging-chain", "catenary of given length (COPS 1)");
  return ocplab::RunCli(argc, argv, mine);
}
