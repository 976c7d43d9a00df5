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

# One lesson: lessons/NN_name/main.cpp -> executable NN_name, its still rendered by
# `render` and its animation by `render-animations`.
function(homogen_add_lesson name)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE homogen_common homogen_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lessons)
  install(TARGETS ${name})  # into bin/: shaders and fonts need no files beside it
  add_custom_command(OUTPUT ${HOMOGEN_OUT_DIR}/${name}.png
    COMMAND ${CMAKE_COMMAND} -E make_directory ${HOMOGEN_OUT_DIR}
    COMMAND ${name} --out ${HOMOGEN_OUT_DIR}/${name}.png
    DEPENDS ${name}
    COMMENT "Rendering out/${name}.png")
  add_custom_command(OUTPUT ${HOMOGEN_OUT_DIR}/${name}.gif
    COMMAND ${CMAKE_COMMAND} -E make_directory ${HOMOGEN_OUT_DIR}
    COMMAND ${name} --frames 60 --out ${HOMOGEN_OUT_DIR}/${name}.png
    DEPENDS ${name}
    COMMENT "Rendering out/${name}.gif and out/${name}/")
  set_property(GLOBAL APPEND PROPERTY HOMOGEN_RENDERS ${HOMOGEN_OUT_DIR}/${name}.png)
  set_property(GLOBAL APPEND PROPERTY HOMOGEN_ANIMATIONS ${HOMOGEN_OUT_DIR}/${name}.gif)
endfunction()

foreach(lesson IN LISTS HOMOGEN_LESSONS)
  homogen_add_lesson(${lesson})
endforeach()
# Every lesson includes lesson.hpp (and slides.hpp), which is most of its compile time
# (OpenImageIO's headers): compiled once, by the first lesson, for all of them.
list(GET HOMOGEN_LESSONS 0 first_lesson)
target_precompile_headers(${first_lesson} PRIVATE
  ${PROJECT_SOURCE_DIR}/common/lesson.hpp ${PROJECT_SOURCE_DIR}/common/slides.hpp)
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  if(NOT lesson STREQUAL first_lesson)
    target_precompile_headers(${lesson} REUSE_FROM ${first_lesson})
  endif()
endforeach()

get_property(renders GLOBAL PROPERTY HOMOGEN_RENDERS)
get_property(animations GLOBAL PROPERTY HOMOGEN_ANIMATIONS)
# `cmake --build build/default --target list`: every lesson's one line, in the slides' order.
set(about_commands "")
foreach(lesson IN LISTS HOMOGEN_LESSONS)
  list(APPEND about_commands COMMAND ${lesson} --about)
endforeach()
add_custom_target(list ${about_commands} DEPENDS ${HOMOGEN_LESSONS} USES_TERMINAL
  COMMENT "The lessons, in the slides' order")

add_custom_target(render DEPENDS ${renders} COMMENT "Every lesson rendered into out/")
add_custom_target(render-animations DEPENDS ${animations}
  COMMENT "Every lesson's animation rendered into out/")
