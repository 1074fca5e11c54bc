// The papers behind `ocplab reproduce`, in the order `reproduce all` runs them.
#pragma once

#include <vector>

#include "ocplab/benchmarks/paper_reproduction.h"

namespace ocplab::papers {

/// Every paper implemented so far.
std::vector<bench::PaperEntry> Papers();

}  // namespace ocplab::papers
