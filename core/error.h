// Error reporting shared by every layer of ocplab.
//
// Bad user input (an unknown name, a value outside its range, a malformed number) raises
// InvalidInput, whose message is one line naming the field, the value and what is allowed
// ("FIELD: invalid value 'VALUE' (allowed: ...)", control characters escaped).  Broken
// internal invariants are caught by OCPLAB_ASSERT, which stays on in release builds.
#pragma once

#include <stdexcept>
#include <string>

namespace ocplab {

/// Thrown for user input that cannot be used; the message is one line naming the field,
/// the offending value and the allowed values or range.
class InvalidInput : public std::invalid_argument {
 public:
  /// `field` names what the caller set: a C++ member of an options struct
  /// ("SolverOptions::tolerance"), "parameter NAME" for a problem parameter, or the name a
  /// client gave it (the command line's "--nodes"), which then says it in its own words.
  InvalidInput(const std::string& field, const std::string& value, const std::string& allowed);
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string field_, value_, allowed_;
};

/// Thrown when results cannot be written (a full disk, a closed stream).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when an internal invariant does not hold (a bug in ocplab, not in the input).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void FailAssertion(const char* condition, const char* file, int line);

/// Formats a double with 10 significant digits, for messages.
std::string FormatNumber(double value);

/// `text` with every control character written as an escape (\n, \t, \r, \xNN), so that
/// a message stays on one line whatever a user typed.
std::string EscapeControlCharacters(const std::string& text);

}  // namespace ocplab

/// Always-on invariant check (also in release builds).
#define OCPLAB_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : ::ocplab::FailAssertion(#condition, __FILE__, __LINE__))
