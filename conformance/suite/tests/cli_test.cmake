# tyndall-conformance's command line: list, --help, usage errors and a broken manifest's message.
# Run with -DTOOL=<the executable> -DCASES=<the cases folder>.
function(expect_run expected_code expected_text)
  execute_process(COMMAND ${TOOL} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "${ARGN}: exit ${code}, expected ${expected_code}\n${out}${err}")
  endif()
  string(FIND "${out}${err}" "${expected_text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${ARGN}: output lacks '${expected_text}':\n${out}${err}")
  endif()
endfunction()

expect_run(0 "usage: tyndall-conformance" --help)
expect_run(0 "sunset_town" list --cases ${CASES})
expect_run(2 "unknown command 'frobnicate'" frobnicate)
expect_run(2 "unknown option '--bogus'" run --bogus)
expect_run(2 "unknown preset 'extreme'" run --preset extreme)
expect_run(2 "unknown backend 'metal'" run --backend metal)

# A copy of one case with a broken manifest: the error names the file, the line and the field.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/cli_test_cases)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/broken)
file(COPY ${CASES}/zero_density/scene.scene DESTINATION ${dir}/broken)
file(WRITE ${dir}/broken/case.manifest "note broken\ntolerance ultra smape lots\n")
expect_run(2 "broken/case.manifest:2: tolerance: field 'smape' needs a finite number"
           run --cases ${dir} --no-validation --out ${dir}/out)
# A case with no blessed inputs says how to make them.
file(WRITE ${dir}/broken/case.manifest "note unblessed\n")
expect_run(2 "no 'provenance': the references were never blessed"
           run --cases ${dir} --no-validation --out ${dir}/out)
# A lamp on the centre pixel's ray (5 x 3 pixels: that ray is the camera's axis) has no finite
# reference: bless refuses it naming the pixel, and a lamp 1 mm beside the ray, whose in-scatter
# there overflows half, naming the stored file and the pixel.
file(REMOVE_RECURSE ${dir}/broken)
file(MAKE_DIRECTORY ${dir}/lamp)
set(lamp_scene "camera eye 0 1 -4 target 0 1 0 size 5 3 far 20\nphase isotropic density 0.1 0.1 0.1\n")
file(WRITE ${dir}/lamp/scene.scene
     "${lamp_scene}light omni position 0 1 0 intensity 1e4 1e4 1e4 far 10\nshadow enabled false\n")
expect_run(2 "pixel (2, 1)'s view ray passes through lights[0]" bless --cases ${dir})
file(WRITE ${dir}/lamp/scene.scene
     "${lamp_scene}light omni position 0.001 1 0 intensity 1e4 1e4 1e4 far 10\nshadow enabled false\n")
file(REMOVE ${dir}/lamp/case.manifest)
expect_run(2 "inscatter.exr: pixel (2, 1) is not finite as stored" bless --cases ${dir})
file(REMOVE_RECURSE ${dir})
