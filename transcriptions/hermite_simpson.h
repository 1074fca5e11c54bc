// Hermite-Simpson collocation in separated form (Betts 2010, sec. 4.6.6): every interval
// [tau_k, tau_{k+1}] of length h has a midpoint node m with its own state and control, and
// two defects (T = tf - t0):
//   Hermite:  x_m - (x_k + x_{k+1})/2 - T h/8 (f_k - f_{k+1}) = 0,
//   Simpson:  x_{k+1} - x_k - T h/6 (f_k + 4 f_m + f_{k+1}) = 0;
// running cost by Simpson's rule.  Fourth order.  The solution it implies has the cubic
// Hermite state through (x_k, f_k, x_{k+1}, f_{k+1}) and the quadratic control through
// (u_k, u_m, u_{k+1}).
#pragma once

#include "ocplab/transcriptions/collocation_transcription.h"

namespace ocplab::transcriptions {

class HermiteSimpson final : public CollocationTranscription {
 public:
  std::string_view name() const override { return "hermite-simpson"; }
  std::string_view description() const override {
    return "Hermite-Simpson collocation, separated form, order 4 (--nodes = intervals)";
  }
  int order() const override { return 4; }
  CollocationScheme Scheme(const Mesh& mesh) const override;
  SchemeShape Shape(const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
