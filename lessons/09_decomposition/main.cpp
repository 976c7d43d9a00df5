// 09 Mátrix felbontás (Matrix decomposition)
//
// Slide ("Felbontások"): taking a composed matrix apart into its factors,
//   M = T(t) R S H = | M̄   t |     M̄ = R S H, the upper-left 3×3
//                    | 0ᵀ  1 |
//   - the translation is the last column: t = (m03, m13, m23) (erratum 21: the slide says
//     "of the orthogonal matrix"; a 4×4 with t ≠ 0 is not orthogonal);
//   - det M̄ < 0 says a reflection was applied (erratum 1: an odd number of negative
//     scale factors);
//   - "separating rotation, scaling and shear takes more effort": the rotation left after
//     removing the shears is Gram–Schmidt on the columns a0, a1, a2 of M̄,
//       q0 = a0/‖a0‖,  q1 ∝ a1 − (a1·q0) q0,  q2 ∝ a2 − (a2·q0) q0 − (a2·q1) q1,
//     R = (q0 q1 q2), or −(q0 q1 q2) when det M̄ < 0, so R stays a rotation;
//   - what is left, Rᵀ M̄, is upper triangular: its diagonal is S and S⁻¹ Rᵀ M̄ is H, a
//     product of H_xy, H_xz, H_yz. Without shear the diagonal is the column lengths
//     ‖a_i‖ (slide::scale_of), with the mirror's sign.
// Here M is composed from the options as T(t) R(r, φ) S(s) H_ij(h) and taken apart again.
// The recovered factors are always such that T R S H = M (M_rebuilt), but they are the
// composed ones only when every s_i > 0 and the shear is xy, xz or yz (upper triangular):
// a negative s_i moves its sign into R (a turn by 180°: R S = (R D)(D S), D = diag(±1),
// det D = 1), and a reflection shows as S = −(the column lengths); a yx, zx or zy shear
// is lower triangular, so Gram–Schmidt gives another R, S and an upper-triangular H.
// The picture: four views from one camera. Without --shear: M applied at once, then the
// recovered factors as steps, right to left: S, then R S, then T R S. With --shear: H,
// S H, R S H, T R S H. In each the grey ghost is the object before that step, the blue box
// after it; its arrows are the images of its x, y, z axes (the columns of the 3×3 so far),
// so a reflection shows as a left-handed frame. The orange arrow is t.
// The animation grows every step's factor from I to itself at once (T, S, H linearly, R
// by slerp from the identity); "M, at once" stays; a still shows the steps done.
// Left out on purpose: the polar decomposition and singular value decomposition (an
// exact split for any shear), and projections (their last row is not 0 0 0 1).
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"  // slide::translation_of, scale_of, rotation_without_shear, is_reflection

#include <array>
#include <cmath>
#include <cstdio>

