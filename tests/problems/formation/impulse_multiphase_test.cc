// problems/formation/impulse_multiphase.h: the coast in chief-and-offset form is two-body
// motion of both satellites, the event is the energy gap, the problem's setup.
#include "ocplab/problems/formation/impulse_multiphase.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::formation {
namespace {

// Chief at 8000 km, deputy offset by about 8 km: [r_c, v_c, rho, rho'] (km, km/s).
const std::vector<double> kState = {6000.0, 4000.0, 3000.0, -4.0, 5.0, 2.0,
                                    3.0,    -2.0,   5.0,    1e-3, 2e-3, -4e-3};

}  // namespace

TEST_CASE("formation_multiphase: the offset dynamics are both satellites' two-body motion") {
  const FormationCoast coast{PhaseSetup{}};
  std::vector<double> rate(12);
  coast.Dynamics(0.0, std::span<const double>(kState), {}, {}, std::span<double>(rate));
  const auto acceleration = [](double x, double y, double z) {
    const double r = std::sqrt(x * x + y * y + z * z);
    const double f = -problems::astro::kMuEarth / (r * r * r);
    return std::vector<double>{f * x, f * y, f * z};
  };
  const auto chief = acceleration(kState[0], kState[1], kState[2]);
  const auto deputy =
      acceleration(kState[0] + kState[6], kState[1] + kState[7], kState[2] + kState[8]);
  for (int i = 0; i < 3; ++i) {
    CHECK(rate[i] == kState[3 + i]);
    CHECK(rate[3 + i] == Approx(chief[i]).epsilon(1e-15));
    CHECK(rate[6 + i] == kState[9 + i]);
    CHECK(rate[9 + i] == Approx(deputy[i] - chief[i]).epsilon(1e-9));
  }
}

TEST_CASE("formation_multiphase: the event is eps_d - eps_c without cancellation") {
  problems::astro::CartesianState<double> chief, deputy;
  for (int i = 0; i < 3; ++i) {
    chief.position_km[i] = kState[i];
    chief.velocity_km_s[i] = kState[3 + i];
    deputy.position_km[i] = kState[i] + kState[6 + i];
    deputy.velocity_km_s[i] = kState[3 + i] + kState[9 + i];
  }
  const double gap = problems::astro::SpecificOrbitalEnergy(deputy) - problems::astro::SpecificOrbitalEnergy(chief);
  std::vector<double> c(1);
  EnergyMatchingEvent{}.Event(0.0, std::span<const double>(kState), {}, std::span<double>(c));
  // The direct difference of two energies of 25 km^2/s^2 is accurate to about 1e-14.
  CHECK(c[0] == Approx(gap).margin(1e-13));
}

TEST_CASE("formation_multiphase: the problem's phases, jumps and reference") {
  const ImpulseMultiPhase fixed(ImpulseMultiPhaseOptions{});
  const MultiPhaseProblem problem = fixed.Setup();
  REQUIRE(problem.num_phases() == 2);
  CHECK(problem.phase_name(0) == "before");
  REQUIRE(problem.jumps().size() == 2);
  CHECK(problem.jumps()[0].jump.name == "dv_c");
  CHECK(problem.jumps()[1].jump.weight == 0.5);
  // The reference is the closed form's cost at the propagated states.
  const ImpulseProblem at = ScenarioOneProblem(fixed.scenario(), 0.5, 0.5);
  REQUIRE(problem.reference.has_value());
  CHECK(problem.reference->objective ==
        Approx(ImpulseCost(at, SolveImpulseAnalytically(at))).epsilon(1e-15));
  const TimeBounds& time = problem.phase(0).setup().time;
  CHECK(time.tf_lower == time.tf_upper);
  CHECK(time.tf_lower == Approx(fixed.scenario().period_s));

  ImpulseMultiPhaseOptions options;
  options.free_impulse_time = true;
  const MultiPhaseProblem free = ImpulseMultiPhase(options).Setup();
  CHECK_FALSE(free.reference.has_value());
  const TimeBounds& window = free.phase(0).setup().time;
  CHECK(window.tf_upper - window.tf_lower == Approx(fixed.scenario().period_s));

  options.alpha = 0.0;
  CHECK_THROWS_AS(ImpulseMultiPhase(options), InvalidInput);
  options.alpha = 0.5;
  options.window_orbits = 1.5;
  CHECK_THROWS_AS(ImpulseMultiPhase(options), InvalidInput);
}

}  // namespace ocplab::problems::formation
