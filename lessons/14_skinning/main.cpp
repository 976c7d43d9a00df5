// 14 Vertex keveredés (Vertex blending, skinning)
//
// Slide: u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,  Σ w_i = 1, w_i ≥ 0; p: the bind-pose vertex, M_i:
//   bone i's initial frame -> world (M_i⁻¹: model -> bone space), B_i(t): the bone's world
//   transform now. B_i(t) M_i⁻¹ are concatenated once per bone per frame and sent to the
//   vertex shader (shaders/14_skinning.vert) as u_bones[i].
// The picture: a two-bone arm (upper arm along +x from the shoulder at the origin, forearm
// from the elbow, bent --bend about z, twisted --twist about its own axis): the bones are
// dark arrows drawn on top of the skin, a tube coloured by weight (blue w_0 = 1, orange
// w_1 = 1) with seams: light in front and below, dark on top and behind. Left, rigid
// ("Merevtest-transzformáció"): weights rounded to 0/1, the pieces cut into each other and
// gape at the elbow. Right, linear blend ("Vertex keveredés"): a smooth elbow that pinches under a
// twist (candy wrapper, a point at 180°: see Σ w_i B_i M_i⁻¹ at w = ½ on the panel). An
// animation runs from the bind pose (t = 0: u = p) to --bend, --twist.
// Left out on purpose: more than two bones, a moving shoulder (B_0 = M_0 = I), dual
// quaternion skinning (the cure for the candy wrapper) and weight painting.
#include "draw/shape_bones.hpp"  // hg::draw_bones: the bones over their skin
#include "draw/shape_skin.hpp"   // hg::shape::skin_tube, posed_bounds: the arm's skin
#include "lesson/lesson.hpp"     // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"       // slide::T, Rz, Rx, inverse, Bone, blend_matrix

#include <algorithm>
#include <array>
#include <cmath>

