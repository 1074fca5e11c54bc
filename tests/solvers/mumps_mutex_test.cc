// solvers/mumps_mutex.h: MUMPS' SCOTCH ordering of a large KKT matrix repeats from call to
// call, so an Ipopt solve repeats from run to run.
#include "ocplab/solvers/mumps_mutex.h"

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <vector>

#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/solvers/kkt_factorisation.h"
#include "ocplab/transcriptions/multiphase_program.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::solvers {
namespace {

TEST_CASE("mumps_mutex: SCOTCH orders a large KKT matrix the same way every time") {
  // The four-phase launch at 100 Hermite-Simpson intervals per phase (8041 variables, 6430
  // constraints, a KKT matrix of 14,471 rows), the matrix whose ordering decided the launch's
  // iteration count.  On one thread but without the reset of SCOTCH's generator the factor of
  // this same matrix took 513,001 to 515,814 entries from call to call; reset but with
  // SCOTCH_PTHREAD_NUMBER=2 in the environment it still varied (514,151 and 514,270).  With
  // both of LockMumps' settings it is 513,001 every time.
  const auto launch = problems::validation::ValidationProblems().Find("launch-ascent").Make({});
  const transcriptions::PhaseTranscription phase{
      transcriptions::MakeTranscription("hermite-simpson"),
      transcriptions::MakeTranscription("hermite-simpson")->UniformMesh(100)};
  const transcriptions::MultiPhaseProgram nlp(
      *launch, std::vector<transcriptions::PhaseTranscription>(launch->num_phases(), phase));
  const Eigen::VectorXd x = nlp.initial_point();
  const Eigen::VectorXd lambda = Eigen::VectorXd::Zero(nlp.num_constraints());
  KktFactorisationOptions options;
  options.ordering = 3;  // SCOTCH
  options.repeats = 1;
  const KktFactorisation first = TimeKktFactorisation(nlp, x, lambda, options);
  REQUIRE(first.ok);
  for (int call = 0; call < 6; ++call) {
    const KktFactorisation again = TimeKktFactorisation(nlp, x, lambda, options);
    REQUIRE(again.ok);
    CHECK(again.factor_entries == first.factor_entries);
    CHECK(again.factor_flops == first.factor_flops);
  }
}

}  // namespace
}  // namespace ocplab::solvers
