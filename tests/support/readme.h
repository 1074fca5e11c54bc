// README.md as the tests that check its quoted figures read it (tests/papers/
// readme_numbers_test.cc, tests/app/validate_command_test.cc): from the source tree
// (OCPLAB_SOURCE_DIR, tests/CMakeLists.txt), every run of whitespace made one space, so that
// a quoted sentence may wrap anywhere; and how a quoted figure is compared with ours.
//
// A figure is never compared at its printed digits alone when ours comes from a solver: a
// solver stops anywhere within its tolerance, and another Ipopt, BLAS or compiler stops
// elsewhere, which moves a figure printed to more digits than that tolerance fixes (and any
// figure that lies near a rounding boundary: brachistochrone's objective 1.8016031225 is
// 2.4e-11 from printing as ...122 instead of ...123).  So:
//   CheckRounded     a figure computed without a solver (a closed form, a fixed-step
//                    propagation) or copied from a committed file: the README prints it
//                    rounded, and only rounding separates the two;
//   CheckSolved      a figure from a solve: the printed value, within half its last digit
//                    plus the tolerance of the method that produced ours (the caller says
//                    which and why);
//   CheckStateError  a verification error, which moves with where the solver stopped.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <string>

namespace ocplab::test {

/// A file of the source tree, whole.
inline std::string SourceFile(const std::string& path) {
  std::ifstream in(std::string(OCPLAB_SOURCE_DIR) + "/" + path);
  INFO("reading " << path);
  REQUIRE(in.good());
  std::stringstream raw;
  raw << in.rdbuf();
  return raw.str();
}

/// README.md with every run of whitespace made one space.
inline const std::string& Readme() {
  static const std::string text =
      std::regex_replace(SourceFile("README.md"), std::regex("\\s+"), " ");
  return text;
}

/// The first capture of `pattern` in the README; fails the test when it is not there.
inline std::string Quoted(const std::string& pattern) {
  std::smatch match;
  const bool found = std::regex_search(Readme(), match, std::regex(pattern));
  INFO("README pattern: " << pattern);
  REQUIRE(found);
  return match[1].str();
}

/// Half a unit in the last digit of the mantissa of the printed number `text`.
inline double HalfUnit(const std::string& text) {
  const std::string mantissa = text.substr(0, text.find_first_of("eE"));
  const size_t point = mantissa.find('.');
  const int decimals =
      point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const double exponent = text.find_first_of("eE") == std::string::npos
                              ? 0.0
                              : std::stod(text.substr(text.find_first_of("eE") + 1));
  return 0.5 * std::pow(10.0, exponent - decimals);
}

/// The README's `text` is `exact` rounded to the digits it prints.  For a figure that does
/// not come from a solver: a closed form or a fixed-step computation, the same on every
/// machine but for the last bits of a double, or a number of a committed result file.
inline void CheckRounded(double exact, const std::string& text) {
  INFO("README " << text << ", ours " << std::setprecision(17) << exact);
  CHECK(std::abs(exact - std::stod(text)) <= HalfUnit(text) * (1.0 + 1e-9));
}

/// The README's `text` is `ours`, a solve's figure, to half a unit of its last digit plus
/// `tolerance` (absolute, in the figure's unit): how far another build's solve of the same
/// problem may land, from the method's tolerances (the caller says which).
inline void CheckSolved(double ours, const std::string& text, double tolerance) {
  INFO("README " << text << ", ours " << std::setprecision(17) << ours << ", tolerance "
                  << tolerance);
  CHECK(std::abs(ours - std::stod(text)) <= HalfUnit(text) + tolerance);
}

/// The README's verification error `text` against ours.  The error compares the solution
/// with its re-propagation; where the solver stopped within its constraint tolerance `floor`
/// (the defects it leaves) moves it: measured by tightening Ipopt's tolerance from 1e-8 to
/// 1e-10 on the validation table's problems, errors above 1e-8 moved by at most 7 %
/// (two-impulse-transfer, 2.39e-7 to 2.21e-7), errors below it by up to four orders of
/// magnitude (bryson-denham-3-phase, 1.5e-9 to 5e-13).  So ours is within a factor of 2 of
/// the printed value, and a printed value below the floor only says that ours is below
/// twice the floor.
inline void CheckStateError(double ours, const std::string& text, double floor) {
  const double printed = std::stod(text);
  INFO("README " << text << ", ours " << std::setprecision(17) << ours << ", floor " << floor);
  CHECK(ours <= 2.0 * std::max(printed, floor));
  if (printed >= floor) CHECK(ours >= printed / 2.0);
}

}  // namespace ocplab::test
