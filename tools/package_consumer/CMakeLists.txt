# An engine's build outside the tree: uses Tyndall only through its installed CMake package.
# tools/tyndall.sh test installs the release and core-only builds and builds this against each:
#
#     cmake -S tools/package_consumer -B <dir> -DCMAKE_PREFIX_PATH=<install prefix>
#           [-DTYNDALL_CONSUMER_VULKAN=OFF]   # a core-only installation
cmake_minimum_required(VERSION 3.22)
project(TyndallPackageConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(TYNDALL_CONSUMER_VULKAN "Use the Vulkan backend too (Tyndall::vulkan)" ON)

if(TYNDALL_CONSUMER_VULKAN)
  find_package(Tyndall 0.1 CONFIG REQUIRED) # every installed component, each required
  if(NOT Tyndall_vulkan_FOUND)
    message(FATAL_ERROR "the Tyndall installation in ${Tyndall_DIR} has no vulkan component")
  endif()
else()
  find_package(Tyndall 0.1 CONFIG REQUIRED COMPONENTS core)
endif()
message(STATUS "Tyndall ${Tyndall_VERSION} from ${Tyndall_DIR}")

add_executable(tyndall_package_consumer main.cpp)
# The public headers must compile cleanly with an engine's strict warnings.
target_compile_options(tyndall_package_consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                                        -Wconversion -Werror)
if(TYNDALL_CONSUMER_VULKAN)
  target_link_libraries(tyndall_package_consumer PRIVATE Tyndall::vulkan) # brings Tyndall::core
  target_compile_definitions(tyndall_package_consumer PRIVATE TYNDALL_CONSUMER_VULKAN=1)
else()
  target_link_libraries(tyndall_package_consumer PRIVATE Tyndall::core)
endif()
