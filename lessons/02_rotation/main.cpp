// 02 Forgatás (Rotation)
//
// Slide: Rx(φ) = | 1   0      0    0 |      Ry(φ) = |  cos φ 0 sin φ 0 |
//                | 0 cos φ −sin φ  0 |              |  0     1 0     0 |
//                | 0 sin φ  cos φ  0 |              | −sin φ 0 cos φ 0 |
//                | 0   0      0    1 |              |  0     0 0     1 |
//        Rz(φ) = | cos φ −sin φ 0 0 |
//                | sin φ  cos φ 0 0 |     x, y, z axes, φ counter-clockwise seen from
//                | 0      0     1 0 |     the axis' tip (the right-hand rule)
//                | 0      0     0 1 |
//   tr(R̄) = 1 + 2 cos φ (R̄ the 3×3; the 4×4's is 2 + 2 cos φ), R⁻¹ = Rᵀ = R(−φ), |R| = 1.
//   About the axis through p parallel to z:  X = T(p) Rz(φ) T(−p)  (here for x and y too).
// The picture: an airplane (nose −z, wings x, fin +y) turned by R about --axis: Rx pitches
// the nose up, Ry turns it left, Rz lifts the right wing; the grey ghost is where it starts,
// off the axes (`home`): R swings it about the origin. The orange arc follows the nose (the
// wing tip for z) from 0 to φ; small arcs on the axes show the positive sense. With --pivot
// p ≠ 0 two views: left R alone, which swings the airplane at p about the ORIGIN; right the
// slide's X = T(p) R T(−p): T(−p) takes p to the origin, R turns, T(p) back: in place.
// Left out on purpose: an arbitrary axis (lesson 10), Euler angles (08). No erratum applies.
#include "draw/arcs.hpp"      // hg::Arc, hg::stroke: an arc swept by a rotation, its head
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::Rx, Ry, Rz, T, inverse, det4, trace, upper3x3

