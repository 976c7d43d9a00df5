# The lessons, in the slides' order. This one list drives the executables, the `render`
# target (every lesson into out/), the tests and the README's table.
set(HOMOGEN_LESSONS
    00_pipeline
    01_translation
    02_rotation
    03_scaling
    04_shear
    05_composition
    06_rigid_normals
    07_projection
    08_gimbal_lock
    09_decomposition
    10_axis_angle
    11_quaternion
    12_slerp
    13_rotate_to
    14_skinning
    CACHE INTERNAL "homogen lessons")

# One lesson: lessons/NN_name/main.cpp -> executable NN_name (rendered by homogen_renders).
function(homogen_add_lesson name)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE homogen_lesson homogen_warnings)
  add_dependencies(${name} homogen-encoders homogen-png) # run-time parts (encoders.hpp)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                           ${PROJECT_BINARY_DIR}/lessons)
  homogen_install(${name}) # into bin/: shaders and fonts need no files beside it, the
  # encoder module is in ../lib/homogen/
endfunction()

# The variants (variants.cmake), kept for the renders below and the goldens (tests/):
# homogen_variant(NAME LESSON "english words" "magyar szavak" ARGS...), the words naming
# the variant in the gallery.
function(homogen_variant name lesson english hungarian)
  set_property(GLOBAL APPEND PROPERTY HOMOGEN_VARIANTS ${name})
  set_property(GLOBAL PROPERTY HOMOGEN_VARIANT_LESSON_${name} ${lesson})
  set_property(GLOBAL PROPERTY HOMOGEN_VARIANT_ARGS_${name} ${ARGN})
  set_property(GLOBAL PROPERTY HOMOGEN_VARIANT_EN_${name} "${english}")
  set_property(GLOBAL PROPERTY HOMOGEN_VARIANT_HU_${name} "${hungarian}")
endfunction()
include(variants.cmake)

# TEXT as a JSON string, in `var`.
function(homogen_json_string var text)
  string(REPLACE "\\" "\\\\" text "${text}")
  string(REPLACE "\"" "\\\"" text "${text}")
  set(${var}
      "\"${text}\""
      PARENT_SCOPE)
endfunction()

# ARGN as a JSON list of strings, in `var`.
function(homogen_json_strings var)
  set(items "")
  foreach(item IN LISTS ARGN)
    homogen_json_string(item "${item}")
    list(APPEND items "${item}")
  endforeach()
  list(JOIN items ", " items)
  set(${var}
      "[${items}]"
      PARENT_SCOPE)
endfunction()

# One render into DIR/IMAGE (a .png, or an animation's .mp4 or .gif; ALSO: the other
# animation files it writes): LESSON ARGS... --out FILE.png run from the repository root,
# word for word as the gallery shows it. Appends IMAGE to `images` and sets `render` to
# its manifest entry, {"file": IMAGE, "command": [...]}.
function(homogen_render dir image lesson)
  cmake_parse_arguments(PARSE_ARGV 3 render "" "" ALSO)
  file(RELATIVE_PATH program ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/lessons/${lesson})
  string(REGEX REPLACE "\\.(gif|mp4)$" ".png" out ${dir}/${image})
  file(RELATIVE_PATH out ${PROJECT_SOURCE_DIR} ${out})
  set(command ${program} ${render_UNPARSED_ARGUMENTS} --out ${out})
  list(TRANSFORM render_ALSO PREPEND ${dir}/)
  get_filename_component(folder ${dir}/${image} DIRECTORY)
  add_custom_command(
    OUTPUT ${dir}/${image} ${render_ALSO}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${folder}
    COMMAND ${command}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS ${lesson}
    COMMENT "Rendering ${image}"
    VERBATIM)
  homogen_json_strings(command ${command})
  set(images
      ${images} ${dir}/${image} ${render_ALSO}
      PARENT_SCOPE)
  set(render
      "{\"file\": \"${image}\", \"command\": ${command}}"
      PARENT_SCOPE)
endfunction()

