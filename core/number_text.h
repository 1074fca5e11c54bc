// Numbers as a user types them: decimal only, read whole or refused.
//
// An integer is an optional sign and decimal digits ("017" is seventeen, not octal; "0x10",
// "1e2", "" and "5 " are not integers); the value must fit in a long long.  A real number is
// an optional sign, digits with an optional decimal point, and an optional exponent
// (e, E, an optional sign, digits): no hexadecimal, no "inf" or "nan", no spaces.  A real
// whose magnitude exceeds the largest double is refused (overflow), and so is a non-zero
// literal that rounds to zero; a tiny value that is still a (subnormal) double is kept.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ocplab {

/// The integer that `text` writes in decimal, or nothing when it is not one or overflows.
std::optional<long long> ReadDecimalInteger(std::string_view text);

/// The finite double that `text` writes in decimal, or nothing when it is malformed,
/// overflows or rounds a non-zero literal to zero.
std::optional<double> ReadDecimalReal(std::string_view text);

/// ReadDecimalInteger in [minimum, maximum]; otherwise throws InvalidInput(field, text,
/// allowed).
long long ParseInteger(const std::string& field, const std::string& text, long long minimum,
                       long long maximum, const std::string& allowed);

/// ReadDecimalReal, or throws InvalidInput(field, text, allowed); the range is the caller's.
double ParseReal(const std::string& field, const std::string& text, const std::string& allowed);

}  // namespace ocplab
