find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 executable per tested folder (tests/<folder>/**/*_test.cc, one file per unit),
# each case a ctest test named "<folder>: <case>".  Every executable links every library;
# which folders a test may include is scripts/check-layering.sh's (the ctest test
# `layering`): the library's tests reach the library, only tests/app the command line.
if(NOT OCPLAB_BUILD_PAPERS)
  message(FATAL_ERROR "OCPLAB_BUILD_TESTS needs OCPLAB_BUILD_PAPERS (the tests cover the papers)")
endif()
# Cases tagged [long] (whole reproductions and long solves, each minutes under the
# sanitizers, whose code the shorter cases run too) are left to the Release suite there.
if(OCPLAB_SANITIZE)
  set(sanitizer_spec TEST_SPEC "~[long]")
endif()
set(test_folders core transcriptions solvers problems solve runs benchmarks papers app)
foreach(folder ${test_folders})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  add_executable(${folder}_tests ${sources})
  ocplab_unity_build(${folder}_tests)
  target_include_directories(${folder}_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${folder}_tests PRIVATE ocplab::cli ocplab::papers Catch2::Catch2WithMain)
  ocplab_compile_options(${folder}_tests)
  # A ctest test whose name matches no case (a name that CMake split at a ";") fails instead
  # of passing with nothing run.
  catch_discover_tests(${folder}_tests TEST_PREFIX "${folder}: " EXTRA_ARGS --warn NoTests
                       ${sanitizer_spec})
endforeach()

