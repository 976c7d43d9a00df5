// 11 Kvaterniók (Quaternions)
//
// Slide: q = (q_v, q_w) = i q_x + j q_y + k q_z + q_w, an egységkvaternió (n(q) = 1)
//   q = (sin φ u_q, cos φ) turns p̂ = (p, 0) by 2φ about u_q:  p′ = q p̂ q⁻¹,
//   q⁻¹ = q*/n(q)² = q* = (−q_v, q_w) for a unit q, and
//          | 1 − s(q_y² + q_z²)  s(q_x q_y − q_w q_z)  s(q_x q_z + q_w q_y)  0 |
//   M^q =  | s(q_x q_y + q_w q_z)  1 − s(q_x² + q_z²)  s(q_y q_z − q_w q_x)  0 |,  s = 2/n(q)²
//          | s(q_x q_z − q_w q_y)  s(q_y q_z + q_w q_x)  1 − s(q_x² + q_y²)  0 |
//          | 0                     0                     0                   1 |
//   The slide's φ is HALF the rotation angle θ = 2φ (as in lesson 13). --phi is the full
//   turn θ, as glm::angleAxis takes it; the image says so and prints both θ and φ = θ/2.
// The picture, two views. Left, q p̂ q⁻¹ on one vector: the axis u (dark), p (grey), p′
// (orange), and the orange arc p's tip runs along on its circle about u (grey). Right,
// M^q on a whole object: the airplane in object space (grey ghost) and turned by M^q
// (coloured), with p and M^q p = p′ again. The animation turns θ from 0 to --phi; at
// θ = 360° the quaternion is −1 = (0, 0, 0, −1) and M^q = I: q and −q turn alike. With p
// along u (p ∥ u) p′ = p: one arrow, and the panel says so.
// Errata: 12 (the slide says q and q⁻¹ give the same rotation: it is q and −q; q⁻¹ turns
// back, shown as q⁻¹ p′ q = p), 13 (s = 2/n(q)², not 2/n(q)) and 15 (entry (1,1) of the
// unit form is 1 − 2(q_x² + q_z²), not 1 − s(...)): M^q is slide::to_matrix_unit, which
// applies both, and equals slide::to_matrix (any length) for this unit q.
// Left out on purpose: products of two rotations (c = r q, shown by lesson 12's keys),
// matrix → quaternion (slides.hpp has both methods), exp, log and powers.
#include "base/subscript.hpp"  // hg::superscript: M^q with a raised q
#include "draw/arcs.hpp"       // hg::Arc, hg::stroke: p's tip turned about u, as a path
#include "lesson/lesson.hpp"   // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"     // slide::Quat, quat_from_axis_angle, inverse, to_matrix_unit

#include <algorithm>
#include <cmath>

