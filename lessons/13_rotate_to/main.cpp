// 13 Egy vektor forgatása egy másikba (Rotating one vector onto another)
//
// Slide: s and t normalised; u = (s × t)/‖s × t‖ the unit rotation axis, e = s·t = cos 2φ
//   and ‖s × t‖ = sin 2φ, θ = 2φ the angle between s and t (erratum 18: printed e = a·t);
//     q = (q_v, q_w) = ( (s × t)/√(2(1 + e)),  √(2(1 + e))/2 )
//   and the same rotation as a matrix (erratum 18: printed "from s to r"):
//              | e + h v_x²        h v_x v_y − v_z   h v_x v_z + v_y   0 |
//     R(s, t) = | h v_x v_y + v_z   e + h v_y²        h v_y v_z − v_x   0 |,  v = s × t,
//              | h v_x v_z − v_y   h v_y v_z + v_x   e + h v_z²        0 |   h = 1/(1 + e)
//              | 0                 0                 0                 1 |
// The picture: the unit sphere (grey), s (grey), t (blue), the orange arc from s to t fanned
// in to the centre, the axis u (dark); the animation runs t along it to --t (q^k s q^−k).
// Numerics, as slides.hpp does them (slide::rotation_between, slide::R_between):
//   - e → −1 (s, t nearly opposite): 1 + e from e = s·t keeps few digits (about δ²/2 at
//     π − δ), so the printed q is not a unit quaternion; the lesson takes √(2(1 + e)) as
//     ‖s + t‖, exact, prints the formula's error beside, and e as −1 + (1 + e).
//   - s = t (‖s − t‖ < 1e-8): no rotation, q = (0, 0, 0, 1); t alone is drawn, named s = t.
//   - s = −t exactly (‖s + t‖ < 1e-8): s × t = 0 and q is 0/0. The slide: any axis
//     perpendicular to s will do; here u = s̄/‖s̄‖ of lesson 10's stable basis
//     (slide::orthonormal_basis(s).s): q = (u, 0), a half turn, and R = 2uuᵀ − I.
// Left out on purpose: other rotations taking s to t (this is the shortest arc); look-at.
#include "base/subscript.hpp"  // hg::superscript: M^q with a raised q
#include "draw/arcs.hpp"       // hg::Arc, hg::stroke: s turned about u, as a path
#include "lesson/lesson.hpp"   // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"     // slide::rotation_between, R_between, to_matrix_unit, pow_q

#include <cmath>

