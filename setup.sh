#!/bin/sh
# Installs the Debian 12 packages homogen needs (only those missing; as root or through
# sudo), then builds every lesson and renders its still and animation into out/.
#   ./setup.sh                 install, build, render
#   ./setup.sh --install-only  install only (what CI runs before the tests)
set -eu
cd "$(dirname "$0")"

# clang-14 builds homogen (every preset names it); g++ is the system's c++ for anything
# built without a preset (the benchmark's reference program, docs/performance.md).
packages="cmake ninja-build clang-14 g++ pkg-config
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libosmesa6-dev
  libglm-dev libopenimageio-dev libfreetype-dev fonts-dejavu-core doctest-dev"
# nlohmann/json writes and parses the --json files (escaping, exact numbers, strictness).
packages="$packages nlohmann-json3-dev"
# Animated GIFs: libimagequant chooses each frame's palette, giflib writes the file.
packages="$packages libimagequant-dev libgif-dev"
# A PNG's chunks and CRCs are checked with zlib before OpenImageIO decodes it (libpng
# would print errors of its own).
packages="$packages zlib1g-dev"
# --live: a window through GLFW (X11), its controls through Dear ImGui (which needs stb);
# its tests run under Xvfb and press keys with xdotool.
# (libx11-dev: the test's close_window, a window manager's close request.)
packages="$packages libglfw3-dev libimgui-dev libstb-dev xvfb xauth xdotool libx11-dev"
# MP4 videos (--anim mp4): FFmpeg's libraries; Debian's libavcodec encodes with libx264.
packages="$packages libavformat-dev libavcodec-dev libswscale-dev libavutil-dev"
# The asan preset (CI): libclang-rt-14-dev holds clang's sanitizer and libFuzzer runtimes
# (libclang_rt.asan, ubsan, fuzzer), which clang-14 pulls in only as a recommendation,
# skipped by --no-install-recommends; llvm-14 has llvm-symbolizer-14, which names a
# report's functions and lines, and without which the runtime warns on stderr.
packages="$packages libclang-rt-14-dev llvm-14"
# The `format` test: clang-format-14 and cmake-format over the files git tracks.
packages="$packages clang-format-14 cmake-format git"
# The `browser` test: headless Chromium opens the gallery (out/index.html) as a
# lecturer's browser would, and shows what it loaded.
packages="$packages chromium"

missing=""
for p in $packages; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing="$missing $p"
done
if [ -n "$missing" ]; then
  as_root=""
  [ "$(id -u)" = 0 ] || as_root=sudo
  echo "setup: installing$missing"
  $as_root apt-get update -q
  DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -q --no-install-recommends $missing
fi

[ "${1:-}" = --install-only ] && exit 0
cmake --workflow --preset render
echo "setup: every lesson is in out/; the gallery is out/index.html (out/index.hu.html)"
