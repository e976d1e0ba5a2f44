add_executable(tyndall_core_tests
  medium_model_tests.cpp
  point_light_tests.cpp
  table_bounds_tests.cpp
  falloff_table_tests.cpp
  spot_cone_tests.cpp
  light_bounds_tests.cpp
  local_light_tests.cpp
  solver_choice_tests.cpp
  validation_tests.cpp
  context_tests.cpp
  frame_plan_tests.cpp
  pipeline_tests.cpp
  recording_backend.h
  test_vectors.h
)
target_link_libraries(tyndall_core_tests PRIVATE tyndall_core Catch2::Catch2WithMain glm::glm)
target_include_directories(tyndall_core_tests PRIVATE ../src)
tyndall_warnings(tyndall_core_tests)
catch_discover_tests(tyndall_core_tests TEST_PREFIX "core: ")

add_test(NAME "core: no graphics-API header under sdk"
         COMMAND ${CMAKE_COMMAND} -DSDK_DIR=${PROJECT_SOURCE_DIR}/sdk -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_api_agnostic.cmake)
