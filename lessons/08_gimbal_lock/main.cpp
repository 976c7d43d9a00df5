// 08 Euler-transzformáció, gimbal lock, paraméterek kinyerése
//    (Euler transform, gimbal lock, extracting the parameters)
//
// Slide: E(h, p, r) = Rz(r) Rx(p) Ry(h)     head h about y first, then pitch p, then roll r
//        extraction (errata 6-9): h = atan2(-f20, f22), p = asin(f21), r = atan2(-f01, f11)
//        cos p = 0 (gimbal lock):  h = 0,  r = atan2(f10, f00)
//        E(h, ±90°, r) = Rz(r ± h) Rx(±90°): only r ± h is left (errata 7, 8, 10)
// The picture: the airplane (nose -z, wings x, fin +y) in three nested gimbal rings, read
// from E's left: the OUTER ring turns about world z by r, carries the MIDDLE ring (about
// its x by p), which carries the INNER ring (about its y by h); the airplane rides the
// inner ring, drawn with E. Rings in the axis colours (r blue, p red, h green); orange, the
// nose tip's way. At p = ±90° the inner ring's pins (h) line up with the outer ones (r):
// both turn about world z (orange), and the nose keeps to one circle. One degree of freedom
// is lost: no ring turns about the third axis, Rz(r) y (erratum 10).
// The panel: the angles, E, the angles extracted back from E, the lock branch. Animation:
// h from 0 to --h, then r from 0 to --r (p stays); with --p 0 the nose's way turns a corner.
// Left out on purpose: other Euler orders, interpolating Euler angles (lesson 12 slerp).
#include "draw/arc_path.hpp"  // hg::traced: the nose's way
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::E, slide::Rz, slide::Rx, slide::extract_euler

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

