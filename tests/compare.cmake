# homogen-compare's verdicts and exit codes. Run by CTest with COMPARE (the tool), CONVERT
# (convert_image, which rewrites an image in another format), SAME and OTHER (goldens of
# two lessons) and WORK (a scratch folder of its own).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# compare(EXPECTED_EXIT ARGS...): runs the tool, fails unless it exits EXPECTED_EXIT.
function(compare expected)
  execute_process(
    COMMAND ${COMPARE} ${ARGN}
    RESULT_VARIABLE code
    OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  if(NOT code STREQUAL expected)
    list(JOIN ARGN " " arguments)
    message(FATAL_ERROR "homogen-compare ${arguments}: exit ${code}, expected ${expected}\n"
                        "stdout: ${out}\nstderr: ${err}")
  endif()
  set(out
      "${out}"
      PARENT_SCOPE)
  set(err
      "${err}"
      PARENT_SCOPE)
endfunction()

# An image against itself: within the limits, and no diff image to write.
compare(0 ${SAME} ${SAME} --diff ${WORK}/same.diff.png)
if(NOT out MATCHES "^max 0 .* 0 pixel\\(s\\) over it, mean 0 ")
  message(FATAL_ERROR "the same image twice should measure 0: ${out}")
endif()
if(EXISTS ${WORK}/same.diff.png)
  message(FATAL_ERROR "images within the limits should leave no diff image")
endif()

# Another lesson's picture: differs, says where and how much, and writes the diff.
compare(1 --diff ${WORK}/other.diff.png ${SAME} ${OTHER})
if(NOT out MATCHES "at pixel \\([0-9]+, [0-9]+\\) channel [0-9], [1-9][0-9]* pixel")
  message(FATAL_ERROR "a difference should name the worst pixel and the count: ${out}")
endif()
compare(0 ${WORK}/other.diff.png ${WORK}/other.diff.png) # a whole, readable image
file(GLOB temporaries ${WORK}/.*)
if(temporaries)
  message(FATAL_ERROR "homogen-compare left temporaries: ${temporaries}")
endif()
# The limits decide: loose enough, the same pair passes.
compare(
  0
  --max
  1
  --mean
  1
  ${SAME}
  ${OTHER})

# A missing image: exit 3, and no diff file.
compare(3 ${SAME} ${WORK}/missing.png --diff ${WORK}/missing.diff.png)
if(EXISTS ${WORK}/missing.diff.png)
  message(FATAL_ERROR "an unreadable input should leave no diff image")
endif()
# A diff into a missing directory: exit 3 before any work.
compare(3 ${SAME} ${OTHER} --diff ${WORK}/no/such/dir.png)

# A truncated PNG: exit 3 and one line, homogen-compare's (libpng says the same on its own
# line first unless it is kept off stderr).
foreach(length 3000 20)
  execute_process(COMMAND head -c ${length} ${SAME} OUTPUT_FILE ${WORK}/truncated.png)
  compare(3 ${SAME} ${WORK}/truncated.png)
  if(NOT err MATCHES "^homogen-compare: cannot read [^\n]*truncated.png: [^\n]+\n$")
    message(FATAL_ERROR "a PNG cut at ${length} bytes should be one line: ${err}")
  endif()
endforeach()

# Another format, though OpenImageIO reads it: exit 3, one line naming the rule.
foreach(format jpg bmp)
  execute_process(COMMAND ${CONVERT} ${SAME} ${WORK}/same.${format} RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "convert_image could not write ${WORK}/same.${format}")
  endif()
  compare(3 ${SAME} ${WORK}/same.${format})
  set(refusal "^homogen-compare: [^\n]*same.${format}: a (JPEG|BMP) file, not a PNG ")
  if(NOT err MATCHES "${refusal}\\(only PNG images are compared\\)\n$")
    message(FATAL_ERROR "a .${format} input should be refused in one line: ${err}")
  endif()
endforeach()
compare(0 --help)
if(NOT out MATCHES "PNG only")
  message(FATAL_ERROR "--help should say that only PNG images are read: ${out}")
endif()

# Bad usage: exit 2, one line naming the fault, nothing written.
compare(2 ${SAME} ${OTHER} --fuzz 3)
if(NOT err MATCHES "^homogen-compare: unknown option --fuzz")
  message(FATAL_ERROR "an unknown option should be named: ${err}")
endif()
compare(2 ${SAME})
compare(2 ${SAME} ${OTHER} --diff ${OTHER}) # would overwrite an input
