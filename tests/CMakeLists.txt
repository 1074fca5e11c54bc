find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 executable per tested folder (tests/<folder>/**/*_test.cc, one file per unit),
# each case a ctest test named "<folder>: <case>".  Tests may reach every layer.
if(NOT OCPLAB_BUILD_PAPERS)
  message(FATAL_ERROR "OCPLAB_BUILD_TESTS needs OCPLAB_BUILD_PAPERS (the tests cover the papers)")
endif()
set(test_folders core transcriptions solvers problems solve benchmarks papers app)
foreach(folder ${test_folders})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  add_executable(${folder}_tests ${sources})
  target_include_directories(${folder}_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${folder}_tests PRIVATE ocplab::cli ocplab::papers Catch2::Catch2WithMain)
  ocplab_compile_options(${folder}_tests)
  catch_discover_tests(${folder}_tests TEST_PREFIX "${folder}: ")
endforeach()

# The README's quoted numbers are checked against the code (tests/papers/readme_numbers_test.cc).
target_compile_definitions(papers_tests PRIVATE OCPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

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
add_test(NAME "app: command-line fuzz, 300 cases" COMMAND cli_fuzz --cases 300 --seed 1)

# The include rules between the folders.
add_test(NAME layering COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh)
