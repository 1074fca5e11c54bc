// Legendre-Gauss-Lobatto (LGL) pseudospectral collocation (Elnagar, Kazemi and Razzaghi,
// IEEE Trans. Autom. Control 40(10), 1995; Fahroo and Ross, J. Guid. Control Dyn. 24(2),
// 2001, and AIAA GNC Conference 2008, AIAA 2008-7309), global or on a mesh of intervals.
//
// Interval k = [b_k, b_{k+1}] of the normalised horizon, length fraction h = b_{k+1} - b_k,
// with n LGL points x_0 = -1 < ... < x_{n-1} = +1 (transcriptions/legendre_points.h) at
//   tau_i = b_k + (x_i + 1) h / 2,   so that dt / dx = (tf - t0) h / 2.
// The state is the degree n - 1 polynomial through the n nodes, and the dynamics are
// collocated at all n of them (D = the n x n differentiation matrix on the x_i):
//   sum_j D_ij x_j  -  (tf - t0) (h/2) f(z_i)  =  0,    i = 0, ..., n - 1,
// i.e. A = D and B = h/2 on the diagonal of the tables of transcriptions/collocation_scheme.h.
// Running cost by the LGL rule (exact to degree 2n - 3): q_i = (h/2) w_i.  Every node
// carries a control and the path constraints.  The last node of interval k is the first of
// interval k + 1: state, control and f are shared there (state continuity without a
// constraint), the node has a defect row from each side, and its quadrature weight is the
// sum of both.  Interpolation: on each interval the Lagrange polynomial through its nodes,
// for the state and for the control.
//
// D has rank n - 1: constants are its kernel and v_i = w_i P_{n-1}(x_i) its left kernel
// (v . p' is the LGL quadrature, exact here, of P_{n-1} p' = 0 for deg p <= n - 1).  So the
// defects of an interval imply v . f_l = 0 for every state component l: nx relations on the
// controls per interval beyond what the n - 1 new states need.  This is the standard LGL
// method; its states and controls converge spectrally on smooth problems, but its KKT
// conditions are not a discretisation of the costate equations, unlike LG and LGR (Garg et
// al., Automatica 46(11), 2010), and on meshes of many short intervals the lost control
// freedom shows (orbit-raising on 64 intervals of 4 points has more equalities than free
// variables); prefer lgr there.  Minimum degree 3: with n = 2 the two defects of an
// interval, x_1 - x_0 = T (h/2) f_0 = T (h/2) f_1, force f_0 = f_1.
#pragma once

#include "ocplab/transcriptions/collocation_transcription.h"
#include "ocplab/transcriptions/legendre_points.h"

namespace ocplab::transcriptions {

/// The "lgl" transcription.  Mesh degrees are LGL points per interval (shared end points
/// counted in both intervals); UniformMesh(1, N) is one interval of N points.
class LobattoPseudospectral final : public CollocationTranscription {
 public:
  std::string_view name() const override { return "lgl"; }
  int order() const override { return 0; }
  std::string_view description() const override {
    return "Legendre-Gauss-Lobatto pseudospectral (--nodes per interval, --segments intervals)";
  }
  int minimum_degree() const override { return 3; }
  int maximum_degree() const override { return kMaxCollocationPoints; }
  CollocationScheme Scheme(const Mesh& mesh) const override;
  SchemeShape Shape(const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
