// 04 Nyírás (Shear)
//
// Slide: H_ij(s), i = the coordinate that changes, j = the coordinate it depends on;
//   s sits at row i, column j:   H_xz(s) = | 1 0 s 0 |    P' = H_xz(s) P
//                                          | 0 1 0 0 |       = (p_x + s p_z, p_y, p_z)
//                                          | 0 0 1 0 |
//                                          | 0 0 0 1 |    H_ij(s)^-1 = H_ij(-s),  |H| = 1
//   Two coordinates sheared by the third k:  H'_ij(s, t) = H_ik(s) H_jk(t)
// The picture: a deck of cards stacked along j fills a unit cube (grey ghost); its first
// card lies on the plane j = 0, which the shear leaves fixed. The blue deck is drawn with
// H: every card slides along i by s times its j, so the top card (j = 1) moves by s (the
// orange arrow) and every card keeps its thickness: the volume stays 1 (|H| = 1). With
// --t the third coordinate m slides too, by t·j: H'_im(s, t) = H_ij(s) H_mj(t). The
// animation runs s (and t) from 0 to the given values.
// Left out on purpose: shearing about a plane other than j = 0 (that is T H T^-1, a
// composition, lesson 05) and removing shear from a matrix (lesson 09).
#include "lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "slides.hpp"  // slide::H, slide::H2, slide::shear_pair, slide::det4

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace {

constexpr int cards = 6;  // cards in the deck

// The unit cube as `cards` slabs stacked along axis j, with j in [0, 1] so the first
// card lies on the fixed plane j = 0. It stands on the ground (y in [0, 1]); the third
// axis is centred. Alternate cards are lighter, so each card can be followed.
glm::dvec3 deck_centre(int j) {
  glm::dvec3 c(0.0, 0.5, 0.0);
  c[j] = 0.5;
  return c;
}

hg::Mesh deck(int j) {
  hg::Mesh m;
  for (int c = 0; c < cards; ++c) {
    glm::vec3 centre(deck_centre(j)), half(0.5f);
    centre[j] = (float(c) + 0.5f) / cards;
    half[j] = 0.5f / cards;
    m.add_box(centre, half, c % 2 ? glm::vec3(1.0f) : glm::vec3(0.78f, 0.82f, 0.88f));
  }
  m.finish();
  return m;
}

// " + 0.80" or " − 1.20", for the equations x′ = x + s·z the panel prints.
std::string plus(double coefficient) {
  return (coefficient < 0 ? " − " : " + ") + hg::format_entry(std::abs(coefficient));
}

}  // namespace

