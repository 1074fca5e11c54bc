// The energy condition of the impulse problem as a polynomial in lambda, Mok et al. (2010),
// KSAS, eqs. (15)-(17). Multiplying g(lambda) = 0 (impulse_problem.h) by
// (lambda + 2 beta)^2 (lambda - 2 alpha)^2 gives eq. (15), which is right as printed:
//
//   2 beta^2 (lambda - 2 alpha)^2 v_d^2 - 2 alpha^2 (lambda + 2 beta)^2 v_c^2
//     + (lambda + 2 beta)^2 (lambda - 2 alpha)^2 rho = 0,     rho = mu/r_c - mu/r_d.
//
// Expanded, with (lambda + 2 beta)(lambda - 2 alpha) = lambda^2 + 2 (beta - alpha) lambda
// - 4 alpha beta, as A lambda^4 + B lambda^3 + C lambda^2 + D lambda + E:
//
//   A = rho
//   B = 4 (beta - alpha) rho
//   C = (4 alpha^2 + 4 beta^2 - 16 alpha beta) rho - 2 alpha^2 v_c^2 + 2 beta^2 v_d^2
//   D = 16 alpha beta (alpha - beta) rho - 8 alpha^2 beta v_c^2 - 8 alpha beta^2 v_d^2
//   E = 16 alpha^2 beta^2 rho - 8 alpha^2 beta^2 v_c^2 + 8 alpha^2 beta^2 v_d^2
//     = 16 alpha^2 beta^2 deps.
//
// The paper's eq. (16) prints C with 16 alpha beta^2 in place of 16 alpha beta and D with
// 16 alpha^2 beta - 16 alpha beta^3 in place of 16 alpha^2 beta - 16 alpha beta^2 (the other
// coefficients agree). Both are provided so that the tests can show that the derived quartic
// has the root of g and the printed one does not. The quartic's other roots lie outside
// (-2 beta, 2 alpha) (g has one root there); only finite weights are allowed.
#pragma once

#include <array>
#include <vector>

#include "ocplab/problems/formation/impulse_problem.h"

namespace ocplab::problems::formation {

/// Coefficients {A, B, C, D, E} of A l^4 + B l^3 + C l^2 + D l + E [km^2/s^2].
using Quartic = std::array<double, 5>;

/// Eq. (15) expanded correctly (above). Requires finite weights (InvalidInput otherwise).
Quartic DerivedQuartic(const ImpulseProblem& problem);

/// Eq. (16) with the coefficients as printed in the paper. Requires finite weights.
Quartic PrintedQuartic(const ImpulseProblem& problem);

/// The polynomial's value at lambda (Horner).
double EvaluateQuartic(const Quartic& quartic, double lambda);

/// The real roots in (lower, upper), ascending: the eigenvalues of the companion matrix
/// with |imaginary part| <= 1e-6 |value|, each polished by Newton steps on the polynomial.
std::vector<double> QuarticRootsIn(const Quartic& quartic, double lower, double upper);

}  // namespace ocplab::problems::formation
