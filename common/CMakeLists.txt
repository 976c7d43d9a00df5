# homogen_common: the one shared library of the lessons (context, GL, target, images,
# captions, command line, meshes, shader programs, cameras, renderer, outputs).
# homogen_math: the slides' formulas, no GL. The encoders: a module of their own, below.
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
  camera.cpp captions.cpp cli.cpp context.cpp context_osmesa.cpp context_probe.cpp diagnose.cpp encoders.cpp
  frame.cpp frame_writer.cpp gl.cpp json.cpp layout.cpp lesson.cpp mesh.cpp meshes.cpp offscreen.cpp output.cpp
  live.cpp png_check.cpp program.cpp renderer.cpp signals.cpp stamp.cpp view.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shaders.cpp)
target_include_directories(homogen_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(homogen_common
  PUBLIC $<$<CONFIG:Debug>:HOMOGEN_GL_CHECKS>)
# EGL is linked; GL itself never is: every GL function comes from the backend (gl.hpp).
# OpenImageIO and FFmpeg are not linked either: the encoders are a module (encoders.hpp).
find_package(Threads REQUIRED)
target_link_libraries(homogen_common
  PUBLIC homogen_math nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::EGL PkgConfig::ZLIB Freetype::Freetype Threads::Threads ${CMAKE_DL_LIBS}
          PkgConfig::IMGUI PkgConfig::GLFW homogen_warnings)
if(OSMESA_FOUND)
  # Its header only: libOSMesa is opened when the backend is tried (context_osmesa.cpp).
  target_compile_definitions(homogen_common PRIVATE HOMOGEN_HAVE_OSMESA)
  target_include_directories(homogen_common PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()

# The encoders, on OpenImageIO (PNG), giflib with libimagequant (GIF) and FFmpeg (MP4):
# homogen_encoding for the tests of the encoders themselves, and the module
# homogen-encoders.so that a lesson opens (encoders.hpp), at ../lib/homogen/ from the
# lessons' folder here as where they are installed.
add_library(homogen_encoding STATIC gif.cpp png.cpp video.cpp)
set_target_properties(homogen_encoding PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(homogen_encoding PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(homogen_encoding
  PRIVATE PkgConfig::OIIO GIF::GIF PkgConfig::IMAGEQUANT PkgConfig::FFMPEG homogen_warnings)
add_library(homogen-encoders MODULE encoders_module.cpp)
set_target_properties(homogen-encoders PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/homogen)
target_link_libraries(homogen-encoders PRIVATE homogen_encoding homogen_warnings)
install(TARGETS homogen-encoders LIBRARY DESTINATION lib/homogen)
add_dependencies(programs homogen-encoders)

# Two images compared as the golden tests do (homogen-compare, tests/golden), on OpenImageIO.
add_library(homogen_compare STATIC compare.cpp)
target_link_libraries(homogen_compare PUBLIC homogen_common PkgConfig::OIIO PRIVATE homogen_warnings)