namespace {

constexpr double l_0 = 1.6, l_1 = 1.6;  // upper arm and forearm lengths, scene units
constexpr double zone = 0.5;            // half-width of the blend zone around the elbow

// The skin weight w_1 of a bind-pose point at x (w_0 = 1 − w_1): a smooth ramp across
// the elbow; `rigid` rounds it to 0 or 1, so every vertex follows one bone only.
double w_1(double x, bool rigid) {
  if (rigid) return x > l_0 ? 1.0 : 0.0;
  const double s = std::clamp((x - (l_0 - zone)) / (2 * zone), 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

// Points a camera must keep in view so that the arm stays in the picture for every elbow
// angle in [from, to] (radians): the upper arm and the wrist's path, with the skin's
// thickness around them.
std::vector<glm::dvec3> arm_reach(double from, double to) {
  std::vector<glm::dvec3> points = hg::corners({-0.4, -0.4, -0.4}, {l_0 + 0.4, 0.4, 0.4});
  for (int k = 0; k <= 16; ++k) {
    const double angle = from + (to - from) * k / 16;
    const glm::dvec3 wrist(l_0 + l_1 * std::cos(angle), l_1 * std::sin(angle), 0);
    for (const glm::dvec3& c : hg::corners(wrist - 0.4, wrist + 0.4)) points.push_back(c);
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  double bend = 90;           // elbow bend θ about z, degrees
  double twist = 0;           // forearm twist τ about its own axis (x), degrees
  std::string mode = "both";  // rigid | blend | both (side by side)

  hg::Lesson lesson({.id = "14_skinning",
                     .title = {"Vertex blending (skinning)", "Vertex keveredés"},
                     .formula = {"u(t) = Σ wᵢ Bᵢ(t) Mᵢ⁻¹ p,    Σ wᵢ = 1,  wᵢ ≥ 0"},
                     .summary = {"a two-bone arm skinned rigidly and by linear blending",
                                 "egy kétcsontú kar bőre merevtest-transzformációval és "
                                 "lineáris vertex keveredéssel"}});
  lesson.option("--bend", "DEG", "elbow bend θ about z", bend, {0, 150});
  lesson.option("--twist", "DEG", "forearm twist τ about its own axis", twist, {-180, 180});
  lesson.option("--mode", "rigid skin, linear blend, or both side by side", mode,
                {"rigid", "blend", "both"});

  // The arm's skin in the bind pose, weighted by w_1; the rigid one takes each band's
  // weight at its middle, so the tube splits at the elbow.
  const hg::Mesh rigid_skin = hg::shape::skin_tube(
      l_0, l_1, [](double x) { return w_1(x, true); }, true);
  const hg::Mesh blend_skin = hg::shape::skin_tube(
      l_0, l_1, [](double x) { return w_1(x, false); }, false);

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The animation runs from the bind pose (t = 0) to --bend and --twist.
    const double theta = glm::radians(frame.progress * bend),
                 tau = glm::radians(frame.progress * twist);
    // M_i: bone i's initial frame -> world; the bones start at the shoulder and the elbow.
    const glm::dmat4 M_0(1.0), M_1 = slide::T(l_0, 0, 0);
    // B_i(t): each bone's frame now; the forearm hangs on the upper arm at the elbow.
    const glm::dmat4 B_0(1.0);
    const glm::dmat4 B_1 = B_0 * slide::T(l_0, 0, 0) * slide::Rz(theta) * slide::Rx(tau);
    const std::vector<slide::Bone> bones = {{B_0, slide::inverse(M_0)},
                                            {B_1, slide::inverse(M_1)}};
    const std::string names[2] = {"upper arm", "forearm"};
    // POI slide: B_i(t) M_i⁻¹, concatenated once per bone per frame for the vertex shader
    const std::array<glm::mat4, 2> u_bones = {glm::mat4(bones[0].B * bones[0].M_inv),
                                              glm::mat4(bones[1].B * bones[1].M_inv)};
    const auto set_bones = [u_bones](const hg::Program& p) {
      p.set("u_bones", std::span<const glm::mat4>(u_bones));
    };
    // Mid-elbow, w_0 = w_1 = ½: a mean of two rotations is no rotation; it shrinks the skin
    // (its 3x3 has det cos²(τ/2) under a pure twist: at 180° the candy wrapper's point).
    const glm::dmat4 half_blend = slide::blend_matrix(bones, {0.5, 0.5});  // POI slide

    // One view per skinning method, side by side; an animation's camera holds every pose.
    std::vector<std::string> kinds;  // left to right
    for (const char* kind : {"rigid", "blend"})
      if (mode == "both" || mode == kind) kinds.push_back(kind);
    std::vector<hg::View> views = frame.columns(int(kinds.size()));
    const double end = glm::radians(bend);
    const hg::Program& skinning = frame.program("14_skinning.vert", "lit.frag");
    for (size_t i = 0; i < kinds.size(); ++i) {
      hg::View& view = views[i];
      const bool rigid = kinds[i] == "rigid";
      const hg::Mesh& skin = rigid ? rigid_skin : blend_skin;
      const std::string kind = " (" + kinds[i] + ")";
      view.heading(rigid ? hg::Text{"rigid", "Merevtest-transzformáció"}
                         : hg::Text{"linear blend", "Vertex keveredés"});
      view.fit(arm_reach(frame.animated ? 0.0 : end, end),
               {.from = {0.25, 0.5, 1.0}, .fovy_degrees = 30, .fill = 0.95});
      view.draw("skin" + kind, skin, glm::dmat4(1.0), glm::vec3(1.0f), skinning, set_bones,
                hg::shape::posed_bounds(skin, bones));
      hg::draw_bones(view, bones,
                     {{names[0], l_0, hg::color::object * 0.55f},
                      {names[1], l_1, hg::color::accent * 0.65f}},
                     kind);  // over the skin (x-ray), along each bone's x axis
    }

    hg::json::Value bones_json = hg::json::Value::array();  // what u_bones is made of
    for (size_t b = 0; b < bones.size(); ++b)
      bones_json.push_back(
          hg::json::Value::object({{"name", names[b]},
                                   {"B", hg::json::rows(bones[b].B)},
                                   {"M_inv", hg::json::rows(bones[b].M_inv)}}));
    const double det = slide::det3(slide::upper3x3(half_blend));
    frame.value("bones", bones_json);
    frame.value("bend", glm::degrees(theta));
    frame.value("twist", glm::degrees(tau));
    frame.value("elbow_blend_det", det);
    frame.matrix("B_1", {"B₁(t) = T(l₀) Rz(θ) Rx(τ) ="}, B_1);
    frame.matrix("B_1_M_1_inv", {"B₁(t) M₁⁻¹ (u_bones[1]) ="}, bones[1].B * bones[1].M_inv);
    frame.matrix("elbow_blend", {"Σ wᵢ Bᵢ Mᵢ⁻¹,  w₀ = w₁ = ½:"}, half_blend);
    const bool rotation = std::abs(det - 1) < 1e-9;  // a rotation keeps det = 1
    frame.note(hg::Text("det = " + hg::format_entry(det)) +
                   (rotation ? hg::Text()
                             : hg::Text{": no rotation, shrinks", ": nem forgatás, zsugorít"}),
               rotation ? hg::color::text : hg::color::x);
    frame.note("M₀ = B₀ = I,  M₁ = T(l₀),  l₀ = 1.6");
    frame.note({"blue: w₀ = 1 (upper arm)", "kék: w₀ = 1 (felkar)"}, hg::color::object);
    frame.note({"orange: w₁ = 1 (forearm)", "narancssárga: w₁ = 1 (alkar)"}, hg::color::accent);
  });
}
