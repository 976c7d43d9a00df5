find_package(doctest REQUIRED)
add_subdirectory(math)

# Helper pieces: parsing, captions, atomic output, JSON, readback orientation (needs GL).
# test_fuzz_findings: one regression case per finding of tests/fuzz.
add_executable(
  unit_tests
  unit/main.cpp
  unit/test_captions.cpp
  unit/test_cli.cpp
  unit/test_json.cpp
  unit/test_meshes.cpp
  unit/test_output.cpp
  unit/test_readback.cpp
  unit/test_soak.cpp
  unit/test_uploads.cpp
  unit/test_views.cpp
  unit/test_fuzz_findings.cpp
  unit/test_gif.cpp
  unit/test_video.cpp)
target_link_libraries(
  unit_tests
  PRIVATE homogen_lesson
          homogen_encoding
          doctest::doctest
          GIF::GIF
          PkgConfig::FFMPEG
          PkgConfig::OIIO
          homogen_warnings)
add_dependencies(unit_tests homogen-encoders)
target_precompile_headers(unit_tests PRIVATE ${HOMOGEN_PRECOMPILED})
add_test(NAME unit COMMAND unit_tests)
set_tests_properties(unit PROPERTIES LABELS "unit;gl")

# The lessons as programs: the contract (options, exit codes, files, JSON) and each
# lesson's own numbers against the slide math.
list(JOIN HOMOGEN_LESSONS "," lesson_names) # a define cannot hold ";"
set(lesson_test_sources
    lessons/main.cpp
    lessons/test_contract.cpp
    lessons/test_diagnose.cpp
    lessons/test_captions.cpp
    lessons/test_drivers.cpp
    lessons/test_hungarian.cpp
    lessons/test_labels.cpp
    lessons/test_panel.cpp
    lessons/test_reliability.cpp)
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  list(APPEND lesson_test_sources lessons/test_${lesson}.cpp)
endforeach()
add_executable(lesson_tests ${lesson_test_sources})
# No OpenImageIO: giflib counts a GIF's frames, libpng reads pixels (support/png.hpp).
find_package(PNG REQUIRED)
target_link_libraries(lesson_tests PRIVATE homogen_lesson doctest::doctest PkgConfig::FFMPEG
                                           GIF::GIF PNG::PNG homogen_warnings)
target_compile_definitions(
  lesson_tests PRIVATE HOMOGEN_LESSON_DIR="${PROJECT_BINARY_DIR}/lessons"
                       HOMOGEN_LESSON_NAMES="${lesson_names}")
add_dependencies(lesson_tests ${HOMOGEN_LESSONS})
# The headers every lesson test reads, compiled once (main.cpp defines doctest's main
# before including it, so it is left out).
target_precompile_headers(lesson_tests PRIVATE support/lesson.hpp
                          ${PROJECT_SOURCE_DIR}/common/math/slides.hpp)
