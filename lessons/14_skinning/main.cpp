// 14 Vertex keveredés (Vertex blending, skinning)
//
// Slide: u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,  Σ w_i = 1, w_i ≥ 0; p: the bind-pose vertex, M_i:
//   bone i's initial frame -> world (M_i⁻¹: model -> bone space), B_i(t): the bone's world
//   transform now. B_i(t) M_i⁻¹ are concatenated once per bone per frame and sent to the
//   vertex shader (shaders/14_skinning.vert) as u_bones[i].
// The picture: a two-bone arm (upper arm along +x from the shoulder at the origin, forearm
// from the elbow, bent --bend about z, twisted --twist about its own axis): the bones are
// dark arrows drawn on top of the skin, a tube coloured by weight (blue w_0 = 1, orange
// w_1 = 1) with a light front seam and a dark top seam. Left, rigid ("Merevtest-
// transzformáció"): weights rounded to 0/1, the pieces cut into each other and gape at the
// elbow. Right, linear blend ("Vertex keveredés"): a smooth elbow that pinches under a
// twist (candy wrapper, a point at 180°: see Σ w_i B_i M_i⁻¹ at w = ½ on the panel). An
// animation runs from the bind pose (t = 0: u = p) to --bend, --twist.
// Left out on purpose: more than two bones, a moving shoulder (B_0 = M_0 = I), dual
// quaternion skinning (the cure for the candy wrapper) and weight painting.
#include "lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "slides.hpp"  // slide::T, Rz, Rx, inverse, Bone, blend_matrix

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
  // Side j of a ring spans the angles a(j)..a(j + 1). Two seams make a twist visible:
  // sides 0, 1 (the front, +z) are light, sides 21, 22 (the top, +y) dark.
  auto a = [](int j) { return glm::pi<double>() * (0.5 + 2.0 * (j - 1) / sides); };
  auto vertex = [&](double x, double angle, double w, int j, glm::vec3 cap_normal) {
    const float r = float(0.32 - 0.025 * x);
    glm::vec3 colour = glm::mix(hg::color::object, hg::color::accent, float(w));
    if (j == 0 || j == 1) colour = glm::mix(colour, glm::vec3(1.0f), 0.6f);
    if (j == 21 || j == 22) colour = glm::mix(colour, hg::color::text, 0.45f);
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

// A camera for one panel that keeps the arm in view for every elbow angle in [from, to]
// (radians), seen from the front, a little from above and the right. `top` is the
// fraction of the view kept free for the title and heading.
hg::Camera fit(double from, double to, hg::Viewport view, double top) {
  glm::dvec3 lo(-0.4, -0.4, -0.4), hi(l_0 + 0.4, 0.4, 0.4);  // the upper arm and margins
  for (int k = 0; k <= 16; ++k) {                            // the wrist's path
    const double angle = from + (to - from) * k / 16;
    const glm::dvec3 wrist(l_0 + l_1 * std::cos(angle), l_1 * std::sin(angle), 0);
    lo = glm::min(lo, wrist - 0.4), hi = glm::max(hi, wrist + 0.4);
  }
  const double fovy = glm::radians(30.0), aspect = double(view.width) / view.height;
  const glm::dvec3 half = (hi - lo) / 2.0 * 1.12;
  const double tan_y = std::tan(fovy / 2), tan_x = tan_y * aspect;
  const double distance = std::max(half.x / tan_x, half.y / (tan_y * (1 - top))) + half.z;
  glm::dvec3 centre = (lo + hi) / 2.0;
  centre.y += top * distance * tan_y;  // the box sits below the reserved band
  return hg::look_at(centre + distance * glm::normalize(glm::dvec3(0.25, 0.5, 1.0)), centre,
                     view, glm::degrees(fovy));
}

}  // namespace

