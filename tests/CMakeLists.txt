find_package(doctest REQUIRED)
add_subdirectory(math)

# Helper pieces: parsing, captions, atomic output, JSON, readback orientation (needs GL).
# test_fuzz_findings: one regression case per finding of tests/fuzz.
add_executable(unit_tests unit/main.cpp unit/test_captions.cpp unit/test_cli.cpp unit/test_json.cpp
  unit/test_output.cpp unit/test_readback.cpp unit/test_soak.cpp unit/test_uploads.cpp
  unit/test_views.cpp unit/test_fuzz_findings.cpp unit/test_gif.cpp unit/test_video.cpp)
target_link_libraries(unit_tests PRIVATE homogen_common doctest::doctest GIF::GIF PkgConfig::FFMPEG
  homogen_warnings)
add_test(NAME unit COMMAND unit_tests)
set_tests_properties(unit PROPERTIES LABELS "unit;gl")

# The lessons as programs: the contract (options, exit codes, files, JSON) and each
# lesson's own numbers against the slide math.
list(JOIN HOMOGEN_LESSONS "," lesson_names)  # a define cannot hold ";"
set(lesson_test_sources lessons/main.cpp lessons/test_contract.cpp lessons/test_diagnose.cpp
  lessons/test_drivers.cpp lessons/test_labels.cpp lessons/test_reliability.cpp)
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  list(APPEND lesson_test_sources lessons/test_${lesson}.cpp)
endforeach()
add_executable(lesson_tests ${lesson_test_sources})
target_link_libraries(lesson_tests PRIVATE homogen_common doctest::doctest homogen_warnings)
target_compile_definitions(lesson_tests PRIVATE
  HOMOGEN_LESSON_DIR="${PROJECT_BINARY_DIR}/lessons"
  HOMOGEN_LESSON_NAMES="${lesson_names}")