set_source_files_properties(lessons/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# One CTest entry per lesson for the contract and for its own cases, so they run in
# parallel; HOMOGEN_LESSON narrows the contract's loop over the lessons to one.
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  add_test(NAME lessons.contract.${lesson} COMMAND lesson_tests -tc=contract*)
  add_test(NAME lessons.${lesson} COMMAND lesson_tests -tc=${lesson}*)
  set_tests_properties(lessons.contract.${lesson} PROPERTIES LABELS "lessons;gl" ENVIRONMENT
                                                             HOMOGEN_LESSON=${lesson})
  set_tests_properties(lessons.${lesson} PROPERTIES LABELS "lessons;gl")
endforeach()
# The contract's checks of common/ alone, once, through the first lesson.
add_test(NAME lessons.contract.common COMMAND lesson_tests "-tc=common contract*")
set_tests_properties(lessons.contract.common PROPERTIES LABELS "lessons;gl")
# Under the sanitizers: every lesson captioned, still and animation, English and
# Hungarian (the other lesson runs are --plain or small; lessons.sizes is left out there).
if(HOMOGEN_SANITIZE)
  foreach(lesson IN LISTS HOMOGEN_LESSONS)
    add_test(NAME lessons.captions.${lesson} COMMAND lesson_tests -tc=captions*)
    set_tests_properties(lessons.captions.${lesson} PROPERTIES LABELS "lessons;gl" ENVIRONMENT
                                                               HOMOGEN_LESSON=${lesson})
  endforeach()
endif()
# The Hungarian images have no English caption: each lesson's still, its animation's first
# frame and its variants (HOMOGEN_VARIANTS: each variant's options, "|" between variants).
get_property(variants GLOBAL PROPERTY HOMOGEN_VARIANTS)
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  set(options "")
  foreach(variant IN LISTS variants)
    get_property(of GLOBAL PROPERTY HOMOGEN_VARIANT_LESSON_${variant})
    if(of STREQUAL lesson)
      get_property(args GLOBAL PROPERTY HOMOGEN_VARIANT_ARGS_${variant})
      list(JOIN args " " args)
      list(APPEND options "${args}")
    endif()
  endforeach()
  list(JOIN options "|" options)
  add_test(NAME lessons.hungarian.${lesson} COMMAND lesson_tests -tc=hungarian*)
  set_tests_properties(
    lessons.hungarian.${lesson}
    PROPERTIES LABELS "lessons;gl" ENVIRONMENT
               "HOMOGEN_LESSON=${lesson};HOMOGEN_VARIANTS=${options}")
endforeach()

# Broken and unusual drivers, faked through Mesa's environment variables.
add_test(NAME lessons.drivers COMMAND lesson_tests -tc=drivers*)
set_tests_properties(lessons.drivers PROPERTIES LABELS "lessons;gl")

# --diagnose: each backend's state and reason, on this machine and under broken drivers.
add_test(NAME lessons.diagnose COMMAND lesson_tests -tc=diagnose*)
set_tests_properties(lessons.diagnose PROPERTIES LABELS "lessons;gl")

# Text on text: headings, labels and the caption band, over option sets that once collided.
add_test(NAME lessons.labels COMMAND lesson_tests -tc=labels*)
set_tests_properties(lessons.labels PROPERTIES LABELS "lessons;gl")
# The panel against the JSON: each matrix under its label as its value, the number lines
# as the lesson formats them; one entry per lesson ("panel: NN_name ..." cases).
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  add_test(NAME lessons.panel.${lesson} COMMAND lesson_tests "-tc=panel: ${lesson}*")
  set_tests_properties(lessons.panel.${lesson} PROPERTIES LABELS "lessons;gl")
endforeach()
# The same at every shape of image: tall (the panel below), the smallest captioned, 4K.
add_test(NAME lessons.sizes COMMAND lesson_tests -tc=sizes*)
set_tests_properties(lessons.sizes PROPERTIES LABELS "lessons;gl")

# Outputs under hostile conditions (full disk, signals, collisions), through one lesson.
# The full-disk case apart: where it cannot run (no private mount namespace) it alone is
# reported as skipped.
add_test(NAME lessons.reliability COMMAND lesson_tests -tc=reliability*
                                          "-tce=reliability: a full filesystem*")
add_test(NAME lessons.reliability.full_disk COMMAND lesson_tests
                                                    "-tc=reliability: a full filesystem*")
set_tests_properties(lessons.reliability lessons.reliability.full_disk
                     PROPERTIES LABELS "lessons;gl;reliability")

# The live window (--live) under a private Xvfb, keys pressed through xdotool, the close
# button through close_window (WM_DELETE_WINDOW), the screen read back by same_as_window.
find_package(X11 REQUIRED)
add_executable(close_window live/close_window.cpp)
target_link_libraries(close_window PRIVATE X11::X11)
add_executable(same_as_window live/same_as_window.cpp)
target_link_libraries(same_as_window PRIVATE X11::X11)
add_test(
  NAME live
  COMMAND
    sh ${CMAKE_CURRENT_SOURCE_DIR}/live/live.sh ${PROJECT_BINARY_DIR}/lessons
    $<TARGET_FILE:close_window> ${PROJECT_BINARY_DIR}/live_test $<TARGET_FILE:same_as_window>
    $<TARGET_FILE:convert_image>)
# A control driven with the mouse (xdotool moves and clicks through the X server), and a
# --live-script run twice: the same saves, the same bytes.
add_test(NAME live.mouse
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/live/mouse.sh ${PROJECT_BINARY_DIR}/lessons
                 ${PROJECT_BINARY_DIR}/live_mouse_test)
add_test(NAME live.script
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/live/script.sh ${PROJECT_BINARY_DIR}/lessons
                 ${PROJECT_BINARY_DIR}/live_script_test)
set_tests_properties(live live.mouse live.script PROPERTIES LABELS "live;gl")

# Golden images: each lesson at 320x180 --plain, on every backend, against one golden.
add_executable(golden golden/golden.cpp)
target_link_libraries(golden PRIVATE homogen_lesson Freetype::Freetype PNG::PNG
                                     homogen_warnings)
target_compile_definitions(golden PRIVATE HOMOGEN_COMPARE="$<TARGET_FILE:homogen-compare>")
add_dependencies(golden homogen-compare)
set(golden_backends egl-device egl-surfaceless)
if(OSMESA_FOUND)
  list(APPEND golden_backends osmesa)
endif()
set(golden_work ${PROJECT_BINARY_DIR}/golden)
set(golden_updates "")

# homogen_golden_update(NAME LESSON FLAGS... -- ARGS...): in the caller's golden_updates,
# the command of `update-goldens` that rewrites golden NAME on every backend (a macro: the
# list is the calling function's, handed up from there).
macro(homogen_golden_update name lesson)
  list(JOIN golden_backends "," every_backend)
  set(golden_updates
      ${golden_updates}
      COMMAND
      golden
      ${name}
      $<TARGET_FILE:${lesson}>
      ${every_backend}
      ${HOMOGEN_GOLDEN_DIR}
      ${golden_work}
      --update
      ${ARGN})
  set(golden_updates
      ${golden_updates}
      PARENT_SCOPE)
endmacro()

# homogen_golden(NAME LESSON [ARGS...]): the golden tests/golden/NAME.png of LESSON ARGS.
function(homogen_golden name lesson)
  foreach(backend IN LISTS golden_backends)
    add_test(NAME golden.${name}.${backend}
             COMMAND golden ${name} $<TARGET_FILE:${lesson}> ${backend} ${HOMOGEN_GOLDEN_DIR}
                     ${golden_work} -- ${ARGN})
    set_tests_properties(golden.${name}.${backend} PROPERTIES LABELS "golden;gl"
                                                              SKIP_RETURN_CODE 77)
  endforeach()
  homogen_golden_update(${name} ${lesson} -- ${ARGN})
endfunction()

foreach(lesson IN LISTS HOMOGEN_LESSONS)
  homogen_golden(${lesson} ${lesson})
endforeach()
# Unusual options worth a picture of their own: the variants of lessons/variants.cmake.
get_property(variants GLOBAL PROPERTY HOMOGEN_VARIANTS)
foreach(variant IN LISTS variants)
  get_property(lesson GLOBAL PROPERTY HOMOGEN_VARIANT_LESSON_${variant})
  get_property(args GLOBAL PROPERTY HOMOGEN_VARIANT_ARGS_${variant})
  homogen_golden(${variant} ${lesson} ${args})
endforeach()

# One captioned golden per lesson, and one in Hungarian: the whole still at 1280x720 (title,
# formula, labels, panel) on one backend; its .txt records the font and FreeType.
function(homogen_captioned_golden name lesson)
  add_test(NAME golden.${name}.egl-device
           COMMAND golden ${name} $<TARGET_FILE:${lesson}> egl-device ${HOMOGEN_GOLDEN_DIR}
                   ${golden_work} --captioned -- ${ARGN})
  set_tests_properties(golden.${name}.egl-device PROPERTIES LABELS "golden;gl" SKIP_RETURN_CODE
                                                            77)
  homogen_golden_update(${name} ${lesson} --captioned -- ${ARGN})
endfunction()
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  homogen_captioned_golden(${lesson}.captioned ${lesson})
endforeach()
homogen_captioned_golden(00_pipeline.captioned.hu 00_pipeline --lang hu)

# The check itself fails on a wrong or missing golden, and leaves its evidence.
add_test(
  NAME golden.self_test
  COMMAND
    ${CMAKE_COMMAND} -DGOLDEN=$<TARGET_FILE:golden> -DCONVERT=$<TARGET_FILE:convert_image>
    -DRIGHT=${HOMOGEN_GOLDEN_DIR}/01_translation.png -DLESSON=$<TARGET_FILE:01_translation>
    -DWRONG=${HOMOGEN_GOLDEN_DIR}/04_shear.png -DWORK=${golden_work}/self_test -P
    ${CMAKE_CURRENT_SOURCE_DIR}/golden/self_test.cmake)
set_tests_properties(golden.self_test PROPERTIES LABELS "golden;gl")

# Regenerates every golden from the backends, refusing one where they disagree; says
# which goldens change and by how much, with build/debug/golden/NAME.update.png (old |
# new | difference) for each. Look at each one before committing it.
add_custom_target(
  update-goldens
  ${golden_updates}
  DEPENDS golden ${HOMOGEN_LESSONS}
  COMMENT "Rewriting tests/golden/*.png: open and check each before committing")

# The gallery in a browser: gallery-test (tools/gallery) writes a small gallery in the build
# tree, then headless Chromium opens both pages: every file they name is there and
# decodes, every anchor exists, every render is shown, the first screen is not blank.
find_program(CHROMIUM chromium) # setup.sh installs it; a missing one fails the test
add_executable(browser_tests gallery/browser.cpp)
target_link_libraries(browser_tests PRIVATE homogen_lesson doctest::doctest GIF::GIF
                                            PkgConfig::FFMPEG PkgConfig::OIIO homogen_warnings)
target_compile_definitions(
  browser_tests
  PRIVATE HOMOGEN_GALLERY_TEST_DIR="${PROJECT_BINARY_DIR}/gallery_test"
          HOMOGEN_GALLERY_TEST_MANIFEST="${PROJECT_BINARY_DIR}/lessons/render-gallery-test.json"
          HOMOGEN_CHROMIUM="${CHROMIUM}")
add_test(NAME browser.gallery COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target
                                      gallery-test --parallel 2)
set_tests_properties(browser.gallery PROPERTIES LABELS browser FIXTURES_SETUP gallery)
add_test(NAME browser COMMAND browser_tests)
set_tests_properties(browser PROPERTIES LABELS browser FIXTURES_REQUIRED gallery)

# The gallery's own failures: no or a bad manifest, a missing picture, a page that cannot
# be written; each one line and an exit code, no page changed.
add_test(
  NAME gallery.errors
  COMMAND
    ${CMAKE_COMMAND} -DGALLERY=$<TARGET_FILE:homogen_gallery>
    -DLESSON=$<TARGET_FILE:01_translation> -DPICTURE=${HOMOGEN_GOLDEN_DIR}/01_translation.png
    -DWORK=${PROJECT_BINARY_DIR}/gallery_errors -P
    ${CMAKE_CURRENT_SOURCE_DIR}/gallery/errors.cmake)
set_tests_properties(gallery.errors PROPERTIES LABELS gallery)

# The README's lesson table names every lesson of the list, and its count of tests is
# CTest's.
add_test(NAME readme
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 "-DLESSONS=${lesson_names}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readme.cmake)
set_tests_properties(readme PROPERTIES LABELS docs)

# The house style, checked: clang-format-14 on C++ files, cmake-format on CMake files.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format)
find_program(CMAKE_FORMAT NAMES cmake-format)
add_test(NAME format
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                 -DCMAKE_FORMAT=${CMAKE_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/format.cmake)
set_tests_properties(format PROPERTIES LABELS docs)

# common/'s layers: no file includes a layer above its own, and the build rejects one that
# does (up.cpp, a draw/ file including lesson/; built by the test, never by `all`).
foreach(probe up down)
  add_library(layers_${probe} OBJECT EXCLUDE_FROM_ALL layers/${probe}.cpp)
  target_link_libraries(layers_${probe} PRIVATE homogen_draw homogen_warnings)
endforeach()
get_property(layers GLOBAL PROPERTY HOMOGEN_LAYERS)
list(JOIN layers "," layers)
add_test(NAME layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                 -DLAYERS=${layers} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
set_tests_properties(layers PROPERTIES LABELS docs)

# Every lesson at most 150 lines and every label placed by the library, not by a literal
# offset.
add_test(NAME lesson_shape
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} "-DLESSONS=${lesson_names}"
                 -DLIMIT=150 -P ${CMAKE_CURRENT_SOURCE_DIR}/lesson_shape.cmake)
set_tests_properties(lesson_shape PROPERTIES LABELS docs)

# homogen-compare's verdicts and exit codes, on two goldens, a truncated copy of one and
# copies in other formats (made by convert_image).
add_executable(convert_image support/convert_image.cpp)
target_link_libraries(convert_image PRIVATE PkgConfig::OIIO homogen_warnings)
add_test(
  NAME compare
  COMMAND
    ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:homogen-compare>
    -DCONVERT=$<TARGET_FILE:convert_image> -DSAME=${HOMOGEN_GOLDEN_DIR}/01_translation.png
    -DOTHER=${HOMOGEN_GOLDEN_DIR}/04_shear.png -DWORK=${PROJECT_BINARY_DIR}/compare_test -P
    ${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)
set_tests_properties(compare PROPERTIES LABELS compare)

# cmake --install, then installed lessons run from / and from a fresh directory.
add_test(
  NAME install
  COMMAND
    ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/install_test
    -DGOLDEN=${HOMOGEN_GOLDEN_DIR} "-DLESSONS=${lesson_names}"
    -DPRESETS=${PROJECT_SOURCE_DIR}/CMakePresets.json -P
    ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(install PROPERTIES LABELS "install;gl")

# docs/lessons.md and its Hungarian docs/lessons.hu.md: a section per lesson, every line
# link, erratum and option still true.
foreach(guide IN ITEMS guide guide.hu)
  string(REPLACE "guide" "lessons" file ${guide})
  add_test(
    NAME ${guide}
    COMMAND
      ${CMAKE_COMMAND} -DGUIDE=${PROJECT_SOURCE_DIR}/docs/${file}.md
      -DSOURCE=${PROJECT_SOURCE_DIR} "-DLESSONS=${lesson_names}" -P
      ${CMAKE_CURRENT_SOURCE_DIR}/guide.cmake)
  set_tests_properties(${guide} PROPERTIES LABELS docs)
endforeach()

# Guards on the doctest programs' entries: one whose filter selects no case fails (doctest
# itself exits 0 then, printing "test cases: 0"); one where a case could not run here
# exits 77 and is reported as skipped, by name, at the end of the run; in CI (CI=true) such
# a skip fails, unless tests/expected_skips.txt lists it (support/skip.hpp). The goldens
# read the same list.
set(no_case "test cases: +0 \\|")
get_directory_property(all_tests TESTS)
foreach(test IN LISTS all_tests)
  if(test MATCHES "^(unit|browser|lessons\\..*)$")
    set_tests_properties(${test} PROPERTIES FAIL_REGULAR_EXPRESSION "${no_case}"
                                            SKIP_RETURN_CODE 77)
  endif()
  if(test MATCHES "^(unit|lessons\\..*|golden\\..*)$")
    set_tests_properties(
      ${test}
      PROPERTIES ENVIRONMENT_MODIFICATION
                 "HOMOGEN_EXPECTED_SKIPS=set:${CMAKE_CURRENT_SOURCE_DIR}/expected_skips.txt")
  endif()
endforeach()
# The readme test compares this count, every test CTest has, with the one the README states
# (ctest -N in a test would overwrite the running suite's Testing/Temporary/LastTest.log).
get_directory_property(all_tests TESTS)
get_property(
  math_tests
  DIRECTORY math
  PROPERTY TESTS)
list(LENGTH all_tests count)
list(LENGTH math_tests math_count)
math(EXPR count "${count} + ${math_count} + 1") # + tests.no_case, below
set_tests_properties(readme PROPERTIES ENVIRONMENT HOMOGEN_TEST_COUNT=${count})
# The guard itself: a filter that matches no case must fail (WILL_FAIL turns that into a
# pass; without the guard it would exit 0, and fail here).
add_test(NAME tests.no_case COMMAND lesson_tests -tc=no-such-case*)
set_tests_properties(tests.no_case PROPERTIES FAIL_REGULAR_EXPRESSION "${no_case}" WILL_FAIL
                                              TRUE LABELS guard)
