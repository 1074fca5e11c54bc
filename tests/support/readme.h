// README.md as the tests that check its quoted figures read it (tests/papers/
// readme_numbers_test.cc, tests/app/validate_command_test.cc): from the source tree
// (OCPLAB_SOURCE_DIR, tests/CMakeLists.txt), every run of whitespace made one space, so that
// a quoted sentence may wrap anywhere.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace ocplab::test {

/// README.md with every run of whitespace made one space.
inline const std::string& Readme() {
  static const std::string text = [] {
    std::ifstream in(std::string(OCPLAB_SOURCE_DIR) + "/README.md");
    std::stringstream raw;
    raw << in.rdbuf();
    return std::regex_replace(raw.str(), std::regex("\\s+"), " ");
  }();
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

/// `ours` equals the README's `text` to the precision it is printed with: half a unit in
/// the last digit of the mantissa.
inline void CheckPrinted(double ours, const std::string& text) {
  std::string mantissa = text.substr(0, text.find_first_of("eE"));
  const size_t point = mantissa.find('.');
  const int decimals =
      point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const double exponent = text.find_first_of("eE") == std::string::npos
                              ? 0.0
                              : std::stod(text.substr(text.find_first_of("eE") + 1));
  const double half_unit = 0.5 * std::pow(10.0, exponent - decimals);
  INFO("README " << text << ", computed " << ours);
  CHECK(std::abs(ours - std::stod(text)) <= half_unit * (1.0 + 1e-9));
}

}  // namespace ocplab::test
