// 10 Forgatás tetszőleges tengely körül (Rotation about an arbitrary axis)
//
// Slide: r the normalised rotation axis; s, t two more unit axes, orthonormal with r:
//   s̄ = r with its smallest component (in |.|) set to 0, the other two swapped and the
//       first of them negated, e.g. |r_x| smallest: s̄ = (0, −r_z, r_y);
//   s = s̄/‖s̄‖ (erratum 11: the slide does not normalise; ‖s̄‖ lies in [√(2/3), 1]);
//   t = r × s.
//   M = | rᵀ |   (rows r, s, t): M r = x, M s = y, M t = z
//       | sᵀ |
//       | tᵀ |                    X = Mᵀ Rx(α) M     (1)
//   Goldman's matrix, rotation by φ about r (c = cos φ, s = sin φ, k = 1 − cos φ):
//   R = | c + k r_x²         k r_x r_y − r_z s   k r_x r_z + r_y s |
//       | k r_x r_y + r_z s  c + k r_y²          k r_y r_z − r_x s |
//       | k r_x r_z − r_y s  k r_y r_z + r_x s   c + k r_z²        |
//   With α = φ the two are the same matrix.
// The picture: four views from one camera, the method's stages left to right, top to
// bottom. 0: the airplane and the basis r (orange, on the grey line of the axis), s, t.
// 1: drawn with M, which turns r onto x, s onto y, t onto z. 2: with Rx(α) M, turned by α
// about x (r stays on x), and M s = y with it; the orange arc is the way of its tip.
// 3: with Mᵀ Rx(α) M = X, back in the first basis: r is where it was, and s has turned by
// α about r into X s; the grey ghost is the untouched airplane. The panel holds M, X and
// Goldman's R: the same numbers.
// The animation runs α from 0 to --phi; stages 0 and 1 do not depend on α.
// Left out on purpose: the quaternion of the same rotation (lesson 11) and turning one
// vector onto another (lesson 13).
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::orthonormal_basis, Rx, R_goldman

#include <array>
#include <cstdio>

