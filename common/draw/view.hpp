// A view: a part of the image with its own camera, heading and draws. A frame is one view
// over the whole scene; a lesson that shows two things side by side asks it for columns,
// rows or a grid and draws into each, e.g.
//   auto [left, right] = frame.columns<2>();
//   left.heading({"rigid", "merev"});
//   left.fit(points);
//   left.draw("skin", skin, M);
// Every split and margin comes from the Layout: a view that reaches the top of the image
// keeps its subject below the caption band, and a split view keeps room for its heading.
#pragma once

#include "base/text.hpp"
#include "draw/arc_path.hpp"  // Stroke: how View::path draws
#include "draw/camera.hpp"
#include "draw/captions.hpp"
#include "draw/layout.hpp"
#include "draw/mesh.hpp"
#include "draw/palette.hpp"
#include "gl/program.hpp"

#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hg {

// What a frame's views record, to be drawn once the lesson's draw function returns.
struct Canvas {
  struct Draw {
    std::string name;  // empty: drawn, but not a lesson object (the axes)
    const Mesh* mesh;
    glm::dmat4 model;
    glm::vec4 tint;
    const Program* program;  // null: the lit program
    std::function<void(const Program&)> uniforms;
    Camera camera;
    bool on_top;                    // drawn over everything else (View::on_top)
    glm::dvec3 aabb_min, aabb_max;  // the object's bounds as drawn, in model space
  };
  struct Lines {
    std::vector<glm::vec3> points;
    glm::vec4 colour;
    Camera camera;
    bool guide;  // the ground grid: labels may lie over it, as over the background
  };

  Canvas(Layout image, std::string language) : layout(image), lang(std::move(language)) {}

  Layout layout;
  std::string lang;         // "en" or "hu"
  std::vector<Draw> draws;  // opaque and ghost objects, in the order drawn
  std::deque<Mesh> meshes;  // the frame's own meshes (stable addresses)
  std::vector<Lines> lines;
  std::vector<Label> labels;
};

class View {
 public:
  Camera camera;  // the camera the next draws use: point it with look_at or fit, or set it

  bool plain() const { return canvas_->layout.plain(); }  // --plain: objects only
  const std::string& translate(const Text& text) const { return text.in(canvas_->lang); }

  // Splits the view into n equal columns (left to right), rows (top to bottom) or a grid
  // (row by row). Each part gets the lessons' default camera and room for a heading.
  std::vector<View> columns(int n) const { return grid(1, n); }
  std::vector<View> rows(int n) const { return grid(n, 1); }
  std::vector<View> grid(int rows, int columns) const;
  template <int N>
  std::array<View, N> columns() const {
    return first<N>(columns(N));
  }
  template <int N>
  std::array<View, N> rows() const {
    return first<N>(rows(N));
  }
  template <int Rows, int Columns>  // auto [a, b, c, d] = frame.grid<2, 2>();
  std::array<View, Rows * Columns> grid() const {
    return first<Rows * Columns>(grid(Rows, Columns));
  }

  // The camera at `eye` looking at `center`, with vertical field fovy, its subject below
  // the caption band and the heading.
  void look_at(glm::dvec3 eye, glm::dvec3 center, double fovy_degrees = 32,
               glm::dvec3 up = {0, 1, 0});
  // The camera that keeps every point in view (see hg::fit), below band and heading.
  void fit(const std::vector<glm::dvec3>& points, const Fit& how = {});
  // A camera of the lesson's own (a view V and projection P of the slide), on a screen of
  // width/height `aspect`, as large as fits below the heading and centred.
  void through(const glm::dmat4& V, const glm::dmat4& P, double aspect);

  // The same view, drawing over everything else (an x-ray: bones over their skin).
  View on_top() const;

  // The reference frame (skipped with --plain): ground grid on y = 0, RGB axes x y z.
  void ground(double half_extent = 4);
  void axes(double length = 1.6);

  // A lesson object, lit; recorded in the JSON with its matrices, viewport and bounds. The
  // default model: the mesh where it was built (a mesh built in world space).
  void draw(const std::string& name, const Mesh& mesh,
            const glm::dmat4& model = glm::dmat4(1.0), glm::vec3 colour = color::object);
  // The same with a lesson's own program; `uniforms` sets its extra uniforms just before
  // the draw (objects are drawn after the lesson's draw function returns: capture by
  // value). Where the program moves the vertices (skinning), `bounds` gives the min and
  // max corners of the object as drawn, in model space, for the JSON; default, the mesh's.
  void draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
            glm::vec3 colour, const Program& program,
            std::function<void(const Program&)> uniforms,
            std::optional<std::array<glm::dvec3, 2>> bounds = std::nullopt);
  // The untransformed object: translucent grey, drawn after the opaque objects.
  void ghost(const std::string& name, const Mesh& mesh, const glm::dmat4& model);
  // A path through world points drawn as `how` says (hg::stroke), as a lesson object
  // (none when `name` is empty): the way a point goes, an arc, a thin arrow.
  void path(const std::string& name, const std::vector<glm::vec3>& points, const Stroke& how);
  // An arrow from `from` to `to` (a vector of the slide), as a lesson object.
  void arrow(const std::string& name, glm::dvec3 from, glm::dvec3 to, glm::vec3 colour);
  // Line segments between consecutive pairs of world points (no lighting, not in JSON);
  // labels keep off them as off objects, unless they are a `guide` like the ground grid.
  void lines(std::vector<glm::vec3> points, glm::vec4 colour, bool guide = false);
  // The border of the camera's viewport: the screen a camera of the lesson's draws on
  // (skipped with --plain).
  void border(glm::vec3 colour);

  // Where a world point lies on the image, in pixels from its top-left corner, through
  // this view's camera; none behind the camera.
  std::optional<glm::dvec2> project(glm::dvec3 world) const;

  // Text beside a world point, clear of other text and of the drawn objects (Label), and
  // the view's heading in its top-left corner (both skipped with --plain). The point is
  // what the label names: the label finds its own place around it.
  void label(glm::dvec3 world, const Text& text, glm::vec3 colour = color::text);
  void heading(const Text& text, glm::vec3 colour = color::text);

 protected:
  explicit View(Canvas& canvas);

 private:
  View(Canvas& canvas, Viewport area, int band, int heading);

  template <int N>
  static std::array<View, N> first(const std::vector<View>& views) {
    return [&]<size_t... I>(std::index_sequence<I...>) {
      return std::array<View, N>{views[I]...};
    }
    (std::make_index_sequence<N>());
  }
  int top_margin() const { return band_ + heading_; }  // kept clear of the subject
  // Every object drawn: with this view's camera, into the canvas (bounds: the mesh's own
  // when not given).
  void record(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
              glm::vec4 tint, const Program* program,
              std::function<void(const Program&)> uniforms,
              std::optional<std::array<glm::dvec3, 2>> bounds);

  Canvas* canvas_;
  Viewport area_;    // the part of the image this view owns
  int band_ = 0;     // the caption band's share of its top rows
  int heading_ = 0;  // room for its heading, below the band
  bool on_top_ = false;
};

// The 12 edges of the cube [−1,1]³ mapped by `to` (and divided by w), as the point pairs
// View::lines draws: with to = V⁻¹ P⁻¹, the view volume of a camera in world space.
std::vector<glm::vec3> cube_edges(const glm::dmat4& to);
// A circle of radius r about the origin, perpendicular to n, as View::lines point pairs
// (96 segments): a sphere's outline seen from n, a great circle with normal n.
std::vector<glm::vec3> circle_edges(glm::dvec3 n, double r);

}  // namespace hg