#include <array>
#include <cmath>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::string axis = "y";       // the axis of R_i(φ): x, y or z
  double phi_deg = 60;          // the angle φ, degrees, counter-clockwise (right-hand rule)
  glm::dvec3 p{0.0, 0.0, 0.0};  // the pivot p the axis goes through; the origin: X = R
  constexpr double airplane = 1.25;           // the airplane's scale, scene units
  constexpr glm::dvec3 home{1.7, 0.6, -1.4};  // its start without --pivot: clear of each axis
  constexpr double axes = 2.4;       // the world axes' length: longer than the airplane
  constexpr double axis_half = 1.8;  // half the length of the axis line through p

  hg::Lesson lesson(
      {.id = "02_rotation",
       .title = {"Rotation", "Forgatás"},
       .formula = {"Rx(φ), Ry(φ), Rz(φ):   R⁻¹ = Rᵀ,   |R| = 1,   tr(R) = 1 + 2 cos φ"},
       .summary = {"an airplane turned by Rx, Ry or Rz(φ), about the origin or "
                   "about the axis through p: X = T(p) R T(−p)",
                   "egy repülő Rx, Ry vagy Rz(φ) forgatással, az origó vagy a p-n átmenő "
                   "tengely körül: X = T(p) R T(−p)"}});
  lesson.option("--axis", "the axis of the rotation R_i(φ)", axis, {"x", "y", "z"});
  lesson.option("--phi", "DEG", "rotation angle φ, counter-clockwise seen from the axis' tip",
                phi_deg, {-360, 360});
  lesson.option("--pivot", "X,Y,Z", "point p the axis goes through: X = T(p) R T(−p)", p,
                {-4, 4});

  auto R_i = [](slide::Axis i, double phi) {  // Rx(φ), Ry(φ) or Rz(φ)
    return std::array{slide::Rx(phi), slide::Ry(phi), slide::Rz(phi)}[slide::index(i)];
  };
  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const slide::Axis i = slide::Axis(axis[0] - 'x');              // "x", "y", "z"
    const std::string R_name = std::string("R") + slide::name(i);  // "Rx", "Ry", "Rz"
    const double phi_end = glm::radians(phi_deg);
    const double phi = frame.progress * phi_end;  // the animation runs φ from 0 to --phi
    const glm::dmat4 R = R_i(i, phi);             // POI slide: Rx(φ), Ry(φ), Rz(φ)
    const glm::dmat4 X = slide::T(p) * R * slide::T(-p);  // POI slide: X = T(p) Rz(φ) T(−p)
    const glm::dmat4 R_inv = slide::inverse(R);           // slide: R⁻¹ = Rᵀ = R(−φ)
    const double det = slide::det4(R);                    // slide: |R| = 1
    const double trace = slide::trace(slide::upper3x3(R));  // slide: tr = 1 + 2 cos φ (3×3)
    const bool pivot = glm::length(p) > 0;
    const glm::dmat4 I(1.0);  // the arcs and the axis line are drawn in world space
    const glm::dmat4 start = slide::T(pivot ? p : home) * slide::S(glm::dvec3(airplane));
    const glm::dmat3 unit(1.0);                  // its columns: the axes' unit vectors
    const glm::dvec3 e = unit[slide::index(i)];  // the axis of R
    const bool wing = i == slide::Axis::z;       // Rz spins the nose: follow the right wing tip
    const bool on_axis = glm::length(glm::cross(p, e)) < 1e-12;  // p on R's axis: X = R
    const glm::dvec3 q = slide::transform_point(start, wing ? 0.95 * unit[0] : -0.9 * unit[2]);
    const glm::vec3 colours[3] = {hg::color::x, hg::color::y, hg::color::z};
    // Each view: the axis through c, the ghost at the start, M_of(φ) = T(c) R T(−c), the arc.
    const hg::Mesh& plane = hg::mesh::airplane();
    auto show = [&](hg::View& view, const std::string& which, glm::dvec3 c) {
      auto M_of = [&](double a) { return slide::T(c) * R_i(i, a) * slide::T(-c); };
      // The axes and their names, the axis through c and every pose up to --phi in view.
      std::vector<glm::dvec3> seen = {c - axis_half * e, c + axis_half * e};
      for (int k = 0; k < 3; ++k) seen.push_back((axes + 0.3) * unit[k]);
      for (int k = 0; k <= 8; ++k)
        for (const glm::dvec3& corner : hg::corners(plane.aabb_min, plane.aabb_max))
          seen.push_back(slide::transform_point(M_of(phi_end * k / 8) * start, corner));
      view.fit(seen, {.from = {6.2, 5.5, 6.2}, .fill = 0.92});
      view.ground();
      view.axes(axes);
      // The positive sense of R about an axis k at `at`: 270° from at + 0.2 × the next axis.
      auto sense = [&](int k, glm::dvec3 at) {
        const hg::Arc arc{at, unit[k], at + 0.2 * unit[(k + 1) % 3], glm::radians(270.0)};
        const hg::Stroke how{0.012f, colours[k], .09, .04, 5};  // the head along 5 steps
        if (!view.plain())
          view.draw("", frame.mesh(hg::stroke(arc.points(64), how)), I, hg::color::white);
      };
      for (int k = 0; k < 3; ++k) sense(k, (axes - 0.55) * unit[k]);
      if (c != glm::dvec3(0)) {  // the axis through p, parallel to the world axis
        sense(slide::index(i), c + (axis_half - 0.2) * e);
        const std::vector<glm::vec3> ends{c - axis_half * e, c + axis_half * e};
        view.path("axis through p" + which, ends, {0.018f, colours[slide::index(i)]});
        view.label(c, "p");
      }
      view.ghost("airplane (start)" + which, plane, start);
      view.draw("airplane" + which, plane, M_of(phi) * start, hg::color::white);
      // The tracked point's way about the axis through c, over the airplane (x-ray).
      if (std::abs(phi) > 1e-9) {
        const hg::Arc way{c, e, q, phi};
        const hg::Stroke how{0.02f, hg::color::accent, .16, .07};  // its head at φ
        view.on_top().path("arc of φ" + which, way.points(64), how);
        view.label(way.middle(), "φ = " + hg::format_degrees(phi, 0), hg::color::accent);
      }
    };
    if (pivot) {
      auto [left, right] = frame.columns<2>();
      left.heading(
          R_name + (on_axis ? hg::Text{"(φ) alone: the same here", "(φ) egyedül: itt ugyanaz"}
                            : hg::Text{"(φ) alone: about the origin",
                                       "(φ) egyedül: az origó körül"}),
          on_axis ? hg::color::text : hg::color::x);
      right.heading({"X: about the axis through p", "X: a p ponton átmenő tengely körül"});
      show(left, " (about the origin)", glm::dvec3(0));
      show(right, "", p);
      frame.formula("X = T(p) " + R_name + "(φ) T(−p)");
    } else {
      show(frame, "", glm::dvec3(0));
    }
    frame.matrix("R", R_name + "(φ) =", R);
    const std::string inverse = R_name + "(φ)⁻¹ = " + R_name + "(φ)ᵀ = " + R_name + "(−φ)";
    if (pivot) {
      frame.matrix("X", "X = T(p) " + R_name + "(φ) T(−p) =", X);
      frame.value("R_inv", hg::json::rows(R_inv));
      frame.note(inverse);
    } else {
      frame.matrix("R_inv", inverse + " =", R_inv);
      frame.value("X", hg::json::rows(X));  // p = 0: X = R
    }
    frame.value("det", det);
    frame.value("pivot_on_axis", on_axis);
    frame.value("trace", trace);
    frame.value("phi", glm::degrees(phi));
    frame.note("φ = " + hg::format_degrees(phi, 1));
    frame.note("|R| = " + hg::format_entry(det));
    frame.note("tr (3×3) = 1 + 2 cos φ = " + hg::format_entry(trace));
    const hg::Text way =
        wing ? hg::Text{"wing tip", "a szárnyvég útja"} : hg::Text{"nose", "az orr útja"};
    frame.note(hg::Text{"orange: the way of the ", "narancssárga: "} + way, hg::color::accent);
    frame.note({"arcs: positive φ, right-hand rule", "ívek: pozitív φ, jobbkéz-szabály"},
               hg::color::muted);
  });
}
