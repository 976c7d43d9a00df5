// 14 Vertex keveredés (Vertex blending, skinning)
//
// Slide: u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,  Σ w_i = 1, w_i ≥ 0; p: the bind-pose vertex, M_i:
//   bone i's initial frame -> world (M_i⁻¹: model -> bone space), B_i(t): the bone's world
//   transform now. B_i(t) M_i⁻¹ are concatenated once per bone per frame and sent to the
//   vertex shader (shaders/14_skinning.vert) as u_bones[i].
// The picture: a two-bone arm (upper arm along +x from the shoulder at the origin, forearm
// from the elbow, bent --bend about z, twisted --twist about its own axis): the bones are
// dark arrows drawn on top of the skin, a tube coloured by weight (blue w_0 = 1, orange
// w_1 = 1) with seams: light in front and below, dark on top and behind. Left, rigid ("Merevtest-
// transzformáció"): weights rounded to 0/1, the pieces cut into each other and gape at the
// elbow. Right, linear blend ("Vertex keveredés"): a smooth elbow that pinches under a
// twist (candy wrapper, a point at 180°: see Σ w_i B_i M_i⁻¹ at w = ½ on the panel). An
// animation runs from the bind pose (t = 0: u = p) to --bend, --twist.
// Left out on purpose: more than two bones, a moving shoulder (B_0 = M_0 = I), dual
// quaternion skinning (the cure for the candy wrapper) and weight painting.
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::T, Rz, Rx, inverse, Bone, blend_matrix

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

// The arm's skin in the bind pose: rings along x, denser near the elbow, radius tapering
// from 0.32 to 0.24. A rigid skin takes each band's weight at its middle, so the tube
// splits at the elbow; both cut ends get a cap.
hg::Mesh skin(bool rigid) {
  constexpr int bands = 41, sides = 28;  // odd: no ring lies exactly on the elbow
  auto ring_x = [](int k) {
    const double u = 2.0 * k / bands - 1.0;  // -1 shoulder, 0 elbow, +1 wrist
    return l_0 + (u < 0 ? l_0 : l_1) * std::copysign(std::pow(std::abs(u), 1.6), u);
  };
  // Side j of a ring spans the angles a(j)..a(j + 1). Four seams make a twist visible:
  // sides 0, 1 (the front, +z) and 7, 8 (below) are light, 14, 15 (behind) and 21, 22
  // (the top, +y) dark; a half turn swaps light and dark on the sides the camera sees.
  auto a = [](int j) { return glm::pi<double>() * (0.5 + 2.0 * (j - 1) / sides); };
  auto vertex = [&](double x, double angle, double w, int j, glm::vec3 cap_normal) {
    const float r = float(0.32 - 0.025 * x);
    glm::vec3 colour = glm::mix(hg::color::object, hg::color::accent, float(w));
    if (j == 0 || j == 1 || j == 7 || j == 8) colour = glm::mix(colour, glm::vec3(1.0f), 0.6f);
    if (j == 14 || j == 15 || j == 21 || j == 22)
      colour = glm::mix(colour, hg::color::text, 0.45f);
    const glm::vec3 radial(0.0f, float(std::cos(angle)), float(std::sin(angle)));
    return hg::Vertex{glm::vec3(float(x), 0, 0) + r * radial,
                      cap_normal == glm::vec3(0.0f) ? radial : cap_normal, colour,
                      glm::vec4(float(1 - w), float(w), 0, 0)};  // w_0, w_1
  };
  hg::Mesh mesh;
  auto cap = [&](double x, double w, float side) {
    const glm::vec3 n(side, 0, 0);
    hg::Vertex centre = vertex(x, 0, w, -1, n);
    centre.position = glm::vec3(float(x), 0, 0);
    for (int j = 0; j < sides; ++j)
      mesh.add_triangle(centre, vertex(x, a(j), w, -1, n), vertex(x, a(j + 1), w, -1, n));
  };
  for (int k = 0; k < bands; ++k) {
    const double x0 = ring_x(k), x1 = ring_x(k + 1);
    const double w0 = rigid ? w_1((x0 + x1) / 2, true) : w_1(x0, false);
    const double w1 = rigid ? w0 : w_1(x1, false);
    for (int j = 0; j < sides; ++j) {
      const hg::Vertex p00 = vertex(x0, a(j), w0, j, {}), p10 = vertex(x1, a(j), w1, j, {});
      const hg::Vertex p01 = vertex(x0, a(j + 1), w0, j, {});
      const hg::Vertex p11 = vertex(x1, a(j + 1), w1, j, {});
      mesh.add_triangle(p00, p10, p11);
      mesh.add_triangle(p00, p11, p01);
    }
    const double w_next = rigid && k + 1 < bands ? w_1((x1 + ring_x(k + 2)) / 2, true) : w1;
    if (w_next != w1) {  // the rigid skin's cut at the elbow: close both pieces
      cap(x1, w1, 1.0f);
      cap(x1, w_next, -1.0f);
    }
  }
  cap(0.0, w_1(0.0, rigid), -1.0f);
  cap(l_0 + l_1, w_1(l_0 + l_1, rigid), 1.0f);
  mesh.finish();
  return mesh;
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

// The bounds of a skin as drawn: every vertex through u = Σ w_i B_i M_i⁻¹ p, as the vertex
// shader moves it (the JSON's aabb bounds the bent arm, not the bind pose).
std::array<glm::dvec3, 2> posed_bounds(const hg::Mesh& skin,
                                       const std::vector<slide::Bone>& bones) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const hg::Vertex& v : skin.vertices) {
    const glm::dvec3 u = slide::blend(bones, {1.0 - v.weights[1], v.weights[1]}, v.position);
    lo = glm::min(lo, u), hi = glm::max(hi, u);
  }
  return {lo, hi};
}

}  // namespace

int main(int argc, char** argv) {
  double bend = 90;           // elbow bend θ about z, degrees
  double twist = 0;           // forearm twist τ about its own axis (x), degrees
  std::string mode = "both";  // rigid | blend | both (side by side)

  hg::Lesson lesson({.id = "14_skinning",
                     .title = {"Vertex blending (skinning)", "Vertex keveredés"},
                     .formula = {"u(t) = Σ wᵢ Bᵢ(t) Mᵢ⁻¹ p,    Σ wᵢ = 1,  wᵢ ≥ 0"},
                     .summary = "a two-bone arm skinned rigidly and by linear blending"});
  lesson.option("--bend", "DEG", "elbow bend θ about z", bend, {0, 150});
  lesson.option("--twist", "DEG", "forearm twist τ about its own axis", twist, {-180, 180});
  lesson.option("--mode", "rigid skin, linear blend, or both side by side", mode,
                {"rigid", "blend", "both"});

  const hg::Mesh rigid_skin = skin(true), blend_skin = skin(false);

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
                posed_bounds(skin, bones));
      // The bones over the skin (x-ray); bone b runs along its frame's x axis, the arrows
      // stopping short of the joints.
      for (size_t b = 0; b < bones.size(); ++b)
        view.on_top().arrow(
            "bone " + std::to_string(b) + " " + names[b] + kind,
            slide::transform_point(bones[b].B, {0.12, 0, 0}),
            slide::transform_point(bones[b].B, {(b == 0 ? l_0 : l_1) - 0.12, 0, 0}),
            b == 0 ? hg::color::object * 0.55f : hg::color::accent * 0.65f);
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
    frame.note({"orange: w₁ = 1 (forearm)", "narancs: w₁ = 1 (alkar)"}, hg::color::accent);
  });
}
