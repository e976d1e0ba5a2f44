cmake_minimum_required(VERSION 3.22)
project(Tyndall VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(TYNDALL_WERROR "Treat warnings as errors" OFF)
option(TYNDALL_BUILD_TESTS "Build the tests" ON)
# The core (sdk/) needs no graphics API. Everything else here is optional so the core can be built
# and tested alone on a machine with no Vulkan SDK.
option(TYNDALL_CORE_ONLY "Build only the API-agnostic core and its tests" OFF)
# libFuzzer targets (tools/fuzz/README.md); needs clang, see the `fuzz` preset.
option(TYNDALL_FUZZ "Build the fuzz targets and their short runs as tests" OFF)

function(tyndall_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(TYNDALL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(Threads REQUIRED)
if(TYNDALL_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
if(TYNDALL_FUZZ)
  enable_testing()
endif()

add_subdirectory(sdk)

if(NOT TYNDALL_CORE_ONLY)
  find_package(OpenEXR REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(Vulkan REQUIRED)
  include(cmake/TyndallShaders.cmake)
  add_subdirectory(conformance)
  add_subdirectory(backends)
  add_subdirectory(tools)
  add_subdirectory(sample_engine)
endif()

# `cmake --install` installs the libraries, their headers and the CMake package
# (find_package(Tyndall)); see cmake/TyndallPackage.cmake.
include(cmake/TyndallPackage.cmake)
