# The API-agnostic core. Depends on nothing but the C++ standard library and GLM (header-only,
# internal: no GLM type appears in a public header).
find_package(glm REQUIRED)

add_library(tyndall_core STATIC
  src/context.cpp
  src/medium_model.cpp
  src/presets.cpp
  src/status.cpp
  src/validation.cpp
  src/view_geometry.cpp
  src/frame_plan.cpp
  src/volume/light_volume_plan.cpp
  src/pipeline/low_resolution.cpp
)
add_library(tyndall::core ALIAS tyndall_core)
target_include_directories(tyndall_core PUBLIC include PRIVATE src)
target_link_libraries(tyndall_core PRIVATE glm::glm)
tyndall_warnings(tyndall_core)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
