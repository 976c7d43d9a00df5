// slides.cpp: implementations of slides.hpp. Matrices are written row by row (from_rows),
// as printed on the slides; each formula's line carries a "slide:" marker.
#include "math/slides.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace slide {

namespace {

// Fails loudly: every degenerate input ends here with the function's name and the cause.
[[noreturn]] void fail(const std::string& function, const std::string& why) {
  throw std::domain_error(function + ": " + why);
}

[[noreturn]] void bad_argument(const std::string& function, const std::string& why) {
  throw std::invalid_argument(function + ": " + why);
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// v/‖v‖ (slides.hpp's unit, named for the function that asks); a zero (or non-finite)
// vector has no direction.
vec3 unit(const vec3& v, const std::string& function, const std::string& what) {
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(largest > 0.0) || !std::isfinite(largest))
    fail(function, what + " has no direction (largest |component| = " + number(largest) + ")");
  // Scaled by 2^−k, exactly, so that the largest |component| is in [1, 2): ‖w‖² neither
  // underflows nor overflows (a power of 2 changes no digit of v).
  const int k = std::ilogb(largest);
  const vec3 w(std::ldexp(v.x, -k), std::ldexp(v.y, -k), std::ldexp(v.z, -k));
  return w / glm::length(w);
}

// Hadamard bound Π‖row_i‖ ≥ |det|, used to make the singularity test scale-free.
double row_norm_product(const mat3& A) {
  double product = 1.0;
  for (int i = 0; i < 3; ++i) product *= std::hypot(at(A, i, 0), at(A, i, 1), at(A, i, 2));
  return product;
}

double row_norm_product(const mat4& A) {
  double product = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double row = std::sqrt(at(A, i, 0) * at(A, i, 0) + at(A, i, 1) * at(A, i, 1) +
                                 at(A, i, 2) * at(A, i, 2) + at(A, i, 3) * at(A, i, 3));
    product *= row;
  }
  return product;
}

bool is_singular(double det, double hadamard) {
  return !(std::abs(det) > singular_tol * hadamard);
}

// R is a rotation: RᵀR = I entry-wise within tol and det R = 1 within tol.
bool is_rotation(const mat3& R, double tol) {
  const mat3 RtR = glm::transpose(R) * R;
  return max_abs_diff(RtR, mat3(1.0)) <= tol && std::abs(det3(R) - 1.0) <= tol;
}

void require_rotation(const mat3& R, const std::string& function) {
  if (!is_rotation(R, rotation_tol))
    fail(function, "matrix is not a rotation (RᵀR ≠ I or det ≠ 1)");
}

// The quaternion matrix M^q: its upper 3×3 a rotation and m33 = 1 (errata 14, 16).
void require_rotation_4x4(const mat4& M, const std::string& function) {
  require_rotation(upper3x3(M), function);
  if (std::abs(at(M, 3, 3) - 1.0) > rotation_tol)
    fail(function, "m33 = " + number(at(M, 3, 3)) + ", the matrix M^q has m33 = 1");
}

void require_unit(const Quat& q, const std::string& function, const std::string& what) {
  const double n2 = dot(q, q);
  if (!(std::abs(n2 - 1.0) <= unit_tol))
    fail(function, what + " is not a unit quaternion (n = " + number(std::sqrt(n2)) + ")");
}

void require_box(double l, double r, double b, double t, double n, double f,
                 const std::string& function) {
  if (r == l) fail(function, "r = l (zero width)");
  if (t == b) fail(function, "t = b (zero height)");
  if (f == n) fail(function, "f = n (zero depth)");
  if (!std::isfinite(l + r + b + t + n + f)) fail(function, "a plane is not finite");
}

// The weights of vertex blending: as many as bones, w_i ≥ 0, Σ w_i = 1.
void require_weights(const std::vector<Bone>& bones, const std::vector<double>& w) {
  if (bones.empty()) bad_argument("blend", "no bones");
  if (bones.size() != w.size())
    bad_argument("blend", std::to_string(bones.size()) + " bones but " +
                              std::to_string(w.size()) + " weights");
  double sum = 0.0;
  for (const double w_i : w) {
    if (!std::isfinite(w_i) || w_i < 0.0)
      bad_argument("blend", "weight " + number(w_i) + " is not ≥ 0 (w_i ≥ 0)");
    sum += w_i;
  }
  if (std::abs(sum - 1.0) > 1e-9)
    bad_argument("blend", "weights sum to " + number(sum) + ", not 1 (Σ w_i = 1)");
}

}  // namespace

