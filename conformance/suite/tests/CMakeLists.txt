add_executable(tyndall_suite_tests manifest_tests.cpp case_checks_tests.cpp suite_backend_tests.cpp derive_tests.cpp
                                   temporal_flicker_tests.cpp)
target_link_libraries(tyndall_suite_tests PRIVATE tyndall_suite Catch2::Catch2WithMain)
target_compile_definitions(tyndall_suite_tests PRIVATE
  TYNDALL_CASES_DIR="${PROJECT_SOURCE_DIR}/conformance/cases")
tyndall_warnings(tyndall_suite_tests)
catch_discover_tests(tyndall_suite_tests TEST_PREFIX "suite: ")

# Through the Vulkan backend (lavapipe on CI): the bounds of the fast cases catch a bright backend;
# sunset_woods with the temporal filter on stays within the truth's p99 change + 1 %.
add_executable(tyndall_suite_vulkan_tests bright_backend_tests.cpp
                                          composite_backend_tests.cpp
                                          temporal_filter_tests.cpp)
target_link_libraries(tyndall_suite_vulkan_tests PRIVATE tyndall_suite_vulkan
                                                         Catch2::Catch2WithMain)
target_compile_definitions(tyndall_suite_vulkan_tests PRIVATE
  TYNDALL_CASES_DIR="${PROJECT_SOURCE_DIR}/conformance/cases")
tyndall_warnings(tyndall_suite_vulkan_tests)
catch_discover_tests(tyndall_suite_vulkan_tests TEST_PREFIX "suite: " PROPERTIES TIMEOUT 300)
# The fast subset: cases tagged `fast` (320 x 180) at every preset, temporal stability over a few
# frames, through the Vulkan backend under the validation layer. Fails on any failed case.
add_test(NAME "conformance: fast subset"
  COMMAND tyndall-conformance run --tag fast --preset all --cases ${PROJECT_SOURCE_DIR}/conformance/cases
          --out ${CMAKE_BINARY_DIR}/conformance-fast)
set_tests_properties("conformance: fast subset" PROPERTIES TIMEOUT 300)
# Without --full the other presets and the long temporal sequence are skipped, and the run says so.
add_test(NAME "conformance: --full-only work is skipped without --full"
  COMMAND tyndall-conformance run --case zero_density --temporal-frames 0
          --cases ${PROJECT_SOURCE_DIR}/conformance/cases
          --out ${CMAKE_BINARY_DIR}/conformance-skip)
set_tests_properties("conformance: --full-only work is skipped without --full" PROPERTIES
  PASS_REGULAR_EXPRESSION "skipped: presets low, medium, high"
  FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME "conformance: list and usage errors"
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tyndall-conformance>
          -DCASES=${PROJECT_SOURCE_DIR}/conformance/cases
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
