#include "lesson.hpp"

#include "context.hpp"
#include "error.hpp"
#include "offscreen.hpp"
#include "output.hpp"
#include "signals.hpp"
#include "slides.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <iostream>

namespace hg {

namespace {

// Maps the unit +y arrow mesh onto the segment from -> to: its columns are t, v = to - from
// (the arrow's +y) and s, with r, s, t the slide's orthonormal basis of v/|v|; t, r, s is
// right-handed, so the arrow is turned, never mirrored.
glm::dmat4 arrow_model(glm::dvec3 from, glm::dvec3 to) {
  const glm::dvec3 v = to - from;
  const slide::Basis basis = slide::orthonormal_basis(v);
  return {glm::dvec4(basis.t, 0), glm::dvec4(v, 0), glm::dvec4(basis.s, 0),
          glm::dvec4(from, 1)};
}

json::Value viewport_json(const Viewport& v) {
  return json::Value::array({v.x, v.y, v.width, v.height});
}

}  // namespace

Frame::Frame(const CommonOptions& common, Viewport scene_area, Renderer& renderer)
    : options(common), scene_(scene_area), renderer_(renderer) {
  camera = look_at({5.6, 3.9, 7.6}, {1.0, 0.55, 0.0}, scene_);
}

void Frame::look_at_points(const std::vector<glm::dvec3>& points, glm::dvec3 from) {
  const int title_band = options.plain ? 0 : int(std::lround(110 * options.height / 720.0));
  camera = hg::look_at_points(points, scene_, from, {0, 1, 0}, 32, title_band);
}

const std::string& Frame::tr(const Text& text) const {
  return options.lang == "hu" ? text.hu : text.en;
}

void Frame::grid(double half_extent) {
  if (options.plain) return;
  std::vector<glm::vec3> points;
  const float e = float(half_extent);
  for (int i = -int(half_extent); i <= int(half_extent); ++i) {
    const float k = float(i);
    points.insert(points.end(), {{k, 0, -e}, {k, 0, e}, {-e, 0, k}, {e, 0, k}});
  }
  lines(std::move(points), glm::vec4(color::grid, 1.0f));
}

void Frame::axes(double length) {
  if (options.plain) return;
  const glm::dvec3 tips[3] = {{length, 0, 0}, {0, length, 0}, {0, 0, length}};
  const glm::vec3 colours[3] = {color::x, color::y, color::z};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    // No name: the reference frame is drawn but is not a lesson object in the JSON.
    draws_.push_back({"",
                      &mesh::arrow(),
                      arrow_model({0, 0, 0}, tips[i]),
                      glm::vec4(colours[i], 1.0f),
                      nullptr,
                      {},
                      camera});
    label(tips[i] * 1.1, names[i], colours[i]);
  }
}

void Frame::draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
                 glm::vec3 colour) {
  draws_.push_back({name, &mesh, model, glm::vec4(colour, 1.0f), nullptr, {}, camera});
}

void Frame::draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
                 glm::vec3 colour, const Program& program,
                 std::function<void(const Program&)> uniforms) {
  draws_.push_back(
      {name, &mesh, model, glm::vec4(colour, 1.0f), &program, std::move(uniforms), camera});
}

const Mesh& Frame::mesh(Mesh built) {
  built.finish();
  return meshes_.emplace_back(std::move(built));
}

const Program& Frame::program(const std::string& vertex_file,
                              const std::string& fragment_file) {
  return renderer_.program(vertex_file, fragment_file);
}

void Frame::ghost(const std::string& name, const Mesh& mesh, const glm::dmat4& model) {
  draws_.push_back({name, &mesh, model, glm::vec4(color::ghost, 0.28f), nullptr, {}, camera});
}

void Frame::arrow(const std::string& name, glm::dvec3 from, glm::dvec3 to, glm::vec3 colour) {
  if (glm::length(to - from) < 1e-9) return;  // a zero vector has no arrow
  draw(name, mesh::arrow(), arrow_model(from, to), colour);
}

void Frame::lines(std::vector<glm::vec3> points, glm::vec4 colour) {
  line_sets_.push_back({std::move(points), colour, camera});
}

void Frame::matrix(const std::string& key, const Text& label, const glm::dmat4& m) {
  panel_.push_back({tr(label), true, m, glm::vec3(0.0f)});
  value(key, json::rows(m));
}

void Frame::value(const std::string& key, json::Value v) { values_[key] = std::move(v); }

void Frame::note(const std::string& text, glm::vec3 colour) {
  panel_.push_back({text, false, glm::dmat4(1.0), colour});
}

void Frame::label(glm::dvec3 world, const std::string& text, glm::vec3 colour) {
  if (options.plain) return;
  const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(world, 1.0);
  if (clip.w <= 0) return;  // behind the camera
  const Viewport& v = camera.viewport;
  const glm::dvec3 window = slide::ndc_to_window(glm::dvec3(clip) / clip.w, v.x, v.y, v.width,
                                                 v.height);  // slide: viewport mapping
  labels_.push_back({{window.x, options.height - window.y}, text, colour});  // image rows
}

