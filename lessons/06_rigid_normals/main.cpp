// 06 Merevtest-transzformáció, normálvektorok, inverz (Rigid body, normals, inverse)
//
// Slide: X = T(t) R = | r00 r01 r02 t_x |    X⁻¹ = (T(t) R)⁻¹ = R⁻¹ T(t)⁻¹ = Rᵀ T(−t)
//                     | r10 r11 r12 t_y |
//                     | r20 r21 r22 t_z |    Normals: N = (M⁻¹)ᵀ, of the upper-left 3×3
//                     |  0   0   0   1  |    M̄ of M; or adj(M̄)ᵀ, "no division needed"
// Here R = Ry(φ), and the sphere is placed by M = X S(s) H_ij(h) = T(t) Ry(φ) S(s) H_ij(h).
// The picture: the unit sphere squashed by M, twice, with small arrows for normals on its
// outline. Left: normals multiplied by M̄ itself (shaders/lit.* handed M̄ as their normal
// matrix): the arrows lean off the surface, light and shade do not follow the shape (the
// headings write M n: M takes a direction (n, 0) by M̄ alone). Right: normals by
// N = (M̄⁻¹)ᵀ, perpendicular to the outline, lit as a real ellipsoid. The panel checks the
// rigid-body inverse Rᵀ T(−t) against the general one (adjoint method) and prints N.
// A similarity M̄ (a uniform scale, M̄ᵀ M̄ = k² I) keeps n's direction: "normalise", not wrong.
// The animation squashes from I to S(s), shears from h = 0 (a mirror from the first frame).
// Erratum 20: adj(M̄)ᵀ = det(M̄) (M̄⁻¹)ᵀ, so "no division needed" flips every normal inward
// when det M̄ < 0 (a mirror, an odd number of negative s): then the right view also shows
// adj(M̄)ᵀ n as red arrows over the sphere, pointing in; N uses adj(M̄)ᵀ · sign(det M̄).
// Left out on purpose: a singular M (a flat sphere has no normals); LU, Gauss elimination.
#include "base/error.hpp"     // hg::UsageError: a factor too small for N to exist
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::rigid_inverse, inverse_adjoint, normal_matrix, adjoint

