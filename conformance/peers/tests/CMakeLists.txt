# The peer methods on the stored cases, through the headless device under the validation layer
# (lavapipe on CI). Frames of 320 x 180, the stored size; a few seconds.
add_executable(tyndall_peers_tests peer_tests.cpp)
target_link_libraries(tyndall_peers_tests PRIVATE tyndall_peers tyndall_suite Catch2::Catch2WithMain)
target_compile_definitions(tyndall_peers_tests PRIVATE
  TYNDALL_CASES_DIR="${PROJECT_SOURCE_DIR}/conformance/cases")
tyndall_warnings(tyndall_peers_tests)
catch_discover_tests(tyndall_peers_tests TEST_PREFIX "peers: " PROPERTIES TIMEOUT 300)
# The method axis through the CLI: each peer at its default setting on a directional case and on
# a dual-paraboloid lamp, measured (not judged) under the validation layer; the run passes.
add_test(NAME "conformance: peer methods beside the presets"
  COMMAND tyndall-conformance run --case unshadowed_sun --case lamp_fence_paraboloid
          --methods tyndall,march,froxel --temporal-frames 0
          --cases ${PROJECT_SOURCE_DIR}/conformance/cases
          --out ${CMAKE_BINARY_DIR}/conformance-peers)
set_tests_properties("conformance: peer methods beside the presets" PROPERTIES
  PASS_REGULAR_EXPRESSION "lamp_fence_paraboloid froxel 12px x64: ok .*measured, not judged"
  FAIL_REGULAR_EXPRESSION "FAIL")
