// The optimal-control problems of the reproduced papers, registered like any researcher's
// (ocplab/core/problem_registry.h): leo-altitude and leo-altitude-averaged (Park et al. 2008),
// thruster-attitude-recovery (Oh 1999).
#pragma once

#include "ocplab/core/problem_registry.h"

namespace ocplab::papers {

/// The paper problems in display order.
ProblemRegistry PaperProblems();

}  // namespace ocplab::papers
