// `ocplab reproduce PAPER|all`: the satellite papers rebuilt as problems of the framework,
// each published table row printed beside ours with the relative difference; progress
// lines per case on stderr.  `--jobs N` (default: the number of cores) runs the solves of
// the papers that have many (PaperEntry::serve) in N worker processes of the program, each
// started as `reproduce PAPER --run DIR --quiet --worker ID`; under `mpirun -n N` the ranks
// share them instead.  With --out, such a paper's run is kept in OUT/PAPER/cases, one file
// per finished solve (papers/leo_case_pool.h): Ctrl-C (exit 130) or a killed job leaves it,
// and `--resume` solves only what is missing; an --out holding a run is refused without
// --resume, as `sweep` refuses its journal.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/app/arguments.h"
#include "ocplab/app/command_context.h"
#include "ocplab/benchmarks/paper_reproduction.h"

namespace ocplab::cli {

/// The grammar and help of `reproduce` for `papers`.
CommandSpec ReproduceCommandSpec(const std::vector<bench::PaperEntry>& papers);

/// Runs the paper named by the argument (or every paper) of `papers`; throws InvalidInput for
/// an unknown paper or an --out that cannot be written.  Returns 3 when a row's value comes
/// from a solution that is not verified, else 0.
int RunReproduceCommand(const std::vector<bench::PaperEntry>& papers,
                        const ParsedArguments& arguments, std::ostream& out, std::ostream& err,
                        const CommandContext& context);

}  // namespace ocplab::cli
