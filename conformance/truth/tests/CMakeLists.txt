add_executable(tyndall_truth_tests
  closed_form_directional_tests.cpp
  closed_form_point_tests.cpp
  shadow_walk_tests.cpp
  box_shadow_tests.cpp
  visibility_agreement_tests.cpp
  frame_tests.cpp
  layout_tests.cpp
  test_support.h
)
target_link_libraries(tyndall_truth_tests PRIVATE tyndall_truth Catch2::Catch2WithMain glm::glm)
tyndall_warnings(tyndall_truth_tests)
catch_discover_tests(tyndall_truth_tests TEST_PREFIX "truth: ")
