# An installed lesson runs from any directory: the shaders are built in and the font is a
# system one. Run by CTest with BUILD (the build tree), PREFIX (an install folder of its
# own), GOLDEN (tests/golden), LESSONS (the list, comma-separated) and PRESETS
# (CMakePresets.json).

# The Quick start's build (setup.sh: the render build preset) builds `programs`, every
# program installed below (homogen_install), so that a checkout built that way installs
# (README, "Install"); the render targets alone leave homogen-compare unbuilt.
file(READ ${PRESETS} presets)
string(JSON count LENGTH "${presets}" buildPresets)
math(EXPR last "${count} - 1")
set(render_targets "")
foreach(i RANGE ${last})
  string(
    JSON
    name
    GET
    "${presets}"
    buildPresets
    ${i}
    name)
  if(name STREQUAL "render")
    string(
      JSON
      targets
      GET
      "${presets}"
      buildPresets
      ${i}
      targets)
    string(JSON n LENGTH "${targets}")
    math(EXPR n_last "${n} - 1")
    foreach(j RANGE ${n_last})
      string(JSON target GET "${targets}" ${j})
      list(APPEND render_targets ${target})
    endforeach()
  endif()
endforeach()
list(FIND render_targets programs at)
if(at EQUAL -1)
  message(FATAL_ERROR "the render build preset (setup.sh's build) should build `programs`, "
                      "everything cmake --install installs; it builds: ${render_targets}")
endif()

file(REMOVE_RECURSE ${PREFIX})
execute_process(
  COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
  RESULT_VARIABLE code
  OUTPUT_QUIET
  ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${code}): ${err}")
endif()
string(REPLACE "," ";" LESSONS "${LESSONS}")
foreach(
  program IN
  LISTS LESSONS
  ITEMS homogen-compare)
  if(NOT EXISTS ${PREFIX}/bin/${program})
    message(FATAL_ERROR "cmake --install put no ${program} into ${PREFIX}/bin")
  endif()
endforeach()
set(bin ${PREFIX}/bin)

# run(DIR ARGS...): runs an installed program with DIR as the current directory.
function(run dir)
  execute_process(
    COMMAND ${ARGN}
    WORKING_DIRECTORY ${dir}
    RESULT_VARIABLE code
    OUTPUT_QUIET
    ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${command} in ${dir}: exit ${code}: ${err}")
  endif()
endfunction()

# From /, with captions (the font) and --out elsewhere: a whole PNG where --out says; and
# --plain, the golden's picture.
file(MAKE_DIRECTORY ${PREFIX}/work)
run(/ ${bin}/01_translation --size 640x360 --out ${PREFIX}/work/captioned.png)
run(/ ${bin}/homogen-compare ${PREFIX}/work/captioned.png ${PREFIX}/work/captioned.png)
run(/
    ${bin}/01_translation
    --plain
    --size
    320x180
    --out
    ${PREFIX}/work/plain.png)
run(/ ${bin}/homogen-compare ${PREFIX}/work/plain.png ${GOLDEN}/01_translation.png)

# Without --out, from a fresh folder (where no relative path of the sources resolves):
# out/NN_name.png under the current directory, captions and all.
file(MAKE_DIRECTORY ${PREFIX}/cwd)
run(${PREFIX}/cwd ${bin}/02_rotation --size 640x360)
if(NOT EXISTS ${PREFIX}/cwd/out/02_rotation.png)
  message(FATAL_ERROR "02_rotation without --out should write out/02_rotation.png under "
                      "the current directory (${PREFIX}/cwd)")
endif()
run(/ ${bin}/homogen-compare ${PREFIX}/cwd/out/02_rotation.png
    ${PREFIX}/cwd/out/02_rotation.png)

# The encoders are a module and a still's PNG encoder at ../lib/homogen/ from bin/
# (common/io/encoders.hpp, png_process.hpp): the prefix moves as a whole, and an animation
# (GIF and MP4) and a still render from the moved one.
foreach(part homogen-encoders.so homogen-png)
  if(NOT EXISTS ${PREFIX}/lib/homogen/${part})
    message(FATAL_ERROR "cmake --install put no ${part} into ${PREFIX}/lib/homogen")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX}.moved)
file(RENAME ${PREFIX} ${PREFIX}.moved)
file(MAKE_DIRECTORY ${PREFIX}.moved/anim)
run(/
    ${PREFIX}.moved/bin/03_scaling
    --size
    640x360
    --frames
    2
    --anim
    gif,mp4
    --out
    ${PREFIX}.moved/anim/s.png)
foreach(file s.gif s.mp4 s/frame_0001.png)
  if(NOT EXISTS ${PREFIX}.moved/anim/${file})
    message(FATAL_ERROR "03_scaling from the moved prefix wrote no ${file}")
  endif()
endforeach()
run(/ ${PREFIX}.moved/bin/03_scaling --size 640x360 --out ${PREFIX}.moved/anim/still.png)
if(NOT EXISTS ${PREFIX}.moved/anim/still.png)
  message(FATAL_ERROR "03_scaling from the moved prefix wrote no still")
endif()
file(REMOVE_RECURSE ${PREFIX}.moved)
