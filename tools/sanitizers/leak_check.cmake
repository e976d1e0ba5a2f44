# Runs tyndall-leak-check (-DTOOL=...) in both modes under the sanitizer options of the environment
# (the `debug` test preset sets them): `driver` must exit 0 (the suppressions hide the driver's
# and loader's leaks), `own` must fail with LeakSanitizer's report of its 12345 bytes (they do
# not hide ours).
if(NOT "$ENV{LSAN_OPTIONS}" MATCHES "suppressions=")
  message(FATAL_ERROR "LSAN_OPTIONS has no suppressions: run through `ctest --preset debug`")
endif()

execute_process(COMMAND ${TOOL} driver RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "driver mode failed (exit ${rc}): the suppressions do not hide the "
                      "driver's leaks\n${out}${err}")
endif()
message(STATUS "driver mode: exit 0\n${err}")

execute_process(COMMAND ${TOOL} own RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "own mode exited 0: a leak of our own went unreported\n${out}${err}")
endif()
if(NOT err MATCHES "ERROR: LeakSanitizer: detected memory leaks" OR
   NOT err MATCHES "Direct leak of 12345 byte\\(s\\)")
  message(FATAL_ERROR "own mode failed (exit ${rc}) without LeakSanitizer's report of the 12345 "
                      "bytes\n${out}${err}")
endif()
message(STATUS "own mode: exit ${rc}, LeakSanitizer reported the 12345 bytes")
