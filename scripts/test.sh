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
ctest --test-dir "$build_dir" --output-on-failure -j2
