// 09 Mátrix felbontás (Matrix decomposition)
//
// Slide ("Felbontások"): taking a composed matrix apart into its factors,
//   M = T(t) R S H = | M̄   t |     M̄ = R S H, the upper-left 3×3
//                    | 0ᵀ  1 |
//   - the translation is the last column: t = (m03, m13, m23) (erratum 21: not "of the
//     orthogonal matrix"; a 4×4 with t ≠ 0 is not orthogonal);
//   - det M̄ < 0: a reflection (erratum 1: an odd number of negative scale factors);
//   - "separating rotation, scaling and shear takes more effort": the rotation without
//     the shears is Gram–Schmidt on the columns a0, a1, a2 of M̄,
//       q0 = a0/‖a0‖,  q1 ∝ a1 − (a1·q0) q0,  q2 ∝ a2 − (a2·q0) q0 − (a2·q1) q1,
//     R = (q0 q1 q2), or −(q0 q1 q2) when det M̄ < 0, so R stays a rotation;
//   - what is left, Rᵀ M̄, is upper triangular: its diagonal is S and S⁻¹ Rᵀ M̄ is H (of
//     H_xy, H_xz, H_yz). Without shear S is the column lengths ‖a_i‖, with the mirror's sign.
// Here M = T(t) R(r, φ) S(s) H_ij(h) from the options is taken apart again: always
// T R S H = M (M_rebuilt), the composed factors only for every s_i > 0 and an xy, xz or yz
// shear: a negative s_i moves its sign into R (R S = (R D)(D S), D = diag(±1), det D = 1),
// a reflection shows as S = −(column lengths), a lower triangular shear gives another R, S, H.
// The picture: four views, one camera: without --shear M at once, then the recovered
// factors as steps, right to left (S, R S, T R S); with --shear H, S H, R S H, T R S H.
// Grey ghost: the box before the step; blue: after it, its arrows the images of its x, y, z
// axes (a reflection: left-handed); orange: t. An animation grows each factor from I.
// Left out on purpose: the polar and SVD decompositions, projections (last row ≠ 0 0 0 1).
#include "draw/ghosts_step.hpp"  // hg::draw_step: one step, the box before and after
#include "lesson/lesson.hpp"     // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"       // slide::translation_of, rotation_without_shear, product_text

#include <string>
#include <vector>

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
                     .summary = {"a composed matrix T R S H taken apart into its factors",
                                 "egy összefűzött T R S H mátrix felbontása a tényezőire"}});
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
    const glm::dmat4 I(1.0);
    const bool sheared = shear != "none";
    const glm::dmat4 H_in =
        sheared ? slide::H(slide::shear_pair(shear).first, slide::shear_pair(shear).second, h)
                : I;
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
    const std::string order = sheared ? "TRSH" : "TRS";  // as written: H acts first
    const int n = int(order.size());
    auto factor = [&](char F) { return F == 'H' ? H : F == 'S' ? S : F == 'R' ? R : T; };
    std::vector<glm::dmat4> stage = {I};
    for (int k = n - 1; k >= 0; --k) stage.push_back(factor(order[k]) * stage.back());
    // A factor grown from I: R along its arc by slerp from I (lesson 12), T, S, H linearly.
    const slide::Quat q = slide::from_matrix_stable(R);
    auto grown = [&](char F, double p) {
      return F == 'R' ? slide::to_matrix_unit(slide::slerp(slide::identity_quat(), q, p))
                      : I + p * (factor(F) - I);
    };
    std::vector<glm::dvec3> seen;  // one camera for every stage's box and frame
    for (const glm::dmat4& X : stage)
      for (const glm::dvec3& c : hg::corners(glm::dvec3(-0.5), glm::dvec3(0.5)))
        seen.push_back(slide::transform_point(X, 1.6 * c));
    std::vector<hg::View> views = frame.grid(2, 2);
    for (int v = 0; v < 4; ++v) {
      hg::View& view = views[v];
      const bool at_once = !sheared && v == 0;  // without shear, M at once comes first
      const int k = sheared ? v + 1 : v;        // the stage this view ends at
      const char F = at_once ? 'M' : order[n - k];
      const glm::dmat4 before = at_once ? I : stage[k - 1];
      const glm::dmat4 after = at_once ? M : grown(F, frame.progress) * before;
      const std::string which = " (" + std::to_string(v) + ")";
      const bool mirrored = slide::det3(slide::upper3x3(after)) < 0;  // a left-handed frame
      view.heading((at_once
                        ? hg::Text{"M, at once", "M, egyszerre"}
                        : std::to_string(k) + ". " + slide::product_text(order.substr(n - k)) +
                              (k == n ? " = M" : "")) +
                   (mirrored ? hg::Text{": left-handed", ": balsodrású"} : hg::Text()));
      view.fit(seen, {.fill = 0.95});
      hg::draw_step(view, "box", hg::mesh::cube(), before, after, 0.85, which);
      if (F == 'T' || at_once) {  // the translation: the box's centre moves by t
        const glm::dvec3 was = slide::transform_point(before, {}),
                         is = slide::transform_point(after, {});
        view.on_top().arrow("t" + which, was, is, hg::color::accent);
        view.label(0.5 * (was + is), "t", hg::color::accent);
      }
    }

    for (const char F : std::string("MTRSH"))  // M, R (and H) are on the panel below too
      frame.value(std::string(1, F), hg::json::rows(F == 'M' ? M : factor(F)));
    frame.value("det", det);
    frame.value("reflection", reflection);
    frame.value("M_rebuilt", hg::json::rows(M_rebuilt));
    frame.value("same_factors", same);
    frame.value("column_lengths", hg::json::vec(slide::scale_of(M)));
    frame.matrix("M", {"M (composed) =", "M (összefűzött) ="}, M);
    frame.matrix("R", {"R (Gram–Schmidt) =", "R (Gram–Schmidt) ="}, R);
    if (sheared) frame.matrix("H", {"H = S⁻¹ Rᵀ M̄ ="}, H);
    frame.note(hg::Text{"t = last column = ", "t = utolsó oszlop = "} +
                   hg::format_point(slide::translation_of(M)),
               hg::color::accent);
    frame.note("S = diag" + hg::format_point(s_found));
    frame.note(
        hg::Text{"column lengths ", "oszlophosszak "} + hg::format_point(slide::scale_of(M)),
        hg::color::muted);
    frame.note("det M̄ = " + hg::format_entry(det) +
                   (reflection ? hg::Text{" < 0: a reflection", " < 0: tükrözés"} : hg::Text()),
               reflection ? hg::color::x : hg::color::text);
    frame.note("max |" + slide::product_text(order) +
               " − M| = " + hg::format_small(slide::max_abs_diff(M_rebuilt, M), 0));
    if (!same)
      frame.note({"≠ the composed R, S, H; same M", "≠ az összefűzött R, S, H; ugyanaz az M"},
                 hg::color::x);
  });
}