// A gimbal ring: a torus of `radius` in the plane of the unit axes `pivot` and `other`
// (object space), with two pins along ±pivot out to `pin_to`, where the parent holds it.
hg::Mesh gimbal_ring(double radius, int pivot, int other, double pin_to) {
  const float from = float(radius), to = float(pin_to), pin = 0.03f;  // pin radius 0.03
  const glm::vec3 a(pivot == 0, pivot == 1, pivot == 2), b(other == 0, other == 1, other == 2);
  hg::Mesh ring;
  ring.add_torus(a, b, from, 0.045f, glm::vec3(1.0f));
  ring.add_tube_along(pivot, from, to, pin, pin, glm::vec3(1.0f), 12);
  ring.add_tube_along(pivot, -to, -from, pin, pin, glm::vec3(1.0f), 12);
  ring.finish();
  return ring;
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults in the lock, so the first picture shows it; -180 and 180 are both accepted.
  double h = 60;  // head, about y, degrees, in [-180, 180]
  double p = 90;  // pitch, about x, degrees, in [-90, 90]; ±90 is the gimbal lock
  double r = 45;  // roll, about z, degrees, in [-180, 180]

  hg::Lesson lesson(
      {.id = "08_gimbal_lock",
       .title = {"Euler transform, gimbal lock", "Euler-transzformáció, gimbal lock"},
       .formula = {"E(h, p, r) = Rz(r) Rx(p) Ry(h);   p = ±90°:  E = Rz(r ± h) Rx(±90°)"},
       .summary = {"an airplane in three gimbal rings: E(h, p, r) and its lock",
                   "egy repülő három kardángyűrűben: E(h, p, r) és a gimbal lock"}});
  lesson.option("--h", "DEG", "head h, about y, applied first", h, {-180, 180});
  lesson.option("--p", "DEG", "pitch p, about x; ±90 locks the gimbal", p, {-90, 90});
  lesson.option("--r", "DEG", "roll r, about z, applied last", r, {-180, 180});

  // Radii: the inner ring clears the airplane; pins reach the parent ring (the outer's: pins_r).
  const double radius_r = 1.85, radius_p = 1.55, radius_h = 1.25, pins_r = 2.25;
  const hg::Mesh ring_r = gimbal_ring(radius_r, 2, 0, pins_r);    // outer: pins z, holds x pins
  const hg::Mesh ring_p = gimbal_ring(radius_p, 0, 1, radius_r);  // middle: pins x, holds y's
  const hg::Mesh ring_h = gimbal_ring(radius_h, 1, 2, radius_p);  // inner: pins y, the plane
  hg::Mesh cone, world_z;  // a point on the nose block (which ends at z = −0.9); world z
  cone.add_tube(0.0f, 0.25f, 0.1f, 0.0f, glm::vec3(1.0f));
  world_z.add_path({{0, 0, -2.7f}, {0, 0, 2.7f}}, 0.028f, glm::vec3(1.0f), 12);
  cone.finish(), world_z.finish();
  const glm::dvec3 nose{0, 0, -1.15};  // the cone's tip, just inside the inner ring
  const glm::dvec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The animation turns h in its first half and r in its second; a still shows the end.
    const double h_now = glm::radians(h * std::min(2 * frame.progress, 1.0));
    const double r_now = glm::radians(r * std::max(2 * frame.progress - 1, 0.0));
    const double p_now = glm::radians(p);
    const glm::dmat4 E = slide::E(h_now, p_now, r_now);  // POI slide: E = Rz(r) Rx(p) Ry(h)
    const slide::Euler found = slide::extract_euler(E);  // POI slide: h, p, r from f_ij
    const int sin_p = found.p > 0 ? 1 : -1;
    // POI slide: E(h, ±π/2, r) = Rz(r ± h) Rx(±π/2), only r ± h is left (errata 7, 8)
    const glm::dmat4 E_lock = slide::E_gimbal_lock(h_now, r_now, sin_p);
    // The rings read E from the left: each carries the next.
    const glm::dmat4 outer = slide::Rz(r_now), middle = outer * slide::Rx(p_now);
    // The nose's way: under E(s h, p, 0) while h turns, then under E(h, p, s r), s: 0 → 1.
    const auto way_h =
        hg::traced([&](double s) { return slide::E(s * h_now, p_now, 0); }, nose, 48);
    const auto way_r =
        hg::traced([&](double s) { return slide::E(h_now, p_now, s * r_now); }, nose, 48);
    hg::Mesh way;
    if (h_now != 0) way.add_path(way_h, 0.05f, glm::vec3(1.0f));
    if (r_now != 0) way.add_path(way_r, 0.05f, glm::vec3(1.0f));

    frame.look_at({-3.4, 5.0, 7.6}, {0, 0, 0}, 33);  // from above left: no ring edge-on
    frame.axes(2.4);
    frame.draw("outer ring r (about z)", ring_r, outer, hg::color::z);
    frame.draw("middle ring p (about x)", ring_p, middle, hg::color::x);
    frame.draw("inner ring h (about y)", ring_h, E, hg::color::y);
    frame.draw("airplane", hg::mesh::airplane(), E, hg::color::white);
    // add_tube runs along +y; Rx(−90°) turns it onto the nose direction −z.
    frame.draw("nose cone", cone, E * slide::T(0, 0, -0.9) * slide::Rx(-glm::half_pi<double>()),
               hg::color::x);
    if (!way.vertices.empty())
      frame.draw("nose way", frame.mesh(std::move(way)), glm::dmat4(1.0), hg::color::accent);
    if (found.gimbal_lock)
      frame.draw("shared axis of h and r (world z)", world_z, glm::dmat4(1.0),
                 hg::color::accent);
    // Each ring's letter at the end of its pins, the axis it turns about.
    frame.label(pins_r * z, "r", hg::color::z);
    frame.label(slide::transform_direction(middle, radius_r * x), "p", hg::color::x);
    frame.label(slide::transform_direction(E, radius_p * y), "h", hg::color::y);

    // "r = 45.0°  ◀": an angle as the panel shows it, marked while the animation turns it.
    auto angle = [](const char* name, double value, bool turning) {
      return std::string(name) + " = " + hg::format_degrees(value, 1) + (turning ? "  ◀" : "");
    };
    const bool turning_h = frame.animated && frame.progress <= 0.5;
    const bool turning_r = frame.animated && frame.progress > 0.5;
    frame.note(hg::Text{"outer ring (z): ", "külső gyűrű (z): "} + angle("r", r_now, turning_r),
               hg::color::z);
    frame.note(hg::Text{"middle ring (x): ", "középső gyűrű (x): "} + angle("p", p_now, false),
               hg::color::x);
    frame.note(hg::Text{"inner ring (y): ", "belső gyűrű (y): "} + angle("h", h_now, turning_h),
               hg::color::y);
    frame.note("");
    frame.matrix("E", {"E(h, p, r) ="}, E);
    frame.value("extracted",
                hg::json::vec(glm::degrees(glm::dvec3(found.h, found.p, found.r))));
    frame.value("gimbal_lock", found.gimbal_lock);
    frame.note({"extracted from E:", "E-ből kinyerve:"});
    frame.note(angle("h", found.h, false) + "  " + angle("p", found.p, false) + "  " +
               angle("r", found.r, false));
    if (found.gimbal_lock) {
      frame.value("E_gimbal_lock", hg::json::rows(E_lock));
      frame.note("gimbal lock: cos p = 0", hg::color::accent);
      frame.note("h := 0,  r = atan2(f10, f00)", hg::color::accent);
      frame.note(sin_p > 0 ? "E = Rz(r + h) Rx(90°)" : "E = Rz(r − h) Rx(−90°)",
                 hg::color::accent);
      // Erratum 10: the slide's "no turn about world z" is the wrong axis.
      for (const hg::Text& line :
           {hg::Text{"h and r both turn about world z:",
                     "h és r is a z világtengely körül forgat:"},
            hg::Text{"one degree of freedom is lost,", "egy szabadsági fokot elveszítünk,"},
            hg::Text{"no ring turns about Rz(r) y", "egy gyűrű sem forog Rz(r) y körül"}})
        frame.note(line, hg::color::accent);
    } else {
      char cos_p[48];
      std::snprintf(cos_p, sizeof cos_p, "cos p = %.3g ≠ 0", std::cos(found.p));
      frame.note(cos_p, hg::color::muted);
    }
  });
}
