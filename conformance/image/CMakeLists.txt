# Float images: EXR files (OpenEXR), PNG previews (zlib only) and HDR-safe image metrics.
add_library(tyndall_image STATIC
  src/exr_file.cpp
  src/exr_header.cpp
  src/exr_memory_stream.cpp
  src/png_file.cpp
  src/metrics.cpp
  src/temporal_stability.cpp
  src/magnified_difference.cpp
  src/exposure.cpp
)
add_library(tyndall::image ALIAS tyndall_image)
target_include_directories(tyndall_image PUBLIC include)
target_link_libraries(tyndall_image PRIVATE OpenEXR::OpenEXR ZLIB::ZLIB)
tyndall_warnings(tyndall_image)

if(TYNDALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
