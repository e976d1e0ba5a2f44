# Command-line programs. Each is a thin main() over the libraries; the work lives in them.
add_executable(tyndall-render render/main.cpp)
target_link_libraries(tyndall-render PRIVATE tyndall_suite tyndall_vulkan_headless tyndall_truth
                                              tyndall_scene tyndall_image)
tyndall_warnings(tyndall-render)

# tyndall-bench: the cost model's benchmark (docs/benchmark.md). Its reference pass has its own
# two shaders, compiled like the backend's and embedded.
if(Vulkan_GLSLANG_VALIDATOR_EXECUTABLE)
  set(TYNDALL_BENCH_GLSLANG ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE})
else()
  find_program(TYNDALL_BENCH_GLSLANG glslangValidator REQUIRED)
endif()
set(bench_shader_gen ${CMAKE_CURRENT_BINARY_DIR}/bench_shaders)
set(bench_shader_headers)
foreach(source reference_pass.vert reference_pass.frag)
  string(REPLACE "." "_" name ${source})
  set(header ${bench_shader_gen}/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${bench_shader_gen}
    COMMAND ${TYNDALL_BENCH_GLSLANG} -V --target-env vulkan1.3 --quiet --vn ${name} -o ${header}
            ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders/${source}
    COMMENT "Compiling shader ${source}"
    VERBATIM)
  list(APPEND bench_shader_headers ${header})
endforeach()
add_executable(tyndall-bench bench/main.cpp bench/preset_frames.cpp bench/reference_pass.cpp
                             bench/bench_results.cpp bench/peer_comparison.cpp
                             bench/scaling_sweep.cpp
                             ${bench_shader_headers})
# json.h is conformance/report's own JSON writer (private to tyndall_report, linked here): the
# benchmark's file reuses it rather than carrying a second writer.
target_include_directories(tyndall-bench PRIVATE ${bench_shader_gen}
                                                 ${PROJECT_SOURCE_DIR}/conformance/report/src)
target_link_libraries(tyndall-bench PRIVATE tyndall_suite tyndall_vulkan_headless tyndall_peers
                                             tyndall_truth
                                             tyndall_scene tyndall_image tyndall_report)
tyndall_warnings(tyndall-bench)
# Vulkan structs written `VkFoo foo{VK_STRUCTURE_TYPE_FOO}`, as in the backend.
target_compile_options(tyndall-bench PRIVATE -Wno-missing-field-initializers)

if(TYNDALL_BUILD_TESTS)
  # A smoke test, not a timed one: one case at a tiny size runs, exits 0 and prints the table
  # with its ratio column. No thresholds on times (they mean nothing on a shared CI machine).
  add_test(NAME "bench: smoke run at 64x36"
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tyndall-bench>
            -DCASES=${PROJECT_SOURCE_DIR}/conformance/cases
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_smoke
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/smoke_test.cmake)
  # The scaling sweeps at two tiny points each: the tables and their exponent rows are printed.
  add_test(NAME "bench: sweep smoke run at 160x90"
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tyndall-bench>
            -DCASES=${PROJECT_SOURCE_DIR}/conformance/cases
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_sweep_smoke
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/sweep_smoke_test.cmake)
endif()

# Sanitizer builds (the `debug` preset) only: the leak check of LeakSanitizer's suppressions.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  add_subdirectory(sanitizers)
endif()

if(TYNDALL_FUZZ)
  add_subdirectory(fuzz)
endif()

# tyndall-soak: many frames with context re-creation and render-size changes, checking memory and
# the backend's Vulkan objects for growth (docs/hardening.md).
add_executable(tyndall-soak soak/main.cpp soak/vulkan_object_counter.cpp soak/resident_memory.cpp)
target_link_libraries(tyndall-soak PRIVATE tyndall_vulkan_headless tyndall_scene)
tyndall_warnings(tyndall-soak)
if(TYNDALL_BUILD_TESTS)
  # The short soak: 240 frames at 64x36, a change every 20: 12 contexts, the warm-up (4), the
  # references (4) and 4 checked against them (docs/hardening.md, "Soak"); with synchronization
  # validation, which is short enough for its own growth (~7 KiB a frame) to stay far inside the
  # memory bound.
  add_test(NAME "soak: 240 frames at 64x36, context and render size changed every 20"
    COMMAND tyndall-soak --scene ${PROJECT_SOURCE_DIR}/conformance/scenes/lamp_fence.scene
            --size 64x36 --frames 240 --interval 20 --sync-validation)
endif()
