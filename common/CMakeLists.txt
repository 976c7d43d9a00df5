# homogen_common: the one shared library of the lessons (context, GL, target, images,
# captions, command line, meshes, shader programs, cameras, renderer). homogen_math: the slides' formulas, no GL.
add_library(homogen_math STATIC slides.cpp)
target_include_directories(homogen_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(homogen_math PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(homogen_math PUBLIC glm::glm PRIVATE homogen_warnings)

# Every shader of shaders/, built in (shaders.hpp).
file(GLOB shaders CONFIGURE_DEPENDS ${HOMOGEN_SHADER_DIR}/*.vert ${HOMOGEN_SHADER_DIR}/*.frag)
list(JOIN shaders "|" shader_list)  # a command line cannot hold ";"
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp -DSHADERS=${shader_list}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shaders} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Building the shaders into the lessons" VERBATIM)

add_library(homogen_common STATIC
  camera.cpp captions.cpp cli.cpp compare.cpp context.cpp context_osmesa.cpp context_probe.cpp diagnose.cpp stamp.cpp
  frame.cpp frame_writer.cpp gif.cpp gl.cpp json.cpp layout.cpp lesson.cpp mesh.cpp meshes.cpp offscreen.cpp output.cpp
  png_check.cpp program.cpp renderer.cpp signals.cpp video.cpp view.cpp ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp)
target_include_directories(homogen_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(homogen_common
  PUBLIC $<$<CONFIG:Debug>:HOMOGEN_GL_CHECKS>)
# EGL is linked; GL itself never is: every GL function comes from the backend (gl.hpp).
target_link_libraries(homogen_common
  PUBLIC homogen_math PkgConfig::OIIO nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::EGL PkgConfig::ZLIB Freetype::Freetype GIF::GIF PkgConfig::IMAGEQUANT PkgConfig::FFMPEG
          homogen_warnings)
if(OSMESA_FOUND)
  target_compile_definitions(homogen_common PRIVATE HOMOGEN_HAVE_OSMESA)
  target_link_libraries(homogen_common PRIVATE PkgConfig::OSMESA)
endif()
