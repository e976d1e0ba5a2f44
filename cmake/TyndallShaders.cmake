# GLSL compute and graphics shaders compiled to SPIR-V at build time, each into a C header with
# the code as a uint32_t array (glslangValidator --vn), for the Vulkan backend, its tests and the
# peer methods. Included once, after find_package(Vulkan): TYNDALL_GLSLANG is the compiler,
# FindVulkan's glslangValidator or else one on the PATH.
if(Vulkan_GLSLANG_VALIDATOR_EXECUTABLE)
  set(TYNDALL_GLSLANG ${Vulkan_GLSLANG_VALIDATOR_EXECUTABLE})
else()
  find_program(TYNDALL_GLSLANG glslangValidator REQUIRED)
endif()

# tyndall_add_shader(<headers_var> SOURCE <file> NAME <array name> OUTPUT_DIR <dir>
#                    [DEFINES -DNAME=value...] [INCLUDE_DIRS <dir>...] [DEPENDS <file>...]
#                    [COMMENT <text>])
# Compiles SOURCE into OUTPUT_DIR/NAME.h holding `NAME`, rebuilt when SOURCE or a DEPENDS file
# (the includes it reads) changes, and appends the header to <headers_var>. Vulkan 1.2 SPIR-V:
# glslang targeting 1.3 declares compute workgroup sizes with LocalSizeId, which needs the
# maintenance4 feature an engine may not enable.
function(tyndall_add_shader headers_var)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SOURCE;NAME;OUTPUT_DIR;COMMENT"
                        "DEFINES;INCLUDE_DIRS;DEPENDS")
  if(NOT arg_SOURCE OR NOT arg_NAME OR NOT arg_OUTPUT_DIR)
    message(FATAL_ERROR "tyndall_add_shader: SOURCE, NAME and OUTPUT_DIR are required")
  endif()
  if(NOT arg_COMMENT)
    set(arg_COMMENT "Compiling shader ${arg_NAME}")
  endif()
  set(header ${arg_OUTPUT_DIR}/${arg_NAME}.h)
  list(TRANSFORM arg_INCLUDE_DIRS PREPEND -I)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${arg_OUTPUT_DIR}
    COMMAND ${TYNDALL_GLSLANG} -V --target-env vulkan1.2 --quiet --vn ${arg_NAME}
            ${arg_DEFINES} ${arg_INCLUDE_DIRS} -o ${header} ${arg_SOURCE}
    DEPENDS ${arg_SOURCE} ${arg_DEPENDS}
    COMMENT "${arg_COMMENT}"
    VERBATIM)
  set(${headers_var} ${${headers_var}} ${header} PARENT_SCOPE)
endfunction()
