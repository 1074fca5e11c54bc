#include "ocplab/papers/paper_problems.h"

#include "ocplab/problems/attitude/attitude_recovery.h"
#include "ocplab/problems/formation/impulse_multiphase.h"
#include "ocplab/problems/leo/leo_altitude.h"
#include "ocplab/problems/leo/leo_altitude_averaged.h"

namespace ocplab::papers {

ProblemRegistry PaperProblems() {
  ProblemRegistry registry;
  registry.Add<problems::leo::LeoAltitude>(
      "leo-altitude", "LEO altitude maintenance against drag (Park et al. 2008)");
  registry.Add<problems::leo::LeoAltitudeAveraged>(
      "leo-altitude-averaged", "orbit-averaged LEO altitude maintenance (Gauss a-equation)");
  registry.Add<problems::formation::ImpulseMultiPhase>(
      "formation-impulse",
      "formation keeping's impulse pair (Mok et al. 2010) as two coasts with velocity jumps "
      "and energy matching");
  registry.Add<problems::attitude::AttitudeRecovery>(
      "thruster-attitude-recovery",
      "minimum-time delta-V attitude recovery with 4 asymmetric thrusters (Oh 1999)");
  return registry;
}

}  // namespace ocplab::papers
