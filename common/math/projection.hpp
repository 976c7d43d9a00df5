// projection.hpp: Vetítés (projection): orthographic, perspective, field of view,
// stereo and the viewport.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// Plane conventions, per function:
//   SIGNED planes (the slides): n and f are z VALUES in eye space; the camera looks down
//     −z, so a visible box has 0 > n > f (e.g. n = −1, f = −100).
//   POSITIVE distances (OpenGL, GLM, the lessons' --near/--far): N = −n > 0, F = −f > 0.
//   l, r, b, t are x and y values (at the near plane for a frustum) in both.
// Clip space → NDC is homogeneous_divide; OpenGL NDC is [−1, 1]³ and left-handed.

// The simplest orthographic projection (drops z):
//   P_O = ( 1 0 0 0 )       det P_O = 0, so it has no inverse.
//         ( 0 1 0 0 )
//         ( 0 0 0 0 )
//         ( 0 0 0 1 )
mat4 P_O();

// Orthographic projection of the box (l, b, n)–(r, t, f) onto [−1, 1]³, SIGNED planes:
//   P_o = S(s) T(t)
//       = ( 2/(r−l) 0       0       −(r+l)/(r−l) )
//         ( 0       2/(t−b) 0       −(t+b)/(t−b) )
//         ( 0       0       2/(f−n) −(f+n)/(f−n) )
//         ( 0       0       0        1           )
// (l, b, n) → (−1, −1, −1), (r, t, f) → (1, 1, 1).
// glm::ortho(l, r, b, t, N, F) = P_o(l, r, b, t, −N, −F).
// Throws std::domain_error if r = l, t = b or f = n.
mat4 P_o(double l, double r, double b, double t, double n, double f);

// P_o⁻¹ = T(c) S((r−l)/2, (t−b)/2, (f−n)/2), c = ((r+l)/2, (t+b)/2, (f+n)/2) the box
// centre. The slide prints T(−t) S(...): there t is the translation vector of P_o =
// S(s) T(t), t = −c, so T(−t) = T(c); it is NOT the top plane t.
mat4 P_o_inverse(double l, double r, double b, double t, double n, double f);

// Perspective projection onto the plane z = −d (d > 0), eye at the origin (the slide's
// first P_p, "Perspektív vetítési mátrix"; named P_simple here to tell it from the
// frustum matrix below):
//   P_simple(d) = ( 1 0 0    0 )   P_simple p = (p_x, p_y, p_z, −p_z/d)
//                 ( 0 1 0    0 )     → (−d p_x/p_z, −d p_y/p_z, −d, 1) after the divide
//                 ( 0 0 1    0 )
//                 ( 0 0 −1/d 0 )
// Throws std::domain_error unless d > 0.
mat4 P_simple(double d);

// The frustum matrix exactly as printed, SIGNED planes (0 > n > f):
//   ( 2n/(r−l) 0        −(r+l)/(r−l)  0           )
//   ( 0        2n/(t−b) −(t+b)/(t−b)  0           )
//   ( 0        0         (f+n)/(f−n) −2fn/(f−n)   )
//   ( 0        0         1            0           )
// Erratum 4: after the divide z = n → −1 and z = f → +1 as the slide says, but
// w_clip = z_eye < 0 for every visible point, so OpenGL clipping rejects everything.
// Kept for the erratum lessons and tests; draw with P_p or P_p_gl. Accepts any non-zero
// n ≠ f (erratum 5 calls it with positive distances); throws if r = l, t = b, f = n,
// n = 0 or f = 0.
mat4 P_p_printed(double l, double r, double b, double t, double n, double f);

// The frustum matrix to use with SIGNED planes: P_p = −P_p_printed (last row
// (0, 0, −1, 0)): the same NDC point, and w_clip = −z_eye > 0 in front of the camera.
// Throws std::domain_error unless 0 > n, 0 > f, n ≠ f, r ≠ l, t ≠ b.
mat4 P_p(double l, double r, double b, double t, double n, double f);

