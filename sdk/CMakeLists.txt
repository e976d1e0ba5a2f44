# The API-agnostic core. Depends on nothing but the C++ standard library and GLM (header-only,
# internal: no GLM type appears in a public header).
find_package(glm REQUIRED)

# The core's conversions between its public matrices and GLM (tyndall/detail/matrix_conversion.h),
# header-only, for the core and the in-tree code that plans in GLM beside it. Not installed.
add_library(tyndall_glm_conversion INTERFACE)
add_library(tyndall::glm_conversion ALIAS tyndall_glm_conversion)
target_include_directories(tyndall_glm_conversion INTERFACE internal/include)
target_link_libraries(tyndall_glm_conversion INTERFACE glm::glm)

add_library(tyndall_core STATIC
  src/context.cpp
  src/diagnostics.cpp
  src/medium_model.cpp
  src/presets.cpp
  src/status.cpp
  src/validation.cpp
  src/validation_api.cpp
  src/view_geometry.cpp
  src/frame_plan.cpp
  src/volume/light_volume_plan.cpp
  src/shadows/shadow_elements.cpp
  src/pipeline/low_resolution.cpp
  src/lights/point_light.cpp
  src/lights/falloff_table.cpp
  src/lights/table_bounds.cpp
  src/lights/spot_cone.cpp
  src/lights/local_light.cpp
  src/lights/solver_choice.cpp
  src/lights/light_bounds.cpp
)
# tyndall::core in this tree; Tyndall::core, the installed package's name, works here too.
add_library(tyndall::core ALIAS tyndall_core)
add_library(Tyndall::core ALIAS tyndall_core)
set_target_properties(tyndall_core PROPERTIES EXPORT_NAME core)
target_include_directories(tyndall_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
# GLM is header-only and used by the sources alone. BUILD_INTERFACE keeps it out of the installed
# link interface, which a static library would otherwise carry as $<LINK_ONLY:glm::glm>.
target_link_libraries(tyndall_core PRIVATE $<BUILD_INTERFACE:glm::glm>
                                           $<BUILD_INTERFACE:tyndall_glm_conversion>)
tyndall_warnings(tyndall_core)

install(TARGETS tyndall_core EXPORT TyndallCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tyndall DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
