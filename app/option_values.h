// Typed values of the command line's options, read strictly (core/number_text.h) against the
// ranges that the help text shows: one table of ranges for both.
#pragma once

#include <string>
#include <vector>

#include "ocplab/app/arguments.h"

namespace ocplab::cli {

/// An integer option's range, and the text the help and the errors show.
struct IntegerRange {
  long long minimum;
  long long maximum;
  std::string Text() const;  ///< "an integer in [1, 100]"
};

/// A real option's range: minimum < x (or <=) and x <= maximum (or <).
struct RealRange {
  double minimum;
  double maximum;
  bool minimum_open = true;
  bool maximum_open = false;
  std::string unit = "";     ///< "s" or empty.
  std::string Text() const;  ///< "a number in (0, 1e+06] (s)"
  bool Contains(double x) const;
};

inline const IntegerRange kMaxIterRange{1, 1000000000};
inline const IntegerRange kVerboseRange{0, 12};
inline const IntegerRange kMeshIterationsRange{1, 100};
inline const IntegerRange kRepeatRange{1, 1000};
inline const RealRange kToleranceRange{0.0, 1.0, true, true};
inline const RealRange kMaxSecondsRange{0.0, 1e6, true, false, "s"};

/// The option's value as an integer in `range`, or `fallback` when not given; throws
/// InvalidInput(option, text, range.Text()).
int IntegerOption(const ParsedArguments& arguments, const std::string& option, int fallback,
                  const IntegerRange& range);
/// The option's value as a real number in `range`, or `fallback` when not given.
double RealOption(const ParsedArguments& arguments, const std::string& option, double fallback,
                  const RealRange& range);
/// The option's value, one of `choices`, or `fallback` when not given.
std::string ChoiceOption(const ParsedArguments& arguments, const std::string& option,
                         const std::string& fallback, const std::vector<std::string>& choices);
/// A comma-separated list of integers in `range` ("10,20"); `fallback` when not given.
std::vector<int> IntegerListOption(const ParsedArguments& arguments, const std::string& option,
                                   const std::vector<int>& fallback, const IntegerRange& range);
/// A comma-separated list of names ("ipopt,nlopt-slsqp"); `fallback` when not given.
std::vector<std::string> NameListOption(const ParsedArguments& arguments, const std::string& option,
                                        const std::vector<std::string>& fallback);

}  // namespace ocplab::cli
