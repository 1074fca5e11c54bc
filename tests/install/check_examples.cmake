# The project as a researcher uses it: installed to a fresh prefix, the example project
# (examples/) configured with find_package alone, built, run, and its answers checked; then
# the same example project beside the source tree by add_subdirectory, which must not define
# the paper libraries.  Every program runs with an argument vector (no shell).
#
#   cmake -DBUILD_DIR=<ocplab build> -DSOURCE_DIR=<ocplab source> -DWORK_DIR=<scratch> -P ...
#
# The installed Python package: tests/install/check_python.cmake.

include(${CMAKE_CURRENT_LIST_DIR}/run_and_require.cmake)
install_to_scratch_prefix()
foreach(file lib/cmake/ocplab/ocplabConfig.cmake lib/cmake/ocplab/ocplabConfigVersion.cmake
             include/ocplab/core/model.h include/ocplab/solve/solve.h include/ocplab/app/cli.h
             bin/ocplab)
  require("the install lacks ${file}" EXISTS ${prefix}/${file})
endforeach()

# The installed headers are the public API: each includes installed headers only, no internal
# one is installed, and docs/api.md lists exactly them (scripts/api-page.sh writes it).
file(GLOB_RECURSE installed RELATIVE ${prefix}/include/ocplab ${prefix}/include/ocplab/*.h)
foreach(header ${installed})
  file(STRINGS ${prefix}/include/ocplab/${header} includes REGEX "^#include \"ocplab/")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"ocplab/([^\"]+)\".*" "\\1" included "${line}")
    require("the installed ${header} includes ${included}, which is not installed"
            EXISTS ${prefix}/include/ocplab/${included})
  endforeach()
endforeach()
foreach(internal solvers/mumps_mutex.h solve/warm_start.h app/option_values.h)
  require("the internal header ${internal} is installed"
          NOT EXISTS ${prefix}/include/ocplab/${internal})
endforeach()
run(page code ${SOURCE_DIR}/scripts/api-page.sh ${prefix})
require("scripts/api-page.sh failed: ${page_error}" code EQUAL 0)
file(WRITE ${WORK_DIR}/api.md "${page}")
file(SHA256 ${WORK_DIR}/api.md written)
file(SHA256 ${SOURCE_DIR}/docs/api.md committed)
require("docs/api.md is not the page of the installed headers: run scripts/api-page.sh PREFIX > docs/api.md"
        written STREQUAL committed)

# find_package(ocplab) and one target_link_libraries line per program.
set(build ${WORK_DIR}/examples)
run(out code ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${build} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix})
require("configuring the examples against the install failed: ${out_error}" code EQUAL 0)
run(out code ${CMAKE_COMMAND} --build ${build} -j2)
require("building the examples failed: ${out}${out_error}" code EQUAL 0)

run(out code ${build}/examples list)
require("examples list failed" code EQUAL 0)
foreach(word "lander  -  " "v_max = 0.5" "hanging-chain  -  " "length = 4" "bryson-denham"
             "waypoint  -  " "phase 1 back: 2 states, 1 controls, from out")
  string(FIND "${out}" "${word}" found)
  require("examples list does not show '${word}': ${out}" NOT found EQUAL -1)
endforeach()

# solve --json: objective beside the analytic answer, verification of the solution.
function(check_solve name tolerance)
  run(out code ${build}/examples solve ${name} ${ARGN} --json)
  require("examples solve ${name} exited ${code}: ${out}" code EQUAL 0)
  string(JSON relative GET "${out}" reference relative_error)
  string(JSON state_error GET "${out}" verification max_relative_state_error)
  message(STATUS "${name}: relative error ${relative}, verification ${state_error}")
  require("${name}: relative error ${relative} >= ${tolerance}" relative LESS ${tolerance})
  require("${name}: verification error ${state_error} >= 1e-6" state_error LESS 1e-6)
endfunction()
# Measured: lander 1.1e-7 (6 refinements to 328 intervals), chain 1.3e-14.
check_solve(lander 1e-6 --transcription hermite-simpson --nodes 20 --mesh-tol 1e-7)
check_solve(hanging-chain 1e-9 --transcription lgl --nodes 8 --segments 10)
# Two cubic arcs: exact for Hermite-Simpson and LGR (examples/waypoint.h), J* = 12 d^2, so the
# error left is the solver's tolerance, 1e-8 (measured 1.1e-9).
check_solve(waypoint 1e-8 --transcription lgr,hermite-simpson --points 4 --intervals 2
            --set d=2)

# A multi-phase sweep: one verified row per case, J = 12 d^2 each (Hermite-Simpson on 4
# intervals a phase, exact as above).
run(out code ${build}/examples sweep waypoint --grid d=1,3 --intervals 4 --out ${WORK_DIR}/sweep
    --jobs 1 --json --quiet)
require("examples sweep waypoint exited ${code}: ${out}${out_error}" code EQUAL 0)
foreach(row 0 1)
  string(JSON verified GET "${out}" rows ${row} verdict verified)
  string(JSON relative GET "${out}" rows ${row} reference relative_error)
  require("examples sweep waypoint row ${row}: verified ${verified}, error ${relative}"
          verified AND relative LESS 1e-8)
endforeach()

run(out code ${build}/examples bench lander --nodes 20,40 --repeat 1 --json)
require("examples bench lander exited ${code}" code EQUAL 0)
string(JSON rows LENGTH "${out}" rows)
require("examples bench lander: ${rows} rows, expected 2" rows EQUAL 2)

run(out code ${build}/examples validate --transcription trapezoidal --nodes 100 --json)
foreach(name lander hanging-chain)
  string(FIND "${out}" "\"problem\": \"${name}\"" found)
  require("examples validate does not list ${name}" NOT found EQUAL -1)
endforeach()

run(out code ${build}/examples_library_api)
require("examples_library_api exited ${code}: ${out}" code EQUAL 0)
foreach(word "lander: converged" "waypoint: converged" "(exact 48.000000000), verified")
  string(FIND "${out}" "${word}" found)
  require("examples_library_api does not print '${word}': ${out}" NOT found EQUAL -1)
endforeach()

# add_subdirectory: the examples beside the source tree, without the paper libraries.
set(wrapper ${WORK_DIR}/wrapper)
file(WRITE ${wrapper}/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.22)\nproject(wrapper LANGUAGES CXX)\n"
  "add_subdirectory(${SOURCE_DIR} ocplab)\nadd_subdirectory(${SOURCE_DIR}/examples examples)\n")
run(out code ${CMAKE_COMMAND} -S ${wrapper} -B ${wrapper}/build -DCMAKE_BUILD_TYPE=Release)
require("configuring the examples by add_subdirectory failed: ${out}${out_error}" code EQUAL 0)
run(targets code ${CMAKE_COMMAND} --build ${wrapper}/build --target help)
foreach(target examples ocplab_core ocplab_cli)
  string(FIND "${targets}" "... ${target}\n" found)
  require("add_subdirectory: no target ${target}" NOT found EQUAL -1)
endforeach()
foreach(target ocplab_papers ocplab_leo ocplab_geo ocplab_formation ocplab_attitude ocplab_astro)
  string(FIND "${targets}" "... ${target}\n" found)
  require("add_subdirectory defines the paper library ${target}" found EQUAL -1)
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
