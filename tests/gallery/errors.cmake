# homogen_gallery's failures: each is one line on stderr that starts with the program's
# name, its exit code, and no page written or changed.
#   cmake -DGALLERY=... -DLESSON=<a lesson executable> -DPICTURE=<a PNG> -DWORK=<a folder>
#         -P errors.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/pages)
file(COPY_FILE ${PICTURE} ${WORK}/pages/still.png)

# An animation of LESSON in WORK/pages: anim.mp4, anim.gif and its frames in anim/.
function(animate frames anim)
  execute_process(
    COMMAND ${LESSON} --plain --size 160x90 --frames ${frames} --anim ${anim} --out
            ${WORK}/pages/anim.png
    RESULT_VARIABLE rc
    ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${LESSON} --frames ${frames} --anim ${anim}: exit ${rc}: ${err}")
  endif()
endfunction()
animate(2 mp4,gif)

# A manifest of one lesson whose every still is FILE and whose animation is ANIMATION,
# for pages in WORK/pages.
function(manifest path file animation)
  set(render "{\"file\": \"${file}\", \"command\": [\"${LESSON}\"]}")
  set(video "{\"file\": \"${animation}\", \"command\": [\"${LESSON}\"]}")
  file(
    WRITE ${path}
    "{\"root\": \"/\", \"dir\": \"${WORK}/pages\", \"lessons\": [{\"id\": "
    "\"01_translation\", \"still\": ${render}, \"still_hu\": ${render}, "
    "\"animation\": ${video}, \"animation_hu\": ${video}, \"variants\": []}]}")
endfunction()

# Runs the gallery with ARGN (the manifest) and checks the exit code and the one line.
function(expect code)
  execute_process(
    COMMAND ${GALLERY} ${ARGN}
    RESULT_VARIABLE rc
    ERROR_VARIABLE err
    OUTPUT_QUIET)
  string(REGEX MATCHALL "\n" lines "${err}")
  list(LENGTH lines count)
  if(NOT rc EQUAL code
     OR NOT count EQUAL 1
     OR NOT err MATCHES "^homogen_gallery: ")
    message(FATAL_ERROR "homogen_gallery ${ARGN}: expected exit ${code} and one line, "
                        "got ${rc}: ${err}")
  endif()
  message(STATUS "exit ${rc}: ${err}")
endfunction()

# The pages' folder holds exactly FILES, and index.html still says OLD where given.
function(expect_pages old)
  file(
    GLOB files
    RELATIVE ${WORK}/pages
    ${WORK}/pages/* ${WORK}/pages/.*)
  list(SORT files)
  if(NOT files STREQUAL "${ARGN}")
    message(FATAL_ERROR "the pages' folder holds ${files}, not ${ARGN}")
  endif()
  if(old)
    file(READ ${WORK}/pages/index.html text)
    if(NOT text STREQUAL old)
      message(FATAL_ERROR "index.html was changed: ${text}")
    endif()
  endif()
endfunction()

file(WRITE ${WORK}/pages/index.html "an older gallery")
file(WRITE ${WORK}/not_json.json "{\"root\": ")
manifest(${WORK}/missing_picture.json missing.png anim.mp4)
manifest(${WORK}/good.json still.png anim.mp4)
set(renders anim anim.gif anim.mp4)

expect(2) # no manifest given
expect(2 ${WORK}/no_such_manifest.json)
expect(2 ${WORK}/not_json.json)
expect(4 ${WORK}/missing_picture.json) # a picture the page would show is not there
expect_pages("an older gallery" ${renders} index.html still.png)

# The GIF the page links beside the MP4 is missing, then from another run: the MP4 of a
# later run with --anim mp4 has another length than the GIF of the run before.
file(RENAME ${WORK}/pages/anim.gif ${WORK}/anim.gif)
expect(4 ${WORK}/good.json)
animate(3 mp4)
file(RENAME ${WORK}/anim.gif ${WORK}/pages/anim.gif)
expect(4 ${WORK}/good.json)
expect_pages("an older gallery" ${renders} index.html still.png)
animate(2 mp4,gif)

# gallery.css cannot be written (a folder has its name): neither page is written either.
file(MAKE_DIRECTORY ${WORK}/pages/gallery.css)
expect(3 ${WORK}/good.json)
expect_pages("an older gallery" ${renders} gallery.css index.html still.png)

# The same manifest, once the way is clear, writes all three.
file(REMOVE_RECURSE ${WORK}/pages/gallery.css)
execute_process(
  COMMAND ${GALLERY} ${WORK}/good.json
  RESULT_VARIABLE rc
  ERROR_VARIABLE err
  OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "homogen_gallery ${WORK}/good.json: exit ${rc}: ${err}")
endif()
expect_pages("" ${renders} gallery.css index.html index.hu.html still.png)