# The README's quoted numbers are checked against the code (tests/support/readme.h: the
# papers' in tests/papers/readme_numbers_test.cc, the validation table in
# tests/app/validate_command_test.cc).
target_compile_definitions(papers_tests PRIVATE OCPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(app_tests PRIVATE OCPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The app tests also run the `ocplab` program as a child process (tests/support/child_process.h).
target_compile_definitions(app_tests PRIVATE OCPLAB_PROGRAM_PATH="$<TARGET_FILE:ocplab>")
add_dependencies(app_tests ocplab)

# The command-line fuzz test (tests/app/cli_fuzz.cc): generated argument vectors run against
# the program in child processes; `cli_fuzz --cases N --seed S` for a long run.
add_executable(cli_fuzz app/cli_fuzz.cc)
target_include_directories(cli_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cli_fuzz PRIVATE ocplab::cli ocplab::papers nlohmann_json::nlohmann_json)
target_compile_definitions(cli_fuzz PRIVATE OCPLAB_PROGRAM_PATH="$<TARGET_FILE:ocplab>")
ocplab_compile_options(cli_fuzz)
add_dependencies(cli_fuzz ocplab)
# Under the sanitizers every case is an instrumented child process about four times slower:
# 50 cases there keep CI short, the 300 of the Release suite cover the generator's classes.
if(OCPLAB_SANITIZE)
  set(fuzz_cases 50)
else()
  set(fuzz_cases 300)
endif()
add_test(NAME "app: command-line fuzz, ${fuzz_cases} cases"
         COMMAND cli_fuzz --cases ${fuzz_cases} --seed 1)

# The include rules between the folders (a check of the sources, run once: in the Release
# suite).
if(NOT OCPLAB_SANITIZE)
  add_test(NAME layering COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh)
endif()

# Models with a mistake must not compile, and the compiler's message must name the member
# (core/model_checks.h): each file is an object library outside `all`, built by its test.
# The Release suite runs them; the sanitizers would add nothing to a compiler's message.
# Each case is listed with the start of the message it must give (a CMake regular expression:
# "." stands for a backquote, parentheses are escaped).  The cases run one at a time: each is a
# build in this build tree, and two builds there at once would share Ninja's log.
if(NOT OCPLAB_SANITIZE)
  set(compile_failures
    misspelt_path_constraints
      "kDimensions.path > 0 but there is no member .template <typename T> void PathConstraints"
    wrong_boundary_signature
      "kDimensions.boundary > 0 but there is no member .template <typename T> void BoundaryConstraints"
    cost_and_residuals
      "give RunningResiduals or RunningCost, not both"
    non_const_running_cost
      "ocplab model: RunningCost must be .template <typename T> T RunningCost\\(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p\\) const. \\(declared, but not const"
    wrong_running_cost_signature
      "ocplab model: RunningCost must be .template <typename T> T RunningCost\\(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p\\) const. \\(declared, but not const, not a template on T or with other arguments"
    non_const_terminal_cost
      "ocplab model: TerminalCost must be .template <typename T> T TerminalCost\\(const T& t0, std::span<const T> x0, const T& tf, std::span<const T> xf, std::span<const T> p\\) const. \\(declared, but not const"
    non_const_derived
      "ocplab model: Derived must be .std::vector<ocplab::DerivedValue> Derived\\(const ocplab::Trajectory& trajectory\\) const. \\(declared, but not const"
    non_const_dynamics
      "ocplab model: Dynamics must be .template <typename T> void Dynamics\\(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p, std::span<T> xdot\\) const."
    non_static_parameters
      "ocplab model: Parameters must be .static std::vector<ocplab::ParameterSpec> Parameters\\(\\). \\(declared, but not static"
    non_const_linkage
      "ocplab linkage: Linkage must be .template <typename T> void Linkage\\(const T& t_a, std::span<const T> x_a, const T& t_b, std::span<const T> x_b, std::span<const T> s, std::span<const T> dv, std::span<T> c\\) const."
    non_const_event
      "ocplab event: Event must be .template <typename T> void Event\\(const T& t, std::span<const T> x, std::span<const T> s, std::span<T> c\\) const."
    non_const_multiphase_setup
      "ocplab multi-phase model: Setup must be .ocplab::MultiPhaseProblem Setup\\(\\) const."
    non_const_integrands
      "ocplab integrand: Integrands must be .template <typename T> void Integrands\\(const T& t, std::span<const T> x, std::span<const T> u, std::span<const T> p, std::span<T> h\\) const.")
  while(compile_failures)
    list(POP_FRONT compile_failures case message)
    add_library(compile_failure_${case} OBJECT EXCLUDE_FROM_ALL compile_failures/${case}.cc)
    target_link_libraries(compile_failure_${case} PRIVATE ocplab::core)
    target_include_directories(compile_failure_${case} PRIVATE ${PROJECT_SOURCE_DIR})
    add_test(NAME "model_checks: ${case} does not compile"
             COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target compile_failure_${case})
    set_tests_properties("model_checks: ${case} does not compile" PROPERTIES
      PASS_REGULAR_EXPRESSION "${message}" RESOURCE_LOCK ocplab_build_tree)
  endwhile()
endif()

# Install to a scratch prefix, build and run the example project against it
# (tests/install/check_examples.cmake).  Not under the sanitizers: their shared libraries
# need the runtime in programs built outside this project too.
if(NOT OCPLAB_SANITIZE)
  set(python_check "")
  if(TARGET ocplab_python)
    set(python_check -DPYTHON=${ocplab_python_interpreter} -DPYTHON_SITE=${OCPLAB_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME "install: the examples build and solve against the installed package"
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/install-check
                   ${python_check} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_examples.cmake)
endif()

# The Python module's tests (tests/python, pytest with the module's interpreter), one ctest
# test per file; the examples' lander in a shared library of its own is the out-of-tree
# problem that test_out_of_tree.py loads.  Without the module (python/CMakeLists.txt: no
# pybind11 or NumPy, or OCPLAB_SANITIZE, whose instrumented module an uninstrumented
# interpreter cannot load) there are none.
# Without pytest there are none either, and without matplotlib no test of the example script;
# the configure step says so.
if(TARGET ocplab_python)
  execute_process(COMMAND ${ocplab_python_interpreter} -c "import pytest"
                  RESULT_VARIABLE pytest_code OUTPUT_QUIET ERROR_QUIET)
  execute_process(COMMAND ${ocplab_python_interpreter} -c "import matplotlib"
                  RESULT_VARIABLE matplotlib_code OUTPUT_QUIET ERROR_QUIET)
endif()
if(TARGET ocplab_python AND NOT pytest_code EQUAL 0)
  message(STATUS "ocplab: no Python tests: pytest for ${ocplab_python_interpreter} "
                 "(python3-pytest) not found")
elseif(TARGET ocplab_python)
  add_library(python_test_lander MODULE python/lander_problem.cc)
  target_include_directories(python_test_lander PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(python_test_lander PRIVATE ocplab::core)
  ocplab_compile_options(python_test_lander)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  if(NOT matplotlib_code EQUAL 0)
    message(STATUS "ocplab: no test of examples/python: matplotlib (python3-matplotlib) not found")
    list(FILTER python_tests EXCLUDE REGEX "test_example[.]py$")
  endif()
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME "python: ${test_name}"
             COMMAND ${ocplab_python_interpreter} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties("python: ${test_name}" PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;OCPLAB_PROGRAM=$<TARGET_FILE:ocplab>;OCPLAB_TEST_LIBRARY=$<TARGET_FILE:python_test_lander>;OCPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
