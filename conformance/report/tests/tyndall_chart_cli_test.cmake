# tyndall-chart end to end. Run as: cmake -DTOOL=<tyndall-chart> -DWORK=<scratch folder> -P this.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/out")
set(case_json [=[
    {
      "caseName": "sun <shafts>", "note": "", "preset": "high", "backend": "vulkan",
      "smape": 0.004, "relMse": 0.001, "p99RelativeError": 0.02, "p50RelativeError": 0.0001,
      "fractionOff": 0.001, "maxAbsoluteError": 0.1,
      "nanInfCount": 0, "hasFlip": false, "flipMean": null,
      "gpu": {"beginMs": 0.1, "renderVolumeMs": 1.2, "filterCompositeMs": 0.3,
              "totalMs": 1.7, "valid": true},
      "cpuMs": 0.2,
      "temporal": {"measured": false, "frames": 0, "filtered": false, "meanChange": 0,
                   "p99Change": 0, "truthMeanChange": 0, "truthP99Change": 0},
      "tolerances": {"smape": 0.01, "relMse": -1, "p99RelativeError": -1, "p50RelativeError": -1,
                     "maxAbsoluteError": -1, "maxNanInf": 0, "temporalMeanChange": -1,
                     "temporalP99Change": -1},
      "passed": true, "failures": [],
      "referenceImage": "missing-reference.png", "resultImage": "", "differenceImage": ""
    }]=])
file(WRITE "${WORK}/results.json" "{
  \"format\": \"tyndall-conformance-results\", \"formatVersion\": 2,
  \"tyndallVersion\": \"0.1.0\", \"backend\": \"vulkan\", \"device\": \"test\",
  \"startedAt\": \"2016-03-16T14:05:00Z\",
  \"cases\": [${case_json}]
}
")

function(expect_success)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected success, got ${rc}: ${err}")
  endif()
endfunction()

# Fails with `code` and an error that contains `text`.
function(expect_failure code text)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL ${code})
    message(FATAL_ERROR "expected exit status ${code}, got ${rc}: ${err}")
  endif()
  string(FIND "${err}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected the error to contain '${text}', got: ${err}")
  endif()
endfunction()

expect_success("${TOOL}" "${WORK}/results.json" -o "${WORK}/chart.svg"
               --html "${WORK}/out/report.html")
file(READ "${WORK}/chart.svg" svg)
string(FIND "${svg}" "data-case=\"sun &lt;shafts&gt;\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the chart has no point for the case")
endif()
file(READ "${WORK}/out/report.html" html)
# The image path was relative to the JSON file; the report in out/ names it from there.
string(FIND "${html}" "../missing-reference.png" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the report does not name the rebased image path")
endif()

file(WRITE "${WORK}/bad.json" "{\n  \"format\": \"tyndall-conformance-results\",,\n}\n")
expect_failure(1 "${WORK}/bad.json: line 2, column 43:" "${TOOL}" "${WORK}/bad.json" -o
               "${WORK}/bad.svg")
expect_failure(1 "${WORK}/none.json: cannot open" "${TOOL}" "${WORK}/none.json" -o
               "${WORK}/none.svg")
expect_failure(1 "${WORK}/no-dir/c.svg: cannot create" "${TOOL}" "${WORK}/results.json" -o
               "${WORK}/no-dir/c.svg")
expect_failure(2 "nothing to write" "${TOOL}" "${WORK}/results.json")
expect_failure(2 "unknown option --svg" "${TOOL}" "${WORK}/results.json" --svg x)
