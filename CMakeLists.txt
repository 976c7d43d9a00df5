cmake_minimum_required(VERSION 3.25)
project(
  homogen
  VERSION 0.1
  DESCRIPTION "Headless OpenGL lessons on transformations"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "homogen: build out of the source tree, e.g. cmake --preset default")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE
      RelWithDebInfo
      CACHE STRING "" FORCE)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # --json: writes and reads the lessons' numbers
find_package(Freetype REQUIRED) # captions: OIIO 2.4 garbles UTF-8 text (captions.cpp)
find_package(PkgConfig REQUIRED)
# Animated GIFs: libimagequant picks each frame's palette, giflib writes the file
# (OpenImageIO's GIF writer quantises the lessons' colours away; README, Notes).
find_package(GIF 5 REQUIRED)
pkg_check_modules(IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib) # CRCs of a PNG checked before decoding
# MP4 videos (--anim mp4): FFmpeg's libraries, with libx264 (video.hpp).
pkg_check_modules(
  FFMPEG
  REQUIRED
  IMPORTED_TARGET
  libavformat
  libavcodec
  libswscale
  libavutil)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# OpenImageIO through pkg-config: Debian 12's CMake config of it names files of packages
# it does not depend on (/usr/include/opencv4, /usr/bin/iconvert) and fails without them.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO Imath)
# OSMesa left Mesa in 25.1: the backend is built only where the library is found.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
# --live (common/lesson/live.cpp): a window through GLFW (X11 build), its controls through Dear
# ImGui (Debian's static libimgui with its GLFW and OpenGL 3 backends; it needs stb).
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
if("$ENV{CI}" STREQUAL "true" AND NOT OSMESA_FOUND) # its goldens and tests would vanish
  message(FATAL_ERROR "CI: OSMesa (libosmesa6-dev) is missing; setup.sh installs it")
endif()
option(HOMOGEN_TESTS "Build the tests (needs doctest)" ON)
option(HOMOGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOMOGEN_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

# Every homogen target compiles with the same warnings.
add_library(homogen_warnings INTERFACE)
target_compile_options(homogen_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
# The sanitizers ride on the same target, so every homogen target gets them. The first
# report ends the program (no recovery): a test cannot pass past a finding.
# -fno-omit-frame-pointer keeps the fast unwinder's stacks readable through our code.
# HOMOGEN_SANITIZED tells a test that its limits of time and memory do not hold.
if(HOMOGEN_SANITIZE OR HOMOGEN_FUZZ)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(homogen_warnings INTERFACE ${sanitizers})
  target_link_options(homogen_warnings INTERFACE ${sanitizers})
  target_compile_definitions(homogen_warnings INTERFACE HOMOGEN_SANITIZED)
endif()

# The headers most of homogen's files include, compiled once per target that names
# them: with clang-14 that halves the compile time of common/ (docs/performance.md).
set(HOMOGEN_PRECOMPILED
    <algorithm>
    <cmath>
    <filesystem>
    <functional>
    <memory>
    <optional>
    <string>
    <string_view>
    <vector>
    <glm/glm.hpp>
    <nlohmann/json.hpp>)

set(HOMOGEN_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(HOMOGEN_GOLDEN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/golden")
set(HOMOGEN_OUT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/out")
# `programs`: every program `cmake --install` installs, each added by homogen_install, so
# that a build of it (the render preset's, which setup.sh runs) leaves nothing for
# `cmake --install` to miss.
add_custom_target(programs)
function(homogen_install target)
  install(TARGETS ${target}) # into bin/
  add_dependencies(programs ${target})
endfunction()

add_subdirectory(common)
add_subdirectory(lessons)
add_subdirectory(tools/gallery)
add_subdirectory(bench)
add_subdirectory(tools/compare)
if(HOMOGEN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HOMOGEN_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
