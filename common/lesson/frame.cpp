// frame.cpp: one frame: its views, panel and values, rendered and written as JSON.
#include "lesson/frame.hpp"

namespace hg {

Frame::Frame(const CommonOptions& common, int frame, bool animation, Renderer& renderer)
    : detail::FrameCanvas{Canvas(Layout(common.width, common.height, common.plain),
                                 common.lang)},
      View(canvas),
      options(common),
      index(frame),
      animated(animation || common.progress.has_value()),
      progress(common.progress ? *common.progress
               : animation     ? double(frame) / (common.frames - 1)
                               : 1.0),
      renderer_(renderer) {}

const Mesh& Frame::mesh(Mesh built) {
  built.finish();
  return canvas.meshes.emplace_back(std::move(built));
}

const Program& Frame::program(const std::string& vertex_file,
                              const std::string& fragment_file) {
  return renderer_.program(vertex_file, fragment_file);
}

void Frame::matrix(const std::string& key, const Text& label, const glm::dmat4& m) {
  panel_.push_back({translate(label), true, m, color::text});
  value(key, json::rows(m));
}

void Frame::matrix(const std::string& key, const Text& label, const glm::dmat3& m) {
  panel_.push_back({translate(label), true, glm::dmat4(m), color::text, 3});
  value(key, json::rows(m));
}

void Frame::value(const std::string& key, json::Value v) { values_[key] = std::move(v); }

void Frame::values(const json::Value& object) {
  for (const auto& [key, v] : object.items()) value(key, v);
}

void Frame::quat(const std::string& key, const Text& label, const slide::Quat& q,
                 glm::vec3 colour) {
  note(label + format_quat(q), colour);
  value(key, json::quat(q));
}

void Frame::point(const std::string& key, const Text& label, const glm::dvec3& p,
                  glm::vec3 colour) {
  note(label + format_vector(slide::point(p)), colour);
  value(key, json::vec(p));
}

void Frame::vector(const std::string& key, const Text& label, const glm::dvec4& v,
                   glm::vec3 colour) {
  note(label + format_vector(v), colour);
  value(key, json::vec(v));
}

void Frame::note(const Text& text, glm::vec3 colour) {
  panel_.push_back({translate(text), false, glm::dmat4(1.0), colour});
}

json::Value Frame::to_json() const {
  auto viewport = [](const Viewport& v) {
    return json::Value::array({v.x, v.y, v.width, v.height});
  };
  json::Value objects = json::Value::array();
  for (const Canvas::Draw& d : canvas.draws) {
    if (d.name.empty()) continue;
    objects.push_back(json::Value::object(
        {{"name", d.name},
         {"model", json::rows(d.model)},
         {"view", json::rows(d.camera.view)},
         {"projection", json::rows(d.camera.projection)},
         {"viewport", viewport(d.camera.viewport)},
         {"aabb", json::Value::array({json::vec(d.aabb_min), json::vec(d.aabb_max)})}}));
  }
  return json::Value::object({{"index", index},
                              {"progress", progress},
                              {"objects", std::move(objects)},
                              {"values", values_}});
}

void Frame::render() const {
  renderer_.clear();
  for (const Canvas::Lines& l : canvas.lines)
    renderer_.lines(l.points, l.camera, l.colour, !l.guide);
  // Opaque objects first; ghosts after them, so what is behind a ghost shows through; the
  // x-ray draws last, over everything.
  auto pass = [&](auto wanted) {
    for (const Canvas::Draw& d : canvas.draws)
      if (wanted(d))
        renderer_.draw(*d.mesh, d.model, d.camera, d.tint, d.program, d.uniforms, d.on_top);
  };
  pass([](const Canvas::Draw& d) { return !d.on_top && d.tint.a == 1.0f; });
  pass([](const Canvas::Draw& d) { return !d.on_top && d.tint.a < 1.0f; });
  pass([](const Canvas::Draw& d) { return d.on_top; });
}

}  // namespace hg
