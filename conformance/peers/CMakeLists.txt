# The peer methods: what a team would otherwise ship for volumetric light (a per-pixel ray march,
# a froxel grid), rendered on the same headless Vulkan device, inputs and conventions as Tyndall,
# so the conformance suite and the benchmark can chart them beside its presets. Not part of the
# SDK and not installed. The shaders include the Vulkan backend's scattering.glsl (the same phase
# functions, view rays and scene distances) and are compiled to SPIR-V at build time.

set(peer_shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(peer_shader_gen ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(backend_shader_dir ${PROJECT_SOURCE_DIR}/backends/vulkan/shaders)
set(peer_shader_includes ${peer_shader_dir}/peer_common.glsl ${peer_shader_dir}/peer_constants.h
                         ${backend_shader_dir}/constants.glsl ${backend_shader_dir}/scattering.glsl
                         ${backend_shader_dir}/low_resolution.glsl
                         ${PROJECT_SOURCE_DIR}/sdk/include/tyndall/gpu_constants.h)
set(peer_shader_headers)
foreach(source ray_march.comp froxel_inject.comp froxel_integrate.comp froxel_apply.comp)
  string(REPLACE "." "_" name ${source})
  tyndall_add_shader(peer_shader_headers SOURCE ${peer_shader_dir}/${source} NAME ${name}
                     OUTPUT_DIR ${peer_shader_gen}
                     INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/sdk/include ${backend_shader_dir}
                                  ${peer_shader_dir}
                     DEPENDS ${peer_shader_includes} COMMENT "Compiling peer shader ${source}")
endforeach()

find_package(glm REQUIRED)
add_library(tyndall_peers STATIC src/peer_settings.cpp src/peer_renderer.cpp
                                 src/vulkan_peer_backend.cpp ${peer_shader_headers})
add_library(tyndall::peers ALIAS tyndall_peers)
target_include_directories(tyndall_peers PUBLIC include PRIVATE src shaders ${peer_shader_gen})
# tyndall_suite_vulkan: the frame inputs as the suite backend maps them (headless_frame.h).
target_link_libraries(tyndall_peers PUBLIC tyndall_vulkan_headless tyndall_suite
                                           tyndall_suite_vulkan
                                    PRIVATE glm::glm tyndall::glm_conversion)
tyndall_warnings(tyndall_peers)
target_compile_options(tyndall_peers PRIVATE -Wno-missing-field-initializers)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
