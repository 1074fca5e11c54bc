#include "ocplab/core/parameters.h"

#include <cmath>
#include <limits>

#include "ocplab/core/error.h"
#include "ocplab/core/number_text.h"

namespace ocplab {

ParameterSpec ParameterSpec::Real(std::string name, double default_value, double minimum,
                                  double maximum, std::string unit, std::string description) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.default_value = default_value;
  spec.minimum = minimum;
  spec.maximum = maximum;
  spec.unit = std::move(unit);
  spec.description = std::move(description);
  return spec;
}

ParameterSpec ParameterSpec::Integer(std::string name, int default_value, int minimum,
                                     int maximum, std::string description) {
  ParameterSpec spec = Real(std::move(name), default_value, minimum, maximum, "",
                            std::move(description));
  spec.integer = true;
  return spec;
}

ParameterSpec ParameterSpec::Choice(std::string name, std::vector<std::string> choices,
                                    std::string default_choice, std::string description) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.choices = std::move(choices);
  spec.default_choice = std::move(default_choice);
  spec.description = std::move(description);
  return spec;
}

ParameterSpec ParameterSpec::Or(double value, std::string meaning) const {
  ParameterSpec spec = *this;
  spec.special_value = value;
  spec.special_meaning = std::move(meaning);
  return spec;
}

bool ParameterSpec::Accepts(double value) const {
  if (!std::isfinite(value)) return false;
  if (special_value && value == *special_value) return true;
  return value >= minimum && value <= maximum && (!integer || value == std::floor(value));
}

std::string ParameterSpec::AllowedText() const {
  if (is_choice()) {
    std::string text = "one of: ";
    for (size_t i = 0; i < choices.size(); ++i) text += (i > 0 ? ", " : "") + choices[i];
    return text;
  }
  std::string text =
      special_value ? FormatNumber(*special_value) + " (" + special_meaning + ") or " : "";
  text += std::string(integer ? "an integer" : "a number") + " in [" +
                     FormatNumber(minimum) + ", " + FormatNumber(maximum) + "]";
  if (!unit.empty()) text += " (" + unit + ")";
  return text;
}

ParameterValues::ParameterValues(std::vector<ParameterSpec> specs) : specs_(std::move(specs)) {
  for (const auto& spec : specs_) {
    numbers_.push_back(spec.is_choice() ? std::numeric_limits<double>::quiet_NaN()
                                        : spec.default_value);
    choices_.push_back(spec.default_choice);
  }
  set_.assign(specs_.size(), 0);
}

int ParameterValues::IndexOf(const std::string& name) const {
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void ParameterValues::Set(const std::string& name, const std::string& text) {
  const int index = IndexOf(name);
  if (index < 0) {
    std::string allowed;
    for (const auto& spec : specs_) allowed += (allowed.empty() ? "" : ", ") + spec.name;
    throw InvalidInput("parameter", name, allowed.empty() ? "this problem has no parameters"
                                                          : "one of: " + allowed);
  }
  const ParameterSpec& spec = specs_[index];
  const std::string field = "parameter " + name;
  if (spec.is_choice()) {
    for (const auto& choice : spec.choices) {
      if (choice == text) {
        choices_[index] = text;
        set_[index] = 1;
        return;
      }
    }
    throw InvalidInput(field, text, spec.AllowedText());
  }
  const std::optional<double> value = ReadDecimalReal(text);
  if (!value || !spec.Accepts(*value)) throw InvalidInput(field, text, spec.AllowedText());
  numbers_[index] = *value;
  set_[index] = 1;
}

void ParameterValues::Set(const std::string& name, double value) {
  const int index = IndexOf(name);
  if (index < 0) Set(name, FormatNumber(value));  // refused with the names allowed
  if (specs_[index].is_choice() || !specs_[index].Accepts(value)) {
    throw InvalidInput("parameter " + name, FormatNumber(value), specs_[index].AllowedText());
  }
  numbers_[index] = value;
  set_[index] = 1;
}

void ParameterValues::SetAssignment(const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InvalidInput("parameter", assignment, "NAME=VALUE");
  }
  Set(assignment.substr(0, equals), assignment.substr(equals + 1));
}

double ParameterValues::Real(const std::string& name) const {
  const int index = IndexOf(name);
  OCPLAB_ASSERT(index >= 0 && !specs_[index].is_choice());
  return numbers_[index];
}

int ParameterValues::Integer(const std::string& name) const {
  const int index = IndexOf(name);
  OCPLAB_ASSERT(index >= 0 && specs_[index].integer);
  return static_cast<int>(numbers_[index]);
}

const std::string& ParameterValues::Choice(const std::string& name) const {
  const int index = IndexOf(name);
  OCPLAB_ASSERT(index >= 0 && specs_[index].is_choice());
  return choices_[index];
}

bool ParameterValues::IsSet(const std::string& name) const {
  const int index = IndexOf(name);
  OCPLAB_ASSERT(index >= 0);
  return set_[index] != 0;
}

std::string ParameterValues::Describe(const std::vector<std::string>& names) const {
  std::string text;
  for (const std::string& name : names) {
    const int index = IndexOf(name);
    OCPLAB_ASSERT(index >= 0);
    text += (text.empty() ? "" : ", ") + name + "=" + Text(index) +
            (set_[index] ? " (set)" : " (default)");
  }
  return text;
}

std::string ParameterValues::Text(int i) const {
  return specs_[i].is_choice() ? choices_[i] : FormatNumber(numbers_[i]);
}

std::string ParameterValues::Text(const std::string& name) const {
  const int index = IndexOf(name);
  OCPLAB_ASSERT(index >= 0);
  return Text(index);
}

}  // namespace ocplab