// The frustum matrix with POSITIVE distances N, F (glm::frustum, glFrustum):
//   ( 2N/(r−l) 0         (r+l)/(r−l)   0           )
//   ( 0        2N/(t−b)  (t+b)/(t−b)   0           )
//   ( 0        0        −(F+N)/(F−N)  −2FN/(F−N)   )
//   ( 0        0        −1             0           )
// Erratum 5 ("first multiply by S(1, 1, −1)"), precisely:
//   P_p_gl(l,r,b,t,N,F) = P_p_printed(l,r,b,t,N,F) · S(1,1,−1) = P_p(l,r,b,t,−N,−F).
// Throws std::domain_error unless N > 0, F > 0, N ≠ F, r ≠ l, t ≠ b.
mat4 P_p_gl(double l, double r, double b, double t, double N, double F);

// Field of view ("látómező"): φ = 2 arctan(w / (2d)), w the width seen at distance d.
// Throws std::domain_error unless d > 0.
double fov(double w, double d);

// The planes of a frustum at the near plane (x and y values).
struct Frustum {
  double l, r, b, t;
};
// The window scaled by k: the frustum's cross-section k times as far, or a box's.
inline Frustum operator*(double k, const Frustum& f) {
  return {k * f.l, k * f.r, k * f.b, k * f.t};
}

// Symmetric frustum from a vertical field of view (radians), aspect = width/height and
// the POSITIVE near distance N: t = N tan(fovy/2), b = −t, r = aspect·t, l = −r.
// P_p_gl(l, r, b, t, N, F) then equals glm::perspective(fovy, aspect, N, F).
// Throws std::domain_error unless 0 < fovy < π, aspect > 0, N > 0.
Frustum frustum_from_fovy(double fovy, double aspect, double N);

// One eye's asymmetric frustum ("aszimmetrikus csonka gúla, sztereó látás"), the
// off-axis (parallel-axis asymmetric) method. Both eyes look down −z along parallel
// axes; the eye sits at x = eye_offset (e.g. ±IPD/2) and shares with the other eye the
// screen rectangle at distance convergence_distance, half-width
// a = aspect · convergence_distance · tan(fovy/2). Relative to the eye:
//   l = (−a − eye_offset) N / convergence_distance,
//   r = ( a − eye_offset) N / convergence_distance,   t = N tan(fovy/2), b = −t.
// The view matrix must translate by −eye_offset along x as well (T(−eye_offset, 0, 0)).
// Throws std::domain_error unless 0 < fovy < π, aspect > 0, N > 0, distance > 0.
Frustum stereo_frustum(double fovy, double aspect, double N, double convergence_distance,
                       double eye_offset);

// Nézeti ablak (viewport) and mélység-távolság (depth range): NDC → window coordinates,
//   x_w = x + (x_ndc + 1) w/2,   y_w = y + (y_ndc + 1) h/2,
//   z_w = ((f_d − n_d) z_ndc + f_d + n_d) / 2          (glViewport, glDepthRange)
// As a matrix (applied to (x_ndc, y_ndc, z_ndc, 1)):
//   ( w/2 0   0           x + w/2     )
//   ( 0   h/2 0           y + h/2     )
//   ( 0   0   (f_d−n_d)/2 (f_d+n_d)/2 )
//   ( 0   0   0           1           )
// Throws std::domain_error unless w > 0 and h > 0.
mat4 viewport(double x, double y, double w, double h, double n_d = 0.0, double f_d = 1.0);
double depth_range(double z_ndc, double n_d = 0.0, double f_d = 1.0);
vec3 ndc_to_window(const vec3& ndc, double x, double y, double w, double h, double n_d = 0.0,
                   double f_d = 1.0);

// The view volume ("nézeti térfogat") of a camera with view V (rigid: world → eye) and
// projection P (eye → clip), in world space: NDC → world, the cube [−1, 1]³ mapped by
//   V⁻¹ P⁻¹   (and divided by w): a box for P_o, a csonka gúla (frustum) for P_p.
// Its faces z = −1 and z = +1 are the near and far planes. Throws std::domain_error if V
// is not rigid or P is singular.
mat4 view_volume(const mat4& V, const mat4& P);

}  // namespace slide
