#include "ocplab/core/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// Length of the run of digits of `text` starting at `at`.
size_t Digits(std::string_view text, size_t at) {
  size_t n = 0;
  while (at + n < text.size() && IsDigit(text[at + n])) ++n;
  return n;
}

}  // namespace

std::optional<long long> ReadDecimalInteger(std::string_view text) {
  size_t at = 0;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) at = 1;
  const size_t digits = Digits(text, at);
  if (digits == 0 || at + digits != text.size()) return std::nullopt;
  const std::string copy(text);
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(copy.c_str(), &end, 10);
  if (errno == ERANGE || end != copy.c_str() + copy.size()) return std::nullopt;
  return value;
}

std::optional<double> ReadDecimalReal(std::string_view text) {
  size_t at = 0;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) at = 1;
  const size_t integral = Digits(text, at);
  at += integral;
  size_t fraction = 0;
  if (at < text.size() && text[at] == '.') {
    fraction = Digits(text, at + 1);
    at += 1 + fraction;
  }
  if (integral + fraction == 0) return std::nullopt;
  const size_t mantissa_end = at;
  if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    size_t exponent = at + 1;
    if (exponent < text.size() && (text[exponent] == '+' || text[exponent] == '-')) ++exponent;
    const size_t digits = Digits(text, exponent);
    if (digits == 0) return std::nullopt;
    at = exponent + digits;
  }
  if (at != text.size()) return std::nullopt;
  const std::string copy(text);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(value)) return std::nullopt;
  if (errno == ERANGE && value == 0.0) {
    // Underflow to zero: refused unless every mantissa digit is zero ("0e-400").
    for (size_t i = 0; i < mantissa_end; ++i) {
      if (text[i] >= '1' && text[i] <= '9') return std::nullopt;
    }
  }
  return value;
}

long long ParseInteger(const std::string& field, const std::string& text, long long minimum,
                       long long maximum, const std::string& allowed) {
  const std::optional<long long> value = ReadDecimalInteger(text);
  if (!value || *value < minimum || *value > maximum) throw InvalidInput(field, text, allowed);
  return *value;
}

double ParseReal(const std::string& field, const std::string& text, const std::string& allowed) {
  const std::optional<double> value = ReadDecimalReal(text);
  if (!value) throw InvalidInput(field, text, allowed);
  return *value;
}

}  // namespace ocplab