int main(int argc, char** argv) {
  std::string shear = "xz";  // IJ of H_ij: i changes, by s times j
  double s = 0.8;            // shear factor s (shift of i per unit of j)
  double t = 0.0;            // second factor t: t ≠ 0 shears the third coordinate too

  const std::string formula = "H_ij(s): i′ = i + s·j,   H_ij(s)⁻¹ = H_ij(−s),   |H| = 1";
  hg::Lesson lesson({.id = "04_shear",
                     .title = {"Shear", "Nyírás"},
                     .formula = {formula, formula},
                     .summary = "a deck of cards sheared by H_ij(s): i slides by s·j"});
  lesson.option("--shear", "IJ of H_ij(s): coordinate i changes by s times coordinate j", shear,
                {"xy", "xz", "yx", "yz", "zx", "zy"});
  lesson.option("--s", "S", "shear factor s", s, {-3, 3});
  lesson.option("--t", "T",
                "second factor t; t ≠ 0 also shears the third coordinate m by t·j: "
                "H'_im(s,t) = H_ij(s) H_mj(t) (e.g. --shear xz: H'_xy = H_xz H_yz)",
                t, {-3, 3});
  const std::array<hg::Mesh, 3> decks = {deck(0), deck(1), deck(2)};  // stacked along x, y, z

  return lesson.run(argc, argv, [&](hg::Frame& f) {
    const auto [i, j] = slide::shear_pair(shear);
    const slide::Axis m = static_cast<slide::Axis>(3 - index(i) - index(j));  // the third
    const char I = slide::name(i), J = slide::name(j), M = slide::name(m);
    const bool two = t != 0;  // H'(s, t): two coordinates sheared by the third
    const std::string ij = std::string(1, I) + J, mj = std::string(1, M) + J;
    const std::string im = std::string(1, I) + M;

    const double s_now = f.t * s, t_now = f.t * t;            // the animation runs s, t from 0
    const glm::dmat4 H = two ? slide::H2(i, m, s_now, t_now)  // POI slide: H'_im = H_ij H_mj
                             : slide::H(i, j, s_now);         // POI slide: H_ij(s)
    const glm::dmat4 H_inv = two ? slide::H2(i, m, -s_now, -t_now)  // slide: H_ij(−s)
                                 : slide::H(i, j, -s_now);
    const double det = slide::det4(H);  // slide: |H| = 1

    // The camera looks at the shear plane i-j from the m side; for H′ obliquely across j,
    // so that both shifts show. It aims between the ghost and the sheared deck.
    const glm::dvec3 c = deck_centre(index(j));
    glm::dvec3 e_i(0.0), e_j(0.0), e_m(0.0);
    e_i[index(i)] = e_j[index(j)] = e_m[index(m)] = 1.0;
    const glm::dvec3 shift_end = s * e_i + t * e_m;  // the top card's shift at the end
    const glm::dvec3 from_m[3] = {{8.0, 2.6, -3.0}, {1.5, 8.5, 4.0}, {3.0, 2.6, 8.0}};
    const glm::dvec3 across_j[3] = {{2.5, 4.0, 8.0}, {4.6, 3.35, 7.6}, {3.5, 6.5, 7.0}};
    const glm::dvec3 view = two ? across_j[index(j)] : from_m[index(m)];
    const double zoom = std::max(0.78, 0.4 * (1.0 + glm::length(shift_end)));
    const glm::dvec3 target = c + 0.5 * shift_end + glm::dvec3(0.0, 0.25, 0.0);
    f.camera = hg::look_at(target + zoom * view, target, f.scene());

    f.grid();
    f.axes();
    const hg::Mesh& cards_along_j = decks[index(j)];
    f.ghost("deck (object space)", cards_along_j, glm::dmat4(1.0));
    f.draw("deck", cards_along_j, H);

    // The top card (j = 1) moves by s along i (and t along m): the arrow, just above it.
    const glm::dvec3 top = c + 0.56 * e_j, bottom = c - 0.5 * e_j;  // face centres
    const glm::dvec3 shift = s_now * e_i + t_now * e_m;
    f.arrow("shift of the top card", top, top + shift, hg::color::accent);

    // Labels start at their point and run to the right. Each goes beyond its card along j
    // (clear of the axes through the deck's middle); where j runs sideways on screen, the
    // fixed label goes below the deck (above, if the shear moves it down) and the moved
    // label beyond the arrow's tip.
    const glm::dvec3 right(f.camera.view[0][0], f.camera.view[1][0], f.camera.view[2][0]);
    const glm::dvec3 up(f.camera.view[0][1], f.camera.view[1][1], f.camera.view[2][1]);
    const double away = glm::dot(shift_end, up) > 0 ? -0.8 : 0.8;
    auto beyond = [&](glm::dvec3 face, glm::dvec3 out, double side) {
      return std::abs(glm::dot(out, right)) > 0.5 ? face + side * away * up + 0.1 * right
                                                  : face + 0.75 * out + 0.15 * right;
    };
    const glm::dvec3 top_right = glm::dot(shift, right) < -0.5 * glm::length(shift)
                                     ? top
                                     : top + shift;  // the arrow end further right
    std::string kept = std::string(1, J) + " = 0:  " + I + "′ = " + I;
    if (two) kept += std::string(",  ") + M + "′ = " + M;
    f.label(beyond(bottom, -e_j, 1.0), kept, hg::color::muted);
    std::string moved = std::string(1, J) + " = 1:  " + I + "′ = " + I + plus(s_now);
    if (two) moved += std::string(",  ") + M + "′ = " + M + plus(t_now);
    f.label(beyond(top_right, e_j, -0.6), moved, hg::color::accent);

    if (two)
      f.matrix("H",
               {"H′_" + im + "(s, t) = H_" + ij + "(s) H_" + mj + "(t) =",
                "H′_" + im + "(s, t) = H_" + ij + "(s) H_" + mj + "(t) ="},
               H);
    else
      f.matrix("H", {"H_" + ij + "(s) =", "H_" + ij + "(s) ="}, H);
    const std::string inverse =
        two ? "H′(s, t)⁻¹ = H′(−s, −t) =" : "H_" + ij + "(s)⁻¹ = H_" + ij + "(−s) =";
    f.matrix("H_inv", {inverse, inverse}, H_inv);
    for (const slide::Axis a : {slide::Axis::x, slide::Axis::y, slide::Axis::z}) {
      const char A = slide::name(a);
      const bool changes = a == i || (a == m && two);
      const double by = a == i ? s_now : t_now;  // the slide's P′ = (p_x + s p_z, p_y, p_z)
      f.note(std::string(1, A) + "′ = " + A + (changes ? plus(by) + "·" + J : ""),
             changes ? hg::color::accent : hg::color::muted);
    }
    f.note("|H| = " + hg::format_entry(det));
    f.note(f.tr({"volume: 1.00 → ", "térfogat: 1.00 → "}) + hg::format_entry(det * 1.0));
    f.value("det", det);
    f.value("s", s_now);
    f.value("t", t_now);
  });
}
