# The conformance suite proper: case folders (manifest, baked inputs, stored references), blessing,
# the runner behind the SuiteBackend interface, and the tyndall-conformance tool.
# tyndall_suite needs no graphics API (an engine team links it with its own SuiteBackend);
# tyndall_suite_vulkan is the ready-made backend on Tyndall's Vulkan backend, headless.
add_library(tyndall_suite STATIC
  src/manifest.cpp
  src/case_data.cpp
  src/case_checks.cpp
  src/bless.cpp
  src/suite_support.cpp
  src/runner.cpp
  src/flip.cpp
  src/derive.cpp
)
add_library(tyndall::suite ALIAS tyndall_suite)
target_include_directories(tyndall_suite PUBLIC include PRIVATE src)
target_link_libraries(tyndall_suite PUBLIC tyndall_truth tyndall_scene tyndall_image tyndall_report
                                            tyndall_core)
tyndall_warnings(tyndall_suite)

add_library(tyndall_suite_vulkan STATIC src/vulkan_suite_backend.cpp src/headless_frame.cpp)
# Public: headless_frame.h maps a SuiteFrame onto the headless device's frame inputs.
target_link_libraries(tyndall_suite_vulkan PUBLIC tyndall_suite tyndall_vulkan_headless)
tyndall_warnings(tyndall_suite_vulkan)
target_compile_options(tyndall_suite_vulkan PRIVATE -Wno-missing-field-initializers)

add_executable(tyndall-conformance cli/tyndall_conformance.cpp)
target_link_libraries(tyndall-conformance PRIVATE tyndall_suite tyndall_suite_vulkan tyndall_peers)
tyndall_warnings(tyndall-conformance)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
