// The skeleton every lesson shares: options, then for each frame "build the transforms,
// draw", then save. A lesson's main() declares its options and passes a draw function to
// Lesson::run, which owns the context, the render target, captions, images and JSON.
#pragma once

#include "captions.hpp"
#include "cli.hpp"
#include "json.hpp"
#include "meshes.hpp"
#include "palette.hpp"
#include "renderer.hpp"

#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace hg {

// A caption in the two languages of the course.
struct Text {
  std::string en, hu;
};

struct LessonInfo {
  std::string id;       // "01_translation": executable, default output and JSON name
  Text title;           // "Translation" / "Eltolás"
  Text formula;         // the slide formula in plain text, shown under the title
  std::string summary;  // one line for --help
};

// One frame being built: what the lesson draws and the numbers behind it.
class Frame {
 public:
  int index = 0;          // frame number
  double t = 1.0;         // animation parameter k/(N-1); 1 for a still
  bool animated = false;  // --frames >= 2
  const CommonOptions& options;
  Camera camera;  // the view the next draws use; lessons may replace it

  Frame(const CommonOptions& common, Viewport scene_area, Renderer& renderer);

  // The part of the image the 3D view may use (all of it with --plain), GL convention.
  Viewport scene() const { return scene_; }
  const std::string& tr(const Text& text) const;

  // Points the camera so that every point is in the picture, clear of the title and
  // formula (see look_at_points).
  void look_at_points(const std::vector<glm::dvec3>& points,
                      glm::dvec3 from = {4.6, 3.35, 7.6});

  // The reference frame (skipped with --plain): ground grid on y = 0, RGB axes x y z.
  void grid(double half_extent = 4);
  void axes(double length = 1.6);

  // A lesson object, lit; recorded in the JSON with its matrices and viewport.
  void draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
            glm::vec3 colour = color::object);
  // The same with a lesson's own program; `uniforms` sets its extra uniforms just before
  // the draw (objects are drawn after the lesson's draw function returns: capture by value).
  void draw(const std::string& name, const Mesh& mesh, const glm::dmat4& model,
            glm::vec3 colour, const Program& program,
            std::function<void(const Program&)> uniforms);
  // A mesh built for this frame (a path that grows, a bent skin), kept until the frame
  // is drawn: draw it through the returned reference.
  const Mesh& mesh(Mesh built);
  // A program from two files in shaders/, compiled once per run.
  const Program& program(const std::string& vertex_file, const std::string& fragment_file);
  // The untransformed object: translucent grey, drawn after the opaque objects.
  void ghost(const std::string& name, const Mesh& mesh, const glm::dmat4& model);
  // An arrow from `from` to `to` (a vector of the slide), as a lesson object.
  void arrow(const std::string& name, glm::dvec3 from, glm::dvec3 to, glm::vec3 colour);
  // Line segments between consecutive pairs of world points (no lighting, not in JSON).
  void lines(std::vector<glm::vec3> points, glm::vec4 colour);

  // The panel (skipped with --plain) and the JSON "values".
  void matrix(const std::string& key, const Text& label, const glm::dmat4& m);
  void value(const std::string& key, json::Value v);
  void note(const std::string& text, glm::vec3 colour = glm::vec3(0.0f));
  // Text at a projected world point (skipped with --plain).
  void label(glm::dvec3 world, const std::string& text, glm::vec3 colour = color::text);
  // A heading in the top-left corner of a view, e.g. "orthographic" over a side-by-side
  // panel (skipped with --plain).
  void heading(const Viewport& view, const std::string& text, glm::vec3 colour = color::text);

 private:
  friend class Lesson;  // runs the frame: draws what was recorded, writes its JSON

  struct Draw {
    std::string name;  // empty: drawn, but not a lesson object (the axes)
    const Mesh* mesh;
    glm::dmat4 model;
    glm::vec4 tint;
    const Program* program;  // null: the lit program
    std::function<void(const Program&)> uniforms;
    Camera camera;
  };
  struct Lines {
    std::vector<glm::vec3> points;
    glm::vec4 colour;
    Camera camera;
  };

  void render() const;          // lines, opaque objects, then ghosts
  json::Value to_json() const;  // index, t, objects, values

  Viewport scene_;
  Renderer& renderer_;
  std::vector<Draw> draws_;  // opaque and ghost objects, in the order drawn
  std::deque<Mesh> meshes_;  // this frame's own meshes (stable addresses)
  std::vector<Lines> line_sets_;
  std::vector<PanelItem> panel_;
  std::vector<Label> labels_;
  json::Value values_ = json::Value::object();  // in the order the lesson gave them
};

// A lesson is its command line (option() and flag() bind the lesson's own options to
// variables holding their defaults) plus run().
class Lesson : public CommandLine {
 public:
  explicit Lesson(LessonInfo info);

  // A check of the options together (e.g. --near < --far), run after parsing and before
  // any GL work; it throws UsageError, so bad values exit 2 even where GL is missing.
  void check(std::function<void()> rule) { checks_.push_back(std::move(rule)); }

  // Parses argv, renders every frame, writes the image(s) and JSON, and returns the exit
  // code. Errors end here: one line "NN_name: what" on stderr, no output file touched.
  int run(int argc, char** argv, const std::function<void(Frame&)>& draw);

 private:
  LessonInfo info_;
  std::vector<std::function<void()>> checks_;
};

}  // namespace hg
