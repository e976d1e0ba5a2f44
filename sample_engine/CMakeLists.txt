# The sample engine: an integration of Tyndall as an engine team would write it. It links the
# exported target Tyndall::vulkan and includes only public headers; the conformance libraries
# serve it for loading the analytic scene (tyndall::scene), writing images (tyndall::image) and,
# in src/truth_check.cpp alone, the ground-truth check (tyndall::truth).
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)

set(engine_shader_dir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(engine_shader_headers)
foreach(shader scene.vert paraboloid.vert depth.frag forward.frag sky.vert sky.frag exposure.comp tonemap.frag
               fullscreen.vert taa.frag halo.vert halo.frag)
  string(REPLACE "." "_" name "engine_${shader}")
  tyndall_add_shader(engine_shader_headers
    SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}
    NAME ${name}
    OUTPUT_DIR ${engine_shader_dir}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/common.glsl
    COMMENT "Compiling sample engine shader ${shader}")
endforeach()

add_executable(tyndall-sample-engine
  src/main.cpp src/device.cpp src/swapchain.cpp src/offscreen.cpp src/scene_meshes.cpp
  src/shadows.cpp src/renderer.cpp src/camera_path.cpp src/time_of_day.cpp src/truth_check.cpp
  ${engine_shader_headers})
target_include_directories(tyndall-sample-engine PRIVATE ${engine_shader_dir})
target_link_libraries(tyndall-sample-engine PRIVATE
  Tyndall::vulkan Vulkan::Vulkan glfw glm::glm tyndall::scene tyndall::image tyndall::truth
  Threads::Threads)
target_compile_definitions(tyndall-sample-engine PRIVATE
  TYNDALL_SAMPLE_SCENE="${PROJECT_SOURCE_DIR}/conformance/scenes/default.scene")
tyndall_warnings(tyndall-sample-engine)
# Vulkan structures are initialized as `VkX x{VK_STRUCTURE_TYPE_X}`: the rest zero, on purpose.
target_compile_options(tyndall-sample-engine PRIVATE -Wno-missing-field-initializers)

if(TYNDALL_BUILD_TESTS)
  set(engine_out ${CMAKE_CURRENT_BINARY_DIR}/test_output)
  # (a) Headless: 8 frames at sunset, 320 x 180, EXR and PNG written, under the validation layer
  # with synchronization validation; the script checks the files and the engine the rest.
  add_test(NAME "sample_engine: headless frames"
    COMMAND ${CMAKE_COMMAND} -DENGINE=$<TARGET_FILE:tyndall-sample-engine>
            -DOUT=${engine_out}/headless -DFRAMES=8
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/headless_test.cmake)
  set_tests_properties("sample_engine: headless frames" PROPERTIES TIMEOUT 120)
  # (b) The ground-truth check at Ultra, see tests/README.md for the bound.
  add_test(NAME "sample_engine: ground truth"
    COMMAND tyndall-sample-engine --check-truth 2 --frames 3 --size 160x90 --time 8
            --validation --out ${engine_out}/truth --truth-bound 0.0027 --truth-bound-p99 0.053
            --min-shadowed 0.25)
  set_tests_properties("sample_engine: ground truth" PROPERTIES TIMEOUT 180)
  # (b') The same check, the same bounds, with the other layouts: the sun's cascades in an atlas,
  # both lamps as dual paraboloids (what Tyndall and the truth read is the engine's own map).
  add_test(NAME "sample_engine: ground truth, atlas and paraboloids"
    COMMAND tyndall-sample-engine --check-truth 2 --frames 3 --size 160x90 --time 8
            --validation --out ${engine_out}/truth_layouts --truth-bound 0.0027
            --truth-bound-p99 0.053 --min-shadowed 0.25 --sun-layout atlas
            --lamp-layout paraboloid)
  set_tests_properties("sample_engine: ground truth, atlas and paraboloids" PROPERTIES TIMEOUT 180)
  # (c) The windowed engine under a virtual X server: >= 120 frames along the path, a resize and
  # back, every preset, lamps off and on, every medium, the sun's atlas and back, every lamp
  # layout (one change with the lamps off), zero validation messages, and a last frame
  # that is not black: its average HDR luminance at least what the ambient light alone gives the
  # street (the scene's ambient 0.1 times its albedo 0.45 = 0.045 W m^-2 sr^-1; the sunset frame
  # measures about 0.6).
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME "sample_engine: windowed"
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24"
              $<TARGET_FILE:tyndall-sample-engine> --frames 130 --size 256x144 --time 4
              --quality low --sun-shadow 512 --validation --script resize,presets,layouts
              --min-luminance 0.045)
    set_tests_properties("sample_engine: windowed" PROPERTIES TIMEOUT 180)
  else()
    message(STATUS "xvfb-run not found: the test 'sample_engine: windowed' is skipped")
  endif()
endif()
