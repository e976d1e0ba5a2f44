# The sanitizer build's own checks (the `debug` preset: ASan + UBSan): that LeakSanitizer, with
# lsan.supp's suppressions of the Vulkan driver and loader, still fails a process that leaks.
add_executable(tyndall-leak-check leak_check.cpp)
target_link_libraries(tyndall-leak-check PRIVATE tyndall_vulkan_headless)
tyndall_warnings(tyndall-leak-check)
if(TYNDALL_BUILD_TESTS)
  add_test(NAME "sanitizers: a leak of our own fails despite the driver's suppressions"
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:tyndall-leak-check>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/leak_check.cmake)
endif()
