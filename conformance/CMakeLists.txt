# Ground truth and conformance: analytic scenes, the baker, the ground-truth integrator, image
# files and metrics, the runner. Depends on the core's public headers and OpenEXR; never on a
# graphics API except through a backend the runner is linked with.
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(truth)
add_subdirectory(report)
add_subdirectory(suite)
# The comparison methods (ray march, froxel grid) the suite and the benchmark measure beside Tyndall.
add_subdirectory(peers)
