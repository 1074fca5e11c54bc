// A test case that cannot run here, because what it needs is not installed, is reported
// SKIPPED by ctest instead of passing: Catch2 v2 has no skip of its own, so the case prints
// one line that starts with OCPLAB_TEST_SKIP_MARKER, which tests/CMakeLists.txt sets as every
// test's SKIP_REGULAR_EXPRESSION, and returns before its first assertion.
//
// A line and not an exit code: Catch2 exits with the number of failed assertions, so every
// code is also some failing run's, and ctest would report that failure as a skip; the line
// is printed on one path only, on the way out of a case that has checked nothing yet (ctest
// prefers the skip to any failure, so SkipCase must come before the case's first check).
// The line names the Debian packages that provide what is missing: scripts/test.sh fails on
// a skip whose package scripts/install-dependencies.sh installs.
#pragma once

#include <iostream>
#include <string>

#ifndef OCPLAB_TEST_SKIP_MARKER
#error "OCPLAB_TEST_SKIP_MARKER is defined by tests/CMakeLists.txt"
#endif

namespace ocplab::test {

/// Reports the running case skipped: `packages` (Debian's, separated by spaces) provide what
/// is missing, `reason` says what it is.  The case must return right after, before any check.
inline void SkipCase(const std::string& packages, const std::string& reason) {
  std::cout << OCPLAB_TEST_SKIP_MARKER << packages << ": " << reason << std::endl;
}

}  // namespace ocplab::test
