// 03 Skálázás, tükrözés (Scaling, reflection)
//
// Slide: S(s) = S(s_x, s_y, s_z) = | s_x  0   0   0 |   s_x ≠ 0, s_y ≠ 0, s_z ≠ 0
//                                  |  0  s_y  0   0 |   S(s)⁻¹ = S(1/s_x, 1/s_y, 1/s_z)
//                                  |  0   0  s_z  0 |
//                                  |  0   0   0   1 |
//   Uniform (s_x = s_y = s_z = 5):  diag(5, 5, 5, 1) "=" diag(1, 1, 1, 1/5)
//   A mirror ("tükröző mátrix") when s has a negative factor.
//   Along orthonormal f^x, f^y, f^z (the columns of F):  X = F S(s) Fᵀ
// Errata: 1, a mirror needs an ODD number of negative factors (det S = s_x s_y s_z < 0);
//   two negatives are a rotation by π, shown on the panel as R_i(π) S(|s|). 19, the two
//   uniform matrices are not equal: they give the same point only after the homogeneous
//   divide; with a uniform --s the panel shows both and a corner through each.
// The picture: a letter F (blue, its front face painted cream with a counter-clockwise
// arrow, its back face grey), its see-through ghost where it starts, and the F drawn with
// S(s): S scales positions, so the F also moves away from (or through) the origin. Under a
// mirror the F reads backwards and the arrow turns clockwise, or the grey back face comes
// to the front: the winding of every triangle flips. --frame u scales along f^x = u/|u|
// by X = F S(s) Fᵀ (f^y, f^z by the slide's basis, lesson 10): orange f^x, grey f^y, f^z.
// Left out on purpose: scaling about a point other than the origin (T S T⁻¹, lesson 05)
// and normals under scaling (lesson 06).
#include "base/error.hpp"           // hg::UsageError: a zero scale factor names its option
#include "draw/shape_letter_f.hpp"  // hg::shape::letter_f: the F that shows a mirror
#include "lesson/lesson.hpp"        // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"          // slide::S, S_w, scale_along, R_half_turn, det4

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  glm::dvec3 s{1.5, 0.7, 1.0};  // the scale factors s_x, s_y, s_z (each ≠ 0)
  std::optional<glm::dvec3> u;  // --frame: the direction f^x of F S(s) Fᵀ

  hg::Lesson lesson(
      {.id = "03_scaling",
       .title = {"Scaling, reflection", "Skálázás, tükrözés"},
       .formula = {"p′ = S(s) p = (s_x p_x, s_y p_y, s_z p_z),   S(s)⁻¹ = S(1/s)"},
       .summary = {"a letter F scaled by S(s): non-uniform, uniform, mirrored, "
                   "or along a frame F S(s) Fᵀ",
                   "egy F betű S(s) skálázással: nem egyenletes, egyenletes, tükrözés, vagy "
                   "egy keret mentén F S(s) Fᵀ"}});
  lesson.option("--s", "X,Y,Z",
                "scale factors s_x, s_y, s_z, each non-zero; an odd number of negatives "
                "mirrors",
                s, {-5, 5});
  lesson.direction(
      "--frame",
      "scale along a frame, X = F S(s) Fᵀ: f^x is this direction, normalised; "
      "f^y, f^z complete it by the slide's orthonormal basis (without it X = S(s))",
      u, {-10, 10});
  lesson.check([&] {
    if (s.x == 0 || s.y == 0 || s.z == 0)
      throw hg::UsageError(
          "--s: every factor must be non-zero (the slide's s_x, s_y, s_z ≠ 0)");
  });

  const hg::Mesh F_letter = hg::shape::letter_f(hg::color::object);

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The animation runs s from (1, 1, 1) to --s; a factor changing sign passes 0.
    const glm::dvec3 s_now = glm::mix(glm::dvec3(1.0), s, frame.progress);
    const glm::dmat4 S = slide::S(s_now);  // POI slide: S(s)
    glm::dmat3 F(1.0);                     // F's columns f^x, f^y, f^z
    if (u) {
      const slide::Basis b = slide::orthonormal_basis(*u);
      F = glm::dmat3(b.r, b.s, b.t);
    }
    const glm::dmat4 M = u ? slide::scale_along(F, s_now) : S;  // POI slide: X = F S(s) Fᵀ
    const double det = slide::det4(M);  // = s_x s_y s_z: F and Fᵀ have det 1
    const int negatives = (s_now.x < 0) + (s_now.y < 0) + (s_now.z < 0);
    const bool mirror = det < 0;  // erratum 1: an odd number of negative factors

    // The camera keeps the axes, the ghost and the F at every s up to --s in view.
    std::vector<glm::dvec3> seen = {{1.9, 0, 0}, {0, 1.9, 0}, {0, 0, 1.9}, {0, 0, 0}};
    for (int k = 0; k <= 8; ++k) {
      const glm::dvec3 s_k = glm::mix(glm::dvec3(1.0), s, k / 8.0);
      const glm::dmat4 M_k = u ? slide::scale_along(F, s_k) : slide::S(s_k);
      for (const glm::dvec3& corner : hg::corners(F_letter.aabb_min, F_letter.aabb_max))
        seen.push_back(slide::transform_point(M_k, corner));
    }
    frame.fit(seen, {.from = {2.4, 1.9, 5.2}, .fill = 0.85});
    frame.ground();
    frame.on_top().axes();  // the axes and the ghost over the F: a larger one holds them
    frame.on_top().ghost("F (object space)", F_letter, glm::dmat4(1.0));
    frame.draw("F", F_letter, M, hg::color::white);
    if (u) {  // the frame F S(s) Fᵀ scales along: f^x orange, f^y and f^z grey
      const char* names[3] = {"fˣ", "fʸ", "fᶻ"};
      for (int k = 0; k < 3; ++k) {  // each arrow over the letter, past it at every s
        double length = 1.4;
        for (const glm::dvec3& q : seen) length = std::max(length, glm::dot(q, F[k]) + 0.3);
        const glm::dvec3 tip = length * F[k];
        frame.on_top().arrow(std::string("f") + "xyz"[k], glm::dvec3(0), tip,
                             k == 0 ? hg::color::accent : hg::color::muted);
        frame.label(tip, names[k], k == 0 ? hg::color::accent : hg::color::muted);
      }
    }

    frame.matrix("S", "S(s) =", S);
    if (u) {
      frame.matrix("F", "F = (fˣ fʸ fᶻ) =", slide::to_mat4(F));
      frame.matrix("F_S_Ft", "X = F S(s) Fᵀ =", M);
      frame.formula({"X = F S(s) Fᵀ,   F = (fˣ fʸ fᶻ) orthonormal,   Fᵀ = F⁻¹",
                     "X = F S(s) Fᵀ,   F = (fˣ fʸ fᶻ) ortonormált,   Fᵀ = F⁻¹"});
    }
    frame.value("det", det);
    frame.value("mirror", mirror);
    frame.value("s", hg::json::Value::array({s_now.x, s_now.y, s_now.z}));
    frame.note("s = " + hg::format_point(s_now));
    // det is a product of the options, never rounding error: 1e-27 prints as itself.
    frame.note("|S| = s_x s_y s_z = " + hg::format_entry(det, 0));
    if (mirror) {
      frame.note(
          {"det < 0: a mirror (1 or 3 negatives)", "det < 0: tükrözés (1 vagy 3 negatív)"},
          hg::color::x);
      frame.note(
          {"the winding of every triangle flips", "minden háromszög körüljárása megfordul"},
          hg::color::x);
    } else if (negatives == 2) {  // erratum 1: S(s) = R_i(π) S(|s|), i the positive axis
      const int i = slide::half_turn_axis(s_now);
      const glm::dmat4 R_pi = slide::R_half_turn(i);  // POI slide: S(s) = R_i(π) S(|s|)
      const bool equal = slide::max_abs_diff(R_pi * slide::S(glm::abs(s_now)), S) < 1e-12;
      frame.note(
          {"two negatives: no mirror, a rotation:", "két negatív: nem tükrözés, forgatás:"});
      frame.note(std::string("S(s) = R") + "xyz"[i] + "(π) S(|s|)" + (equal ? "" : " (?)"));
    } else if (det == 0) {
      frame.note({"det = 0: flat, no inverse", "det = 0: lapos, nincs inverze"}, hg::color::x);
    } else {
      frame.note({"det > 0: no mirror", "det > 0: nem tükrözés"});
    }
    // Erratum 19: a uniform S(s) and diag(1, 1, 1, 1/s) move a point alike only after the
    // divide by w. Shown for a uniform s without a frame, with the F's top corner.
    if (!u && s_now.x == s_now.y && s_now.y == s_now.z && s_now.x != 1) {
      const double k = s_now.x;
      const glm::dmat4 S_w = slide::S_w(k);  // POI slide: diag(1, 1, 1, 1/s)
      const glm::dvec4 p{1.5, 1.8, 0.7, 1.0};
      const glm::dvec4 q = S_w * p;
      frame.matrix("S_w", "diag(1, 1, 1, 1/s) =", S_w);
      frame.note("S(s) p = " + hg::format_vector(S * p));
      frame.note("diag(1,1,1,1/s) p = " + hg::format_vector(q));
      frame.note(hg::Text{"÷ w: ", "÷ w: "} + hg::format_vector(slide::homogeneous_divide(q)));
      frame.note({"same point, not the same matrix", "ugyanaz a pont, más mátrix"},
                 hg::color::accent);
    }
    frame.note({"cream: front, grey: back; see-through: before S",  // the ghost is no face
                "krémszínű: elöl, szürke: hátul; áttetsző: S előtt"},
               hg::color::muted);
  });
}
