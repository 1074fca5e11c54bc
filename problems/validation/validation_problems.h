// The validation problems, each with a published or analytic optimum (README, "Validation
// problems"): bryson-denham, brachistochrone, lq-scalar, orbit-raising, goddard.
#pragma once

#include "ocplab/core/problem_registry.h"

namespace ocplab::problems::validation {

/// The validation problems in display order.
ProblemRegistry ValidationProblems();

}  // namespace ocplab::problems::validation
