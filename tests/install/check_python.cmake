# The Python package as a researcher uses it once installed: the project installed to a
# fresh prefix, the package imported from the prefix alone, and a solve.  Every program runs
# with an argument vector (no shell).  Apart from tests/install/check_examples.cmake, so that
# a build without the Python module reports this test skipped (tests/CMakeLists.txt).
#
#   cmake -DBUILD_DIR=<ocplab build> -DWORK_DIR=<scratch> -DPYTHON=<interpreter>
#         -DPYTHON_SITE=<site directory under the prefix> -P ...

function(run output_variable code_variable)  # run(<output> <exit code> command args...)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE output ERROR_VARIABLE error
                  RESULT_VARIABLE code)
  set(${output_variable} "${output}" PARENT_SCOPE)
  set(${output_variable}_error "${error}" PARENT_SCOPE)
  set(${code_variable} "${code}" PARENT_SCOPE)
endfunction()

function(require message)  # require(<message> <condition>...)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${message}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(out code ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
require("install failed: ${out_error}" code EQUAL 0)

# The Python package from the prefix (its module finds the installed libraries by its RPATH).
set(ENV{PYTHONPATH} ${prefix}/${PYTHON_SITE})
run(out code ${PYTHON} -c
    "import ocplab\nr = ocplab.solve('lq-scalar', nodes=20)\nprint(ocplab.__file__, r.status)")
require("the installed Python package failed: ${out}${out_error}" code EQUAL 0)
string(FIND "${out}" "${prefix}/${PYTHON_SITE}/ocplab/__init__.py converged" found)
require("the Python package did not come from the prefix or did not solve: ${out}"
        NOT found EQUAL -1)
unset(ENV{PYTHONPATH})
file(REMOVE_RECURSE ${WORK_DIR})
