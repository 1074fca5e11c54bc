#include "ocplab/transcriptions/registry.h"

#include <initializer_list>
#include <string_view>
#include <utility>

#include "ocplab/core/error.h"
#include "ocplab/core/number_text.h"
#include "ocplab/transcriptions/hermite_simpson.h"
#include "ocplab/transcriptions/legendre_gauss_lobatto.h"
#include "ocplab/transcriptions/legendre_gauss_radau.h"
#include "ocplab/transcriptions/multiple_shooting.h"
#include "ocplab/transcriptions/trapezoidal.h"

namespace ocplab::transcriptions {
namespace {

/// Splits "name:key=value:key=value" at the colons.
std::vector<std::string> SplitSpecification(const std::string& specification) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t colon = specification.find(':', start);
    parts.push_back(specification.substr(start, colon - start));
    if (colon == std::string::npos) return parts;
    start = colon + 1;
  }
}

/// The choice named `value`; throws InvalidInput naming `field` and the names otherwise.
template <typename T>
T ParseChoice(const std::string& field, const std::string& value,
              std::initializer_list<std::pair<std::string_view, T>> choices) {
  std::string names;
  for (const auto& [name, choice] : choices) {
    if (value == name) return choice;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  throw InvalidInput(field, value, "one of: " + names);
}

int ParseSubsteps(const std::string& value) {
  return static_cast<int>(
      ParseInteger("multiple-shooting substeps", value, 1, 1000, "an integer in [1, 1000]"));
}

}  // namespace

const std::vector<std::unique_ptr<Transcription>>& AllTranscriptions() {
  static const auto* all = [] {
    auto* list = new std::vector<std::unique_ptr<Transcription>>;
    list->push_back(std::make_unique<Trapezoidal>());
    list->push_back(std::make_unique<HermiteSimpson>());
    list->push_back(std::make_unique<LobattoPseudospectral>());
    list->push_back(std::make_unique<RadauPseudospectral>());
    list->push_back(std::make_unique<MultipleShooting>());
    return list;
  }();
  return *all;
}

const Transcription& FindTranscription(const std::string& name) {
  std::string allowed;
  for (const auto& transcription : AllTranscriptions()) {
    if (transcription->name() == name) return *transcription;
    allowed += (allowed.empty() ? "" : ", ") + std::string(transcription->name());
  }
  throw InvalidInput("transcription", name, "one of: " + allowed);
}

std::unique_ptr<Transcription> MakeTranscription(const std::string& specification) {
  const std::vector<std::string> parts = SplitSpecification(specification);
  const std::string& name = parts.front();
  FindTranscription(name);  // throws for an unknown name
  if (name != "multiple-shooting") {
    if (parts.size() > 1) {
      throw InvalidInput("transcription", specification,
                         "no options after '" + name + "' (only multiple-shooting takes them)");
    }
    if (name == "trapezoidal") return std::make_unique<Trapezoidal>();
    if (name == "hermite-simpson") return std::make_unique<HermiteSimpson>();
    if (name == "lgl") return std::make_unique<LobattoPseudospectral>();
    return std::make_unique<RadauPseudospectral>();
  }
  MultipleShootingOptions options;
  for (size_t i = 1; i < parts.size(); ++i) {
    const size_t equals = parts[i].find('=');
    const std::string key = parts[i].substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : parts[i].substr(equals + 1);
    if (key == "stepper") {
      options.stepper = ParseChoice<ShootingStepper>(
          "multiple-shooting stepper", value,
          {{"rk4", ShootingStepper::kRk4}, {"rkf78", ShootingStepper::kRkf78}});
    } else if (key == "substeps") {
      options.substeps = ParseSubsteps(value);
    } else if (key == "control") {
      options.control = ParseChoice<ShootingControl>(
          "multiple-shooting control", value,
          {{"constant", ShootingControl::kPiecewiseConstant},
           {"linear", ShootingControl::kPiecewiseLinear}});
    } else {
      throw InvalidInput("multiple-shooting option", parts[i],
                         "stepper=rk4|rkf78, substeps=N, control=constant|linear");
    }
  }
  return std::make_unique<MultipleShooting>(options);
}

}  // namespace ocplab::transcriptions