#include <cmath>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  glm::dvec3 s{0.6, 1.8, 1};     // scale factors s_x, s_y, s_z of S(s)
  std::string shear = "xy";      // IJ of H_ij(h): i changes by h times j
  double h = 0;                  // shear factor h; 0: no shear
  double phi = 30;               // rotation angle φ of R = Ry(φ), degrees
  glm::dvec3 t{0.4, 2.0, -0.3};  // translation vector t of X = T(t) R, scene units

  hg::Lesson lesson(
      {.id = "06_rigid_normals",
       .title = {"Rigid-body transform, normals, inverse",
                 "Merevtest-transzformáció, normálvektorok, inverz"},
       .formula = {"X⁻¹ = (T(t) R)⁻¹ = Rᵀ T(−t),    N = (M⁻¹)ᵀ"},
       .summary = {"normals of a squashed sphere by M (wrong) and by (M⁻¹)ᵀ; the rigid inverse",
                   "egy lapított gömb normálvektorai M-mel (hibás) és (M⁻¹)ᵀ-vel; a "
                   "merevtest-transzformáció inverze"}});
  lesson.option("--s", "X,Y,Z", "scale factors of S(s), each at least 0.1 in size", s, {-3, 3});
  lesson.option("--shear", "IJ of H_ij(h): coordinate i changes by h times coordinate j", shear,
                {"xy", "xz", "yx", "yz", "zx", "zy"});
  lesson.option("--h", "S", "shear factor h of H_ij(h) (0: no shear)", h, {-2, 2});
  lesson.option("--phi", "DEG", "rotation angle φ of R = Ry(φ)", phi, {-180, 180});
  lesson.option("--t", "X,Y,Z", "translation vector t of X = T(t) R", t, {-4, 4});
  lesson.check([&] {
    for (int i = 0; i < 3; ++i)
      if (std::abs(s[i]) < 0.1)
        throw hg::UsageError("--s: each factor must be at least 0.1 in size (N = (M⁻¹)ᵀ)");
  });

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The rigid-body transform and its two inverses.
    const glm::dmat4 R = slide::Ry(glm::radians(phi)), X = slide::T(t) * R;
    const glm::dmat4 X_inv_rigid = slide::rigid_inverse(X);  // POI slide: X⁻¹ = Rᵀ T(−t)
    const glm::dmat4 X_inv = slide::inverse_adjoint(X);      // the general adjoint method

    // The animation runs S from I to S(s) (the sign kept: a mirror stays one) and h from 0.
    auto S_at = [&](double u) {
      return slide::S(glm::sign(s) * (glm::dvec3(1) + u * (glm::abs(s) - 1.0)));
    };
    const auto [i, j] = slide::shear_pair(shear);
    auto M_at = [&, i = i, j = j](double u) { return X * S_at(u) * slide::H(i, j, u * h); };
    const glm::dmat4 M = M_at(frame.progress);
    const glm::dmat3 M_bar = slide::upper3x3(M);
    const glm::dmat3 N = slide::normal_matrix(M);  // POI slide: N = (M̄⁻¹)ᵀ
    const glm::dmat3 N_wrong = M_bar;              // what the left view does: n′ = M̄ n
    const double det = slide::det3(M_bar);
    const glm::dmat3 adj_t = glm::transpose(slide::adjoint(M_bar));  // "no division needed"
    const glm::dmat3 MtM = glm::transpose(M_bar) * M_bar;            // k² I for a similarity
    const bool similar = slide::max_abs_diff(MtM, glm::dmat3(slide::trace(MtM) / 3)) < 1e-12;

    // Normals at 16 points of the sphere's great circle z = 0, which the cameras see as
    // the outline: a normal there lies in the picture, so a wrong one visibly leans.
    std::vector<glm::dvec3> n;
    for (int k = 0; k < 16; ++k)
      n.push_back(
          {std::cos(k * glm::pi<double>() / 8), std::sin(k * glm::pi<double>() / 8), 0});
    constexpr double length = 0.45;  // of a normal arrow, scene units
    const glm::dvec3 from = slide::transform_direction(R, {0.2, 0.35, 1});  // face on to it
    std::vector<glm::dvec3> seen;  // the sphere and both arrows, 26 ways out, every frame
    for (const double u : {0.0, 0.5, 1.0})
      for (int k = 0; k < 27; ++k) {
        const glm::dvec3 d(k % 3 - 1, k / 3 % 3 - 1, k / 9 - 1);
        if (k == 13) continue;  // d = 0
        const glm::dmat3 A = slide::upper3x3(M_at(u));
        const glm::dvec3 p = slide::transform_point(M_at(u), glm::normalize(d));
        seen.insert(seen.end(),
                    {p, p + length * glm::normalize(A * d),
                     p + length * glm::normalize(slide::normal_matrix(M_at(u)) * d)});
      }

    auto [left, right] = frame.columns<2>();
    left.heading(similar ? hg::Text{"n′ = M n: same direction; normalise",  // N's, longer
                                    "n′ = M n: jó irány; normalizáljuk"}
                         : hg::Text{"n′ = M n: wrong", "n′ = M n: hibás"},
                 similar ? hg::color::text : hg::color::x);
    right.heading({"n′ = (M⁻¹)ᵀ n: right", "n′ = (M⁻¹)ᵀ n: helyes"});
    // The lit shader with M̄ as its normal matrix: the same program, the wrong uniform.
    const hg::Program& lit = frame.program("lit.vert", "lit.frag");
    const glm::mat3 wrong(N_wrong);
    for (hg::View* view : {&left, &right}) {
      view->fit(seen, {.from = from, .fovy_degrees = 28, .fill = 0.9});
      view->ground(3);  // no axes: they would stand inside the sphere
    }
    left.draw("sphere, normals by M", hg::mesh::sphere(), M, hg::color::object, lit,
              [wrong](const hg::Program& p) { p.set("u_normal_matrix", wrong); });
    right.draw("sphere, normals by N", hg::mesh::sphere(), M);  // the renderer's N
    for (size_t k = 0; k < n.size(); ++k) {
      const glm::dvec3 p = slide::transform_point(M, n[k]);  // n = p on the unit sphere
      const std::string id = " " + std::to_string(k);
      left.arrow("M n" + id, p, p + length * glm::normalize(N_wrong * n[k]), hg::color::accent);
      right.arrow("N n" + id, p, p + length * glm::normalize(N * n[k]), hg::color::accent);
      if (det < 0)  // erratum 20: adj(M̄)ᵀ n without sign(det) points into the mirror image
        right.on_top().arrow("adj(M)T n" + id, p, p + length * glm::normalize(adj_t * n[k]),
                             hg::color::x);
    }

    frame.value("X", hg::json::rows(X));
    frame.matrix("X_inv_rigid", {"X⁻¹ = Rᵀ T(−t) ="}, X_inv_rigid);
    frame.value("X_inv", hg::json::rows(X_inv));
    frame.note(
        hg::Text{"adjoint method: max |difference| = ", "adjungált módszer: max |eltérés| = "} +
        hg::format_entry(slide::max_abs_diff(X_inv, X_inv_rigid)));
    frame.matrix("M", "M = T(t) Ry(φ) S(s)" + (h != 0 ? " H_" + shear + "(h)" : "") + " =", M);
    frame.matrix("N", {"N = (M̄⁻¹)ᵀ, M̄ = 3×3 of M:", "N = (M̄⁻¹)ᵀ, M̄ = M 3×3-as része:"}, N);
    frame.value("N_wrong", hg::json::rows(N_wrong));
    frame.value("det", det);
    frame.value("similarity", similar);
    frame.note("adj(M̄)ᵀ = det(M̄) N,  det M̄ = " + hg::format_entry(det));
    if (det < 0)
      frame.note(
          {"det < 0: adj(M̄)ᵀ n points in (red)", "det < 0: adj(M̄)ᵀ n befelé mutat (piros)"},
          hg::color::x);
    frame.note({"so: N = adj(M̄)ᵀ · sign(det M̄)  (erratum 20)",
                "ezért: N = adj(M̄)ᵀ · sign(det M̄)  (20. hiba)"},
               hg::color::muted);
  });
}
