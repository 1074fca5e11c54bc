#include "ocplab/core/error.h"

#include <cstdio>

namespace ocplab {

InvalidInput::InvalidInput(const std::string& field, const std::string& value,
                           const std::string& allowed)
    : std::invalid_argument(EscapeControlCharacters(field + ": invalid value '" + value +
                                                    "' (allowed: " + allowed + ")")),
      field_(field),
      value_(value),
      allowed_(allowed) {}

void FailAssertion(const char* condition, const char* file, int line) {
  throw InternalError(std::string("internal error: ") + condition + " failed at " + file + ":" +
                      std::to_string(line));
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string EscapeControlCharacters(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      escaped += "\\n";
    } else if (c == '\t') {
      escaped += "\\t";
    } else if (c == '\r') {
      escaped += "\\r";
    } else if (byte < 0x20 || byte == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
      escaped += buffer;
    } else {
      escaped += c;
    }
  }
  return escaped;
}

}  // namespace ocplab
