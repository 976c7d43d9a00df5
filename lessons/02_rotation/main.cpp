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
//   tr(R̄) = 1 + 2 cos φ (R̄ the upper-left 3×3: the 4×4 trace is 2 + 2 cos φ),
//   R⁻¹ = Rᵀ = R(−φ),  |R| = 1.
//   About the axis through p parallel to z:  X = T(p) Rz(φ) T(−p)  (here for x and y too).
// The picture: an airplane (nose −z, wings x, fin +y) turned by R about --axis: Rx pitches
// the nose up, Ry turns it left, Rz lifts the right wing. The grey ghost is where it starts;
// the orange arc follows the tracked point (nose or wing tip) from 0 to φ, counter-clockwise
// seen from the axis' tip (the right-hand rule); a small arc on each axis shows that sense.
// With --pivot p ≠ 0 two views: left the wrong way, R alone, which turns the airplane
// sitting at p about the axis through the ORIGIN, so it swings away; right the slide's
// X = T(p) R T(−p): T(−p) takes p to the origin, R turns, T(p) takes it back, so it turns
// in place about the axis through p. The animation runs φ from 0 to --phi.
// Left out on purpose: rotation about an arbitrary axis (lesson 10), Euler angles (08).
// No erratum applies; the slide's trace is of the 3×3, which the panel prints.
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::Rx, Ry, Rz, T, inverse, det4, trace, upper3x3

#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr double airplane = 1.25;  // the airplane's scale, scene units
constexpr double axes = 2.4;       // the world axes' length: longer than the airplane
constexpr double axis_half = 1.8;  // half the length of the axis line through p

// R_i(φ) for the chosen axis i.
glm::dmat4 R_i(slide::Axis i, double phi) {
  return i == slide::Axis::x   ? slide::Rx(phi)
         : i == slide::Axis::y ? slide::Ry(phi)
                               : slide::Rz(phi);
}

// The airplane's point the arc follows: one the rotation moves round the axis, in object
// space (the mesh scaled by `airplane`): the nose for x and y, the right wing tip for z.
glm::dvec3 tracked(slide::Axis i) {
  return airplane * (i == slide::Axis::z ? glm::dvec3(0.95, 0, 0) : glm::dvec3(0, 0, -0.9));
}

// The points of q turned about the axis i through c by 0 … φ: an arc, counter-clockwise
// seen from the axis' tip when φ > 0.
std::vector<glm::vec3> arc(slide::Axis i, glm::dvec3 c, glm::dvec3 q, double phi) {
  std::vector<glm::vec3> points;
  for (int k = 0; k <= 64; ++k)
    points.push_back(glm::vec3(c + slide::transform_direction(R_i(i, phi * k / 64), q - c)));
  return points;
}

// The cone mesh (radius 1 at y = 0, a point at y = 1) turned onto the direction v at `at`.
glm::dmat4 head_model(glm::dvec3 at, glm::dvec3 v, double width) {
  const slide::Basis b = slide::orthonormal_basis(v);  // t, r, s right-handed: no mirror
  return {glm::dvec4(width * b.t, 0), glm::dvec4(v, 0), glm::dvec4(width * b.s, 0),
          glm::dvec4(at, 1)};
}

}  // namespace