// =======================================================================================
// Rows and entries
// =======================================================================================

mat4 from_rows(const Rows4& rows) {
  mat4 M(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      M[j][i] = rows[std::size_t(i)][std::size_t(j)];  // slide m_ij is GLM's M[j][i]
  return M;
}

mat3 from_rows3(const Rows3& rows) {
  mat3 M(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M[j][i] = rows[std::size_t(i)][std::size_t(j)];
  return M;
}

Rows4 rows(const mat4& M) {
  Rows4 out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[std::size_t(i)][std::size_t(j)] = at(M, i, j);
  return out;
}

Rows3 rows(const mat3& M) {
  Rows3 out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[std::size_t(i)][std::size_t(j)] = at(M, i, j);
  return out;
}

mat3 upper3x3(const mat4& M) { return mat3(M); }

mat4 to_mat4(const mat3& A) { return mat4(A); }

double trace(const mat3& M) { return at(M, 0, 0) + at(M, 1, 1) + at(M, 2, 2); }

double trace(const mat4& M) { return at(M, 0, 0) + at(M, 1, 1) + at(M, 2, 2) + at(M, 3, 3); }

double det3(const mat3& M) {
  auto m = [&](int i, int j) { return at(M, i, j); };
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

namespace {

// The 3×3 left after deleting row i and column j of M.
mat3 minor_matrix(const mat4& M, int i, int j) {
  mat3 A(0.0);
  for (int a = 0, row = 0; row < 4; ++row) {
    if (row == i) continue;
    for (int b = 0, col = 0; col < 4; ++col) {
      if (col == j) continue;
      A[b][a] = at(M, row, col);
      ++b;
    }
    ++a;
  }
  return A;
}

// C_ij = (−1)^(i+j) det(minor_ij)
double cofactor(const mat4& M, int i, int j) {
  const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0;
  return sign * det3(minor_matrix(M, i, j));
}

}  // namespace

double det4(const mat4& M) {
  double det = 0.0;
  for (int j = 0; j < 4; ++j) det += at(M, 0, j) * cofactor(M, 0, j);  // expansion along row 0
  return det;
}

// =======================================================================================
// Homogén koordináták
// =======================================================================================

vec4 homogeneous_divide(const vec4& q) {
  if (q.w == 0.0 || !std::isfinite(q.w))
    fail("homogeneous_divide", "w = " + number(q.w) + " (a point at infinity)");
  return vec4(q.x / q.w, q.y / q.w, q.z / q.w, 1.0);  // slide: (x/w, y/w, z/w, 1)
}

vec3 transform_point(const mat4& M, const vec3& p) {
  return vec3(homogeneous_divide(M * point(p)));
}

vec3 transform_direction(const mat4& M, const vec3& v) { return vec3(M * direction(v)); }

// =======================================================================================
// Eltolás, forgatás, skálázás
// =======================================================================================

mat4 T(const vec3& t) {
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, t.x},
      {0, 1, 0, t.y},
      {0, 0, 1, t.z},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 Rx(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, c, -s, 0},
      {0, s, c, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 Ry(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, 0, s, 0},
      {0, 1, 0, 0},
      {-s, 0, c, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 Rz(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, -s, 0, 0},
      {s, c, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 rotate_about_point(const vec3& p, double phi) {
  return T(p) * Rz(phi) * T(-p);  // slide: X = T(p) Rz(φ) T(−p)
}

mat4 S(const vec3& s) {
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {s.x, 0, 0, 0},
      {0, s.y, 0, 0},
      {0, 0, s.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 S_w(double s) {
  if (s == 0.0 || !std::isfinite(s)) fail("S_w", "s = " + number(s) + " (1/s undefined)");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, 1, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1 / s},
  }});
  // clang-format on
}

mat4 scale_along(const mat3& F, const vec3& s) {
  if (max_abs_diff(glm::transpose(F) * F, mat3(1.0)) > rotation_tol)
    fail("scale_along", "f^x, f^y, f^z are not orthonormal (FᵀF ≠ I)");
  const mat4 F4 = to_mat4(F);
  return F4 * S(s) * glm::transpose(F4);  // slide: X = F S(s) Fᵀ
}

mat4 scale_along(const vec3& f_x, const vec3& f_y, const vec3& f_z, const vec3& s) {
  return scale_along(mat3(f_x, f_y, f_z), s);  // GLM's mat3(a, b, c) takes COLUMNS
}

mat4 scale_along(const vec3& u, double k) {
  const Basis basis = orthonormal_basis(u);  // throws for u = 0
  return scale_along(basis.r, basis.s, basis.t, vec3(k, 1.0, 1.0));
}

// =======================================================================================
// Nyírás
// =======================================================================================

char name(Axis a) {
  switch (a) {
    case Axis::x: return 'x';
    case Axis::y: return 'y';
    case Axis::z: return 'z';
  }
  return '?';
}

mat4 H(Axis i, Axis j, double s) {
  if (i == j)
    bad_argument("H", std::string("H_") + name(i) + name(j) + " is not a shear (i = j)");
  mat4 M(1.0);
  M[index(j)][index(i)] = s;  // slide: s at row i, column j
  return M;
}

mat4 H2(Axis i, Axis j, double s, double t) {
  if (i == j) bad_argument("H2", std::string("H'_") + name(i) + name(j) + " needs i ≠ j");
  const Axis k = static_cast<Axis>(3 - index(i) - index(j));  // the third coordinate
  return H(i, k, s) * H(j, k, t);  // slide: H'_ij(s, t) = H_ik(s) H_jk(t)
}

std::pair<Axis, Axis> shear_pair(const std::string& ij) {
  auto axis = [](char c, Axis& a) {
    if (c == 'x')
      a = Axis::x;
    else if (c == 'y')
      a = Axis::y;
    else if (c == 'z')
      a = Axis::z;
    else
      return false;
    return true;
  };
  Axis i = Axis::x, j = Axis::x;
  if (ij.size() != 2 || !axis(ij[0], i) || !axis(ij[1], j) || i == j)
    bad_argument("shear_pair", "\"" + ij + "\" is not one of xy, xz, yx, yz, zx, zy");
  return {i, j};
}

// =======================================================================================
// Merevtest, inverz, normálvektorok
// =======================================================================================

bool is_rigid(const mat4& X, double tol) {
  const bool affine = std::abs(at(X, 3, 0)) <= tol && std::abs(at(X, 3, 1)) <= tol &&
                      std::abs(at(X, 3, 2)) <= tol && std::abs(at(X, 3, 3) - 1.0) <= tol;
  return affine && is_rotation(upper3x3(X), tol);
}

mat4 rigid_inverse(const mat4& X) {
  if (!is_rigid(X)) fail("rigid_inverse", "X is not rigid (X ≠ T(t) R)");
  const mat4 R = to_mat4(upper3x3(X));
  const vec3 t = translation_of(X);
  return glm::transpose(R) * T(-t);  // slide: X⁻¹ = Rᵀ T(−t)
}

mat4 rigid_inverse_block(const mat4& X) {
  if (!is_rigid(X)) fail("rigid_inverse_block", "X is not rigid (X ≠ T(t) R)");
  const mat3 R_bar_T = glm::transpose(upper3x3(X));
  const vec3 u = -(R_bar_T * translation_of(X));  // slide: −R̄ᵀ t
  const Rows3 Rt = rows(R_bar_T);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {Rt[0][0], Rt[0][1], Rt[0][2], u.x},
      {Rt[1][0], Rt[1][1], Rt[1][2], u.y},
      {Rt[2][0], Rt[2][1], Rt[2][2], u.z},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat3 adjoint(const mat3& A) {
  // adj(A) has the rows a1 × a2, a2 × a0, a0 × a1 (a_j the columns of A): row i of it
  // is perpendicular to the two other columns, and a_i · (row i) = det A.
  const vec3 r0 = glm::cross(A[1], A[2]);
  const vec3 r1 = glm::cross(A[2], A[0]);
  const vec3 r2 = glm::cross(A[0], A[1]);
  // clang-format off: the matrix as the slide prints it
  return from_rows3({{
      {r0.x, r0.y, r0.z},
      {r1.x, r1.y, r1.z},
      {r2.x, r2.y, r2.z},
  }});
  // clang-format on
}

mat4 adjoint(const mat4& A) {
  mat4 adj(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) adj[j][i] = cofactor(A, j, i);  // adj(A)_ij = C_ji
  return adj;
}

mat4 inverse_adjoint(const mat4& M) {
  const double det = det4(M);
  if (is_singular(det, row_norm_product(M)))
    fail("inverse_adjoint", "matrix is singular (det = " + number(det) + ")");
  return adjoint(M) / det;  // slide: adjungált módszer, M⁻¹ = adj(M)/det(M)
}

mat3 inverse(const mat3& A) {
  const double det = det3(A);
  if (is_singular(det, row_norm_product(A)))
    fail("inverse", "matrix is singular (det = " + number(det) + ")");
  return adjoint(A) / det;
}

mat3 normal_matrix(const mat4& M) {
  const mat3 M_bar = upper3x3(M);
  const double det = det3(M_bar);
  if (is_singular(det, row_norm_product(M_bar)))
    fail("normal_matrix", "upper-left 3×3 of M is singular (det = " + number(det) + ")");
  return glm::transpose(inverse(M_bar));  // slide: N = (M⁻¹)ᵀ
}

mat3 normal_matrix_adjoint(const mat4& M) {
  const mat3 M_bar = upper3x3(M);
  const double det = det3(M_bar);
  if (is_singular(det, row_norm_product(M_bar)))
    fail("normal_matrix_adjoint",
         "upper-left 3×3 of M is singular (det = " + number(det) + ")");
  const double sign = det > 0.0 ? 1.0 : -1.0;    // erratum 20
  return glm::transpose(adjoint(M_bar)) * sign;  // slide: adj(M)ᵀ, times sign(det)
}

// =======================================================================================
// Vetítés
// =======================================================================================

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

mat4 P_p(double l, double r, double b, double t, double n, double f) {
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

// =======================================================================================
// Euler
// =======================================================================================

mat4 E(double h, double p, double r) {
  return Rz(r) * Rx(p) * Ry(h);  // slide: E(h, p, r) = Rz(r) Rx(p) Ry(h)
}

mat4 E_inverse(double h, double p, double r) {
  return Ry(-h) * Rx(-p) * Rz(-r);  // slide: E⁻¹ = Eᵀ = Ry(−h) Rx(−p) Rz(−r)
}

mat4 E_gimbal_lock(double h, double r, int sin_p) {
  if (sin_p != 1 && sin_p != -1)
    bad_argument("E_gimbal_lock", "sin_p = " + std::to_string(sin_p) + ", need ±1");
  const double sigma = sin_p;  // the ± of the slide
  const double c = std::cos(r + sigma * h), s = std::sin(r + sigma * h);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, 0, sigma * s, 0},   // errata 7, 8: ±sin(r ± h)
      {s, 0, -sigma * c, 0},  //              ∓cos(r ± h)
      {0, sigma, 0, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

Euler extract_euler(const mat3& F, double lock_tol) {
  require_rotation(F, "extract_euler");
  auto f = [&](int i, int j) { return at(F, i, j); };
  // atan2 gives −π where its y is −0 or rounds to 0 from below (sin(−π) = −1.2e-16);
  // that is the angle π, and convention 4 keeps h and r in (−π, π].
  auto angle = [](double y, double x) {
    const double a = std::atan2(y, x);
    return a == -std::numbers::pi ? std::numbers::pi : a;
  };
  const double p = std::asin(std::clamp(f(2, 1), -1.0, 1.0));  // slide: p = arcsin(f21)
  if (std::hypot(f(0, 1), f(1, 1)) <= lock_tol) {
    // slide: cos p = 0, f01 = f11 = 0; set h = 0, then tan r = f10/f00 (erratum 9)
    return {0.0, p, angle(f(1, 0), f(0, 0)), true};
  }
  const double h = angle(-f(2, 0), f(2, 2));  // slide: h = arctan(−f20/f22)
  const double r = angle(-f(0, 1), f(1, 1));  // slide: r = arctan(−f01/f11)
  return {h, p, r, false};
}

Euler extract_euler(const mat4& F, double lock_tol) {
  return extract_euler(upper3x3(F), lock_tol);
}

// =======================================================================================
// Mátrix felbontás
// =======================================================================================

vec3 translation_of(const mat4& M) { return vec3(M[3]); }  // GLM column 3 = slide column 3

vec3 scale_of(const mat4& M) {
  return vec3(glm::length(vec3(M[0])), glm::length(vec3(M[1])), glm::length(vec3(M[2])));
}

bool is_reflection(const mat4& M) { return det3(upper3x3(M)) < 0.0; }

mat4 rotation_without_shear(const mat4& M) {
  const mat3 A = upper3x3(M);
  const double det = det3(A);
  if (is_singular(det, row_norm_product(A)))
    fail("rotation_without_shear", "upper 3×3 is singular (det = " + number(det) + ")");
  // Gram–Schmidt on the columns a0, a1, a2 (GLM's A[j] is column j).
  const vec3 q0 = glm::normalize(A[0]);
  const vec3 q1 = glm::normalize(A[1] - glm::dot(A[1], q0) * q0);
  vec3 q2 = A[2] - glm::dot(A[2], q0) * q0;
  q2 = glm::normalize(q2 - glm::dot(q2, q1) * q1);
  mat3 Q(q0, q1, q2);           // columns
  if (det < 0.0) Q = -1.0 * Q;  // a mirror: keep Q a rotation, the scale takes the sign
  return to_mat4(Q);
}

// =======================================================================================
// Forgatás tetszőleges tengely körül
// =======================================================================================

vec3 unit(const vec3& v) { return unit(v, "unit", "v"); }

Basis orthonormal_basis(const vec3& r_in) {
  const vec3 r = unit(r_in, "orthonormal_basis", "axis r");
  const vec3 a = glm::abs(r);
  vec3 s_bar;
  if (a.x <= a.y && a.x <= a.z)
    s_bar = vec3(0.0, -r.z, r.y);  // |r_x| smallest
  else if (a.y <= a.z)
    s_bar = vec3(-r.z, 0.0, r.x);  // |r_y| smallest
  else
    s_bar = vec3(-r.y, r.x, 0.0);             // |r_z| smallest
  const vec3 s = s_bar / glm::length(s_bar);  // erratum 11: normalise
  return {r, s, glm::cross(r, s)};            // slide: t = r × s
}

mat4 R_axis_basis(const vec3& r, double alpha) {
  const Basis b = orthonormal_basis(r);
  // clang-format off: the matrix as the slide prints it
  const mat4 M = from_rows({{
      {b.r.x, b.r.y, b.r.z, 0},  // rᵀ
      {b.s.x, b.s.y, b.s.z, 0},  // sᵀ
      {b.t.x, b.t.y, b.t.z, 0},  // tᵀ
      {0, 0, 0, 1},
  }});
  // clang-format on
  return glm::transpose(M) * Rx(alpha) * M;  // slide: X = Mᵀ Rx(α) M
}

mat4 R_goldman(const vec3& r_in, double phi) {
  const vec3 r = unit(r_in, "R_goldman", "axis r");
  const double c = std::cos(phi), s = std::sin(phi), k = 1 - c;  // k = 1 − cos φ
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c + k * r.x * r.x, k * r.x * r.y - r.z * s, k * r.x * r.z + r.y * s, 0},
      {k * r.x * r.y + r.z * s, c + k * r.y * r.y, k * r.y * r.z - r.x * s, 0},
      {k * r.x * r.z - r.y * s, k * r.y * r.z + r.x * s, c + k * r.z * r.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

// =======================================================================================
// Kvaterniók
// =======================================================================================

Quat operator*(const Quat& q, const Quat& r) {
  // slide: q̂ r̂ = (q_v × r_v + r_w q_v + q_w r_v, q_w r_w − q_v · r_v)
  return {glm::cross(q.v, r.v) + r.w * q.v + q.w * r.v, q.w * r.w - glm::dot(q.v, r.v)};
}

Quat operator+(const Quat& q, const Quat& r) { return {q.v + r.v, q.w + r.w}; }

Quat operator-(const Quat& q, const Quat& r) { return {q.v - r.v, q.w - r.w}; }

Quat operator-(const Quat& q) { return {-q.v, -q.w}; }

Quat operator*(double s, const Quat& q) { return {s * q.v, s * q.w}; }

Quat operator*(const Quat& q, double s) { return s * q; }

Quat conj(const Quat& q) { return {-q.v, q.w}; }  // slide: q̂* = (−q_v, q_w)

double n(const Quat& q) { return std::sqrt(dot(q, q)); }  // slide: √(q_v·q_v + q_w²)

double dot(const Quat& q, const Quat& r) { return glm::dot(q.v, r.v) + q.w * r.w; }

Quat inverse(const Quat& q) {
  const double n2 = dot(q, q);
  if (!(n2 > 0.0)) fail("inverse", "quaternion is zero (n(q) = 0)");
  return (1.0 / n2) * conj(q);  // slide: q̂⁻¹ = q̂*/n(q̂)²
}

Quat normalize(const Quat& q) {
  const double length = n(q);
  if (!(length > 0.0)) fail("normalize", "quaternion is zero (n(q) = 0)");
  return (1.0 / length) * q;
}

Quat quat_from_axis_angle(const vec3& axis, double angle) {
  const vec3 u = unit(axis, "quat_from_axis_angle", "axis");
  const double phi = angle / 2;               // the slide's φ: half the rotation angle
  return {std::sin(phi) * u, std::cos(phi)};  // slide: q̂ = (sin φ u_q, cos φ)
}

double rotation_angle(const Quat& q) {
  if (!(dot(q, q) > 0.0)) fail("rotation_angle", "quaternion is zero (n(q) = 0)");
  return 2.0 * std::atan2(glm::length(q.v), std::abs(q.w));
}

Quat exp_q(const Quat& q) {
  const double a = glm::length(q.v);
  const double e_w = std::exp(q.w);
  if (a == 0.0) return {vec3(0.0), e_w};
  return {e_w * (std::sin(a) / a) * q.v, e_w * std::cos(a)};  // slide: sin φ u + cos φ
}

namespace {

// q̂ = n (sin φ u, cos φ): the norm n, the angle φ ∈ [0, π] and the axis u.
struct Polar {
  double n, phi;
  vec3 u;
};

Polar polar(const Quat& q, const std::string& function) {
  const double length = n(q);
  if (!(length > 0.0)) fail(function, "quaternion is zero (n(q) = 0)");
  const double a = glm::length(q.v);
  if (a == 0.0) {
    if (q.w < 0.0) fail(function, "q is a negative real number: the axis u is undefined");
    return {length, 0.0, vec3(0.0)};  // q = n·1: φ = 0, any axis
  }
  return {length, std::atan2(a, q.w), q.v / a};
}

}  // namespace

Quat log_q(const Quat& q) {
  const Polar pq = polar(q, "log_q");
  return {pq.phi * pq.u, std::log(pq.n)};  // slide: log q̂ = φ u_q (unit q̂)
}

Quat pow_q(const Quat& q, double t) {
  const Polar pq = polar(q, "pow_q");
  const double n_t = std::pow(pq.n, t);
  // slide: q̂^t = sin(φ t) u_q + cos(φ t)
  return {n_t * std::sin(pq.phi * t) * pq.u, n_t * std::cos(pq.phi * t)};
}

vec3 rotate(const Quat& q, const vec3& p) {
  const Quat p_hat{p, 0.0};
  return (q * p_hat * inverse(q)).v;  // slide: q̂ p̂ q̂⁻¹
}

mat4 to_matrix(const Quat& q) {
  const double n2 = dot(q, q);
  if (!(n2 > 0.0)) fail("to_matrix", "quaternion is zero (n(q) = 0)");
  const double s = 2.0 / n2;  // erratum 13: s = 2/n(q̂)²
  const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y), 0},
      {s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x), 0},
      {s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y), 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 to_matrix_unit(const Quat& q) {
  require_unit(q, "to_matrix_unit", "q");
  const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0},
      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0},  // e15
      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

Quat from_matrix_trace(const mat4& M) {
  require_rotation_4x4(M, "from_matrix_trace");
  auto m = [&](int i, int j) { return at(M, i, j); };
  const double tr = trace(M);  // erratum 14: the 4×4 trace, m33 = 1, equals 4 q_w²
  if (!(tr > 0.0))
    fail("from_matrix_trace",
         "tr(M) = " + number(tr) + " (rotation by π, q_w = 0); use from_matrix_stable");
  const double q_w = 0.5 * std::sqrt(tr);         // slide: q_w = ½ √tr(M^q)
  return {vec3((m(2, 1) - m(1, 2)) / (4 * q_w),   // slide: q_x = (m21 − m12)/(4q_w)
               (m(0, 2) - m(2, 0)) / (4 * q_w),   //        q_y = (m02 − m20)/(4q_w)
               (m(1, 0) - m(0, 1)) / (4 * q_w)),  //        q_z = (m10 − m01)/(4q_w)
          q_w};
}

Quat from_matrix_stable(const mat4& M) {
  require_rotation_4x4(M, "from_matrix_stable");
  auto m = [&](int i, int j) { return at(M, i, j); };
  const double m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2), m33 = m(3, 3);
  const double u = m00 + m11 + m22;               // slide: u = t + 2q_w²; m_ii = t + 2q_i²
  if (u >= m00 && u >= m11 && u >= m22) {         // q_w is the largest: the trace method
    const double q_w = 0.5 * std::sqrt(u + m33);  // 4q_w² = tr(M^q)
    const double k = 1 / (4 * q_w);
    return {vec3((m(2, 1) - m(1, 2)) * k, (m(0, 2) - m(2, 0)) * k, (m(1, 0) - m(0, 1)) * k),
            q_w};
  }
  if (m00 >= m11 && m00 >= m22) {                               // q_x is the largest
    const double q_x = 0.5 * std::sqrt(m00 - m11 - m22 + m33);  // 4q_x² = ...
    const double k = 1 / (4 * q_x);
    return {vec3(q_x, (m(0, 1) + m(1, 0)) * k, (m(0, 2) + m(2, 0)) * k),
            (m(2, 1) - m(1, 2)) * k};
  }
  if (m11 >= m22) {  // q_y is the largest
    const double q_y = 0.5 * std::sqrt(-m00 + m11 - m22 + m33);
    const double k = 1 / (4 * q_y);
    return {vec3((m(0, 1) + m(1, 0)) * k, q_y, (m(1, 2) + m(2, 1)) * k),
            (m(0, 2) - m(2, 0)) * k};
  }
  const double q_z = 0.5 * std::sqrt(-m00 - m11 + m22 + m33);  // q_z is the largest
  const double k = 1 / (4 * q_z);
  return {vec3((m(0, 2) + m(2, 0)) * k, (m(1, 2) + m(2, 1)) * k, q_z), (m(1, 0) - m(0, 1)) * k};
}

Quat slerp_formula(const Quat& q, const Quat& r, double t) {
  require_unit(q, "slerp", "q");
  require_unit(r, "slerp", "r");
  // cos φ = q̂·r̂; the same φ, accurate near 0 and π:
  const double phi = 2.0 * std::atan2(n(q - r), n(q + r));
  if (phi < 1e-6) return normalize((1 - t) * q + t * r);  // sin φ → 0: normalised lerp
  if (std::numbers::pi - phi < 1e-6)
    fail("slerp", "r = −q: the arc from q to r is not unique (use the short path)");
  const double sin_phi = std::sin(phi);
  // slide: slerp = sin(φ(1 − t))/sin φ q̂ + sin(φt)/sin φ r̂  (erratum 17: 1 − t)
  return (std::sin(phi * (1 - t)) / sin_phi) * q + (std::sin(phi * t) / sin_phi) * r;
}

Quat slerp(const Quat& q, const Quat& r, double t) {
  const Quat r_short = dot(q, r) < 0.0 ? -r : r;  // the short path: −r̂ is r̂'s rotation
  return slerp_formula(q, r_short, t);
}

Quat slerp_algebraic(const Quat& q, const Quat& r, double t) {
  return pow_q(r * inverse(q), t) * q;  // slide: ŝ(q̂, r̂, t) = (r̂ q̂⁻¹)^t q̂
}

std::vector<Quat> align_signs(std::vector<Quat> keys) {
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (dot(keys[i - 1], keys[i]) < 0.0) keys[i] = -keys[i];
  return keys;
}

Quat squad_control(const Quat& q_prev, const Quat& q_i, const Quat& q_next) {
  const Quat prev = dot(q_i, q_prev) < 0.0 ? -q_prev : q_prev;
  const Quat next = dot(q_i, q_next) < 0.0 ? -q_next : q_next;
  const Quat q_i_inv = inverse(q_i);
  // slide: â_i = q̂_i exp[−(log(q̂_i⁻¹ q̂_{i−1}) + log(q̂_i⁻¹ q̂_{i+1}))/4]
  return q_i * exp_q(-0.25 * (log_q(q_i_inv * prev) + log_q(q_i_inv * next)));
}

Quat squad(const Quat& q_i, const Quat& q_ip1, const Quat& a_i, const Quat& a_ip1, double t) {
  // slide: squad = slerp(slerp(q̂_i, q̂_{i+1}, t), slerp(â_i, â_{i+1}, t), 2t(1 − t))
  return slerp_formula(slerp_formula(q_i, q_ip1, t), slerp_formula(a_i, a_ip1, t),
                       2 * t * (1 - t));
}

Quat rotation_between(const vec3& s_in, const vec3& t_in) {
  const vec3 s = unit(s_in, "rotation_between", "s");
  const vec3 t = unit(t_in, "rotation_between", "t");
  const double root = glm::length(s + t);  // = √(2(1 + e)), e = s·t
  if (root < 1e-8) {
    // Opposite: e = −1, any axis perpendicular to s turns it onto t by π.
    return {orthonormal_basis(s).s, 0.0};
  }
  // slide: q̂ = ((s × t)/√(2(1 + e)), √(2(1 + e))/2)
  return normalize(Quat{glm::cross(s, t) / root, root / 2});
}

namespace {

// e = s·t of unit s and t, kept in [−1, 1] (e_between).
double e_of_units(const vec3& s, const vec3& t) {
  return std::clamp(glm::dot(s, t), -1.0, 1.0);
}

}  // namespace

double e_between(const vec3& s_in, const vec3& t_in) {
  return e_of_units(unit(s_in, "e_between", "s"), unit(t_in, "e_between", "t"));
}

mat4 R_between(const vec3& s_in, const vec3& t_in) {
  const vec3 s = unit(s_in, "R_between", "s");
  const vec3 t = unit(t_in, "R_between", "t");
  const double root = glm::length(s + t);
  if (root < 1e-8) {
    const vec3 u = orthonormal_basis(s).s;  // rotation by π about u: 2uuᵀ − I
    // clang-format off: the matrix as the slide prints it
    return from_rows({{
        {2 * u.x * u.x - 1, 2 * u.x * u.y, 2 * u.x * u.z, 0},
        {2 * u.x * u.y, 2 * u.y * u.y - 1, 2 * u.y * u.z, 0},
        {2 * u.x * u.z, 2 * u.y * u.z, 2 * u.z * u.z - 1, 0},
        {0, 0, 0, 1},
    }});
    // clang-format on
  }
  const vec3 v = glm::cross(s, t);     // slide: v = s × t
  const double e = e_of_units(s, t);   // slide: e = cos 2φ = s·t
  const double h = 2 / (root * root);  // slide: h = 1/(1 + e), 1 + e = ‖s + t‖²/2
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {e + h * v.x * v.x, h * v.x * v.y - v.z, h * v.x * v.z + v.y, 0},
      {h * v.x * v.y + v.z, e + h * v.y * v.y, h * v.y * v.z - v.x, 0},
      {h * v.x * v.z - v.y, h * v.y * v.z + v.x, e + h * v.z * v.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

glm::dquat to_glm(const Quat& q) {
  glm::dquat g;
  g.x = q.v.x;
  g.y = q.v.y;
  g.z = q.v.z;
  g.w = q.w;
  return g;
}

Quat from_glm(const glm::dquat& q) { return {vec3(q.x, q.y, q.z), q.w}; }

// =======================================================================================
// Vertex keveredés
// =======================================================================================

mat4 blend_matrix(const std::vector<Bone>& bones, const std::vector<double>& w) {
  require_weights(bones, w);
  mat4 sum(0.0);
  for (std::size_t i = 0; i < bones.size(); ++i)
    sum += w[i] * (bones[i].B * bones[i].M_inv);  // Σ w_i B_i(t) M_i⁻¹
  return sum;
}

vec3 blend(const std::vector<Bone>& bones, const std::vector<double>& w, const vec3& p) {
  const vec4 u = blend_matrix(bones, w) * point(p);  // slide: u(t) = Σ w_i B_i M_i⁻¹ p
  if (std::abs(u.w - 1.0) > 1e-9)
    fail("blend", "result has w = " + number(u.w) + ": a bone is not affine");
  return vec3(u);
}

// =======================================================================================
// Comparing
// =======================================================================================

namespace {

// The larger of d and |x|, where a NaN wins (std::max would drop it).
double worse(double d, double x) {
  const double a = std::abs(x);
  return (std::isnan(a) || a > d) ? a : d;
}

}  // namespace

double max_abs_diff(const mat4& A, const mat4& B) {
  double d = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) d = worse(d, A[j][i] - B[j][i]);
  return d;
}

double max_abs_diff(const mat3& A, const mat3& B) {
  double d = 0.0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) d = worse(d, A[j][i] - B[j][i]);
  return d;
}

double max_abs_diff(const vec4& a, const vec4& b) {
  double d = 0.0;
  for (int i = 0; i < 4; ++i) d = worse(d, a[i] - b[i]);
  return d;
}

double max_abs_diff(const vec3& a, const vec3& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) d = worse(d, a[i] - b[i]);
  return d;
}

double max_abs_diff(const Quat& a, const Quat& b) {
  return worse(max_abs_diff(a.v, b.v), a.w - b.w);
}

}  // namespace slide
