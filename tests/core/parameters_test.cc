#include "ocplab/core/parameters.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "ocplab/core/error.h"
#include "tests/support/refusal.h"

namespace ocplab {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using test::Refusal;

std::vector<ParameterSpec> Specs() {
  return {ParameterSpec::Real("l", 1.0 / 9.0, 0.01, 1.0, "m", "upper bound on x"),
          ParameterSpec::Integer("n", 10, 1, 100, "number of items"),
          ParameterSpec::Choice("model", {"max", "mean", "min"}, "mean", "atmosphere model")};
}

TEST_CASE("Parameter specs describe their allowed values") {
  const std::vector<ParameterSpec> specs = Specs();
  CHECK(specs[0].AllowedText() == "a number in [0.01, 1] (m)");
  CHECK(specs[1].AllowedText() == "an integer in [1, 100]");
  CHECK(specs[1].integer);
  CHECK_FALSE(specs[0].is_choice());
  CHECK(specs[2].is_choice());
  CHECK(specs[2].default_choice == "mean");
}

TEST_CASE("ParameterValues start at the defaults") {
  const ParameterValues values(Specs());
  CHECK(values.Real("l") == 1.0 / 9.0);
  CHECK(values.Integer("n") == 10);
  CHECK(values.Choice("model") == "mean");
  CHECK(values.Number(0) == 1.0 / 9.0);
  CHECK(values.Number(1) == 10.0);
  CHECK(std::isnan(values.Number(2)));
  CHECK(values.Text(0) == "0.1111111111");
  CHECK(values.Text(1) == "10");
  CHECK(values.Text(2) == "mean");
  CHECK(values.specs().size() == 3);
}

TEST_CASE("Set accepts valid values, including the range ends") {
  ParameterValues values(Specs());
  values.Set("l", "0.5");
  CHECK(values.Real("l") == 0.5);
  values.Set("l", "1e-1");
  CHECK(values.Real("l") == 0.1);
  values.Set("l", "0.01");
  CHECK(values.Real("l") == 0.01);
  values.Set("l", "1");
  CHECK(values.Real("l") == 1.0);
  values.Set("n", "42");
  CHECK(values.Integer("n") == 42);
  values.Set("n", "1e1");  // integral, written in exponent form
  CHECK(values.Integer("n") == 10);
  values.Set("model", "max");
  CHECK(values.Choice("model") == "max");
  CHECK(values.Text(2) == "max");
}

TEST_CASE("Set with an unknown name names the field parameter and lists the allowed names") {
  ParameterValues values(Specs());
  const std::string message = Refusal([&] { values.Set("L", "0.5"); });
  CHECK_THAT(message, Contains("parameter: ") && Contains("'L'") && Contains("l, n, model"));
  try {
    values.Set("length", "0.5");
  } catch (const InvalidInput& error) {
    CHECK(error.field() == "parameter");
  }
  ParameterValues none({});
  CHECK_THAT(Refusal([&] { none.Set("l", "1"); }),
             Contains("parameter: ") && Contains("this problem has no parameters"));
}

TEST_CASE("Set out of range names the field, the value and the range") {
  ParameterValues values(Specs());
  for (const std::string text : {"2", "-0.5", "0.00999", "1.0000001"}) {
    CAPTURE(text);
    const std::string message = Refusal([&] { values.Set("l", text); });
    CHECK_THAT(message, Contains("parameter l:") && Contains("'" + text + "'") &&
                            Contains("[0.01, 1]") && Contains("(m)"));
  }
  CHECK_THAT(Refusal([&] { values.Set("n", "101"); }),
             Contains("parameter n:") && Contains("'101'") && Contains("an integer in [1, 100]"));
  CHECK_THAT(Refusal([&] { values.Set("n", "0"); }), Contains("[1, 100]"));
  // A rejected value leaves the previous one.
  CHECK(values.Real("l") == 1.0 / 9.0);
  CHECK(values.Integer("n") == 10);
}

TEST_CASE("Set rejects malformed numbers") {
  ParameterValues values(Specs());
  // "nan" and "inf" parse as numbers but are not finite; "1e400" overflows (ERANGE).
  for (const std::string text : {"1.2.3", "", "nan", "inf", "-inf", "1e400", "abc", "0.5x",
                                 "0.5 ", "0,5"}) {
    CAPTURE(text);
    const std::string message = Refusal([&] { values.Set("l", text); });
    CHECK_THAT(message, Contains("parameter l:") && Contains("'" + text + "'") &&
                            Contains("a number in [0.01, 1]"));
    CHECK(values.Real("l") == 1.0 / 9.0);
  }
}

TEST_CASE("An integer parameter rejects a fractional value") {
  ParameterValues values(Specs());
  CHECK_THAT(Refusal([&] { values.Set("n", "2.5"); }),
             Contains("parameter n:") && Contains("'2.5'") && Contains("an integer in [1, 100]"));
  CHECK(values.Integer("n") == 10);
}

TEST_CASE("A choice parameter accepts exactly its names") {
  ParameterValues values(Specs());
  values.Set("model", "min");
  CHECK(values.Choice("model") == "min");
  for (const std::string text : {"median", "MAX", "", "1"}) {
    CAPTURE(text);
    const std::string message = Refusal([&] { values.Set("model", text); });
    CHECK_THAT(message, Contains("parameter model:") && Contains("'" + text + "'") &&
                            Contains("max") && Contains("mean") && Contains("min"));
  }
  CHECK(values.Choice("model") == "min");
}

TEST_CASE("SetAssignment parses name=value") {
  ParameterValues values(Specs());
  values.SetAssignment("l=0.25");
  CHECK(values.Real("l") == 0.25);
  values.SetAssignment("model=max");
  CHECK(values.Choice("model") == "max");
  CHECK_THAT(Refusal([&] { values.SetAssignment("l"); }),
             Contains("parameter: ") && Contains("'l'") && Contains("NAME=VALUE"));
  CHECK_THAT(Refusal([&] { values.SetAssignment("=0.5"); }), Contains("NAME=VALUE"));
  CHECK_THAT(Refusal([&] { values.SetAssignment("l="); }), Contains("parameter l:") && Contains("''"));
  CHECK_THAT(Refusal([&] { values.SetAssignment("l=0.5=3"); }), Contains("'0.5=3'"));
  CHECK_THAT(Refusal([&] { values.SetAssignment("x=1"); }), Contains("l, n, model"));
  CHECK(values.Real("l") == 0.25);
}

TEST_CASE("Reading a parameter under the wrong kind is an internal error") {
  const ParameterValues values(Specs());
  CHECK_THROWS_AS(values.Real("model"), InternalError);
  CHECK_THROWS_AS(values.Integer("l"), InternalError);
  CHECK_THROWS_AS(values.Choice("n"), InternalError);
  CHECK_THROWS_AS(values.Real("missing"), InternalError);
}

TEST_CASE("parameters: a choice's AllowedText is comma separated as documented") {
  CHECK_THAT(Specs()[2].AllowedText(), Equals("one of: max, mean, min"));
}

}  // namespace
}  // namespace ocplab
