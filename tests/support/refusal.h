// The tests of bad input: the message of the InvalidInput (core/error.h) a piece of code
// throws, and the check that it is one line naming the field, the value and what is allowed.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab::test {

/// The message of the InvalidInput that `f` throws; the test fails, saying `accepted`, when
/// `f` throws none.
template <typename F>
std::string Refusal(F&& f, const std::string& accepted = "no InvalidInput thrown") {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  FAIL(accepted);
  return "";
}

/// Checks that `message` is one line and names each of `words`.
inline void CheckNamesOnOneLine(const std::string& message, const std::vector<std::string>& words) {
  INFO(message);
  CHECK(message.find('\n') == std::string::npos);
  for (const auto& word : words) CHECK(message.find(word) != std::string::npos);
}

}  // namespace ocplab::test