namespace {

constexpr double airplane = 0.85;  // the airplane's scale: its wings span 1.6
constexpr double basis = 1.25;     // the length of the arrows r, s, t

// The way of point p under X(a) for a from 0 to alpha, as line pairs.
template <class Rotation>
std::vector<glm::vec3> arc(Rotation X, glm::dvec3 p, double alpha) {
  std::vector<glm::vec3> points;
  for (int k = 0; k < 48; ++k)
    for (int e : {k, k + 1}) points.push_back(slide::transform_point(X(alpha * e / 48), p));
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  glm::dvec3 axis{1, 1, -2};  // the rotation axis r, any length but 0 (it is normalised)
  double phi = 120;           // the rotation angle φ = α, degrees

  hg::Lesson lesson(
      {.id = "10_axis_angle",
       .title = {"Rotation about an arbitrary axis", "Forgatás tetszőleges tengely körül"},
       .formula = {"X = Mᵀ Rx(α) M = R(r, φ) (Goldman), α = φ;   M = (rᵀ; sᵀ; tᵀ)"},
       .summary = {"the basis method Mᵀ Rx(α) M in its three stages, beside Goldman's matrix",
                   "az Mᵀ Rx(α) M bázismódszer három lépésben, Goldman mátrixa mellett"}});
  lesson.direction("--axis", "rotation axis r (normalised)", axis, {-10, 10});
  lesson.option("--phi", "DEG", "rotation angle φ (the slide's α)", phi, {-360, 360});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const double alpha = glm::radians(frame.progress * phi);  // the animation runs α from 0
    const slide::Basis b = slide::orthonormal_basis(axis);    // POI slide: r, s, t (erratum 11)
    const glm::dvec3 r = b.r, s = b.s, t = b.t;
    // POI slide: M = (rᵀ; sᵀ; tᵀ), the basis vectors as ROWS
    const glm::dmat4 M = slide::from_rows(
        {{{r.x, r.y, r.z, 0}, {s.x, s.y, s.z, 0}, {t.x, t.y, t.z, 0}, {0, 0, 0, 1}}});
    const glm::dmat4 X = glm::transpose(M) * slide::Rx(alpha) * M;  // POI slide: (1)
    const glm::dmat4 R = slide::R_goldman(r, alpha);                // POI slide: Goldman

    // The stages, each the one before with one more factor, right to left.
    const std::array<glm::dmat4, 4> stage = {glm::dmat4(1.0), M, slide::Rx(alpha) * M, X};
    const std::array<hg::Text, 4> heading = {
        hg::Text{"0. the basis r, s, t", "0. az r, s, t bázis"},
        hg::Text{"1. M: r → x, s → y, t → z", "1. M: r → x, s → y, t → z"},
        hg::Text{"2. Rx(α) M: about x, α = ", "2. Rx(α) M: x körül, α = "} +
            hg::format_degrees(alpha, 0),
        hg::Text{"3. Mᵀ Rx(α) M: back", "3. Mᵀ Rx(α) M: vissza"}};
    // The camera keeps the ball the airplane and the arrows turn in, and the axes' names.
    std::vector<glm::dvec3> seen;
    for (const glm::dvec3& c : hg::corners(glm::dvec3(-1), glm::dvec3(1)))
      seen.push_back(1.45 * glm::normalize(c));
    for (int i = 0; i < 3; ++i) seen.push_back(1.75 * glm::dmat3(1.0)[i]);

    std::vector<hg::View> views = frame.grid(2, 2);
    for (int k = 0; k < 4; ++k) {
      hg::View& view = views[k];
      const std::string n = " (" + std::to_string(k) + ")";
      view.heading(heading[k]);
      view.fit(seen, {.fill = 0.95});
      view.axes(1.55);
      view.draw("airplane" + n, hg::mesh::airplane(), stage[k] * slide::S(glm::dvec3(airplane)),
                hg::color::white);
      if (k == 3)  // X against the untouched airplane
        view.ghost("airplane (object space)", hg::mesh::airplane(),
                   slide::S(glm::dvec3(airplane)));
      // r with the line of the axis through the origin; s and t where they show the basis,
      // over the airplane and over a world axis they may lie on (--axis 1,0,0: s on z).
      const glm::dvec3 r_k = slide::transform_direction(stage[k], r);
      view.lines({glm::vec3(-1.6 * r_k), glm::vec3(1.6 * r_k)}, glm::vec4(hg::color::muted, 1));
      view.on_top().arrow("r" + n, {0, 0, 0}, basis * r_k, hg::color::accent);
      view.label(basis * r_k, "r", hg::color::accent);
      // s (named for what it is in each stage), and t in stages 0 and 1.
      const std::array<const char*, 4> s_name = {"s", "s", "Rx(α) y", "X s"};
      const glm::dvec3 s_k = slide::transform_direction(stage[k], s);
      view.on_top().arrow("s" + n, {0, 0, 0}, basis * s_k, hg::color::muted);
      view.label(basis * s_k, s_name[k], hg::color::muted);
      if (k >= 2) continue;
      const glm::dvec3 t_k = slide::transform_direction(stage[k], t);
      view.on_top().arrow("t" + n, {0, 0, 0}, basis * t_k, hg::color::muted);
      view.label(basis * t_k, "t", hg::color::muted);
    }
    // The way of s's tip by α: about x in stage 2 (from M s = y), about r in stage 3.
    const auto Rx = [](double a) { return slide::Rx(a); };
    const auto X_of = [&](double a) { return slide::R_axis_basis(r, a); };
    views[2].lines(arc(Rx, basis * glm::dvec3(0, 1, 0), alpha),
                   glm::vec4(hg::color::accent, 1));
    views[3].lines(arc(X_of, basis * s, alpha), glm::vec4(hg::color::accent, 1));
    views[2].label(slide::transform_point(Rx(alpha / 2), {0, basis, 0}), "α",
                   hg::color::accent);
    views[3].label(slide::transform_point(X_of(alpha / 2), basis * s), "α", hg::color::accent);

    frame.value("r", hg::json::vec(r));
    frame.value("s", hg::json::vec(s));
    frame.value("t", hg::json::vec(t));
    frame.value("phi", glm::degrees(alpha));
    frame.matrix("M", {"M = (rᵀ; sᵀ; tᵀ) ="}, M);
    frame.matrix("R", {"X = Mᵀ Rx(α) M ="}, X);
    frame.matrix("R_goldman", {"R (Goldman), φ = α:", "R (Goldman módszere), φ = α:"}, R);
    frame.note(hg::Text{"r normalised: ", "r normalizálva: "} + hg::format_point(r),
               hg::color::accent);
    frame.note("s = s̄/‖s̄‖ = " + hg::format_point(s), hg::color::muted);
    frame.note("t = r × s = " + hg::format_point(t), hg::color::muted);
    const double d = slide::max_abs_diff(X, R);  // rounding only: ~1e-16
    frame.note("α = φ = " + hg::format_degrees(alpha, 0) +
               ",   max |X − R| = " + hg::format_small(d, 0));
  });
}
