#include "ocplab/problems/attitude/pulse_modulation.h"

#include <algorithm>
#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab::problems::attitude {

void PulseModulationOptions::Validate() const {
  const auto positive = [](const char* field, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InvalidInput(field, FormatNumber(value), "a finite value > 0");
    }
  };
  positive("period_s", period_s);
  positive("gain_s_per_n", gain_s_per_n);
  positive("threshold_n", threshold_n);
  positive("limit_n", limit_n);
  if (gain_s_per_n * limit_n > period_s * (1.0 + 1e-12)) {
    throw InvalidInput("gain_s_per_n", FormatNumber(gain_s_per_n),
                       "<= period_s / limit_n = " + FormatNumber(period_s / limit_n));
  }
  if (threshold_n >= limit_n) {
    throw InvalidInput("threshold_n", FormatNumber(threshold_n), "< limit_n");
  }
  if (!(min_pulse_s >= 0.0 && min_pulse_s < period_s)) {
    throw InvalidInput("min_pulse_s", FormatNumber(min_pulse_s), "in [0, period_s)");
  }
}

double OnTime(const PulseModulationOptions& options, double delta) {
  double t_on = 0.0;
  if (delta >= options.limit_n) {
    t_on = options.period_s;  // 7-1
  } else if (delta >= options.threshold_n) {
    t_on = options.gain_s_per_n * delta;  // 7-2
  }  // 7-3 below the threshold
  if (t_on > 0.0 && t_on < options.min_pulse_s) t_on = 0.0;
  if (options.period_s - t_on > 0.0 && options.period_s - t_on < options.min_pulse_s) {
    t_on = options.period_s;
  }
  return t_on;
}

double OffTime(const PulseModulationOptions& options, double delta) {
  return options.period_s - OnTime(options, delta);
}

OffModulator::OffModulator(const PulseModulationOptions& options, int thrusters)
    : options_(options), remainder_(Eigen::VectorXd::Zero(thrusters)) {
  options_.Validate();
}

Eigen::VectorXd OffModulator::Step(const Eigen::VectorXd& delta) {
  Eigen::VectorXd on(delta.size());
  for (int i = 0; i < delta.size(); ++i) {
    const double command =
        options_.carry_remainder ? delta(i) + remainder_(i) / options_.period_s : delta(i);
    on(i) = OnTime(options_, command);
    if (options_.carry_remainder) {
      const double cap = options_.limit_n * options_.period_s;
      remainder_(i) = std::clamp(
          remainder_(i) + delta(i) * options_.period_s - options_.limit_n * on(i), -cap, cap);
    }
  }
  return on;
}

}  // namespace ocplab::problems::attitude