int main(int argc, char** argv) {
  using slide::Quat;
  glm::dvec3 s_given{1.0, 0.1, 0.5};    // direction s (normalised by the lesson)
  glm::dvec3 t_given{-0.3, 1.0, 0.15};  // direction t that s is turned onto

  hg::Lesson lesson(
      {.id = "13_rotate_to",
       .title = {"Rotating one vector onto another", "Egy vektor forgatása egy másikba"},
       .formula = {"q̂ = ((s × t)/√(2(1+e)), √(2(1+e))/2),   e = s·t = cos 2φ = cos θ"},
       .summary = {"the quaternion q and matrix R(s, t) that turn direction s "
                   "onto direction t, near-opposite and opposite included",
                   "az s irányt a t irányba forgató q kvaternió és R(s, t) mátrix, közel "
                   "ellentétes és ellentétes irányokra is"}});
  lesson.direction("--s", "direction s (normalised)", s_given, {-10, 10});
  lesson.direction("--t", "direction t (normalised)", t_given, {-10, 10});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const glm::dvec3 s = slide::unit(s_given), t_end = slide::unit(t_given);
    // The animation runs t along the arc, t = q^k s (q^k)* for k = 0 → 1; a still is --t.
    const Quat q_end = slide::rotation_between(s, t_end);
    const glm::dvec3 t =
        frame.progress < 1 ? slide::rotate(slide::pow_q(q_end, frame.progress), s) : t_end;
    const glm::dvec3 v = glm::cross(s, t);         // slide: v = s × t
    const double e = slide::e_between(s, t);       // POI slide: e = s·t = cos 2φ (erratum 18)
    const Quat q = slide::rotation_between(s, t);  // POI slide: q = (v/√(2(1+e)), √(2(1+e))/2)
    const slide::mat4 R = slide::R_between(s, t);     // POI slide: R(s, t)
    const bool opposite = glm::length(s + t) < 1e-8;  // slides.hpp's test: the fallback axis
    const bool same = glm::length(s - t) < 1e-8;      // s = t: no rotation, q = (0, 0, 0, 1)
    // u = (s × t)/‖s × t‖, the axis q turns about; for s = ±t rotation_between's fallback.
    const glm::dvec3 u =
        glm::length(q.v) > 0 ? glm::normalize(q.v) : slide::orthonormal_basis(s).s;
    const double two_phi = slide::rotation_angle(q);  // 2φ, the angle between s and t
    const double error = glm::length(slide::transform_direction(R, s) - t);  // |R s − t|
    // The printed formula, 1 + e taken from e: exact far from e = −1, 0/0 where 1 + e ≤ 0.
    const bool printed = 1 + e > 0;
    const double root = std::sqrt(printed ? 2 * (1 + e) : 1.0);
    const Quat q_printed{v / root, root / 2};
    const double error_printed =
        glm::length((q_printed * Quat{s, 0} * slide::conj(q_printed)).v - t);

    // The sphere seen from the lessons' usual direction, with room for the labels round it.
    const std::vector<glm::vec3> room = hg::circle_edges({4.6, 3.35, 7.6}, 1.3);
    frame.fit({room.begin(), room.end()}, {.from = {4.6, 3.35, 7.6}, .fill = 0.9});
    if (!frame.plain())  // the sphere's outline and the great circle of s and t
      for (glm::dvec3 normal : {glm::dvec3(4.6, 3.35, 7.6), u})
        frame.lines(hg::circle_edges(normal, 1.0), glm::vec4(hg::color::grid, 1));
    if (two_phi > 1e-9) {  // s turned about u by 0 → 2φ in 1° steps, fanned in to the centre
      const hg::Arc arc{{0, 0, 0}, u, s, two_phi};
      const std::vector<glm::vec3> way = arc.points(hg::steps_of(glm::degrees(two_phi), 1));
      std::vector<glm::vec3> fan;
      for (size_t k = 0; k < way.size(); k += 6) fan.insert(fan.end(), {glm::vec3(0), way[k]});
      frame.draw("arc from s to t", frame.mesh(hg::stroke(way, {0.018f, hg::color::accent})),
                 glm::dmat4(1.0), hg::color::white);
      if (!frame.plain())
        frame.lines(fan, glm::vec4(glm::mix(hg::color::accent, hg::color::background, .5f), 1));
      frame.label(0.5 * arc.middle(), "θ = 2φ = " + hg::format_degrees(two_phi, 0),
                  hg::color::accent);
    }
    if (!same) {  // s = t: the t arrow alone, named for both; no axis to turn about
      frame.arrow("s", {0, 0, 0}, s, hg::color::ghost);
      frame.arrow("axis u", {0, 0, 0}, 0.8 * u, hg::color::text);
      frame.label(s, "s", hg::color::muted);
      frame.label(u, hg::Text{"u", "u"} +
                         (opposite ? hg::Text{" (fallback)", " (tetszőleges)"} : hg::Text()));
    }
    frame.arrow("t", {0, 0, 0}, t, hg::color::object);
    frame.label(t, same ? "s = t = R(s, t) s" : "t = R(s, t) s", hg::color::object);

    frame.value("s", hg::json::vec(s));
    frame.value("t", hg::json::vec(t));
    frame.value("e", e);
    frame.value("v", hg::json::vec(v));
    frame.value("u", hg::json::vec(u));
    frame.value("theta", glm::degrees(two_phi));    // the full turn θ = 2φ, as in lesson 11
    frame.value("phi", glm::degrees(two_phi / 2));  // the slide's φ
    frame.value("q", hg::json::quat(q));
    frame.value("opposite", opposite);
    frame.value("same", same);
    frame.value("error", error);
    frame.value("q_printed", printed ? hg::json::quat(q_printed) : hg::json::Value());
    frame.value("error_printed", printed ? hg::json::Value(error_printed) : hg::json::Value());
    frame.note({"s, t normalised:", "s és t normalizálva:"});
    frame.note("s = " + hg::format_point(s), hg::color::muted);
    frame.note("t = " + hg::format_point(t), hg::color::object);
    const bool near = 1 + e > 0 && 1 + e < 1e-6;  // e rounds to −1: the digits that matter
    frame.note("e = s·t = cos 2φ = " +
               (near ? "−1 + " + hg::format_small(1 + e) : hg::format_entry(e)));
    frame.note("θ = 2φ = " +
               (near ? "180° − " + hg::format_small(180 - glm::degrees(two_phi)) + "°"
                     : hg::format_degrees(two_phi, 1)));
    if (same) frame.note({"s = t: no rotation", "s = t: nincs forgatás"});  // q̂ = (0, 0, 0, 1)
    if (!same) frame.note((opposite ? "u = " : "u = (s × t)/‖s × t‖ = ") + hg::format_point(u));
    frame.note("q̂ = " + hg::format_quat(q));
    frame.matrix("R", "R(s, t) =", R);
    frame.note("|M" + hg::superscript('q') + " − R(s, t)| = " +
               hg::format_small(slide::max_abs_diff(slide::to_matrix_unit(q), R)) +
               ",  |R s − t| = " + hg::format_small(error));
    const glm::vec3 warn = e < -0.999 ? hg::color::accent : hg::color::muted;
    if (opposite) {
      for (const hg::Text& line :
           {hg::Text{"s = −t: s × t = 0 and q̂ = 0/0;",
                     "ellentétes s és t: s × t = 0, q̂ = 0/0;"},
            hg::Text{"any axis perpendicular to s will do:",
                     "bármely s-re merőleges tengely jó:"},
            hg::Text{"u = s̄/‖s̄‖ of the axis–angle basis", "u = s̄/‖s̄‖, a tetszőleges tengely"},
            hg::Text{"(lesson 10), a half turn",
                     "körüli forgatás bázisából (10.): félfordulat"}})
        frame.note(line, hg::color::accent);
    } else {
      frame.note(hg::Text{"here 1 + e = ‖s + t‖²/2 = ", "itt 1 + e = ‖s + t‖²/2 = "} +
                 hg::format_number(glm::dot(s + t, s + t) / 2));
      frame.note(
          hg::Text{"as printed, 1 + e = 1 + s·t = ", "a dia szerint 1 + e = 1 + s·t = "} +
              hg::format_number(1 + e) + (printed ? "" : ": 0/0"),
          warn);
      if (printed)
        frame.note("  n(q̂) − 1 = " + hg::format_small(slide::n(q_printed) - 1) +
                       ",  |q̂ s q̂* − t| = " + hg::format_small(error_printed),
                   warn);
    }
  });
}
