#include "ocplab/transcriptions/collocation_scheme.h"

#include "ocplab/core/error.h"

namespace ocplab::transcriptions {

void CollocationScheme::CheckConsistency() const {
  const int n = num_nodes();
  OCPLAB_ASSERT(n >= 2 && tau.front() == 0.0 && tau.back() == 1.0);
  for (int j = 1; j < n; ++j) OCPLAB_ASSERT(tau[j] > tau[j - 1]);
  OCPLAB_ASSERT(static_cast<int>(evaluated.size()) == n);
  OCPLAB_ASSERT(static_cast<int>(path.size()) == n);
  OCPLAB_ASSERT(static_cast<int>(quadrature.size()) == n);
  for (int j = 0; j < n; ++j) OCPLAB_ASSERT(evaluated[j] || (!path[j] && quadrature[j] == 0.0));
  for (const auto& c : state_coefficients) {
    OCPLAB_ASSERT(c.row >= 0 && c.row < num_defect_rows && c.node >= 0 && c.node < n);
  }
  for (const auto& c : rate_coefficients) {
    OCPLAB_ASSERT(c.row >= 0 && c.row < num_defect_rows && c.node >= 0 && c.node < n);
    OCPLAB_ASSERT(evaluated[c.node]);
  }
  OCPLAB_ASSERT(!intervals.empty() && intervals.front().first == 0 &&
                intervals.back().second == n - 1);
  OCPLAB_ASSERT(static_cast<bool>(interpolate));
}

}  // namespace ocplab::transcriptions
