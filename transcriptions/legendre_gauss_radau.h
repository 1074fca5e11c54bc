// Legendre-Gauss-Radau (LGR) pseudospectral collocation in the form of GPOPS-II (Garg et al.,
// Automatica 46(11), 2010; Patterson and Rao, ACM Trans. Math. Softw. 41(1), 2014), global
// or on a mesh of intervals; the Legendre pseudospectral idea goes back to Elnagar, Kazemi
// and Razzaghi, IEEE Trans. Autom. Control 40(10), 1995.
//
// Interval k = [b_k, b_{k+1}] of the normalised horizon, length fraction h = b_{k+1} - b_k,
// with n LGR points x_0 = -1 < ... < x_{n-1} < 1 (transcriptions/legendre_points.h) and the
// non-collocated end x_n = +1, at
//   tau_i = b_k + (x_i + 1) h / 2,   so that dt / dx = (tf - t0) h / 2.
// The state is the degree n polynomial through the n + 1 support points x_0..x_n, and the
// dynamics are collocated at the n LGR points only, with the n x (n + 1) Radau
// differentiation matrix D (RadauDifferentiationMatrix):
//   sum_{j=0..n} D_ij x_j  -  (tf - t0) (h/2) f(z_i)  =  0,    i = 0, ..., n - 1,
// i.e. A = D and B = h/2 on the diagonal of the tables of transcriptions/collocation_scheme.h.
// Running cost by the LGR rule on the collocation points (exact to degree 2n - 2):
// q_i = (h/2) w_i.  Controls and path constraints live on the collocation points.  The end
// x_n of interval k is the first LGR point of interval k + 1 (shared state, continuity
// without a constraint); the end of the last interval, tau = 1, is a state-only node.
// The block of D without its first column is nonsingular, so given x_0 the defects determine
// the interval's states (the integral form is equivalent), and the NLP multipliers of the
// defects map to the costate at the LGR points (Garg et al. 2010).
//
// Interpolation: on each interval the state is the Lagrange polynomial through its n + 1
// support points and the control the degree n - 1 polynomial through its n collocation
// points, extrapolated to the interval end (sampled there, so that the control pieces span
// the horizon); the final node's control in Trajectory::nodes is that extrapolation.
// Minimum degree 1: n = 1 is explicit Euler, x_{k+1} - x_k = (tf - t0) h f(z_k), with the
// rectangle rule, first order but a well-defined member of the family.
#pragma once

#include "ocplab/transcriptions/collocation_transcription.h"
#include "ocplab/transcriptions/legendre_points.h"

namespace ocplab::transcriptions {

/// The "lgr" transcription.  Mesh degrees are LGR (collocation) points per interval;
/// UniformMesh(1, N) is one interval of N collocation points (N + 1 state nodes).
class RadauPseudospectral final : public CollocationTranscription {
 public:
  std::string_view name() const override { return "lgr"; }
  int order() const override { return 0; }
  std::string_view description() const override {
    return "Legendre-Gauss-Radau pseudospectral, GPOPS-II (--nodes per interval, --segments intervals)";
  }
  int minimum_degree() const override { return 1; }
  int maximum_degree() const override { return kMaxCollocationPoints; }
  CollocationScheme Scheme(const Mesh& mesh) const override;
  SchemeShape Shape(const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
