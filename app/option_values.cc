#include "ocplab/app/option_values.h"

#include "ocplab/core/error.h"
#include "ocplab/core/number_text.h"

namespace ocplab::cli {
namespace {

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

}  // namespace

std::string IntegerRange::Text() const {
  return "an integer in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
}

std::string RealRange::Text() const {
  std::string text = std::string("a number in ") + (minimum_open ? "(" : "[") +
                     FormatNumber(minimum) + ", " + FormatNumber(maximum) +
                     (maximum_open ? ")" : "]");
  return unit.empty() ? text : text + " (" + unit + ")";
}

bool RealRange::Contains(double x) const {
  return (minimum_open ? x > minimum : x >= minimum) && (maximum_open ? x < maximum : x <= maximum);
}

int IntegerOption(const ParsedArguments& arguments, const std::string& option, int fallback,
                  const IntegerRange& range) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  return static_cast<int>(ParseInteger(option, *text, range.minimum, range.maximum, range.Text()));
}

double RealOption(const ParsedArguments& arguments, const std::string& option, double fallback,
                  const RealRange& range) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  const double value = ParseReal(option, *text, range.Text());
  if (!range.Contains(value)) throw InvalidInput(option, *text, range.Text());
  return value;
}

std::string ChoiceOption(const ParsedArguments& arguments, const std::string& option,
                         const std::string& fallback, const std::vector<std::string>& choices) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  std::string allowed;
  for (const auto& choice : choices) {
    if (*text == choice) return choice;
    allowed += (allowed.empty() ? "" : ", ") + choice;
  }
  throw InvalidInput(option, *text, "one of: " + allowed);
}

std::vector<int> IntegerListOption(const ParsedArguments& arguments, const std::string& option,
                                   const std::vector<int>& fallback, const IntegerRange& range) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  std::vector<int> values;
  for (const std::string& part : Split(*text)) {
    const std::optional<long long> value = ReadDecimalInteger(part);
    if (!value || *value < range.minimum || *value > range.maximum) {
      throw InvalidInput(option, *text,
                         "comma-separated integers, each in [" + std::to_string(range.minimum) +
                             ", " + std::to_string(range.maximum) + "]");
    }
    values.push_back(static_cast<int>(*value));
  }
  return values;
}

std::vector<std::string> NameListOption(const ParsedArguments& arguments, const std::string& option,
                                        const std::vector<std::string>& fallback) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  std::vector<std::string> names = Split(*text);
  for (const std::string& name : names) {
    if (name.empty()) throw InvalidInput(option, *text, "comma-separated names, none empty");
  }
  return names;
}

}  // namespace ocplab::cli
