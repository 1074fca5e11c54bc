// Trapezoidal collocation (Betts, Practical Methods for Optimal Control, 2nd ed., 2010,
// sec. 4.6.3): on each interval h_k = tau_{k+1} - tau_k,
//   x_{k+1} - x_k - (tf - t0) h_k/2 (f_k + f_{k+1}) = 0,
// running cost by the trapezoidal rule.  Second order.  The solution it implies has a
// linear control and a quadratic state with x'(t_k) = f_k, x'(t_{k+1}) = f_{k+1}.
#pragma once

#include "ocplab/transcriptions/collocation_transcription.h"

namespace ocplab::transcriptions {

class Trapezoidal final : public CollocationTranscription {
 public:
  std::string_view name() const override { return "trapezoidal"; }
  std::string_view description() const override {
    return "trapezoidal collocation, order 2 (--nodes = intervals)";
  }
  int order() const override { return 2; }
  CollocationScheme Scheme(const Mesh& mesh) const override;
  SchemeShape Shape(const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
