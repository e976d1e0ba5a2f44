add_executable(tyndall_report_tests
  json_tests.cpp
  results_json_tests.cpp
  tolerances_tests.cpp
  speed_accuracy_chart_tests.cpp
  html_report_tests.cpp
  temporal_stability_tests.cpp
  magnified_difference_tests.cpp
)
# src/ for the internal JSON reader, tested on its own.
target_include_directories(tyndall_report_tests PRIVATE ../src)
target_link_libraries(tyndall_report_tests PRIVATE tyndall_report tyndall_image
                                                   Catch2::Catch2WithMain)
tyndall_warnings(tyndall_report_tests)
# GCC 12 at -O1 with the sanitizers (the debug preset) reports -Wmaybe-uninitialized inside
# libstdc++'s <regex> (std::function's move in _State), a false positive -Werror would turn into a
# failed build; this file alone includes <regex>.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(speed_accuracy_chart_tests.cpp PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
catch_discover_tests(tyndall_report_tests TEST_PREFIX "report: ")

# The command-line tool end to end: a results file in, a chart and a report out.
add_test(NAME "report: tyndall-chart writes the chart and the report"
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tyndall-chart>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tyndall_chart_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tyndall_chart_cli_test.cmake)
