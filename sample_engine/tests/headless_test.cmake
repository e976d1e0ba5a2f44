# Runs the sample engine headless and checks what it wrote: one PNG and one EXR per frame. The
# engine itself fails on any validation message and on a frame darker than --min-mean.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(
  COMMAND ${ENGINE} --headless --frames ${FRAMES} --size 320x180 --time 8 --validation
          --out ${OUT} --min-mean 0.1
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
