#include "ocplab/solvers/nlp_evaluator.h"

#include <chrono>
#include <exception>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"

namespace ocplab::solvers {
namespace {

/// Runs one evaluation, adds its wall time and maps any exception to a failed evaluation.
template <typename Evaluation>
bool Timed(double& seconds, int& count, Evaluation&& evaluation) {
  const auto start = std::chrono::steady_clock::now();
  bool ok = false;
  try {
    ok = evaluation();
  } catch (const InternalError&) {
    throw;
  } catch (const std::exception&) {
    ok = false;  // a model that throws (domain error, range check) failed to evaluate here
  }
  seconds += SecondsSince(start);
  ++count;
  return ok;
}

}  // namespace

NlpEvaluator::NlpEvaluator(const Nlp& nlp) : nlp_(nlp), workspace_(nlp.MakeWorkspace()) {}

bool NlpEvaluator::Objective(std::span<const double> x, double& f) {
  return Timed(seconds_, counts_.objective, [&] { return nlp_.Objective(x, *workspace_, f); });
}

bool NlpEvaluator::Gradient(std::span<const double> x, std::span<double> gradient) {
  return Timed(seconds_, counts_.gradient,
               [&] { return nlp_.Gradient(x, *workspace_, gradient); });
}

bool NlpEvaluator::Constraints(std::span<const double> x, std::span<double> c) {
  return Timed(seconds_, counts_.constraints, [&] { return nlp_.Constraints(x, *workspace_, c); });
}

bool NlpEvaluator::JacobianValues(std::span<const double> x, std::span<double> values) {
  return Timed(seconds_, counts_.jacobian,
               [&] { return nlp_.JacobianValues(x, *workspace_, values); });
}

bool NlpEvaluator::HessianValues(std::span<const double> x, double sigma,
                                 std::span<const double> lambda, std::span<double> values) {
  return Timed(seconds_, counts_.hessian,
               [&] { return nlp_.HessianValues(x, sigma, lambda, *workspace_, values); });
}

bool NlpEvaluator::Residuals(std::span<const double> x, std::span<double> r) {
  return Timed(seconds_, counts_.residuals,
               [&] { return nlp_.Residuals(x, *workspace_, r); });
}

bool NlpEvaluator::ResidualJacobianValues(std::span<const double> x, std::span<double> values) {
  return Timed(seconds_, counts_.residual_jacobian,
               [&] { return nlp_.ResidualJacobianValues(x, *workspace_, values); });
}

}  // namespace ocplab::solvers
