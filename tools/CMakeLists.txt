# Command-line programs. Each is a thin main() over the libraries; the work lives in them.
add_executable(tyndall-render render/main.cpp)
target_link_libraries(tyndall-render PRIVATE tyndall_suite tyndall_vulkan_headless tyndall_truth
                                              tyndall_scene tyndall_image)
tyndall_warnings(tyndall-render)