int main(int argc, char** argv) {
  double bend = 90;           // elbow bend θ about z, degrees
  double twist = 0;           // forearm twist τ about its own axis (x), degrees
  std::string mode = "both";  // rigid | blend | both (side by side)

  hg::Lesson lesson({.id = "14_skinning",
                     .title = {"Vertex blending (skinning)", "Vertex keveredés"},
                     .formula = {"u(t) = Σ wᵢ Bᵢ(t) Mᵢ⁻¹ p,    Σ wᵢ = 1,  wᵢ ≥ 0",
                                 "u(t) = Σ wᵢ Bᵢ(t) Mᵢ⁻¹ p,    Σ wᵢ = 1,  wᵢ ≥ 0"},
                     .summary = "a two-bone arm skinned rigidly and by linear blending"});
  lesson.option("--bend", "DEG", "elbow bend θ about z", bend, {0, 150});
  lesson.option("--twist", "DEG", "forearm twist τ about its own axis", twist, {-180, 180});
  lesson.option("--mode", "rigid skin, linear blend, or both side by side", mode,
                {"rigid", "blend", "both"});

  const hg::Mesh rigid_skin = skin(true), blend_skin = skin(false);

  return lesson.run(argc, argv, [&](hg::Frame& f) {
    // The animation runs from the bind pose (t = 0) to --bend and --twist.
    const double theta = glm::radians(f.t * bend), tau = glm::radians(f.t * twist);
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

    // Panels: one per skinning method, side by side.
    std::vector<std::string> kinds;  // left to right
    for (const char* kind : {"rigid", "blend"})
      if (mode == "both" || mode == kind) kinds.push_back(kind);
    const hg::Viewport scene = f.scene();
    const int width = scene.width / int(kinds.size());
    const hg::Program& skinning = f.program("14_skinning.vert", "lit.frag");
    for (size_t i = 0; i < kinds.size(); ++i) {
      const std::string& kind = kinds[i];
      const bool rigid = kind == "rigid";
      const hg::Viewport view{scene.x + int(i) * width, scene.y, width, scene.height};
      const double end = glm::radians(bend);  // an animation's camera holds every pose
      f.camera = fit(f.animated ? 0.0 : end, end, view, f.options.plain ? 0.0 : 0.24);
      f.draw("skin (" + kind + ")", rigid ? rigid_skin : blend_skin, glm::dmat4(1.0),
             glm::vec3(1.0f), skinning, set_bones);
      // The bones on top of the skin (x-ray): the same camera with depth squeezed to the
      // near end, z_ndc' = 0.01 z_ndc − 0.99, so the skin never hides them.
      f.camera.projection =
          slide::from_rows({{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0.01, -0.99}, {0, 0, 0, 1}}}) *
          f.camera.projection;
      // Bone b runs along its frame's x axis; the arrows stop short of the joints.
      for (size_t b = 0; b < bones.size(); ++b)
        f.arrow("bone " + std::to_string(b) + " " + names[b] + " (" + kind + ")",
                slide::transform_point(bones[b].B, {0.12, 0, 0}),
                slide::transform_point(bones[b].B, {(b == 0 ? l_0 : l_1) - 0.12, 0, 0}),
                b == 0 ? hg::color::object * 0.55f : hg::color::accent * 0.65f);
      f.heading(view, rigid ? f.tr({"rigid", "Merevtest-transzformáció"})
                            : f.tr({"linear blend", "Vertex keveredés"}));
    }

    hg::json::Value bones_json = hg::json::Value::array();  // what u_bones is made of
    for (size_t b = 0; b < bones.size(); ++b)
      bones_json.push_back(
          hg::json::Value::object({{"name", names[b]},
                                   {"B", hg::json::rows(bones[b].B)},
                                   {"M_inv", hg::json::rows(bones[b].M_inv)}}));
    f.value("bones", bones_json);
    f.value("bend", glm::degrees(theta));
    f.value("twist", glm::degrees(tau));
    f.matrix("B_1", {"B₁(t) = T(l₀) Rz(θ) Rx(τ) =", "B₁(t) = T(l₀) Rz(θ) Rx(τ) ="}, B_1);
    f.matrix("B_1_M_1_inv", {"B₁(t) M₁⁻¹ (u_bones[1]) =", "B₁(t) M₁⁻¹ (u_bones[1]) ="},
             bones[1].B * bones[1].M_inv);
    // Mid-elbow, w_0 = w_1 = 1/2: a mean of two rotations is no rotation; it shrinks the
    // skin (by |cos(τ/2)| under a pure twist: the candy wrapper).
    f.matrix("elbow_blend", {"Σ wᵢ Bᵢ Mᵢ⁻¹,  w₀ = w₁ = ½:", "Σ wᵢ Bᵢ Mᵢ⁻¹,  w₀ = w₁ = ½:"},
             slide::blend_matrix(bones, {0.5, 0.5}));
    f.note("M₀ = B₀ = I,  M₁ = T(l₀),  l₀ = 1.6");
    f.note(f.tr({"blue: w₀ = 1 (upper arm)", "kék: w₀ = 1 (felkar)"}), hg::color::object);
    f.note(f.tr({"orange: w₁ = 1 (forearm)", "narancs: w₁ = 1 (alkar)"}), hg::color::accent);
  });
}
