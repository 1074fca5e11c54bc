#include "ocplab/transcriptions/nlp_size.h"

#include <cstdio>

namespace ocplab::transcriptions {

double NlpSizeEstimate::memory_bytes() const {
  return 80.0 * (jacobian_nonzeros + hessian_nonzeros) + 200.0 * (variables + constraints) +
         factor_bytes;
}

std::string NlpSizeEstimate::Describe() const {
  const double bytes = memory_bytes();
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "%.3g variables, %.3g constraints, %.3g Jacobian and %.3g Hessian non-zeros, "
                "about %.3g GB",
                variables, constraints, jacobian_nonzeros, hessian_nonzeros, bytes / 1e9);
  return buffer;
}

}  // namespace ocplab::transcriptions
