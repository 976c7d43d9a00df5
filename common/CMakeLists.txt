# common/: the one shared code of the lessons, in layers, bottom up:
#   base/    errors, bilingual text, images in memory, the sink an encoder writes into
#   math/    the slides' formulas, no GL
#   io/      JSON, the output transaction, frames, PNG checks, signals; the encoders
#   gl/      GL loading, headless contexts, the offscreen target, programs, --diagnose
#   draw/    palette, cameras, layout, meshes, the renderer, captions, views
#   lesson/  the command line, the frame, the lesson, the live window
# Each layer is a target that links only the layers below it, and sees only their
# headers: its include root holds its own folder and nothing else (build/layers/LAYER/),
# so an #include "lesson/..." in draw/ does not compile (tests/layers.cmake tries one).

# homogen_layer(LAYER [SOURCES...] LINKS lower layers... [PRIVATE libraries...]):
# the target homogen_LAYER of common/LAYER/.
function(homogen_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "SOURCES;LINKS;PRIVATE")
  set(root ${PROJECT_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/${layer} SYMBOLIC)
  list(
    TRANSFORM layer_SOURCES
    PREPEND ${layer}/
    REGEX "^[^/]+$")
  if(layer_SOURCES)
    add_library(homogen_${layer} STATIC ${layer_SOURCES})
    target_include_directories(homogen_${layer} PUBLIC ${root})
    target_precompile_headers(homogen_${layer} PRIVATE ${HOMOGEN_PRECOMPILED})
    target_link_libraries(
      homogen_${layer}
      PUBLIC ${layer_LINKS}
      PRIVATE ${layer_PRIVATE} homogen_warnings)
  else()
    add_library(homogen_${layer} INTERFACE)
    target_include_directories(homogen_${layer} INTERFACE ${root})
    target_link_libraries(homogen_${layer} INTERFACE ${layer_LINKS})
  endif()
  set_property(GLOBAL APPEND PROPERTY HOMOGEN_LAYERS ${layer})
endfunction()

homogen_layer(base)
# math/: a file per section of the slides (slides.hpp includes them all, in the slides' order).
homogen_layer(
  math
  SOURCES matrix.cpp
          homogeneous.cpp
          translation.cpp
          rotation.cpp
          scaling.cpp
          shear.cpp
          rigid_normals.cpp
          projection.cpp
          euler.cpp
          decomposition.cpp
          axis_angle.cpp
          quaternion.cpp
          slerp.cpp
          rotate_to.cpp
          blending.cpp
          difference.cpp
          internal.cpp
          concatenation.cpp
  LINKS homogen_base glm::glm)
target_compile_definitions(homogen_math PUBLIC GLM_ENABLE_EXPERIMENTAL)

find_package(Threads REQUIRED)
homogen_layer(
  io
  SOURCES checked_file.cpp
          encoders.cpp
          frame_writer.cpp
          frames_folder.cpp
          json.cpp
          output.cpp
          picture_digest.cpp
          png_check.cpp
          png_process.cpp
          signals.cpp
          stamp.cpp
  LINKS homogen_math nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::ZLIB Threads::Threads ${CMAKE_DL_LIBS})

# Every shader of shaders/, built in (gl/shaders.hpp).
file(GLOB shaders CONFIGURE_DEPENDS ${HOMOGEN_SHADER_DIR}/*.vert ${HOMOGEN_SHADER_DIR}/*.frag)
list(JOIN shaders "|" shader_list) # a command line cannot hold ";"
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp
          -DSHADERS=${shader_list} -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shaders} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Building the shaders into the lessons"
  VERBATIM)

# EGL is linked; GL itself never is: every GL function comes from the backend (gl/gl.hpp).
homogen_layer(
  gl
  SOURCES context.cpp
          context_osmesa.cpp
          context_probe.cpp
          gl.cpp
          offscreen.cpp
          program.cpp
          diagnose.cpp
          diagnose_environment.cpp
          diagnose_hints.cpp
          diagnose_probe.cpp
          diagnose_report.cpp
          diagnose_text.cpp
          text_report.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp
  LINKS homogen_io
  PRIVATE PkgConfig::EGL ${CMAKE_DL_LIBS})
target_compile_definitions(homogen_gl PUBLIC $<$<CONFIG:Debug>:HOMOGEN_GL_CHECKS>)
# <GL/osmesa.h> brings the system's <GL/gl.h>, whose prototypes clash with gl/gl.hpp's
# function pointers: in a unity build (the asan preset) this file stays on its own.
set_source_files_properties(gl/context_osmesa.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(OSMESA_FOUND)
  # Its header only: libOSMesa is opened when the backend is tried (gl/context_osmesa.cpp).
  target_compile_definitions(homogen_gl PRIVATE HOMOGEN_HAVE_OSMESA)
  target_include_directories(homogen_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()

homogen_layer(
  draw
  SOURCES camera.cpp
          captions.cpp
          layout.cpp
          mesh.cpp
          meshes.cpp
          renderer.cpp
          view.cpp
          arcs.cpp
          arc_path.cpp
          volume.cpp
          scene_axes.cpp
          scene_camera.cpp
          scene_dot.cpp
          scene_mapped.cpp
          scene_rectangle.cpp
          scene_sphere.cpp
          shape_letter_f.cpp
          shape_skin.cpp
          shape_bones.cpp
          shape_deck.cpp
          shape_colonnade.cpp
          camera_views.cpp
          scene_clip_volume.cpp
          space_cell.cpp
          ghosts_steps.cpp
          ghosts_step.cpp
  LINKS homogen_gl
  PRIVATE Freetype::Freetype)

# OpenImageIO and FFmpeg are not linked: the encoders are a module (io/encoders.hpp).
homogen_layer(
  lesson
  SOURCES cli.cpp
          control_words.cpp
          frame.cpp
          lesson.cpp
          live.cpp
          live_controls.cpp
          live_keys.cpp
          live_pictures.cpp
          live_save.cpp
          live_script.cpp
          live_window.cpp
  LINKS homogen_draw
  PRIVATE PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})

# The encoders, on OpenImageIO (PNG), giflib with libimagequant (GIF) and FFmpeg (MP4):
# homogen_encoding for the tests of the encoders themselves, and the module
# homogen-encoders.so that a lesson opens (io/encoders.hpp), at ../lib/homogen/ from the
# lessons' folder here as where they are installed.
add_library(homogen_encoding STATIC io/gif.cpp io/png.cpp io/video.cpp)

# The pixel loops, optimised in every build: at -O0 the encoders' frame differences, the
# caption's label placement (its coverage sums) and the readback's row flip took a third
# and more of a debug lesson's time, and of the tests'. (Clang refuses a precompiled
# header built at another -O.)
target_compile_options(homogen_encoding PRIVATE $<$<CONFIG:Debug>:-O2>)
set_source_files_properties(
  draw/captions.cpp gl/offscreen.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Debug>:-O2>
                                                SKIP_PRECOMPILE_HEADERS ON)
set_target_properties(
  homogen_encoding
  PROPERTIES POSITION_INDEPENDENT_CODE ON
             CXX_VISIBILITY_PRESET hidden
             VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(
  homogen_encoding
  PUBLIC homogen_base
  PRIVATE PkgConfig::OIIO GIF::GIF PkgConfig::IMAGEQUANT PkgConfig::FFMPEG homogen_warnings)
target_include_directories(homogen_encoding PUBLIC ${PROJECT_BINARY_DIR}/layers/io)
add_library(homogen-encoders MODULE io/encoders_module.cpp)
set_target_properties(
  homogen-encoders
  PROPERTIES PREFIX ""
             CXX_VISIBILITY_PRESET hidden
             VISIBILITY_INLINES_HIDDEN ON
             LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/homogen)
target_link_libraries(homogen-encoders PRIVATE homogen_encoding homogen_warnings)
install(TARGETS homogen-encoders LIBRARY DESTINATION lib/homogen)
add_dependencies(programs homogen-encoders)
# homogen-png, beside the module: a still's PNG encoder, in a process of its own
# (io/png_process.hpp).
add_executable(homogen-png io/png_process_main.cpp)
set_target_properties(homogen-png PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                             ${PROJECT_BINARY_DIR}/lib/homogen)
target_link_libraries(homogen-png PRIVATE homogen_encoding homogen_warnings)
install(TARGETS homogen-png RUNTIME DESTINATION lib/homogen)
add_dependencies(programs homogen-png)

# Two images compared as the golden tests do (homogen-compare, tests/golden), on OpenImageIO.
add_library(homogen_compare STATIC io/compare.cpp)
target_link_libraries(
  homogen_compare
  PUBLIC homogen_io PkgConfig::OIIO
  PRIVATE homogen_warnings)

# libFuzzer's coverage hooks in the code tests/fuzz drives, and there only (elsewhere they
# would slow every sanitized lesson for nothing): the command line and what it checks
# sizes against (fuzz_cli), the JSON (fuzz_json). tests/fuzz links libFuzzer's main.
# Clang refuses a precompiled header built without them, so these compile without one.
if(HOMOGEN_FUZZ)
  set_source_files_properties(
    lesson/cli.cpp lesson/control_words.cpp draw/layout.cpp io/json.cpp
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link SKIP_PRECOMPILE_HEADERS ON)
endif()
