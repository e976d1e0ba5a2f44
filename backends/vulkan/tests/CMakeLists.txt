# Backend tests on a headless device. Every test runs with the Khronos validation layer and fails
# on any validation warning or error.
find_package(glm REQUIRED)

# The math tests' probe shader: the backend's shader includes evaluated on given inputs.
set(probe_gen ${CMAKE_CURRENT_BINARY_DIR}/shaders)
tyndall_add_shader(probe_headers SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phase_probe.comp
                   NAME phase_probe_comp OUTPUT_DIR ${probe_gen}
                   INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/../shaders ${shader_include_dir}
                   DEPENDS ${shader_includes} COMMENT "Compiling shader phase_probe.comp")

add_executable(tyndall_vulkan_tests
  backend_creation_tests.cpp
  backend_misuse_tests.cpp
  cascade_tests.cpp
  debug_label_tests.cpp
  frame_tests.cpp
  output_tests.cpp
  pipeline_tests.cpp
  scattering_math_tests.cpp
  test_support.cpp
  test_support.h
  ${probe_headers}
)
target_include_directories(tyndall_vulkan_tests PRIVATE ${probe_gen})
target_link_libraries(tyndall_vulkan_tests PRIVATE tyndall_vulkan_headless Catch2::Catch2WithMain
                                                   glm::glm tyndall::glm_conversion)
tyndall_warnings(tyndall_vulkan_tests)
tyndall_vulkan_idioms(tyndall_vulkan_tests)
catch_discover_tests(tyndall_vulkan_tests TEST_PREFIX "vulkan: ")

# Host memory: its own executable, because it replaces the global operator new to count.
add_executable(tyndall_vulkan_memory_tests host_memory_tests.cpp test_support.cpp test_support.h)
target_link_libraries(tyndall_vulkan_memory_tests PRIVATE tyndall_vulkan_headless
                                                          Catch2::Catch2WithMain glm::glm
                                                          tyndall::glm_conversion)
# It wraps the commands the backend calls: the backend's own list of them (src/functions.h).
target_include_directories(tyndall_vulkan_memory_tests PRIVATE ${PROJECT_SOURCE_DIR}/backends/vulkan/src)
tyndall_warnings(tyndall_vulkan_memory_tests)
tyndall_vulkan_idioms(tyndall_vulkan_memory_tests)
catch_discover_tests(tyndall_vulkan_memory_tests TEST_PREFIX "vulkan: ")

# The local lights' solvers against the core's references (sdk/src/lights): the point-light
# table's compute pass, called on a context's resources (backend and core internals), and frames
# whose solver the core chose, against the bounds it chose by.
add_executable(tyndall_vulkan_table_tests point_table_tests.cpp local_light_tests.cpp
                                          test_support.cpp test_support.h)
target_include_directories(tyndall_vulkan_table_tests
  PRIVATE ${PROJECT_SOURCE_DIR}/backends/vulkan/src ${PROJECT_SOURCE_DIR}/sdk/src)
target_link_libraries(tyndall_vulkan_table_tests PRIVATE tyndall_vulkan_headless
                                                         Catch2::Catch2WithMain glm::glm
                                                         tyndall::glm_conversion)
tyndall_warnings(tyndall_vulkan_table_tests)
tyndall_vulkan_idioms(tyndall_vulkan_table_tests)
catch_discover_tests(tyndall_vulkan_table_tests TEST_PREFIX "vulkan: ")

# The accuracy test against the ground-truth integrator, when the conformance libraries are built.
if(TARGET tyndall_truth AND TARGET tyndall_scene)
  add_executable(tyndall_vulkan_accuracy_tests accuracy_tests.cpp light_volume_tests.cpp view_tests.cpp
                                               test_support.cpp test_support.h)
  target_compile_definitions(tyndall_vulkan_accuracy_tests
    PRIVATE TYNDALL_SCENES_DIR="${PROJECT_SOURCE_DIR}/conformance/scenes")
  target_link_libraries(tyndall_vulkan_accuracy_tests
    PRIVATE tyndall_vulkan_headless tyndall_truth tyndall_scene Catch2::Catch2WithMain glm::glm
            tyndall::glm_conversion)
  tyndall_warnings(tyndall_vulkan_accuracy_tests)
  tyndall_vulkan_idioms(tyndall_vulkan_accuracy_tests)
  catch_discover_tests(tyndall_vulkan_accuracy_tests TEST_PREFIX "vulkan: ")
endif()
