// Where a lesson frame's time goes, at the lessons' default size: GL draw + MSAA resolve
// + readback, captions, PNG encoding, GIF encoding. Prints milliseconds per frame.
//   bench [--size WxH] [--frames N] [--backend B]
// Wall-clock timing is fine here; the lessons themselves never read a clock.
#include "captions.hpp"
#include "cli.hpp"
#include "context.hpp"
#include "gl.hpp"
#include "meshes.hpp"
#include "offscreen.hpp"
#include "output.hpp"
#include "renderer.hpp"
#include "slides.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    hg::CommandLine cli("bench", "time the stages of a lesson frame");
    const hg::CommonOptions options = cli.parse(argc, argv);
    if (options.help) return 0;
    const int frames = std::max(options.frames, 20);

    hg::GLContext context(options.backend, options.device);
    hg::Offscreen target(options.width, options.height, std::min(4, hg::max_samples()));
    hg::Renderer renderer;
    const hg::Viewport view{0, 0, options.width, options.height};
    const hg::Camera camera = hg::look_at({5.6, 3.9, 7.6}, {1.0, 0.55, 0.0}, view);

    // Written as a lesson writes, but never committed: the temporaries vanish at the end.
    hg::Outputs scratch(
        {{{"bench", "bench.gif"}}, hg::OutputPath{"bench", "bench-frames"}, {}});
    hg::Outputs::Animation gif = scratch.animation("bench.gif", 30);
    double draw_ms = 0, caption_ms = 0, png_ms = 0, gif_ms = 0;
    for (int k = 0; k < frames; ++k) {
      auto start = Clock::now();
      target.bind();
      glClearColor(1, 1, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      for (int i = 0; i < 9; ++i)
        renderer.draw(hg::mesh::airplane(),
                      slide::T({i % 3 * 1.5, 0.5, i / 3 * -1.5}) * slide::Ry(0.1 * k), camera,
                      glm::vec4(1.0f));
      OIIO::ImageBuf image = target.read_rgb();
      draw_ms += ms_since(start);

      start = Clock::now();
      hg::Caption caption{"00  Benchmark", "p' = M p", {}, {}};
      caption.panel.push_back({"M =", true, slide::Ry(0.1 * k), glm::vec3(0.0f)});
      caption.panel.push_back({"M^-1 =", true, slide::Ry(-0.1 * k), glm::vec3(0.0f)});
      hg::draw_caption(image, caption);
      caption_ms += ms_since(start);

      start = Clock::now();
      scratch.write_frame(k, image);
      png_ms += ms_since(start);

      start = Clock::now();
      gif.add(image);
      gif_ms += ms_since(start);
    }
    gif.close();
    std::printf("%s, %dx%d, %d frames, %s\n", context.gl_renderer().c_str(), options.width,
                options.height, frames, context.backend_name().c_str());
    std::printf(
        "ms per frame: draw+resolve+readback %.1f | captions %.1f | PNG %.1f | GIF %.1f\n",
        draw_ms / frames, caption_ms / frames, png_ms / frames, gif_ms / frames);
    return 0;
  } catch (const hg::Error& e) {
    std::cerr << "bench: " << e.what() << "\n";
    return int(e.code);
  }
}
