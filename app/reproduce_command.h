// `ocplab reproduce PAPER|all`: the satellite papers rebuilt as problems of the framework,
// each published table row printed beside ours with the relative difference.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/benchmarks/paper_reproduction.h"

namespace ocplab::cli {

struct ReproduceRequest {
  std::string paper;          ///< A paper's name or "all".
  bool json = false;
  std::string out_directory;  ///< Empty: write nothing; else tables and figures per paper.
};

/// Runs `request.paper` (or every paper) of `papers`; throws InvalidInput for an unknown
/// paper; progress lines go to `progress`.
int RunReproduce(const std::vector<bench::PaperEntry>& papers, const ReproduceRequest& request,
                 std::ostream& out, std::ostream& progress);

}  // namespace ocplab::cli
