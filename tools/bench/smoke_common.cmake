# The helpers tyndall-bench's smoke tests share: run the tool, then check its exit code and its
# output. The including script is run with -DTOOL=<the executable>.

# Runs ${TOOL} with the arguments given; sets `code`, `out` and `err` in the caller's scope.
function(run_tool)
  execute_process(COMMAND ${TOOL} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(code ${code} PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
# The last run_tool's exit code is `expected`; `what` names the run in the failure.
function(expect_exit expected what)
  if(NOT code EQUAL expected)
    message(FATAL_ERROR "${what}: exit ${code}, expected ${expected}\n${out}${err}")
  endif()
endfunction()
# The last run_tool's output (stdout and stderr together) holds `text`.
function(expect_text text)
  string(FIND "${out}${err}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks '${text}':\n${out}${err}")
  endif()
endfunction()
