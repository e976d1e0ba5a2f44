# libFuzzer targets (README.md): built with clang when TYNDALL_FUZZ is ON (the `fuzz` preset, whose
# flags instrument every library with -fsanitize=fuzzer-no-link,address,undefined); each links
# libFuzzer's main with -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TYNDALL_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
endif()

set(TYNDALL_FUZZ_TARGETS)
function(tyndall_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  tyndall_warnings(${name})
  set(TYNDALL_FUZZ_TARGETS ${TYNDALL_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

tyndall_fuzzer(tyndall-fuzz-scene scene_parse_fuzzer.cpp)
target_link_libraries(tyndall-fuzz-scene PRIVATE tyndall_scene)
tyndall_fuzzer(tyndall-fuzz-manifest manifest_parse_fuzzer.cpp)
target_link_libraries(tyndall-fuzz-manifest PRIVATE tyndall_suite)
tyndall_fuzzer(tyndall-fuzz-exr exr_read_fuzzer.cpp allocation_limit.cpp)
target_link_libraries(tyndall-fuzz-exr PRIVATE tyndall_image)
tyndall_fuzzer(tyndall-fuzz-descriptors descriptor_fuzzer.cpp)
target_link_libraries(tyndall-fuzz-descriptors PRIVATE tyndall_core tyndall_scene)

add_custom_target(tyndall-fuzzers DEPENDS ${TYNDALL_FUZZ_TARGETS})

# The short deterministic runs of `tools/tyndall.sh test`: each target from its seed corpus (a
# fresh copy, so every run starts alike), a fixed seed and a fixed number of inputs. run.sh holds
# the seed globs and the per-target limits shared with the long runs.
set(short_runs_scene 20000)
set(short_runs_manifest 20000)
set(short_runs_exr 5000)
set(short_runs_descriptors 20000)
foreach(target scene manifest exr descriptors)
  add_test(NAME "fuzz: ${target}, ${short_runs_${target}} inputs from the seed corpus, seed 1"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --fresh ${target} $<TARGET_FILE:tyndall-fuzz-${target}>
            ${CMAKE_CURRENT_BINARY_DIR}/short/${target} -seed=1 -runs=${short_runs_${target}})
endforeach()
