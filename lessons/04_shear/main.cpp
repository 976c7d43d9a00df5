// 04 Nyírás (Shear)
//
// Slide: H_ij(s), i = the coordinate that changes, j = the coordinate it depends on;
//   s sits at row i, column j:   H_xz(s) = | 1 0 s 0 |    P' = H_xz(s) P
//                                          | 0 1 0 0 |       = (p_x + s p_z, p_y, p_z)
//                                          | 0 0 1 0 |
//                                          | 0 0 0 1 |    H_ij(s)^-1 = H_ij(-s),  |H| = 1
//   Two coordinates sheared by the third: the slide's H'_ij(s, t) = H_ik(s) H_jk(t). Here
//   j stays the coordinate they depend on and m is the second one that changes:
//   H'_im(s, t) = H_ij(s) H_mj(t), so --shear xz --t T is the slide's H'_xy = H_xz H_yz.
// The picture: a deck of cards stacked along j fills a unit cube (grey ghost); its first
// card lies on the plane j = 0, which the shear leaves fixed. The violet deck is drawn
// with H: every card slides along i by s times its j, so the top card (j = 1) moves by s
// (the orange arrow) and every card keeps its thickness: the volume stays 1 (|H| = 1).
// With --t the third coordinate m slides too, by t·j. The animation runs s (and t) from 0
// to the given values. The short axes stand beside the deck, never through it.
// Left out on purpose: shearing about a plane other than j = 0 (that is T H T^-1, a
// composition, lesson 05) and removing shear from a matrix (lesson 09).
#include "draw/shape_deck.hpp"  // hg::shape::deck: the cards the shear slides
#include "lesson/lesson.hpp"    // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"      // slide::H, slide::shear_pair, slide::det4

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr int cards = 6;      // cards in the deck
constexpr double gap = 0.9;   // from the deck to the axes, scene units
constexpr double axes = 0.5;  // the axes' length: they stay clear of the deck
constexpr glm::vec3 deck_colour{0.66f, 0.55f, 0.80f};  // a calm violet, apart from x, y, z

// " + 0.80" or " − 1.20", for the equations x′ = x + s·z on the panel and the labels.
std::string plus(double coefficient) {
  return (coefficient < 0 ? " − " : " + ") + hg::format_entry(std::abs(coefficient));
}

}  // namespace