namespace {

// The box's own frame: its centre and the images of its x, y, z axes (length 0.85, out
// of the unit box, drawn on top of it).
std::array<glm::dvec3, 4> frame_of(const glm::dmat4& X) {
  return {slide::transform_point(X, {0, 0, 0}), slide::transform_point(X, {0.85, 0, 0}),
          slide::transform_point(X, {0, 0.85, 0}), slide::transform_point(X, {0, 0, 0.85})};
}

std::string diag_text(const glm::dvec3& s) { return "diag" + hg::format_point(s); }

// The first k factors of `order` (the one applied first leftmost in `order`) as the
// product the slide writes, applied right to left: "R S H".
std::string product(const std::string& order, int k) {
  std::string text;
  for (int i = k - 1; i >= 0; --i) text += std::string(text.empty() ? "" : " ") + order[i];
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  glm::dvec3 t{1.4, 0.3, -0.8};  // translation t, scene units
  glm::dvec3 axis{0.3, 1, 0.2};  // rotation axis r (normalised)
  double phi = 40;               // rotation angle φ about r, degrees
  glm::dvec3 s{1.4, 0.7, 1.0};   // scale factors s_x, s_y, s_z (non-zero)
  std::string shear = "none";    // IJ of H_ij(h), or none
  double h = 0.6;                // shear factor h (with --shear)

  hg::Lesson lesson({.id = "09_decomposition",
                     .title = {"Matrix decomposition", "Mátrix felbontás"},
                     .formula = {"M = T R S H:   t: last column,   det M̄ < 0: reflection,   "
                                 "S H = Rᵀ M̄",
                                 "M = T R S H:   t: utolsó oszlop,   det M̄ < 0: tükrözés,   "
                                 "S H = Rᵀ M̄"},
                     .summary = "a composed matrix T R S H taken apart into its factors"});
  lesson.option("--t", "X,Y,Z", "translation t", t, {-4, 4});
  lesson.direction("--axis", "rotation axis r (normalised)", axis, {-10, 10});
  lesson.option("--phi", "DEG", "rotation angle φ about r", phi, {-360, 360});
  lesson.option("--s", "X,Y,Z",
                "scale factors (negative: a mirror; none near 0, which would flatten M and "
                "leave no R to find)",
                s, {-3, 3, 0.05});
  lesson.option("--shear", "shear H_ij(h) applied first, or none", shear,
                {"none", "xy", "xz", "yx", "yz", "zx", "zy"});
  lesson.option("--h", "S", "shear factor h of --shear", h, {-2, 2});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // Composed: M = T(t) R(r, φ) S(s) H_ij(h).
    const bool sheared = shear != "none";
    const glm::dmat4 H_in =
        sheared ? slide::H(slide::shear_pair(shear).first, slide::shear_pair(shear).second, h)
                : glm::dmat4(1.0);
    const glm::dmat4 R_in = slide::R_goldman(axis, glm::radians(phi));
    const glm::dmat4 M = slide::T(t) * R_in * slide::S(s) * H_in;

    // Taken apart by the slide's method.
    const glm::dmat4 T = slide::T(slide::translation_of(M));  // POI slide: the last column
    const double det = slide::det3(slide::upper3x3(M));       // POI slide: det < 0: a mirror
    const bool reflection = slide::is_reflection(M);
    const glm::dmat4 R = slide::rotation_without_shear(M);  // POI slide: shears removed
    // POI slide: what is left, Rᵀ M̄ = S H, is upper triangular: S its diagonal
    const glm::dmat3 U = glm::transpose(slide::upper3x3(R)) * slide::upper3x3(M);
    const glm::dvec3 s_found{slide::at(U, 0, 0), slide::at(U, 1, 1), slide::at(U, 2, 2)};
    const glm::dmat4 S = slide::S(s_found);
    const glm::dmat4 H = slide::to_mat4(slide::inverse(slide::upper3x3(S)) * U);
    const glm::dmat4 M_rebuilt = T * R * S * H;
    const bool same = slide::max_abs_diff(R, R_in) < 1e-9 &&
                      slide::max_abs_diff(S, slide::S(s)) < 1e-9 &&
                      slide::max_abs_diff(H, H_in) < 1e-9;

    // The steps, right to left: each stage is the one before with one more factor.
    const std::string order = sheared ? "HSRT" : "SRT";
    auto factor = [&](char F) { return F == 'H' ? H : F == 'S' ? S : F == 'R' ? R : T; };
    std::vector<glm::dmat4> stage = {glm::dmat4(1.0)};
    for (const char F : order) stage.push_back(factor(F) * stage.back());
    // An animation grows each step's factor from I (a still shows it whole): T, S and H
    // linearly, R along its arc, slerp from the identity (lesson 12).
    const slide::Quat q = slide::from_matrix_stable(R);
    auto grown = [&](char F, double p) {
      const glm::dmat4 I(1.0);
      return F == 'H'   ? I + p * (H - I)
             : F == 'S' ? slide::S(glm::dvec3(1.0) + p * (s_found - glm::dvec3(1.0)))
             : F == 'R' ? slide::to_matrix_unit(slide::slerp(slide::identity_quat(), q, p))
                        : slide::T(p * slide::translation_of(M));
    };

    // One camera for every view: every stage's box and frame stay in the picture.
    std::vector<glm::dvec3> seen;
    for (const glm::dmat4& X : stage)
      for (const glm::dvec3& c : hg::corners(glm::dvec3(-0.5), glm::dvec3(0.5)))
        seen.push_back(slide::transform_point(X, 1.6 * c));
    std::vector<hg::View> views = frame.grid(2, 2);
    for (int v = 0; v < 4; ++v) {
      hg::View& view = views[v];
      const bool at_once = !sheared && v == 0;  // without shear, M at once comes first
      const int k = sheared ? v + 1 : v;        // the stage this view ends at
      const char F = at_once ? 'M' : order[k - 1];
      const glm::dmat4 before = at_once ? glm::dmat4(1.0) : stage[k - 1];
      const glm::dmat4 after = at_once ? M : grown(F, frame.progress) * before;
      const std::string n = " (" + std::to_string(v) + ")";
      view.heading(at_once ? hg::Text{"M, at once", "M, egyszerre"}
                           : std::to_string(k) + ". " + product(order, k) +
                                 (k == int(order.size()) ? " = M" : ""));
      view.fit(seen, {.fill = 0.95});
      view.ghost("box before" + n, hg::mesh::cube(), before);
      view.draw("box" + n, hg::mesh::cube(), after);
      const std::array<glm::dvec3, 4> was = frame_of(before), is = frame_of(after);
      const glm::vec3 colour[3] = {hg::color::x, hg::color::y, hg::color::z};
      for (int i = 0; i < 3; ++i) {
        view.lines({glm::vec3(was[0]), glm::vec3(was[i + 1])}, glm::vec4(hg::color::ghost, 1));
        view.on_top().arrow("frame " + std::string(1, "xyz"[i]) + n, is[0], is[i + 1],
                            colour[i]);
      }
      if (F == 'T' || at_once) {  // the translation: the box's centre moves by t
        view.on_top().arrow("t" + n, was[0], is[0], hg::color::accent);
        view.label(0.5 * (was[0] + is[0]), "t", hg::color::accent);
      }
    }

    frame.value("M", hg::json::rows(M));  // on the panel below, with R (and H)
    frame.value("T", hg::json::rows(T));
    frame.value("R", hg::json::rows(R));
    frame.value("S", hg::json::rows(S));
    frame.value("H", hg::json::rows(H));
    frame.value("det", det);
    frame.value("reflection", reflection);
    frame.value("M_rebuilt", hg::json::rows(M_rebuilt));
    frame.value("same_factors", same);
    frame.value("column_lengths", hg::json::vec(slide::scale_of(M)));
    frame.matrix("M", {"M (composed) ="}, M);
    frame.matrix("R", {"R (Gram–Schmidt) =", "R (Gram–Schmidt) ="}, R);
    if (sheared) frame.matrix("H", {"H = S⁻¹ Rᵀ M̄ ="}, H);
    frame.note(hg::Text{"t = last column = ", "t = utolsó oszlop = "} +
                   hg::format_point(slide::translation_of(M)),
               hg::color::accent);
    frame.note("S = " + diag_text(s_found));
    frame.note(
        hg::Text{"column lengths ", "oszlophosszak "} + hg::format_point(slide::scale_of(M)),
        hg::color::muted);
    frame.note("det M̄ = " + hg::format_entry(det) +
                   (reflection ? hg::Text{" < 0: a reflection", " < 0: tükrözés"} : hg::Text()),
               reflection ? hg::color::x : hg::color::text);
    const double rebuilt = slide::max_abs_diff(M_rebuilt, M);
    frame.note("max |" + product(order, int(order.size())) +
               " − M| = " + hg::format_small(rebuilt, 0));
    if (!same)
      frame.note({"≠ the composed R, S, H; same M", "≠ az összefűzött R, S, H; ugyanaz az M"},
                 hg::color::x);
  });
}