add_dependencies(lesson_tests ${HOMOGEN_LESSONS})
# The headers every lesson test reads, compiled once (main.cpp defines doctest's main
# before including it, so it is left out).
target_precompile_headers(lesson_tests PRIVATE support/lesson.hpp ${PROJECT_SOURCE_DIR}/common/slides.hpp)
set_source_files_properties(lessons/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# One CTest entry per lesson for the contract and for its own cases, so they run in
# parallel; HOMOGEN_LESSON narrows the contract's loop over the lessons to one.
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  add_test(NAME lessons.contract.${lesson} COMMAND lesson_tests -tc=contract*)
  add_test(NAME lessons.${lesson} COMMAND lesson_tests -tc=${lesson}*)
  set_tests_properties(lessons.contract.${lesson} PROPERTIES
    LABELS "lessons;gl" ENVIRONMENT HOMOGEN_LESSON=${lesson})
  set_tests_properties(lessons.${lesson} PROPERTIES LABELS "lessons;gl")
endforeach()
# The contract's checks of common/ alone, once, through the first lesson.
add_test(NAME lessons.contract.common COMMAND lesson_tests "-tc=common contract*")
set_tests_properties(lessons.contract.common PROPERTIES LABELS "lessons;gl")
# Broken and unusual drivers, faked through Mesa's environment variables.
add_test(NAME lessons.drivers COMMAND lesson_tests -tc=drivers*)
set_tests_properties(lessons.drivers PROPERTIES LABELS "lessons;gl")

# --diagnose: each backend's state and reason, on this machine and under broken drivers.
add_test(NAME lessons.diagnose COMMAND lesson_tests -tc=diagnose*)
set_tests_properties(lessons.diagnose PROPERTIES LABELS "lessons;gl")

# Text on text: headings, labels and the caption band, over option sets that once collided.
add_test(NAME lessons.labels COMMAND lesson_tests -tc=labels*)
set_tests_properties(lessons.labels PROPERTIES LABELS "lessons;gl")

# Outputs under hostile conditions (full disk, signals, collisions), through one lesson.
add_test(NAME lessons.reliability COMMAND lesson_tests -tc=reliability*)
set_tests_properties(lessons.reliability PROPERTIES LABELS "lessons;gl;reliability")

# Golden images: each lesson at 320x180 --plain, on every backend, against one golden.
add_executable(golden golden/golden.cpp)
target_link_libraries(golden PRIVATE homogen_common homogen_warnings)
set(golden_backends egl-device egl-surfaceless)
if(OSMESA_FOUND)
  list(APPEND golden_backends osmesa)
endif()
set(golden_work ${PROJECT_BINARY_DIR}/golden)
set(golden_updates "")

# homogen_golden(NAME LESSON [ARGS...]): the golden tests/golden/NAME.png of LESSON ARGS.
function(homogen_golden name lesson)
  foreach(backend IN LISTS golden_backends)
    add_test(NAME golden.${name}.${backend}
      COMMAND golden ${name} $<TARGET_FILE:${lesson}> ${backend} ${HOMOGEN_GOLDEN_DIR}
              ${golden_work} -- ${ARGN})
    set_tests_properties(golden.${name}.${backend} PROPERTIES
      LABELS "golden;gl" SKIP_RETURN_CODE 77)
  endforeach()
  set(golden_updates ${golden_updates}
    COMMAND golden ${name} $<TARGET_FILE:${lesson}> egl-device ${HOMOGEN_GOLDEN_DIR}
            ${golden_work} --update -- ${ARGN}
    PARENT_SCOPE)
endfunction()

foreach(lesson IN LISTS HOMOGEN_LESSONS)
  homogen_golden(${lesson} ${lesson})
endforeach()
# Unusual options worth a picture of their own.
homogen_golden(00_pipeline.clipped 00_pipeline --point -1,-1,1)
homogen_golden(02_rotation.pivot 02_rotation --axis z --pivot 1.8,1,0)
homogen_golden(03_scaling.mirror 03_scaling --s -1,1,1)
homogen_golden(03_scaling.frame 03_scaling --s 1.8,1,1 --frame 1,1,0)
homogen_golden(04_shear.h_prime 04_shear --shear xz --s 0.8 --t 0.5)
homogen_golden(04_shear.negative 04_shear --shear yx --s -1.2)
homogen_golden(05_composition.srt 05_composition --order TRS,SRT --phi 60 --t 1.5,0,1)
homogen_golden(06_rigid_normals.mirror 06_rigid_normals --s -0.6,1.8,1 --shear xy --h 0.6)
homogen_golden(07_projection.stereo 07_projection --mode stereo)
homogen_golden(07_projection.asymmetric 07_projection --frustum -0.3,0.9,-0.4,0.5)
homogen_golden(08_gimbal_lock.no_lock 08_gimbal_lock --p 0)
homogen_golden(09_decomposition.reflection 09_decomposition --s 1.2,-0.8,1)
homogen_golden(09_decomposition.shear 09_decomposition --shear yx --h 0.7)
homogen_golden(10_axis_angle.tilted 10_axis_angle --axis 3,1,2 --phi -75)
homogen_golden(11_quaternion.full_turn 11_quaternion --phi 360)
homogen_golden(12_slerp.squad 12_slerp
  --keys 0,1,0,120/0.07,0.9,-0.42,162/-0.06,-0.94,-0.34,161/0.05,-0.99,0.09,120 --t 0.4)
homogen_golden(12_slerp.euler 12_slerp --naive euler --t 0.3)
homogen_golden(13_rotate_to.near_opposite 13_rotate_to --s 1,0,0 --t -1,3e-7,0)
homogen_golden(13_rotate_to.opposite 13_rotate_to --s 0,1,0 --t 0,-2,0)
homogen_golden(14_skinning.candy_wrapper 14_skinning --bend 0 --twist 180)

# The check itself fails on a wrong or missing golden, and leaves its evidence.
add_test(NAME golden.self_test COMMAND ${CMAKE_COMMAND} -DGOLDEN=$<TARGET_FILE:golden>
  -DLESSON=$<TARGET_FILE:01_translation> -DWRONG=${HOMOGEN_GOLDEN_DIR}/04_shear.png
  -DWORK=${golden_work}/self_test -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/self_test.cmake)
set_tests_properties(golden.self_test PROPERTIES LABELS "golden;gl")

# Regenerates every golden from the egl-device backend. Look at each one before
# committing it.
add_custom_target(update-goldens ${golden_updates} DEPENDS golden ${HOMOGEN_LESSONS}
  COMMENT "Rewriting tests/golden/*.png: open and check each before committing")

# The README's lesson table names every lesson of the list.
add_test(NAME readme COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
  "-DLESSONS=${lesson_names}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readme.cmake)
set_tests_properties(readme PROPERTIES LABELS docs)

# The house style, checked: clang-format-14 (Debian's clang-format) on every C++ file.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format)
add_test(NAME format COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
  -DCLANG_FORMAT=${CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/format.cmake)
set_tests_properties(format PROPERTIES LABELS docs)

# homogen-compare's verdicts and exit codes, on two goldens.
add_test(NAME compare COMMAND ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:homogen-compare>
  -DSAME=${HOMOGEN_GOLDEN_DIR}/01_translation.png -DOTHER=${HOMOGEN_GOLDEN_DIR}/04_shear.png
  -DWORK=${PROJECT_BINARY_DIR}/compare_test -P ${CMAKE_CURRENT_SOURCE_DIR}/compare.cmake)
set_tests_properties(compare PROPERTIES LABELS compare)

# cmake --install, then installed lessons run from / and from a fresh directory.
add_test(NAME install COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
  -DPREFIX=${PROJECT_BINARY_DIR}/install_test -DGOLDEN=${HOMOGEN_GOLDEN_DIR}
  "-DLESSONS=${lesson_names}" -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(install PROPERTIES LABELS "install;gl")

# docs/lessons.md: a section per lesson, every line link, erratum and option still true.
add_test(NAME guide COMMAND ${CMAKE_COMMAND} -DGUIDE=${PROJECT_SOURCE_DIR}/docs/lessons.md
  -DSOURCE=${PROJECT_SOURCE_DIR} "-DLESSONS=${lesson_names}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/guide.cmake)
set_tests_properties(guide PROPERTIES LABELS docs)
