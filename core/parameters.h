// Named, documented, range-checked parameters of a problem (for example `l` of
// Bryson-Denham, `altitude_km` of the LEO problem), settable from the command line.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ocplab {

/// One parameter: a real number in [minimum, maximum] (optionally integral), or one of a
/// list of named choices.
struct ParameterSpec {
  std::string name;
  std::string description;  ///< One line.
  std::string unit;         ///< "" for dimensionless.
  double default_value = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  bool integer = false;
  std::vector<std::string> choices;  ///< Non-empty: a named choice; default_choice applies.
  std::string default_choice;
  /// Set: one more accepted value outside [minimum, maximum] with its meaning, e.g. 0 for
  /// "use the solar level" beside F10.7 in [50, 400].
  std::optional<double> special_value;
  std::string special_meaning;

  static ParameterSpec Real(std::string name, double default_value, double minimum,
                            double maximum, std::string unit, std::string description);
  static ParameterSpec Integer(std::string name, int default_value, int minimum, int maximum,
                               std::string description);
  static ParameterSpec Choice(std::string name, std::vector<std::string> choices,
                              std::string default_choice, std::string description);
  /// The same spec with `value` (meaning `meaning`) accepted besides [minimum, maximum].
  ParameterSpec Or(double value, std::string meaning) const;
  bool is_choice() const { return !choices.empty(); }
  /// Whether the number `value` is accepted.
  bool Accepts(double value) const;
  /// "a number in [0.01, 1] (m)", "0 (use the solar level) or a number in [50, 400] (sfu)"
  /// or "one of: max, mean, min".
  std::string AllowedText() const;
};

/// One value per spec; starts at the defaults.
class ParameterValues {
 public:
  explicit ParameterValues(std::vector<ParameterSpec> specs);

  /// Parses `text` for parameter `name` (a number, or one of a choice's names:
  /// Set("solar", "max")); throws InvalidInput naming the field "parameter NAME", the text and
  /// the allowed range or names when either is unknown, malformed or out of range.
  void Set(const std::string& name, const std::string& text);
  /// Sets the number parameter `name` to `value` (Set("l", 0.1)); the same checks (an
  /// integral parameter takes an integral value, a choice no number).
  void Set(const std::string& name, double value);
  /// Parses "name=value" (the text form).
  void SetAssignment(const std::string& assignment);

  double Real(const std::string& name) const;
  int Integer(const std::string& name) const;
  const std::string& Choice(const std::string& name) const;

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  /// The value of spec i as text (the number or the choice).
  std::string Text(int i) const;
  /// The value of parameter `name` as text.
  std::string Text(const std::string& name) const;
  /// Value of spec i as a number (NaN for choices).
  double Number(int i) const { return numbers_[i]; }
  /// Whether parameter `name` was set (Set or SetAssignment) rather than left at its default.
  bool IsSet(const std::string& name) const;
  /// "name=value" of each parameter in `names`, those set marked "(set)" and the others
  /// "(default)", separated by commas: for messages about settings that conflict.
  std::string Describe(const std::vector<std::string>& names) const;

 private:
  int IndexOf(const std::string& name) const;

  std::vector<ParameterSpec> specs_;
  std::vector<double> numbers_;
  std::vector<std::string> choices_;
  std::vector<char> set_;
};

}  // namespace ocplab