int main(int argc, char** argv) {
  std::string axis = "y";       // the axis of R_i(φ): x, y or z
  double phi_deg = 60;          // the angle φ, degrees, counter-clockwise (right-hand rule)
  glm::dvec3 p{0.0, 0.0, 0.0};  // the pivot p the axis goes through; the origin: X = R

  hg::Lesson lesson(
      {.id = "02_rotation",
       .title = {"Rotation", "Forgatás"},
       .formula = {"Rx(φ), Ry(φ), Rz(φ):   R⁻¹ = Rᵀ,   |R| = 1,   tr(R) = 1 + 2 cos φ"},
       .summary = "an airplane turned by Rx, Ry or Rz(φ), about the origin or "
                  "about the axis through p: X = T(p) R T(−p)"});
  lesson.option("--axis", "the axis of the rotation R_i(φ)", axis, {"x", "y", "z"});
  lesson.option("--phi", "DEG", "rotation angle φ, counter-clockwise seen from the axis' tip",
                phi_deg, {-360, 360});
  lesson.option("--pivot", "X,Y,Z", "point p the axis goes through: X = T(p) R T(−p)", p,
                {-4, 4});

  const hg::Mesh cone = [] {
    hg::Mesh m;
    m.add_tube(0.0f, 1.0f, 1.0f, 0.0f, glm::vec3(1.0f), 20);
    m.finish();
    return m;
  }();

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const slide::Axis i = axis == "x"   ? slide::Axis::x
                          : axis == "y" ? slide::Axis::y
                                        : slide::Axis::z;
    const std::string R_name = std::string("R") + slide::name(i);  // "Rx", "Ry", "Rz"
    const double phi_end = glm::radians(phi_deg);
    const double phi = frame.progress * phi_end;  // the animation runs φ from 0 to --phi
    const glm::dmat4 R = R_i(i, phi);             // POI slide: Rx(φ), Ry(φ), Rz(φ)
    const glm::dmat4 X = slide::T(p) * R * slide::T(-p);  // POI slide: X = T(p) Rz(φ) T(−p)
    const glm::dmat4 R_inv = slide::inverse(R);           // slide: R⁻¹ = Rᵀ = R(−φ)
    const double det = slide::det4(R);                    // slide: |R| = 1
    const double trace = slide::trace(slide::upper3x3(R));  // slide: tr = 1 + 2 cos φ (3×3)
    const bool pivot = glm::length(p) > 0;

    // The airplane starts at p (at the origin without --pivot), as T(p) places it.
    const glm::dmat4 start = slide::T(p) * slide::S(airplane, airplane, airplane);
    const glm::dvec3 e = glm::dmat3(1.0)[slide::index(i)];  // the unit vector of the axis
    // Each view: the axis the airplane turns about (through `c`), the ghost where it
    // starts, the airplane drawn with `M`, and the arc of its tracked point from 0 to φ.
    const hg::Mesh& plane = hg::mesh::airplane();
    auto show = [&](hg::View& view, const std::string& which, glm::dvec3 c, auto M_of) {
      std::vector<glm::dvec3> seen = {{axes + 0.3, 0, 0},
                                      {0, axes + 0.3, 0},
                                      {0, 0, axes + 0.3},
                                      c - axis_half * e,
                                      c + axis_half * e};
      for (int k = 0; k <= 8; ++k)  // every pose up to --phi stays in view
        for (const glm::dvec3& corner : hg::corners(plane.aabb_min, plane.aabb_max))
          seen.push_back(slide::transform_point(M_of(phi_end * k / 8) * start, corner));
      view.fit(seen, {.from = {4.6, 2.9, 7.6}, .fill = 0.92});
      view.ground();
      view.axes(axes);
      // The small arcs: the positive sense of Rx, Ry, Rz on each axis, and of R about the
      // axis through p; each turns counter-clockwise seen from its tip.
      std::vector<std::pair<slide::Axis, glm::dvec3>> senses = {
          {slide::Axis::x, {axes - 0.55, 0, 0}},
          {slide::Axis::y, {0, axes - 0.55, 0}},
          {slide::Axis::z, {0, 0, axes - 0.55}}};
      if (c != glm::dvec3(0)) senses.push_back({i, c + (axis_half - 0.2) * e});
      const glm::vec3 colours[3] = {hg::color::x, hg::color::y, hg::color::z};
      for (const auto& [a, at] : senses) {
        const glm::dvec3 n = glm::dmat3(1.0)[(slide::index(a) + 1) % 3];  // the next axis
        const std::vector<glm::vec3> small = arc(a, at, at + 0.2 * n, glm::radians(270.0));
        if (view.plain()) continue;
        hg::Mesh path;
        path.add_path(small, 0.012f, colours[slide::index(a)]);
        view.draw("", frame.mesh(std::move(path)), glm::dmat4(1.0), hg::color::white);
        const glm::dvec3 end(small.back()), before(small[small.size() - 6]);
        view.draw("", cone, head_model(end, 0.09 * glm::normalize(end - before), 0.04),
                  colours[slide::index(a)]);
      }
      if (c != glm::dvec3(0)) {  // the axis through p, parallel to the world axis
        hg::Mesh line;
        line.add_path({glm::vec3(c - axis_half * e), glm::vec3(c + axis_half * e)}, 0.018f,
                      colours[slide::index(i)]);
        view.draw("axis through p" + which, frame.mesh(std::move(line)), glm::dmat4(1.0),
                  hg::color::white);
        view.label(c, "p");
      }
      view.ghost("airplane (start)" + which, hg::mesh::airplane(), start);
      const glm::dmat4 M = M_of(phi) * start;
      view.draw("airplane" + which, hg::mesh::airplane(), M, hg::color::white);
      // The tracked point's way: an arc about the axis through c, with its head at φ.
      const glm::dvec3 q = slide::transform_point(slide::T(p), tracked(i));
      const std::vector<glm::vec3> way = arc(i, c, q, phi);
      if (std::abs(phi) > 1e-9) {
        hg::Mesh path;
        path.add_path(way, 0.02f, hg::color::accent);
        // Over the airplane (x-ray), so the arc shows where the airplane hides it.
        view.on_top().draw("arc of φ" + which, frame.mesh(std::move(path)), glm::dmat4(1.0),
                           hg::color::white);
        const glm::dvec3 end(way.back()), before(way[way.size() - 2]);
        view.on_top().draw("", cone, head_model(end, 0.16 * glm::normalize(end - before), 0.07),
                           hg::color::accent);
        const glm::dvec3 middle(way[way.size() / 2]);
        view.label(middle + 0.25 * glm::normalize(middle - c - glm::dot(middle - c, e) * e),
                   "φ = " + hg::format_degrees(phi, 0), hg::color::accent);
      }
    };

    if (pivot) {
      auto [left, right] = frame.columns<2>();
      left.heading(
          R_name + hg::Text{"(φ) alone: about the origin", "(φ) egyedül: az origó körül"},
          hg::color::x);
      right.heading({"X: about the axis through p", "X: a p ponton átmenő tengely körül"});
      show(left, " (about the origin)", glm::dvec3(0), [&](double a) { return R_i(i, a); });
      show(right, "", p, [&](double a) { return slide::T(p) * R_i(i, a) * slide::T(-p); });
      frame.formula("X = T(p) " + R_name + "(φ) T(−p)");
    } else {
      show(frame, "", glm::dvec3(0), [&](double a) { return R_i(i, a); });
    }

    frame.matrix("R", R_name + "(φ) =", R);
    // With a pivot the panel has room for two matrices: R and X; R⁻¹ = Rᵀ is then a note.
    if (pivot) {
      frame.matrix("X", "X = T(p) " + R_name + "(φ) T(−p) =", X);
      frame.value("R_inv", hg::json::rows(R_inv));
      frame.note(R_name + "(φ)⁻¹ = " + R_name + "(φ)ᵀ = " + R_name + "(−φ)");
    } else {
      frame.matrix("R_inv",
                   R_name + "(φ)⁻¹ = " + R_name + "(φ)ᵀ = " + R_name + "(−φ) =", R_inv);
      frame.value("X", hg::json::rows(X));  // p = 0: X = R
    }
    frame.value("det", det);
    frame.value("trace", trace);
    frame.value("phi", glm::degrees(phi));
    frame.note("φ = " + hg::format_degrees(phi, 1));
    frame.note("|R| = " + hg::format_entry(det));
    frame.note("tr (3×3) = 1 + 2 cos φ = " + hg::format_entry(trace));
    frame.note(hg::Text{"orange: the way of the ", "narancs: "} +
                   hg::Text{i == slide::Axis::z ? "wing tip" : "nose",
                            i == slide::Axis::z ? "a szárnyvég útja" : "az orr útja"},
               hg::color::accent);
    frame.note({"arcs: positive φ, right-hand rule", "ívek: pozitív φ, jobbkéz-szabály"},
               hg::color::muted);
  });
}
