# tyndall-bench's sweep smoke test: usage errors, then every sweep at two tiny points with one
# frame each. Checks the exit code, each sweep's table, an exponent row per method and the JSON's
# sweeps; never a time or an exponent's value (they mean nothing on a shared CI machine).
# Run with -DTOOL=<the executable> -DCASES=<the cases folder> -DWORK=<a scratch folder>.
include(${CMAKE_CURRENT_LIST_DIR}/smoke_common.cmake)

run_tool(--sweep size)
expect_exit(2 "--sweep size")
expect_text("unknown sweep 'size'")
run_tool(--sweep lights --sweep-lights 0,2)
expect_exit(2 "--sweep-lights 0,2")
expect_text("--sweep-lights takes")
run_tool(--sweep shadow --stored-size)
expect_exit(2 "--sweep --stored-size")
expect_text("--sweep and --stored-size exclude each other")
run_tool(--froxel-grids 12x64t1)
expect_exit(2 "--froxel-grids 12x64t1")
expect_text("--froxel-grids: '12x64t1'")

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run_tool(--cases-dir ${CASES} --sweep resolution,shadow,lights --sweep-sizes 96x54,160x90
         --sweep-shadows 256,512 --sweep-lights 1,2 --size 160x90 --repeat 1 --warmup 0
         --json ${WORK}/sweep.json)
expect_exit(0 "sweep run")
expect_text("Sweep resolution: sunset_town")
expect_text("Sweep shadow: sunset_town")
expect_text("Sweep lights: sunset_town")
foreach(axis resolution shadow lights)
  foreach(method "Tyndall High" "march 64" "froxel 12px x64" "froxel 12px x64 t16")
    string(REGEX MATCH "exponent ${axis} ${method}: -?[0-9]+\\.[0-9]+ \\(r2 [0-9]\\.[0-9]+\\)"
           row "${out}")
    if(NOT row)
      message(FATAL_ERROR "no exponent row for ${axis} ${method}:\n${out}")
    endif()
  endforeach()
endforeach()
file(READ ${WORK}/sweep.json json)
foreach(key "\"sweeps\"" "\"exponent\"" "\"r2\"" "\"axis\": \"lights\"")
  string(FIND "${json}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "sweep.json lacks ${key}:\n${json}")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
