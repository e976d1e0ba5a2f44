add_executable(tyndall_scene_tests
  scene_format_tests.cpp
  scene_errors_tests.cpp
  intersection_tests.cpp
  baker_tests.cpp
  shadow_layout_tests.cpp
  scene_sdk_agreement_tests.cpp
  scene_limits_tests.cpp
)
target_link_libraries(tyndall_scene_tests PRIVATE tyndall_scene glm::glm Catch2::Catch2WithMain)
# The default scene is data the tests read; its location is fixed at build time.
target_compile_definitions(tyndall_scene_tests PRIVATE
  TYNDALL_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenes")
tyndall_warnings(tyndall_scene_tests)
catch_discover_tests(tyndall_scene_tests TEST_PREFIX "scene:")