# homogen_renders(TARGET DIR FRAMES N LESSONS NAMES... [ARGS ...]): into DIR, each
# lesson's still NN_name.png and NN_name.hu.png (--lang hu) and each of its variants'
# stills variants/NAME.png and variants/NAME.hu.png (target TARGET), its animation of N
# frames as NN_name.mp4 and NN_name.gif with the frames in NN_name/, and the same in
# Hungarian as NN_name.hu.mp4, NN_name.hu.gif, NN_name.hu/ (target TARGET-animations); ARGS
# (e.g. --size) go into every command.
# The manifest TARGET.json lists them with their commands, in the slides' order, for
# tools/gallery.
function(homogen_renders target dir)
  cmake_parse_arguments(PARSE_ARGV 2 renders "" FRAMES "LESSONS;ARGS")
  get_property(variants GLOBAL PROPERTY HOMOGEN_VARIANTS)
  set(stills_images "")
  set(animation_images "")
  set(lessons "")
  foreach(lesson IN LISTS renders_LESSONS)
    set(images "")
    homogen_render(${dir} ${lesson}.png ${lesson} ${renders_ARGS})
    set(still "${render}")
    homogen_render(${dir} ${lesson}.hu.png ${lesson} --lang hu ${renders_ARGS})
    set(still_hu "${render}")
    set(shown "")
    foreach(variant IN LISTS variants)
      get_property(of GLOBAL PROPERTY HOMOGEN_VARIANT_LESSON_${variant})
      if(of STREQUAL lesson)
        get_property(args GLOBAL PROPERTY HOMOGEN_VARIANT_ARGS_${variant})
        get_property(english GLOBAL PROPERTY HOMOGEN_VARIANT_EN_${variant})
        get_property(hungarian GLOBAL PROPERTY HOMOGEN_VARIANT_HU_${variant})
        homogen_render(${dir} variants/${variant}.png ${lesson} ${args} ${renders_ARGS})
        set(variant_still "${render}")
        homogen_render(
          ${dir}
          variants/${variant}.hu.png
          ${lesson}
          ${args}
          --lang
          hu
          ${renders_ARGS})
        homogen_json_strings(args ${args})
        homogen_json_string(english "${english}")
        homogen_json_string(hungarian "${hungarian}")
        string(
          CONCAT variant_entry
                 "{\"name\": \"${variant}\", "
                 "\"words\": {\"en\": ${english}, \"hu\": ${hungarian}}, "
                 "\"options\": ${args}, \"still\": ${variant_still}, "
                 "\"still_hu\": ${render}}")
        list(APPEND shown "${variant_entry}")
      endif()
    endforeach()
    list(APPEND stills_images ${images})
    set(images "")
    # The video for the page and the projector, and the GIF beside it for slides and chat.
    homogen_render(
      ${dir}
      ${lesson}.mp4
      ${lesson}
      --frames
      ${renders_FRAMES}
      --anim
      mp4,gif
      ${renders_ARGS}
      ALSO ${lesson}.gif)
    set(animation "${render}")
    homogen_render(
      ${dir}
      ${lesson}.hu.mp4
      ${lesson}
      --frames
      ${renders_FRAMES}
      --anim
      mp4,gif
      --lang
      hu
      ${renders_ARGS}
      ALSO ${lesson}.hu.gif)
    list(APPEND animation_images ${images})
    list(JOIN shown ",\n      " shown)
    string(
      JOIN
      ",\n    "
      entry
      "{\"id\": \"${lesson}\""
      "\"still\": ${still}"
      "\"still_hu\": ${still_hu}"
      "\"animation\": ${animation}"
      "\"animation_hu\": ${render}"
      "\"variants\": [${shown}]}")
    list(APPEND lessons "${entry}")
  endforeach()
  list(JOIN lessons ",\n  " lessons)
  homogen_json_string(root_json "${PROJECT_SOURCE_DIR}")
  homogen_json_string(dir_json "${dir}")
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${target}.json @ONLY CONTENT
       "{\"root\": ${root_json}, \"dir\": ${dir_json},\n\"lessons\": [\n  ${lessons}\n]}\n")
  add_custom_target(
    ${target}
    DEPENDS ${stills_images}
    COMMENT "Every lesson's still, in English and Hungarian, and each variant's")
  add_custom_target(
    ${target}-animations
    DEPENDS ${animation_images}
    COMMENT "Every lesson's animation")
endfunction()

foreach(lesson IN LISTS HOMOGEN_LESSONS)
  homogen_add_lesson(${lesson})
endforeach()
# Every lesson includes lesson.hpp (and slides.hpp), which is most of its compile time
# (the headers of common/, glm's and nlohmann/json's): compiled once, by the first
# lesson, for all of them.
list(GET HOMOGEN_LESSONS 0 first_lesson)
target_precompile_headers(
  ${first_lesson} PRIVATE ${PROJECT_SOURCE_DIR}/common/lesson/lesson.hpp
  ${PROJECT_SOURCE_DIR}/common/math/slides.hpp)
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  if(NOT lesson STREQUAL first_lesson)
    target_precompile_headers(${lesson} REUSE_FROM ${first_lesson})
  endif()
endforeach()

# `cmake --build build/default --target list`: every lesson's one line, in the slides' order.
set(about_commands "")
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  list(APPEND about_commands COMMAND ${lesson} --about)
endforeach()
add_custom_target(
  list
  ${about_commands}
  DEPENDS ${HOMOGEN_LESSONS}
  USES_TERMINAL
  COMMENT "The lessons, in the slides' order")

# `render` and `render-animations`: every lesson into out/ (the gallery's pictures).
homogen_renders(
  render ${HOMOGEN_OUT_DIR}
  FRAMES 60
  LESSONS ${HOMOGEN_LESSONS})
# The browser test's small gallery, in the build tree: the first three lessons (one with
# no variant), at the smallest size captions take, each animation two frames.
if(HOMOGEN_TESTS)
  list(SUBLIST HOMOGEN_LESSONS 0 3 gallery_test_lessons)
  homogen_renders(
    render-gallery-test ${PROJECT_BINARY_DIR}/gallery_test
    FRAMES 2
    LESSONS ${gallery_test_lessons}
    ARGS --size 640x360)
endif()
