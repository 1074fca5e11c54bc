cmake_minimum_required(VERSION 3.22)
project(ocplab VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ocplab_top_level ON)
else()
  set(ocplab_top_level OFF)
endif()
option(OCPLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Four source files to a translation unit (cmake/ocplab_targets.cmake): a whole Release build
# with the tests took 295 s instead of 545 s on two cores; OFF compiles each file alone, a
# quicker rebuild after editing one file.
option(OCPLAB_UNITY_BUILD "Compile the libraries and tests four files to a translation unit" ON)
option(OCPLAB_BUILD_TESTS "Build the Catch2 test suite" ${ocplab_top_level})
# The four papers' problems and reproductions (ocplab::papers) and the `ocplab` program that
# reproduces them; a project that adds ocplab with add_subdirectory does not build them.
option(OCPLAB_BUILD_PAPERS "Build the paper problems, reproductions and the ocplab program"
       ${ocplab_top_level})
# Shared by default: one copy of the process-wide problem registry for every library that
# registers into it (ocplab/core/problem_registry.h).
option(BUILD_SHARED_LIBS "Build the ocplab libraries as shared libraries" ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
file(RELATIVE_PATH ocplab_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${ocplab_lib_from_bin}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(${PROJECT_SOURCE_DIR}/cmake/ocplab_targets.cmake)

# The folders are the architecture (scripts/check-layering.sh):
#   core <- {problems, transcriptions, solvers} <- solve <- runs <- benchmarks <- {papers, app}.
add_subdirectory(core)
add_subdirectory(transcriptions)
add_subdirectory(solvers)
add_subdirectory(problems)
add_subdirectory(solve)
add_subdirectory(runs)
add_subdirectory(benchmarks)
if(OCPLAB_BUILD_PAPERS)
  add_subdirectory(papers)
endif()
add_subdirectory(app)
if(OCPLAB_BUILD_PAPERS)
  add_subdirectory(python)
endif()

# ocplab::ocplab: everything a researcher's program needs to state and solve problems.
add_library(ocplab_all INTERFACE)
add_library(ocplab::ocplab ALIAS ocplab_all)
set_target_properties(ocplab_all PROPERTIES EXPORT_NAME ocplab)
target_link_libraries(ocplab_all INTERFACE ocplab::core ocplab::transcriptions ocplab::solvers
                      ocplab::problems ocplab::solve ocplab::runs ocplab::bench)
install(TARGETS ocplab_all EXPORT ocplabTargets)
ocplab_install_package()

if(OCPLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
