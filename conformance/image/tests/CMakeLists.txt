add_executable(tyndall_image_tests
  exr_file_tests.cpp
  exr_limits_tests.cpp
  png_file_tests.cpp
  metrics_tests.cpp
)
target_link_libraries(tyndall_image_tests PRIVATE tyndall_image Catch2::Catch2WithMain)
tyndall_warnings(tyndall_image_tests)
catch_discover_tests(tyndall_image_tests TEST_PREFIX "image:")
