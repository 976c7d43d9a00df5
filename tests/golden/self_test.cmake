# The golden check itself: a wrong golden fails and leaves the actual and diff images; a
# missing golden fails. Run by CTest with GOLDEN (the tool), LESSON, WRONG (an image of
# another lesson) and WORK (a scratch folder).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/goldens)

execute_process(
  COMMAND ${GOLDEN} sample ${LESSON} egl-device ${WORK}/goldens ${WORK}
  RESULT_VARIABLE missing
  OUTPUT_QUIET ERROR_QUIET)
if(NOT missing EQUAL 1)
  message(FATAL_ERROR "a missing golden should fail (exit 1), got ${missing}")
endif()

file(COPY_FILE ${WRONG} ${WORK}/goldens/sample.png)
execute_process(
  COMMAND ${GOLDEN} sample ${LESSON} egl-device ${WORK}/goldens ${WORK}
  RESULT_VARIABLE wrong
  OUTPUT_VARIABLE measured
  ERROR_VARIABLE said)
if(NOT wrong EQUAL 1)
  message(FATAL_ERROR "a wrong golden should fail (exit 1), got ${wrong}: ${said}")
endif()
if(NOT measured MATCHES "at pixel \\([0-9]+, [0-9]+\\) channel [0-9], [1-9][0-9]* pixel")
  message(FATAL_ERROR "a failed golden check should name the worst pixel and count the "
                      "pixels over the limit: ${measured}")
endif()
foreach(image sample.egl-device.png sample.egl-device.diff.png)
  if(NOT EXISTS ${WORK}/${image})
    message(FATAL_ERROR "a failed golden check should leave ${image}: ${said}")
  endif()
endforeach()

# A backend that cannot make a context (GALLIUM_DRIVER=bogus) is a skip, 77, outside CI;
# in CI (CI=true) it fails, unless the list of expected skips names it.
file(WRITE ${WORK}/expected_skips.txt "backend-egl-device  expected here\n")
foreach(case "CI=false|none|77" "CI=true|none|1" "CI=true|${WORK}/expected_skips.txt|77")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 ci)
  list(GET case 1 expected)
  list(GET case 2 code)
  execute_process(
    COMMAND
      ${CMAKE_COMMAND} -E env GALLIUM_DRIVER=bogus ${ci} HOMOGEN_EXPECTED_SKIPS=${expected}
      ${GOLDEN} sample ${LESSON} egl-device ${WORK}/goldens ${WORK}
    RESULT_VARIABLE rc
    OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "a missing backend with ${ci}, expected skips '${expected}': exit "
                        "${code} expected, got ${rc}: ${out}${err}")
  endif()
  if(code EQUAL 1 AND NOT err MATCHES "in CI this must run \\(backend-egl-device\\)")
    message(FATAL_ERROR "a refused skip should say why: ${err}")
  endif()
endforeach()

# The tests' limit is identical pixels: one level in 255 on 1% of the golden's pixels fails.
file(COPY_FILE ${RIGHT} ${WORK}/goldens/right.png)
execute_process(
  COMMAND ${GOLDEN} right ${LESSON} egl-device ${WORK}/goldens ${WORK}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the right golden should pass: exit ${rc}: ${out}${err}")
endif()
execute_process(
  COMMAND ${CONVERT} ${RIGHT} ${WORK}/goldens/right.png --nudge 1
  RESULT_VARIABLE rc
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "convert_image --nudge: ${err}")
endif()
execute_process(
  COMMAND ${GOLDEN} right ${LESSON} egl-device ${WORK}/goldens ${WORK}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES " 576 pixel\\(s\\) over it")
  message(FATAL_ERROR "one level on 1% of the pixels should fail, 576 pixels over: exit "
                      "${rc}: ${out}${err}")
endif()
