// view.cpp: views: splits, cameras, the reference frame, draws, labels, headings.
#include "draw/view.hpp"

#include "draw/meshes.hpp"
#include "math/slides.hpp"

#include <algorithm>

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

}  // namespace

View::View(Canvas& canvas) : View(canvas, canvas.layout.scene(), canvas.layout.band(), 0) {}

View::View(Canvas& canvas, Viewport area, int band, int heading)
    : canvas_(&canvas), area_(area), band_(band), heading_(heading) {
  look_at({5.6, 3.9, 7.6}, {1.0, 0.55, 0.0});
}

std::vector<View> View::grid(int rows, int columns) const {
  // The rows share the height below the caption band equally; the top row also owns the
  // band's rows above it (its camera frames its subject below them).
  const int below_band = area_.height - band_;
  const int w = area_.width / columns, h = below_band / rows;
  std::vector<View> views;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      // Row 0 is the top one; GL's y runs up from the bottom.
      const int band = i == 0 ? band_ : 0;
      const Viewport part{area_.x + j * w, area_.y + below_band - (i + 1) * h, w, h + band};
      views.push_back(View(*canvas_, part, band, canvas_->layout.heading()));
    }
  return views;
}

void View::look_at(glm::dvec3 eye, glm::dvec3 center, double fovy_degrees, glm::dvec3 up) {
  camera = hg::look_at(eye, center, area_, top_margin(), fovy_degrees, up);
}

void View::fit(const std::vector<glm::dvec3>& points, const Fit& how) {
  camera = hg::fit(points, area_, top_margin(), how);
}

void View::through(const glm::dmat4& V, const glm::dmat4& P, double aspect) {
  // The room below the heading, less a little at the bottom edge of the image.
  const int pad = canvas_->layout.heading() / 3;
  const int room_w = area_.width, room_h = area_.height - top_margin() - pad;
  const int w = std::min(room_w, int(room_h * aspect)), h = int(w / aspect);
  camera = {V, P, {area_.x + (room_w - w) / 2, area_.y + pad + (room_h - h) / 2, w, h}};
}

View View::on_top() const {
  View v = *this;
  v.on_top_ = true;
  return v;
}

void View::ground(double half_extent) {
  if (plain()) return;
  std::vector<glm::vec3> points;
  const float e = float(half_extent);
  for (int i = -int(half_extent); i <= int(half_extent); ++i) {
    const float k = float(i);
    points.insert(points.end(), {{k, 0, -e}, {k, 0, e}, {-e, 0, k}, {e, 0, k}});
  }
  lines(std::move(points), glm::vec4(color::grid, 1.0f), true);
}

void View::axes(double length) {
  if (plain()) return;
  const glm::dvec3 tips[3] = {{length, 0, 0}, {0, length, 0}, {0, 0, length}};
  const glm::vec3 colours[3] = {color::x, color::y, color::z};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    // No name: the reference frame is drawn but is not a lesson object in the JSON.
    draw("", mesh::arrow(), arrow_model({0, 0, 0}, tips[i]), colours[i]);
    label(tips[i], names[i], colours[i]);
  }
}

void View::draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
                glm::vec3 colour) {
  record(name, mesh, model, glm::vec4(colour, 1.0f), nullptr, {}, std::nullopt);
}

void View::draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
                glm::vec3 colour, const Program& program,
                std::function<void(const Program&)> uniforms,
                std::optional<std::array<glm::dvec3, 2>> bounds) {
  record(name, mesh, model, glm::vec4(colour, 1.0f), &program, std::move(uniforms), bounds);
}

void View::ghost(const std::string& name, const Mesh& mesh, const glm::dmat4& model) {
  record(name, mesh, model, glm::vec4(color::ghost, 0.28f), nullptr, {}, std::nullopt);
}

void View::record(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
                  glm::vec4 tint, const Program* program,
                  std::function<void(const Program&)> uniforms,
                  std::optional<std::array<glm::dvec3, 2>> bounds) {
  const auto [lo, hi] =
      bounds.value_or(std::array<glm::dvec3, 2>{mesh.aabb_min, mesh.aabb_max});
  canvas_->draws.push_back(
      {name, &mesh, model, tint, program, std::move(uniforms), camera, on_top_, lo, hi});
}

void View::path(const std::string& name, const std::vector<glm::vec3>& points,
                const Stroke& how) {
  draw(name, canvas_->meshes.emplace_back(stroke(points, how)), glm::dmat4(1.0), color::white);
}

void View::arrow(const std::string& name, glm::dvec3 from, glm::dvec3 to, glm::vec3 colour) {
  if (glm::length(to - from) < 1e-9) return;  // a zero vector has no arrow
  draw(name, mesh::arrow(), arrow_model(from, to), colour);
}

void View::lines(std::vector<glm::vec3> points, glm::vec4 colour, bool guide) {
  canvas_->lines.push_back({std::move(points), colour, camera, guide});
}

void View::border(glm::vec3 colour) {
  if (plain()) return;
  // The square [−1, 1]² of normalised device coordinates, drawn straight in NDC.
  const Camera camera_before = camera;
  camera = {glm::dmat4(1.0), glm::dmat4(1.0), camera.viewport};
  lines({{-1, -1, 0},
         {1, -1, 0},
         {1, -1, 0},
         {1, 1, 0},
         {1, 1, 0},
         {-1, 1, 0},
         {-1, 1, 0},
         {-1, -1, 0}},
        glm::vec4(colour, 1));
  camera = camera_before;
}

std::optional<glm::dvec2> View::project(glm::dvec3 world) const {
  const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(world, 1.0);
  if (clip.w <= 0) return std::nullopt;  // behind the camera
  const Viewport& v = camera.viewport;
  const glm::dvec3 window = slide::ndc_to_window(glm::dvec3(clip) / clip.w, v.x, v.y, v.width,
                                                 v.height);          // slide: viewport mapping
  return glm::dvec2(window.x, canvas_->layout.height() - window.y);  // image rows run down
}

void View::label(glm::dvec3 world, const Text& text, glm::vec3 colour) {
  if (plain()) return;
  const std::optional<glm::dvec2> pixel = project(world);
  if (!pixel) return;
  const glm::dvec2 centre{area_.x + area_.width / 2.0,
                          canvas_->layout.height() - (area_.y + area_.height / 2.0)};
  canvas_->labels.push_back({*pixel, translate(text), colour, false, centre});
}

void View::heading(const Text& text, glm::vec3 colour) {
  if (plain()) return;
  const Layout& layout = canvas_->layout;
  const int top = layout.height() - (area_.y + area_.height);  // the view's top row
  canvas_->labels.push_back({{area_.x + layout.margin(), layout.heading_baseline(top, band_)},
                             translate(text),
                             colour,
                             true});
}

std::vector<glm::vec3> cube_edges(const glm::dmat4& to) {
  const auto corner = [](int c) {  // corner bits: x, y, z
    return glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
  };
  std::vector<glm::vec3> points;
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit))
        for (int c : {a, a | bit})
          points.push_back(glm::vec3(slide::transform_point(to, corner(c))));
  return points;
}

std::vector<glm::vec3> circle_edges(glm::dvec3 n, double r) {
  const slide::Basis b = slide::orthonormal_basis(n);
  std::vector<glm::vec3> points;
  for (int k = 0; k < 192; ++k) {
    const double a = glm::pi<double>() * ((k + 1) / 2) / 48;  // k = 2e, 2e + 1: e → e + 1
    points.push_back(glm::vec3(r * (std::cos(a) * b.s + std::sin(a) * b.t)));
  }
  return points;
}

}  // namespace hg
