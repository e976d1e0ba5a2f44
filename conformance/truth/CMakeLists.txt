# The ground-truth integrator: CPU, double precision, exact canonical shadow-map visibility and
# adaptive quadrature. Shares no code with the polygonal method (only the medium model's
# conventions from the core).
find_package(glm REQUIRED)

add_library(tyndall_truth STATIC
  src/integrator.cpp
  src/light_masks.cpp
  src/prepared_light.cpp
  src/ray_integrator.cpp
  src/visibility.cpp
)
add_library(tyndall::truth ALIAS tyndall_truth)
target_include_directories(tyndall_truth PUBLIC include PRIVATE src)
target_link_libraries(tyndall_truth
  PUBLIC tyndall_core tyndall_image tyndall_scene
  PRIVATE glm::glm Threads::Threads)
tyndall_warnings(tyndall_truth)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
