// Binds an Nlp to one workspace for the duration of a solve, counting the evaluations and
// the wall time spent in them.  Adapters call the NLP through it only.
#pragma once

#include <memory>
#include <span>

#include "ocplab/core/nlp.h"

namespace ocplab::solvers {

struct EvaluationCounts {
  int objective = 0;
  int gradient = 0;
  int constraints = 0;
  int jacobian = 0;
  int hessian = 0;
  int residuals = 0;          ///< Least-squares form r(x) (core/nlp.h).
  int residual_jacobian = 0;
};

class NlpEvaluator {
 public:
  explicit NlpEvaluator(const Nlp& nlp);

  const Nlp& nlp() const { return nlp_; }
  bool Objective(std::span<const double> x, double& f);
  bool Gradient(std::span<const double> x, std::span<double> gradient);
  bool Constraints(std::span<const double> x, std::span<double> c);
  bool JacobianValues(std::span<const double> x, std::span<double> values);
  bool HessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                     std::span<double> values);
  bool Residuals(std::span<const double> x, std::span<double> r);
  bool ResidualJacobianValues(std::span<const double> x, std::span<double> values);

  const EvaluationCounts& counts() const { return counts_; }
  /// Seconds spent inside the NLP's functions so far.
  double seconds() const { return seconds_; }

 private:
  const Nlp& nlp_;
  std::unique_ptr<NlpWorkspace> workspace_;
  EvaluationCounts counts_;
  double seconds_ = 0.0;
};

}  // namespace ocplab::solvers
