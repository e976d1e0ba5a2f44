# Runs the sample engine headless and checks what it wrote: one PNG and one EXR per frame. The
# engine itself fails on any validation message and on a last frame darker than the bounds: its
# average HDR luminance below what the ambient light alone gives the street (the scene's ambient
# 0.1 times its albedo 0.45), or its mean displayed value below 0.1 (black is 0; the sunset
# frame measures about 0.5).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(
  COMMAND ${ENGINE} --headless --frames ${FRAMES} --size 320x180 --time 8 --validation
          --out ${OUT} --min-mean 0.1 --min-luminance 0.045
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the sample engine failed (exit status ${result})")
endif()
math(EXPR last "${FRAMES} - 1")
foreach(i RANGE ${last})
  string(LENGTH "${i}" n)
  set(name "${i}")
  while(n LESS 4)
    set(name "0${name}")
    math(EXPR n "${n} + 1")
  endwhile()
  foreach(ext png exr)
    if(NOT EXISTS ${OUT}/frame_${name}.${ext})
      message(FATAL_ERROR "missing ${OUT}/frame_${name}.${ext}")
    endif()
  endforeach()
endforeach()
message(STATUS "${FRAMES} frames written to ${OUT}")
