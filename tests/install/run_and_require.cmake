# The two helpers of the install tests (check_examples.cmake, check_python.cmake): a program
# run with an argument vector (no shell), and a condition that ends the test with a message.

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

# Installs BUILD_DIR to a fresh prefix under WORK_DIR; sets `prefix` in the caller.
macro(install_to_scratch_prefix)
  file(REMOVE_RECURSE ${WORK_DIR})
  set(prefix ${WORK_DIR}/prefix)
  run(install_out install_code ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  require("install failed: ${install_out_error}" install_code EQUAL 0)
endmacro()
