# Analytic test scenes: the scene file format, ray casting against its primitives, and the
# deterministic baker of every backend's inputs (camera depth, scene colour, shadow maps).
find_package(glm REQUIRED)

add_library(tyndall_scene STATIC
  src/statement.cpp
  src/scene_parse.cpp
  src/scene_checks.cpp
  src/scene_format.cpp
  src/scene_equality.cpp
  src/descriptors.cpp
  src/projection.cpp
  src/leaves_pattern.cpp
  src/ray_cast.cpp
  src/light_irradiance.cpp
  src/baker.cpp
)
add_library(tyndall::scene ALIAS tyndall_scene)
target_include_directories(tyndall_scene PUBLIC include PRIVATE src)
target_link_libraries(tyndall_scene PUBLIC tyndall_image tyndall_core PRIVATE glm::glm
                                           Threads::Threads)
tyndall_warnings(tyndall_scene)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