int main(int argc, char** argv) {
  using slide::Quat;
  glm::dvec3 axis{0.25, 1.0, 0.35};  // rotation axis u (normalised by the lesson)
  double theta = 120;                // the full rotation angle θ = 2φ, degrees (--phi)
  glm::dvec3 p{1.2, -0.2, 1.0};      // the vector p that q turns
  constexpr double airplane = 1.0;   // the airplane's scale: about as long as p

  hg::Lesson lesson({.id = "11_quaternion",
                     .title = {"Quaternions", "Kvaterniók"},
                     .formula = {"p̂′ = q̂ p̂ q̂⁻¹,   q̂ = (sin φ u, cos φ),   θ = 2φ,   n(q̂) = 1"},
                     .summary = {"a vector turned by a unit quaternion, q p q^-1, beside the "
                                 "matrix M^q turning an airplane",
                                 "egy vektor egységkvaternióval forgatva, q p q⁻¹, mellette az "
                                 "M^q mátrix egy repülőt forgat"}});
  lesson.direction("--axis", "rotation axis u (normalised)", axis, {-10, 10});
  lesson.option("--phi", "DEG", "the full turn θ = 2φ; q = (sin φ u, cos φ)", theta,
                {-720, 720});
  lesson.option("--p", "X,Y,Z", "the vector p turned by q p q^-1", p, {-3, 3});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const glm::dvec3 u = slide::unit(axis);
    const double theta_now = frame.progress * glm::radians(theta);  // θ = 2φ grows from 0
    // POI slide: q = (sin φ u_q, cos φ), φ = θ/2
    const Quat q = slide::quat_from_axis_angle(u, theta_now);
    const Quat q_inv = slide::inverse(q);                // slide: q⁻¹ = q*/n(q)² = q*
    const Quat p_hat{p, 0.0};                            // slide: p̂ = (p, 0)
    const glm::dvec3 p_rotated = (q * p_hat * q_inv).v;  // POI slide: p′ = q p̂ q⁻¹
    const glm::dvec3 p_minus_q = (-q * p_hat * slide::inverse(-q)).v;  // −q: the same
    const glm::dvec3 p_back = (q_inv * Quat{p_rotated, 0.0} * q).v;    // q⁻¹ undoes it
    const slide::mat4 M_q = slide::to_matrix_unit(q);  // POI slide: M^q (errata 13, 15)
    const glm::dvec3 M_q_p = slide::transform_direction(M_q, p);

    // What both views keep in view in every frame: the axis through the origin, p's whole
    // circle about it, and the airplane however it is turned.
    const double reach = std::max(glm::length(p), 1.2) + 0.35;
    const hg::Arc circle{{0, 0, 0}, u, p, glm::two_pi<double>()};  // p's tip about u
    std::vector<glm::dvec3> seen = {-reach * u, reach * u};
    for (int k = 0; k <= 48; ++k) seen.push_back(circle.at(circle.phi * k / 48));
    for (const glm::dvec3& c : hg::corners(glm::dvec3(-0.9), glm::dvec3(0.9)))
      seen.push_back(c);
    const hg::Fit from{.from = {4.6, 3.8, 7.6}, .fill = 0.9};
    const glm::dvec3 centre = glm::dot(p, u) * u;         // the centre of p's circle
    const bool on_axis = glm::length(p - centre) < 1e-6;  // p ∥ u: p does not move

    // The axis through the origin, thinner than the vectors, its head at +u.
    const hg::Mesh& axis_line = frame.mesh(hg::stroke(
        {glm::vec3(-reach * u), glm::vec3((reach - 0.3) * u)}, {0.015f, hg::color::text}));
    auto draw_axis = [&](hg::View& view) {
      view.draw("axis u", axis_line, glm::dmat4(1.0), hg::color::white);
      view.arrow("u", (reach - 0.4) * u, reach * u, hg::color::text);
      view.label(reach * u, "u");
    };
    auto [left, right] = frame.columns<2>();
    left.heading({"q̂ p̂ q̂⁻¹ turns one vector", "q̂ p̂ q̂⁻¹ egy vektort forgat"});
    left.fit(seen, from);
    draw_axis(left);
    if (!left.plain() && !on_axis) left.lines(circle.edges(48), glm::vec4(hg::color::grid, 1));
    if (!on_axis && std::abs(theta_now) > 1e-9) {
      const hg::Arc arc{{0, 0, 0}, u, p, theta_now};  // p's tip from 0 to θ: 2° steps
      const std::vector<glm::vec3> way = arc.points(hg::steps_of(theta_now, glm::radians(2.0)));
      left.draw("arc of p", frame.mesh(hg::stroke(way, {0.02f, hg::color::accent})),
                glm::dmat4(1.0), hg::color::white);
      left.label((centre + arc.middle()) / 2.0, "θ = 2φ = " + hg::format_degrees(theta_now, 0),
                 hg::color::accent);
    }
    if (!on_axis) left.arrow("p", {0, 0, 0}, p, hg::color::ghost);  // p ∥ u: p′ = p, one arrow
    if (!on_axis) left.label(p, "p̂ = q̂⁻¹ p̂′ q̂", hg::color::muted);
    left.arrow("p′", {0, 0, 0}, p_rotated, hg::color::accent);
    left.label(p_rotated, on_axis ? "p′ = p" : "p̂′ = q̂ p̂ q̂⁻¹", hg::color::accent);

    const std::string Mq = "M" + hg::superscript('q');  // as the slide writes it
    right.heading({Mq + " turns every point", Mq + " minden pontot forgat"});
    right.fit(seen, from);
    draw_axis(right);
    const slide::mat4 scale = slide::S(airplane, airplane, airplane);
    right.ghost("airplane (object space)", hg::mesh::airplane(), scale);
    right.draw("airplane", hg::mesh::airplane(), M_q * scale, hg::color::white);
    right.arrow("M^q p", {0, 0, 0}, M_q_p, hg::color::accent);
    right.label(M_q_p, Mq + " p = p′", hg::color::accent);

    frame.value("phi", glm::degrees(theta_now / 2));  // the slide's φ
    frame.value("theta", glm::degrees(theta_now));    // the full turn θ = 2φ
    frame.value("u", hg::json::vec(u));
    frame.value("q", hg::json::quat(q));
    frame.value("q_inv", hg::json::quat(q_inv));
    frame.value("p", hg::json::vec(p));
    frame.value("p_rotated", hg::json::vec(p_rotated));
    frame.value("p_rotated_minus_q", hg::json::vec(p_minus_q));
    frame.value("p_back", hg::json::vec(p_back));
    frame.value("M_q_p", hg::json::vec(M_q_p));
    frame.note("u = " + hg::format_point(u));
    frame.note("θ = 2φ = " + hg::format_degrees(theta_now, 1) +
               " (--phi),  φ = " + hg::format_degrees(theta_now / 2, 1));
    frame.note("q̂ = " + hg::format_quat(q) + ",  n(q̂) = " + hg::format_entry(slide::n(q)));
    frame.note("q̂⁻¹ = q̂* = " + hg::format_quat(q_inv));
    frame.note("−q̂ = " + hg::format_quat(-q));
    frame.note("p = " + hg::format_point(p), hg::color::muted);
    frame.note("p′ = q̂ p̂ q̂⁻¹ = " + hg::format_point(p_rotated), hg::color::accent);
    if (on_axis) frame.note({"p ∥ u: unchanged, p′ = p", "p ∥ u: nem mozdul, p′ = p"});
    frame.note(hg::Text{"(−q̂) p̂ (−q̂)⁻¹ = p̂′: the same rotation",
                        "(−q̂) p̂ (−q̂)⁻¹ = p̂′: ugyanaz a forgatás"});
    frame.note(hg::Text{"q̂⁻¹ p̂′ q̂ = p̂: q̂⁻¹ turns back (erratum 12)",
                        "q̂⁻¹ p̂′ q̂ = p̂: q̂⁻¹ visszaforgat (12. hiba)"});
    frame.matrix("M_q", Mq + " =", M_q);
    frame.note(Mq + " p = " + hg::format_point(M_q_p), hg::color::accent);
    frame.note(hg::Text{"s = 2/n(q̂)² = 2 (errata 13, 15)", "s = 2/n(q̂)² = 2 (13., 15. hiba)"});
  });
}