int main(int argc, char** argv) {
  std::string shear = "xz";  // IJ of H_ij: i changes, by s times j
  double s = 0.8;            // shear factor s (shift of i per unit of j)
  double t = 0.0;            // second factor t: t ≠ 0 shears the third coordinate m too

  hg::Lesson lesson({.id = "04_shear",
                     .title = {"Shear", "Nyírás"},
                     .formula = {"H_ij(s): i′ = i + s·j,   H_ij(s)⁻¹ = H_ij(−s),   |H| = 1"},
                     .summary = {"a deck of cards sheared by H_ij(s): i slides by s·j",
                                 "egy pakli kártya H_ij(s) nyírással: i elcsúszik s·j-vel"}});
  lesson.option("--shear", "IJ of H_ij(s): coordinate i changes by s times coordinate j", shear,
                {"xy", "xz", "yx", "yz", "zx", "zy"});
  lesson.option("--s", "S", "shear factor s", s, {-3, 3});
  lesson.option("--t", "T",
                "second factor t; t ≠ 0 also shears the third coordinate m by t·j: "
                "H′_im(s, t) = H_ij(s) H_mj(t) (e.g. --shear xz: H′_xy = H_xz H_yz)",
                t, {-3, 3});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const auto [i, j] = slide::shear_pair(shear);
    const slide::Axis m = static_cast<slide::Axis>(3 - index(i) - index(j));  // the third
    const std::string I(1, slide::name(i)), J(1, slide::name(j)), M(1, slide::name(m));
    const bool two = t != 0;  // H′(s, t): two coordinates sheared by the third
    const double s_now = frame.progress * s,
                 t_now = frame.progress * t;  // the animation runs from 0
    // POI slide: H′_im(s, t) = H_ij(s) H_mj(t); H_mj(0) = I: without --t, H is H_ij(s).
    const glm::dmat4 H = slide::H(i, j, s_now) * slide::H(m, j, t_now);
    // slide: H_ij(s)⁻¹ = H_ij(−s), for each factor, in reverse order.
    const glm::dmat4 H_inv = slide::H(m, j, -t_now) * slide::H(i, j, -s_now);
    const double det = slide::det4(H);  // slide: |H| = 1

    // Where the deck is. Its first card lies on the fixed plane j = 0, and the short axes
    // stay clear of it, sheared or not, in front of it and beside it: it lies `gap` from
    // them along i, on the side its cards slide to, and behind the plane i-j as the camera
    // sees it from the m side (on the ground where m = y: there the camera looks down).
    // Where its top card would sink, it is lifted by as much, to stay above the ground.
    const glm::dmat3 E(1.0);  // its columns are the unit vectors e_x, e_y, e_z
    const glm::dvec3 e_i = E[index(i)], e_j = E[index(j)], e_m = E[index(m)], e_y = E[1];
    const glm::dvec3 shift_end = s * e_i + t * e_m, shift = s_now * e_i + t_now * e_m;
    const bool from_above = m == slide::Axis::y;
    const double side = i != slide::Axis::y && s < 0 ? -1 : 1;
    const glm::dvec3 centre = side * (gap + 0.5) * e_i + 0.5 * e_j +
                              (from_above ? 0.5 : -gap - 0.5) * e_m +
                              std::max(0.0, -shift_end.y) * e_y;
    // The box the deck fills before and at --s, --t.
    std::vector<glm::dvec3> box;
    for (const glm::dvec3 edge : {-e_i - e_m, -e_i + e_m, e_i - e_m, e_i + e_m}) {
      const glm::dvec3 low = centre + 0.5 * (edge - e_j), high = low + e_j;
      box.insert(box.end(), {low, high, high + shift_end});
    }

    // The camera looks at the plane i-j from the m side, a little from the other two and
    // from above (with --t more along j, so that the shift along m shows too), and keeps
    // the axes, the ghost and the deck at --s, --t in view in every frame.
    std::vector<glm::dvec3> keep = {{0, 0, 0}, axes * e_i, axes * e_j, axes * e_m};
    keep.insert(keep.end(), box.begin(), box.end());
    const glm::dvec3 from =
        (from_above ? e_y + 0.45 * e_j : e_m + 0.45 * (glm::dvec3(1) - e_m) + 0.3 * e_y) +
        (two ? 0.8 : 0.0) * e_j;
    frame.fit(keep, {.from = from, .fill = 0.8});

    frame.ground();
    frame.axes(axes);
    const hg::Mesh& cards_along_j = frame.mesh(hg::shape::deck(j, centre, cards));
    frame.ghost("deck (object space)", cards_along_j, glm::dmat4(1.0));
    frame.draw("deck", cards_along_j, H, deck_colour);
    // The top card (j = 1) moves by s along i (and t along m): the arrow, just above it.
    const glm::dvec3 above = centre + 0.56 * e_j;
    frame.arrow("shift of the top card", above, above + shift, hg::color::accent);

    // Each label names its card at the edge that leads the way the top card slides: the
    // top one (j = 1, moved) there, the fixed one (j = 0) at the opposite edge.
    const glm::dvec3 lead = 0.5 / std::max({std::abs(s), std::abs(t), 1e-9}) * shift_end;
    std::string kept = J + " = 0:  " + I + "′ = " + I;
    std::string moved = J + " = 1:  " + I + "′ = " + I + plus(s_now);
    if (two) kept += ",  " + M + "′ = " + M, moved += ",  " + M + "′ = " + M + plus(t_now);
    frame.label(centre - 0.5 * e_j - lead, kept, hg::color::muted);
    frame.label(centre + 0.5 * e_j + shift + lead, moved, hg::color::accent);

    const std::string H_ij = "H_" + I + J, H_mj = "H_" + M + J, H_im = "H′_" + I + M;
    if (two) {
      frame.formula("H′_im(s, t) = H_ij(s) H_mj(t):   i′ = i + s·j,   m′ = m + t·j");
      frame.matrix("H", H_im + "(s, t) = " + H_ij + "(s) " + H_mj + "(t) =", H);
      frame.matrix("H_inv", H_im + "(s, t)⁻¹ = " + H_im + "(−s, −t) =", H_inv);
    } else {
      frame.matrix("H", H_ij + "(s) =", H);
      frame.matrix("H_inv", H_ij + "(s)⁻¹ = " + H_ij + "(−s) =", H_inv);
    }
    for (const slide::Axis a : {slide::Axis::x, slide::Axis::y, slide::Axis::z}) {
      const std::string A(1, slide::name(a));
      const bool changes = a == i || (a == m && two);
      const double by = a == i ? s_now : t_now;  // the slide's P′ = (p_x + s p_z, p_y, p_z)
      frame.note(A + "′ = " + A + (changes ? plus(by) + "·" + J : ""),
                 changes ? hg::color::accent : hg::color::muted);
    }
    frame.note("|H| = " + hg::format_entry(det));
    frame.note(hg::Text{"volume: 1.00 → ", "térfogat: 1.00 → "} + hg::format_entry(det));
    frame.value("det", det);
    frame.value("s", s_now);
    frame.value("t", t_now);
  });
}
