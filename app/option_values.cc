#include "ocplab/app/option_values.h"

#include "ocplab/core/error.h"
#include "ocplab/core/number_text.h"
#include "ocplab/transcriptions/registry.h"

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

std::string NodeRangesText() {
  std::string local, pseudospectral;
  for (const auto& transcription : transcriptions::AllTranscriptions()) {
    std::string& group = transcription->minimum_degree() > 0 ? pseudospectral : local;
    group += (group.empty() ? "" : ", ") + std::string(transcription->name());
    if (transcription->minimum_degree() > 0) {
      group += " [" + std::to_string(transcription->min_nodes()) + ", " +
               std::to_string(transcription->max_nodes()) + "]";
    }
  }
  return "intervals of " + local + ": [1, " + std::to_string(transcriptions::kMaxMeshIntervals) +
         "]; nodes per interval of " + pseudospectral;
}

int NodesOption(const ParsedArguments& arguments, const std::string& option, int fallback,
                const transcriptions::Transcription& transcription) {
  const std::optional<std::string> text = arguments.Value(option);
  if (!text) return fallback;
  const IntegerRange range{transcription.min_nodes(), transcription.max_nodes()};
  const std::string meaning =
      transcription.minimum_degree() > 0 ? "nodes per interval" : "intervals";
  return static_cast<int>(
      ParseInteger(option, *text, range.minimum, range.maximum,
                   range.Text() + " (" + meaning + " of " + transcription.specification() + ")"));
}

int SegmentsOption(const ParsedArguments& arguments, int fallback,
                   const transcriptions::Transcription& transcription) {
  const std::optional<std::string> text = arguments.Value("--segments");
  if (!text) return fallback;
  const std::string allowed =
      transcription.max_segments() == 1
          ? "1 for " + transcription.specification() + " (its --nodes is the number of intervals)"
          : IntegerRange{1, transcription.max_segments()}.Text() + " (intervals of " +
                transcription.specification() + ")";
  return static_cast<int>(
      ParseInteger("--segments", *text, 1, transcription.max_segments(), allowed));
}

}  // namespace ocplab::cli
