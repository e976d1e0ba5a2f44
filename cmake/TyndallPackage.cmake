# The installed CMake package: an engine outside this tree writes
#
#     find_package(Tyndall 0.1 CONFIG REQUIRED)            # every component installed
#     find_package(Tyndall 0.1 CONFIG REQUIRED COMPONENTS core)
#     target_link_libraries(engine PRIVATE Tyndall::vulkan)  # or Tyndall::core alone
#
# Components, one export set each: core (Tyndall::core, the API-agnostic core) and, unless
# TYNDALL_CORE_ONLY, vulkan (Tyndall::vulkan, the Vulkan backend; needs core and Vulkan). Both are
# static libraries. Installed under the prefix: include/tyndall/ (the headers),
# lib/libtyndall_*.a and lib/cmake/Tyndall/ (this package), lib as GNUInstallDirs says.
include(CMakePackageConfigHelpers)

set(TYNDALL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Tyndall)

set(TYNDALL_PACKAGE_COMPONENTS core)
install(EXPORT TyndallCoreTargets NAMESPACE Tyndall:: FILE TyndallCoreTargets.cmake
        DESTINATION ${TYNDALL_INSTALL_CMAKEDIR})
if(TARGET tyndall_vulkan)
  list(APPEND TYNDALL_PACKAGE_COMPONENTS vulkan)
  install(EXPORT TyndallVulkanTargets NAMESPACE Tyndall:: FILE TyndallVulkanTargets.cmake
          DESTINATION ${TYNDALL_INSTALL_CMAKEDIR})
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/TyndallConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/TyndallConfig.cmake
                              INSTALL_DESTINATION ${TYNDALL_INSTALL_CMAKEDIR})
# SameMinorVersion: while the major version is 0 a minor release may change descriptors and the
# backend interface (version.h), so a request for 0.1 accepts 0.1.x only, never 0.2.
# SameMajorVersion would accept 0.2 for 0.1.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/TyndallConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/TyndallConfig.cmake
              ${PROJECT_BINARY_DIR}/TyndallConfigVersion.cmake
        DESTINATION ${TYNDALL_INSTALL_CMAKEDIR})
