#include "ocplab/core/error.h"

#include <cstdio>

namespace ocplab {

InvalidInput::InvalidInput(const std::string& field, const std::string& value,
                           const std::string& allowed)
    : std::invalid_argument(field + ": invalid value '" + value + "' (allowed: " + allowed + ")"),
      field_(field) {}

void FailAssertion(const char* condition, const char* file, int line) {
  throw InternalError(std::string("internal error: ") + condition + " failed at " + file + ":" +
                      std::to_string(line));
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace ocplab
