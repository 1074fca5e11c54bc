#!/usr/bin/env bash
# Quick start, command two: build everything in Release and run the whole test suite.
# With --sanitize, the same in a separate AddressSanitizer + UBSan build (build-sanitize/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
build_dir=build
options=(-DCMAKE_BUILD_TYPE=Release -DOCPLAB_BUILD_TESTS=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-sanitize
  # -O1 (the AddressSanitizer documentation's advice for reasonable speed) without debug
  # information: about half the time of RelWithDebInfo; reports name the functions, not the
  # lines. Cases tagged [long] run in the Release suite only (tests/CMakeLists.txt).
  options=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1" -DOCPLAB_BUILD_TESTS=ON
           -DOCPLAB_SANITIZE=ON)
fi
# Ninja keeps both cores busy across the libraries' boundaries (Make waits for each library
# before compiling its dependents); a build directory configured earlier keeps its generator.
[ -f "$build_dir/CMakeCache.txt" ] || options+=(-G Ninja)
cmake -S . -B "$build_dir" "${options[@]}" > /dev/null
cmake --build "$build_dir" -j2
results="$PWD/$build_dir/ctest-results.xml"
ctest --test-dir "$build_dir" --output-on-failure -j2 --output-junit "$results"
# ctest counts a skipped test as passed.  A test that cannot run here names the Debian
# packages that provide what it lacks ("ocplab test skipped, needs: PACKAGES: reason",
# tests/support/skip.h); install-dependencies.sh, run above, installed its list, so a skip
# that names one of those packages means the quick start is broken (the package went
# missing, or CMake did not find it): fail.  A skip that names none of them stays a skip.
# The sanitizer build's Python tests are not skips: that suite has none (tests/CMakeLists.txt).
installed=" $(sed -n '/^packages=(/,/^)/p' scripts/install-dependencies.sh | sed 's/#.*//' |
              tr -s '()\n' ' ') "
status=0
while IFS= read -r skip; do
  needs=${skip#*needs: }
  for package in ${needs%%:*}; do
    if [[ "$installed" == *" $package "* ]]; then
      echo "error: a test was skipped for $package, which install-dependencies.sh installs ($skip)" >&2
      status=1
      break
    fi
  done
done < <(grep -o 'ocplab test skipped, needs: [^<]*' "$results" | sort -u)
exit $status
