# The Vulkan backend (tyndall::vulkan): records Tyndall's passes into the engine's command buffers.
# Its shaders are compiled to SPIR-V at build time and embedded. The headless device
# (tyndall_vulkan_headless) stands in for an engine in tests and tools; the backend never uses it.

set(shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(shader_gen ${CMAKE_CURRENT_BINARY_DIR}/shaders)
# constants.glsl includes the core's tyndall/gpu_constants.h, the constant blocks' one definition.
set(shader_include_dir ${PROJECT_SOURCE_DIR}/sdk/include)
set(shader_includes ${shader_dir}/constants.glsl ${shader_dir}/scattering.glsl
                    ${shader_dir}/scene_distance.glsl ${shader_dir}/low_resolution.glsl
                    ${shader_dir}/light_volume_tiles.glsl ${shader_dir}/composite.glsl
                    ${shader_dir}/local_light.glsl
                    ${shader_include_dir}/tyndall/gpu_constants.h)
set(shader_sources fullscreen.vert scattering_to_scene_depth.frag shadow_volume_mesh.vert
                   shadow_volume_mesh.frag composite.frag
                   # the separate output textures (WriteOutputs, src/pipeline/composite.cpp)
                   composite_outputs.frag
                   # the light volume's tile classification (src/volume/)
                   light_volume_classify.comp
                   # the lights' solvers (src/lights/): the directional light's per-pixel
                   # factor, a local light's ray data and integral (numerical rule), its
                   # scattering, the point-light table
                   directional_factor.frag local_factor.frag local_scattering.frag point_table.comp
                   # the low-resolution pipeline (src/pipeline/)
                   scene_distance_copy.frag distance_downsample.frag temporal_filter.frag)
set(shader_headers)
foreach(source ${shader_sources})
  string(REPLACE "." "_" name ${source}) # fullscreen.vert -> fullscreen_vert
  tyndall_add_shader(shader_headers SOURCE ${shader_dir}/${source} NAME ${name}
                     OUTPUT_DIR ${shader_gen} INCLUDE_DIRS ${shader_include_dir}
                     DEPENDS ${shader_includes} COMMENT "Compiling shader ${source}")
endforeach()
# Variants compiled with defines, "source|name|define...": the light volume's shaders for a
# 2D-array shadow map (CascadedArray, Cube), the classification's refine and gate passes (every layout:
# it reads only the tile buffer), and the local lights' (src/lights/local.h), where the
# point-table solver reads the table, the Fixed falloff's also its moment tables (and their own
# compute pass fills them), and the numerical one reads neither, each a module of its own.
foreach(variant "shadow_volume_mesh.vert|shadow_volume_mesh_array_vert|-DTYNDALL_SHADOW_ARRAY=1"
                "light_volume_classify.comp|light_volume_classify_array_comp|-DTYNDALL_SHADOW_ARRAY=1"
                "light_volume_classify.comp|light_volume_refine_comp|-DTYNDALL_REFINE_PASS=1"
                "light_volume_classify.comp|light_volume_gate_comp|-DTYNDALL_GATE_PASS=1"
                "scattering_to_scene_depth.frag|scattering_negate_frag|-DTYNDALL_NEGATE=1"
                "scattering_to_scene_depth.frag|scattering_fallback_frag|-DTYNDALL_FILL_FALLBACK=1"
                "shadow_volume_mesh.frag|shadow_volume_mesh_table_frag|-DTYNDALL_LOCAL_LIGHT=1|-DTYNDALL_POINT_TABLE=1"
                "shadow_volume_mesh.frag|shadow_volume_mesh_numerical_frag|-DTYNDALL_LOCAL_LIGHT=1"
                "shadow_volume_mesh.frag|shadow_volume_mesh_falloff_frag|-DTYNDALL_LOCAL_LIGHT=1|-DTYNDALL_POINT_TABLE=1|-DTYNDALL_FALLOFF_TABLE=1"
                "local_factor.frag|local_factor_table_frag|-DTYNDALL_POINT_TABLE=1"
                "local_factor.frag|local_factor_falloff_frag|-DTYNDALL_POINT_TABLE=1|-DTYNDALL_FALLOFF_TABLE=1"
                "point_table.comp|falloff_table_comp|-DTYNDALL_FALLOFF_MOMENTS=1")
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 source)
  list(GET parts 1 name)
  list(SUBLIST parts 2 -1 defines)
  tyndall_add_shader(shader_headers SOURCE ${shader_dir}/${source} NAME ${name}
                     OUTPUT_DIR ${shader_gen} DEFINES ${defines}
                     INCLUDE_DIRS ${shader_include_dir} DEPENDS ${shader_includes}
                     COMMENT "Compiling shader ${source} (${name})")
endforeach()

add_library(tyndall_vulkan STATIC
  src/backend_vulkan.cpp
  src/debug_labels.cpp
  src/functions.cpp
  src/passes.cpp
  src/resources.cpp
  src/timings.cpp
  src/volume/light_volume.cpp
  src/lights/directional.cpp
  src/lights/local.cpp
  src/lights/point_table.cpp
  src/pipeline/targets.cpp
  src/pipeline/depth_copy.cpp
  src/pipeline/resolve.cpp
  src/pipeline/temporal.cpp
  src/pipeline/composite.cpp
  ${shader_headers}
)
# tyndall::vulkan in this tree; Tyndall::vulkan, the installed package's name, works here too.
add_library(tyndall::vulkan ALIAS tyndall_vulkan)
add_library(Tyndall::vulkan ALIAS tyndall_vulkan)
set_target_properties(tyndall_vulkan PROPERTIES EXPORT_NAME vulkan)
target_include_directories(tyndall_vulkan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src ${shader_gen})
target_link_libraries(tyndall_vulkan PUBLIC Vulkan::Vulkan tyndall_core)
tyndall_warnings(tyndall_vulkan)
# Vulkan structs are written `VkFoo foo{VK_STRUCTURE_TYPE_FOO}` (the rest zero-initialized), the
# idiom of the API's own samples; -Wextra would flag every one.
function(tyndall_vulkan_idioms target)
  target_compile_options(${target} PRIVATE -Wno-missing-field-initializers)
endfunction()
tyndall_vulkan_idioms(tyndall_vulkan)

# The SPIR-V is embedded in the library: nothing but it and the public header is installed.
install(TARGETS tyndall_vulkan EXPORT TyndallVulkanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tyndall/vulkan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tyndall
        FILES_MATCHING PATTERN "*.h")

# Not installed: a test and tool helper, not part of the package.
add_library(tyndall_vulkan_headless STATIC headless/src/headless.cpp headless/src/frame_renderer.cpp)
add_library(tyndall::vulkan_headless ALIAS tyndall_vulkan_headless)
target_include_directories(tyndall_vulkan_headless PUBLIC headless/include)
target_link_libraries(tyndall_vulkan_headless PUBLIC tyndall_vulkan tyndall_image)
tyndall_warnings(tyndall_vulkan_headless)
tyndall_vulkan_idioms(tyndall_vulkan_headless)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
