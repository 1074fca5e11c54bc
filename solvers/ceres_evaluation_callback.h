// What the evaluation callbacks of the Ceres adapters share (internal to solvers/, included by
// .cc files only).  Ceres calls PrepareForEvaluation once before it evaluates the residual
// blocks at a new point; the adapters evaluate the NLP there, once for all blocks.  This base
// records the setup time (from the solve's start to Ceres' first evaluation, less the
// evaluations before it), counts the evaluations that failed and keeps an exception thrown by
// one, which must not cross Ceres, until RethrowFailure() after Ceres returns.
#pragma once

#include <ceres/ceres.h>

#include <chrono>
#include <exception>
#include <optional>

#include "ocplab/core/seconds_since.h"
#include "ocplab/solvers/nlp_evaluator.h"

namespace ocplab::solvers {

class GuardedEvaluationCallback : public ceres::EvaluationCallback {
 public:
  int failed_evaluations() const { return failed_evaluations_; }
  /// Seconds from `start` to Ceres' first evaluation, less the evaluations before it.
  std::optional<double> setup_seconds() const { return setup_seconds_; }
  void RethrowFailure() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  /// The options of a problem evaluated through this callback, whose cost functions the
  /// adapter owns (they must outlive the problem).
  ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options options;
    options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    options.evaluation_callback = this;
    return options;
  }

 protected:
  GuardedEvaluationCallback(NlpEvaluator& evaluator, std::chrono::steady_clock::time_point start)
      : evaluator_(evaluator), start_(start) {}

  /// Runs `evaluate`, which returns whether the evaluation succeeded, as Ceres prepares an
  /// evaluation: records the setup time at the first, counts a failure, keeps an exception.
  template <typename Evaluate>
  void Guard(Evaluate&& evaluate) {
    if (!setup_seconds_) setup_seconds_ = SecondsSince(start_) - evaluator_.seconds();
    Catch([&] {
      if (!evaluate()) ++failed_evaluations_;
    });
  }
  /// Runs `f`, keeping an exception it throws (failed() from then on).
  template <typename F>
  void Catch(F&& f) {
    try {
      f();
    } catch (...) {
      failure_ = std::current_exception();
    }
  }
  /// An evaluation has thrown.
  bool failed() const { return static_cast<bool>(failure_); }

  NlpEvaluator& evaluator_;

 private:
  const std::chrono::steady_clock::time_point start_;
  int failed_evaluations_ = 0;
  std::optional<double> setup_seconds_;
  std::exception_ptr failure_;
};

}  // namespace ocplab::solvers
