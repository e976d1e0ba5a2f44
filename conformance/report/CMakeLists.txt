# Reporting of conformance runs: the results model and its JSON file, tolerance checks, the
# speed-vs-accuracy chart (SVG) and the self-contained HTML report; the tyndall-chart tool.
# Standard library only: the runner fills a RunResult and calls this.
add_library(tyndall_report STATIC
  src/results.cpp
  src/results_json.cpp
  src/json.cpp
  src/utf8.cpp
  src/number_text.cpp
  src/markup.cpp
  src/file_io.cpp
  src/speed_accuracy_chart.cpp
  src/html_report.cpp
)
add_library(tyndall::report ALIAS tyndall_report)
target_include_directories(tyndall_report PUBLIC include PRIVATE src)
tyndall_warnings(tyndall_report)

add_executable(tyndall-chart cli/tyndall_chart.cpp)
target_link_libraries(tyndall-chart PRIVATE tyndall_report)
tyndall_warnings(tyndall-chart)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
