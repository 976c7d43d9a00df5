// projection.cpp: the projection matrices, the frustums and the viewport.
#include "math/projection.hpp"

#include "math/internal.hpp"       // fail, number
#include "math/rigid_normals.hpp"  // rigid_inverse, inverse, for the view volume
#include "math/scaling.hpp"        // S, for P_o⁻¹
#include "math/translation.hpp"    // T, for P_o⁻¹

#include <cmath>
#include <numbers>

namespace slide {

namespace {

void require_box(double l, double r, double b, double t, double n, double f,
                 const std::string& function) {
  if (r == l) fail(function, "r = l (zero width)");
  if (t == b) fail(function, "t = b (zero height)");
  if (f == n) fail(function, "f = n (zero depth)");
  if (!std::isfinite(l + r + b + t + n + f)) fail(function, "a plane is not finite");
}

}  // namespace

mat4 P_O() {
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, 1, 0, 0},
      {0, 0, 0, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 P_o(double l, double r, double b, double t, double n, double f) {
  require_box(l, r, b, t, n, f, "P_o");
  // slide: P_o = S(s) T(t), multiplied out
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {2 / (r - l), 0, 0, -(r + l) / (r - l)},
      {0, 2 / (t - b), 0, -(t + b) / (t - b)},
      {0, 0, 2 / (f - n), -(f + n) / (f - n)},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 P_o_inverse(double l, double r, double b, double t, double n, double f) {
  require_box(l, r, b, t, n, f, "P_o_inverse");
  const vec3 centre((r + l) / 2, (t + b) / 2, (f + n) / 2);     // = −(P_o's translation)
  return T(centre) * S((r - l) / 2, (t - b) / 2, (f - n) / 2);  // slide: T(−t) S(...)
}

mat4 P_simple(double d) {
  if (!(d > 0.0) || !std::isfinite(d)) fail("P_simple", "d = " + number(d) + ", need d > 0");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, 1, 0, 0},
      {0, 0, 1, 0},
      {0, 0, -1 / d, 0},
  }});
  // clang-format on
}

mat4 P_p_printed(double l, double r, double b, double t, double n, double f) {
  require_box(l, r, b, t, n, f, "P_p_printed");
  if (n == 0.0 || f == 0.0) fail("P_p_printed", "n = 0 or f = 0 (plane through the eye)");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {2 * n / (r - l), 0, -(r + l) / (r - l), 0},
      {0, 2 * n / (t - b), -(t + b) / (t - b), 0},
      {0, 0, (f + n) / (f - n), -2 * f * n / (f - n)},
      {0, 0, 1, 0},
  }});
  // clang-format on
}

mat4 minus_P_p(double l, double r, double b, double t, double n, double f) {
  if (!(n < 0.0 && f < 0.0))
    fail("P_p", "signed planes need 0 > n and 0 > f (n = " + number(n) + ", f = " + number(f) +
                    "); for positive distances use P_p_gl");
  require_box(l, r, b, t, n, f, "P_p");
  return -1.0 * P_p_printed(l, r, b, t, n, f);  // erratum 4: last row (0, 0, −1, 0)
}

mat4 P_p_gl(double l, double r, double b, double t, double N, double F) {
  if (!(N > 0.0 && F > 0.0))
    fail("P_p_gl",
         "distances need N > 0 and F > 0 (N = " + number(N) + ", F = " + number(F) + ")");
  require_box(l, r, b, t, N, F, "P_p_gl");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {2 * N / (r - l), 0, (r + l) / (r - l), 0},
      {0, 2 * N / (t - b), (t + b) / (t - b), 0},
      {0, 0, -(F + N) / (F - N), -2 * F * N / (F - N)},
      {0, 0, -1, 0},
  }});
  // clang-format on
}

double fov(double w, double d) {
  if (!(d > 0.0)) fail("fov", "d = " + number(d) + ", need d > 0");
  return 2.0 * std::atan(w / (2.0 * d));  // slide: φ = 2 arctan(w/(2d))
}

namespace {

void require_perspective(double fovy, double aspect, double N, const std::string& function) {
  if (!(fovy > 0.0 && fovy < std::numbers::pi))
    fail(function, "fovy = " + number(fovy) + " rad, need 0 < fovy < π");
  if (!(aspect > 0.0) || !std::isfinite(aspect))
    fail(function, "aspect = " + number(aspect) + ", need aspect > 0");
  if (!(N > 0.0) || !std::isfinite(N)) fail(function, "N = " + number(N) + ", need N > 0");
}

}  // namespace

Frustum frustum_from_fovy(double fovy, double aspect, double N) {
  require_perspective(fovy, aspect, N, "frustum_from_fovy");
  const double t = N * std::tan(fovy / 2);
  const double r = aspect * t;
  return {-r, r, -t, t};
}

Frustum stereo_frustum(double fovy, double aspect, double N, double convergence_distance,
                       double eye_offset) {
  require_perspective(fovy, aspect, N, "stereo_frustum");
  if (!(convergence_distance > 0.0) || !std::isfinite(convergence_distance))
    fail("stereo_frustum",
         "convergence distance = " + number(convergence_distance) + ", need > 0");
  const double a = aspect * convergence_distance * std::tan(fovy / 2);  // screen half-width
  const double to_near = N / convergence_distance;  // similar triangles: screen → near
  const double t = N * std::tan(fovy / 2);
  return {(-a - eye_offset) * to_near, (a - eye_offset) * to_near, -t, t};
}

mat4 viewport(double x, double y, double w, double h, double n_d, double f_d) {
  if (!(w > 0.0 && h > 0.0))
    fail("viewport", "w = " + number(w) + ", h = " + number(h) + ", need w, h > 0");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {w / 2, 0, 0, x + w / 2},
      {0, h / 2, 0, y + h / 2},
      {0, 0, (f_d - n_d) / 2, (f_d + n_d) / 2},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

double depth_range(double z_ndc, double n_d, double f_d) {
  return ((f_d - n_d) * z_ndc + f_d + n_d) / 2;  // z_w = ((f−n) z_ndc + f + n)/2
}

vec3 ndc_to_window(const vec3& ndc, double x, double y, double w, double h, double n_d,
                   double f_d) {
  if (!(w > 0.0 && h > 0.0))
    fail("ndc_to_window", "w = " + number(w) + ", h = " + number(h) + ", need w, h > 0");
  return vec3(x + (ndc.x + 1) * w / 2,  // x_w = x + (x_ndc + 1) w/2
              y + (ndc.y + 1) * h / 2,  // y_w = y + (y_ndc + 1) h/2
              depth_range(ndc.z, n_d, f_d));
}

mat4 view_volume(const mat4& V, const mat4& P) {
  return rigid_inverse(V) * inverse(P);  // slide: NDC → world, V⁻¹ P⁻¹
}

}  // namespace slide
