# The Python package as a researcher uses it once installed: the project installed to a
# fresh prefix, the package imported from the prefix alone, and a solve.  Every program runs
# with an argument vector (no shell).  Apart from tests/install/check_examples.cmake, so that
# a build without the Python module reports this test skipped (tests/CMakeLists.txt).
#
#   cmake -DBUILD_DIR=<ocplab build> -DWORK_DIR=<scratch> -DPYTHON=<interpreter>
#         -DPYTHON_SITE=<site directory under the prefix> -P ...

include(${CMAKE_CURRENT_LIST_DIR}/run_and_require.cmake)
install_to_scratch_prefix()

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
