#include "ocplab/problems/validation/validation_problems.h"

#include "ocplab/problems/validation/brachistochrone.h"
#include "ocplab/problems/validation/bryson_denham.h"
#include "ocplab/problems/validation/goddard.h"
#include "ocplab/problems/validation/lq_scalar.h"
#include "ocplab/problems/validation/orbit_raising.h"

namespace ocplab::problems {

ProblemRegistry ValidationProblems() {
  ProblemRegistry registry;
  registry.Add<BrysonDenham>("bryson-denham", "double integrator with a state bound, J = 4/(9l)");
  registry.Add<Brachistochrone>("brachistochrone", "fastest descent, cycloid tf = 1.8016 s");
  registry.Add<LqScalar>("lq-scalar", "scalar LQR, J = tanh(1)/2, known costate");
  registry.Add<OrbitRaising>("orbit-raising",
                             "Bryson-Ho maximum-radius transfer, r(tf) = 1.5252777");
  registry.Add<Goddard>("goddard", "COPS Goddard rocket, maximum altitude 1.01283");
  return registry;
}

}  // namespace ocplab::problems
