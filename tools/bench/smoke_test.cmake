# tyndall-bench's smoke test: usage errors, then one case at 64x36 with one frame. Checks the exit
# code, the table header, the ratio column, a row per preset and the JSON file; never a time.
# Run with -DTOOL=<the executable> -DCASES=<the cases folder> -DWORK=<a scratch folder>.
include(${CMAKE_CURRENT_LIST_DIR}/smoke_common.cmake)

run_tool(--size 0x36)
expect_exit(2 "--size 0x36")
expect_text("--size takes WxH")
run_tool(--cases no_such_case --cases-dir ${CASES})
expect_exit(2 "--cases no_such_case")
expect_text("no case 'no_such_case'")

file(REMOVE_RECURSE ${WORK})
run_tool(--cases-dir ${CASES} --cases sunset_town --size 64x36 --repeat 1 --cache ${WORK}/cache
         --json ${WORK}/bench.json)
expect_exit(0 "smoke run")
expect_text("device: ")
expect_text("case")
expect_text("total ms")
expect_text(" ratio ")
expect_text("sunset_town 64x36")
foreach(preset Low Medium High Ultra)
  string(REGEX MATCH "\n +${preset} +[0-9n]" row "${out}")
  if(NOT row)
    message(FATAL_ERROR "no row for ${preset}:\n${out}")
  endif()
endforeach()
expect_text("median ratio")
if(NOT EXISTS ${WORK}/bench.json)
  message(FATAL_ERROR "--json wrote no file")
endif()
file(READ ${WORK}/bench.json json)
string(FIND "${json}" "\"format\": \"tyndall-bench\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "bench.json lacks its format line:\n${json}")
endif()
# A second run reads the truth from the cache.
run_tool(--cases-dir ${CASES} --cases sunset_town --size 64x36 --repeat 1 --cache ${WORK}/cache
         --quality ultra)
expect_exit(0 "cached run")
expect_text("truth from cache")
# The peer methods: a usage error, then one setting of each beside one preset, the comparison and
# the goals printed (their figures are not checked: a smoke run).
run_tool(--peers tyndall)
expect_exit(2 "--peers tyndall")
expect_text("unknown method 'tyndall'")
run_tool(--cases-dir ${CASES} --cases sunset_town --size 64x36 --repeat 1 --cache ${WORK}/cache
         --quality high --peers march,froxel --march-steps 8 --froxel-grids 12x8,12x8t4
         --json ${WORK}/peers.json)
expect_exit(0 "peer run")
expect_text("Peer methods")
expect_text("march 8")
expect_text("froxel 12px x8")
expect_text("froxel 12px x8 t4")
expect_text("at equal or lower error")
expect_text("High >= 30x faster than the ray march")
file(READ ${WORK}/peers.json json)
string(FIND "${json}" "\"atEqualOrLowerError\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "peers.json lacks the comparison:\n${json}")
endif()
file(REMOVE_RECURSE ${WORK})
