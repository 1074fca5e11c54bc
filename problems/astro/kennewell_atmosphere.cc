#include "ocplab/problems/astro/kennewell_atmosphere.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace ocplab::problems::astro {
namespace {

double RequireInRange(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream message;
    message << "KennewellAtmosphere: " << field << " = " << value
            << " is outside the valid range [" << lo << ", " << hi << "]";
    throw std::invalid_argument(message.str());
  }
  return value;
}

}  // namespace

std::string_view ToString(SolarActivity activity) {
  switch (activity) {
    case SolarActivity::kMax:
      return "max";
    case SolarActivity::kMean:
      return "mean";
    case SolarActivity::kMin:
      return "min";
  }
  throw std::logic_error("ToString: unknown SolarActivity");
}

SolarActivity SolarActivityFromName(std::string_view name) {
  for (SolarActivity activity :
       {SolarActivity::kMax, SolarActivity::kMean, SolarActivity::kMin}) {
    if (name == ToString(activity)) return activity;
  }
  throw std::invalid_argument("solar activity \"" + std::string(name) +
                              "\" is unknown; allowed: max, mean, min");
}

SolarInputs SolarInputsOf(SolarActivity activity) {
  // Ap held at 15; F10.7 gives T = 1248, 1085, 912 K (header comment).
  switch (activity) {
    case SolarActivity::kMax:
      return {.f107_sfu = 200.2, .ap = 15.0};
    case SolarActivity::kMean:
      return {.f107_sfu = 135.0, .ap = 15.0};
    case SolarActivity::kMin:
      return {.f107_sfu = 65.8, .ap = 15.0};
  }
  throw std::logic_error("SolarInputsOf: unknown SolarActivity");
}

SolarInputs SolarInputsFromName(std::string_view name) {
  return SolarInputsOf(SolarActivityFromName(name));
}

KennewellAtmosphere::KennewellAtmosphere(const SolarInputs& inputs)
    : inputs_{RequireInRange("f107_sfu", inputs.f107_sfu, kMinF107, kMaxF107),
              RequireInRange("ap", inputs.ap, kMinAp, kMaxAp)},
      temperature_k_(900.0 + 2.5 * (inputs.f107_sfu - 70.0) + 1.5 * inputs.ap) {}

KennewellAtmosphere::KennewellAtmosphere(SolarActivity activity)
    : KennewellAtmosphere(SolarInputsOf(activity)) {}

double KennewellAtmosphere::DensityChecked(double h_km) const {
  if (!(h_km >= kMinAltitudeKm && h_km <= kMaxAltitudeKm)) {
    std::ostringstream message;
    message << "KennewellAtmosphere: altitude h_km = " << h_km
            << " km is outside the model's validity range [" << kMinAltitudeKm << ", "
            << kMaxAltitudeKm << "] km";
    throw std::out_of_range(message.str());
  }
  return Density(h_km);
}

}  // namespace ocplab::problems::astro
