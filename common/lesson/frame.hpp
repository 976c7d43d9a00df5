// One frame being built: the view over the whole scene (split it for side-by-side views),
// the matrix panel, and the numbers behind the picture for the JSON.
#pragma once

#include "draw/renderer.hpp"
#include "draw/view.hpp"
#include "io/json.hpp"
#include "lesson/cli.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hg {

namespace detail {
struct FrameCanvas {  // constructed before the View that draws into it
  Canvas canvas;
};
}  // namespace detail

class Frame : private detail::FrameCanvas, public View {
 public:
  const CommonOptions& options;
  const int index;      // frame number
  const bool animated;  // --frames >= 2, or a still at --progress
  const double
      progress;  // how far the animation is, k/(N−1) from 0 to 1; a still: 1, or --progress

  // `animation`: the run writes an animation (the output plan has a frames folder).
  Frame(const CommonOptions& options, int index, bool animation, Renderer& renderer);
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  // A mesh built for this frame (a path that grows, a bent skin), kept until the frame
  // is drawn: draw it through the returned reference.
  const Mesh& mesh(Mesh built);
  // A program from two files in shaders/, compiled once per run.
  const Program& program(const std::string& vertex_file, const std::string& fragment_file);

  // Replaces the formula under the title, where the options change which formula the
  // picture shows (e.g. squad instead of slerp).
  void formula(const Text& text) { formula_ = text; }
  const std::optional<Text>& formula() const { return formula_; }

  // The panel (skipped with --plain) and the JSON "values", in the order given.
  void matrix(const std::string& key, const Text& label, const glm::dmat4& m);
  void matrix(const std::string& key, const Text& label, const glm::dmat3& m);  // 3 rows
  void value(const std::string& key, json::Value v);
  void values(const json::Value& object);  // several at once: {{"near", N}, {"far", F}}
  // A quaternion: "label (x, y, z, w)" on the panel (format_quat), [x, y, z, w] in the JSON.
  void quat(const std::string& key, const Text& label, const slide::Quat& q,
            glm::vec3 colour = color::text);
  // A point p of space: "label (x, y, z, 1)" on the panel (format_vector), [x, y, z] in
  // the JSON; a vector of homogeneous coordinates (a point before the divide, a direction
  // with w = 0): "label (x, y, z, w)" on the panel, [x, y, z, w] in the JSON.
  void point(const std::string& key, const Text& label, const glm::dvec3& p,
             glm::vec3 colour = color::text);
  void vector(const std::string& key, const Text& label, const glm::dvec4& v,
              glm::vec3 colour = color::text);
  void note(const Text& text, glm::vec3 colour = color::text);

  // What the lesson does with the frame once its draw function returned.
  void render() const;          // lines, objects, ghosts, x-ray
  json::Value to_json() const;  // index, progress, objects, values
  const std::vector<PanelItem>& panel() const { return panel_; }
  const std::vector<Label>& labels() const { return canvas.labels; }

 private:
  Renderer& renderer_;
  std::optional<Text> formula_;
  std::vector<PanelItem> panel_;
  json::Value values_ = json::Value::object();
};

}  // namespace hg