void Frame::heading(const Viewport& view, const std::string& text, glm::vec3 colour) {
  if (options.plain) return;
  const double scale = options.height / 720.0;  // as the captions scale
  // At the left edge of the view; below the lesson title and formula if the view reaches
  // the top of the image.
  const double top = options.height - (view.y + view.height);
  labels_.push_back({{view.x + 26 * scale, top + (top < 1 ? 140 : 34) * scale}, text, colour});
}

json::Value Frame::to_json() const {
  json::Value objects = json::Value::array();
  for (const Draw& d : draws_) {
    if (d.name.empty()) continue;
    objects.push_back(json::Value::object(
        {{"name", d.name},
         {"model", json::rows(d.model)},
         {"view", json::rows(d.camera.view)},
         {"projection", json::rows(d.camera.projection)},
         {"viewport", viewport_json(d.camera.viewport)},
         {"aabb",
          json::Value::array({json::vec(d.mesh->aabb_min), json::vec(d.mesh->aabb_max)})}}));
  }
  return json::Value::object(
      {{"index", index}, {"t", t}, {"objects", std::move(objects)}, {"values", values_}});
}

void Frame::render() const {
  renderer_.clear();
  for (const Lines& l : line_sets_) renderer_.lines(l.points, l.camera, l.colour);
  // Opaque objects first; ghosts after them, so what is behind a ghost shows through.
  for (bool translucent : {false, true})
    for (const Draw& d : draws_)
      if ((d.tint.a < 1.0f) == translucent)
        renderer_.draw(*d.mesh, d.model, d.camera, d.tint, d.program, d.uniforms);
}

Lesson::Lesson(LessonInfo info) : CommandLine(info.id, info.summary), info_(std::move(info)) {}

namespace {

// What the run writes: a still, or an animation's GIF (first) and frames folder; the JSON.
OutputPlan plan_outputs(const CommonOptions& options) {
  OutputPlan plan;
  if (options.frames >= 2) {
    const std::filesystem::path stem = options.out.parent_path() / options.out.stem();
    plan.files.push_back({"--out", stem.string() + ".gif"});
    plan.frames = OutputPath{"--out", stem};
  } else {
    plan.files.push_back({"--out", options.out});
  }
  if (options.json) plan.files.push_back({"--json", *options.json});
  if (options.out_is_default) plan.may_create = options.out.parent_path();
  return plan;
}

}  // namespace

int Lesson::run(int argc, char** argv, const std::function<void(Frame&)>& draw) {
  signals::install(info_.id.c_str());
  const auto fail = [this](Exit code, const char* what) {  // one line, then the exit code
    std::cerr << info_.id << ": " << one_line(what) << "\n";
    return int(code);
  };
  try {
    const CommonOptions options = parse(argc, argv);
    if (options.help) return 0;
    for (const auto& rule : checks_) rule();

    // Every output is checked and reserved before any work: a bad path fails fast and
    // touches nothing; a failure later removes what was reserved.
    const OutputPlan plan = plan_outputs(options);
    Outputs outputs(plan);
    const bool animated = plan.frames.has_value();

    GLContext context(options.backend, options.device);
    int samples = options.samples;
    if (!options.samples_given) samples = std::min(samples, max_samples());
    Offscreen target(options.width, options.height, samples);
    Renderer renderer;

    const int panel = options.plain ? 0 : panel_width(options.width, options.height);
    const Viewport scene{0, 0, options.width - panel, options.height};
    std::optional<Outputs::Gif> gif;
    if (animated) gif.emplace(outputs.gif(plan.files[0].path, options.fps));
    json::Value frames_json = json::Value::array();
    for (int k = 0; k < options.frames; ++k) {
      Frame frame(options, scene, renderer);
      frame.index = k;
      frame.animated = animated;
      frame.t = animated ? double(k) / (options.frames - 1) : 1.0;
      draw(frame);

      target.bind();
      frame.render();
      OIIO::ImageBuf image = target.read_rgb();
      if (!options.plain) {
        // "01  Translation": the lesson's number, then its title.
        const Caption caption{info_.id.substr(0, 2) + "  " + frame.tr(info_.title),
                              frame.tr(info_.formula), frame.panel_, frame.labels_};
        draw_caption(image, caption);
      }
      if (animated) {
        outputs.write_frame(k, image);
        gif->add(image);
      } else {
        outputs.write_png(options.out, image);
      }
      frames_json.push_back(frame.to_json());
    }
    if (gif) gif->close();

    if (options.json) {
      const json::Value document = json::Value::object(
          {{"lesson", info_.id},
           {"renderer", json::Value::object({{"backend", context.backend_name()},
                                             {"gl_renderer", context.gl_renderer()},
                                             {"gl_version", context.gl_version()}})},
           {"size", json::Value::array({options.width, options.height})},
           {"samples", samples},
           {"frames", std::move(frames_json)}});
      outputs.write_text(*options.json, json::dump(document));
    }
    outputs.commit();
    return 0;
  } catch (const Error& e) {
    return fail(e.code, e.what());
  } catch (const std::invalid_argument& e) {  // the slide math rejects these values
    return fail(Exit::usage, e.what());
  } catch (const std::domain_error& e) {  // e.g. a singular matrix from the options
    return fail(Exit::usage, e.what());
  } catch (const std::bad_alloc&) {
    return fail(Exit::resource, "out of memory");
  } catch (const std::exception& e) {
    return fail(Exit::resource, e.what());
  }
}

}  // namespace hg
