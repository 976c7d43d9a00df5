// slides.hpp: the formulas of the lecture "Geometriai transzformációk" (geometric
// transformations; Real-Time Rendering, "Transforms"), one function per formula.
//
// Read this next to docs/slides/transformations.hu.md and docs/SLIDE_ERRATA.md ("erratum N").
//
// Conventions (docs/SLIDE_ERRATA.md, "Conventions"):
//   - Double precision throughout. Angles are in RADIANS (lessons print degrees).
//   - Column vectors, x' = M x; a product acts right to left: T R S p = T(R(S p)).
//   - Matrices in this file are written ROW BY ROW, exactly as printed on the slides
//     (from_rows). GLM stores columns, so slide m_ij is GLM's M[j][i]; use at(M, i, j).
//   - Eye space is right-handed and the camera looks down −z with +y up.
//   - Quaternions are (q_v, q_w): the vector part first, the real part w last.
//   - Degenerate input (a singular matrix, a zero axis, r = l, ...) throws
//     std::domain_error naming the function and the cause; a malformed argument (a bad
//     shear name, weights that do not sum to 1) throws std::invalid_argument.
//     No function returns NaN silently.
#pragma once

#include <glm/glm.hpp>             // dvec3, dvec4, dmat3, dmat4
#include <glm/gtc/quaternion.hpp>  // glm::dquat, only for to_glm / from_glm

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace slide {

using vec3 = glm::dvec3;
using vec4 = glm::dvec4;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;

// A matrix as its rows, m_ij = rows[i][j]: the slides' layout and the JSON layout.
using Rows4 = std::array<std::array<double, 4>, 4>;
using Rows3 = std::array<std::array<double, 3>, 3>;

// Tolerances used by the checks below (all relative to entries of size ~1).
inline constexpr double singular_tol = 1e-12;  // |det| ≤ this · Π‖row_i‖: singular
inline constexpr double rotation_tol = 1e-9;   // |RᵀR − I|, |det R − 1|: still a rotation
inline constexpr double unit_tol = 1e-9;       // |n(q)² − 1|: still a unit quaternion

// ---------------------------------------------------------------------------------------
// Rows and entries
// ---------------------------------------------------------------------------------------

// Builds a matrix from its rows, so a slide matrix reads in the source as printed:
//   from_rows({{ {1, 0, 0, t.x},
//                {0, 1, 0, t.y},
//                {0, 0, 1, t.z},
//                {0, 0, 0, 1  } }})
// Write all four rows of four: a shorter list is zero-filled by C++ without a warning.
mat4 from_rows(const Rows4& rows);
mat3 from_rows3(const Rows3& rows);  // the 3×3 form (a separate name: {{...}} is ambiguous)

// Slide entry m_ij (row i, column j), i.e. GLM's M[j][i].
inline double at(const mat4& M, int i, int j) { return M[j][i]; }
inline double at(const mat3& M, int i, int j) { return M[j][i]; }

// The rows of M, m_ij = rows(M)[i][j] (for JSON output and printing).
Rows4 rows(const mat4& M);
Rows3 rows(const mat3& M);

// The upper-left 3×3 ("bal felső 3×3-as részmátrix") and its embedding back into 4×4:
//   to_mat4(A) = ( A  0 )
//                ( 0ᵀ 1 )
mat3 upper3x3(const mat4& M);
mat4 to_mat4(const mat3& A);

// tr(M) = Σ m_ii ("mátrix nyoma"); det by cofactor expansion along the first row.
double trace(const mat3& M);
double trace(const mat4& M);
double det3(const mat3& M);
double det4(const mat4& M);

// ---------------------------------------------------------------------------------------
// Homogén koordináták (homogeneous coordinates)
// ---------------------------------------------------------------------------------------

// (x, y, z) → (x, y, z, 1), a point; (x, y, z) → (x, y, z, 0), a direction
// ("w = 0: a point at infinity").
inline vec4 point(const vec3& p) { return vec4(p, 1.0); }
inline vec4 direction(const vec3& v) { return vec4(v, 0.0); }

// Homogén osztás (homogeneous divide): (x, y, z, w) → (x/w, y/w, z/w, 1).
// Throws std::domain_error when w = 0 (a point at infinity has no Cartesian form).
vec4 homogeneous_divide(const vec4& q);

// M applied to the point (p, 1), then divided by w; M applied to the direction (v, 0).
vec3 transform_point(const mat4& M, const vec3& p);
vec3 transform_direction(const mat4& M, const vec3& v);

// ---------------------------------------------------------------------------------------
// Eltolás (translation)
// ---------------------------------------------------------------------------------------

// T(t) = ( 1 0 0 t_x )      T(t)⁻¹ = T(−t)
//        ( 0 1 0 t_y )
//        ( 0 0 1 t_z )
//        ( 0 0 0 1   )
mat4 T(const vec3& t);
inline mat4 T(double t_x, double t_y, double t_z) { return T(vec3(t_x, t_y, t_z)); }

// ---------------------------------------------------------------------------------------
// Forgatás (rotation), angle φ counter-clockwise by the right-hand rule
// ---------------------------------------------------------------------------------------

// Rx(φ) = ( 1 0    0     0 )   Ry(φ) = (  cos φ 0 sin φ 0 )   Rz(φ) = ( cos φ −sin φ 0 0 )
//         ( 0 cosφ −sinφ 0 )           (  0     1 0     0 )           ( sin φ  cos φ 0 0 )
//         ( 0 sinφ  cosφ 0 )           ( −sin φ 0 cos φ 0 )           ( 0      0     1 0 )
//         ( 0 0    0     1 )           (  0     0 0     1 )           ( 0      0     0 1 )
// Properties on the slide: tr = 1 + 2 cos φ (of the 3×3), R⁻¹ = Rᵀ, R(−φ) = R(φ)⁻¹,
// det R = 1.
mat4 Rx(double phi);
mat4 Ry(double phi);
mat4 Rz(double phi);

// Rotation by φ about the axis through p parallel to z:
//   X = T(p) Rz(φ) T(−p)
mat4 rotate_about_point(const vec3& p, double phi);

// ---------------------------------------------------------------------------------------
// Skálázás (scaling), tükrözés (reflection)
// ---------------------------------------------------------------------------------------

// S(s) = ( s_x 0   0   0 )      S(s)⁻¹ = S(1/s_x, 1/s_y, 1/s_z)
//        ( 0   s_y 0   0 )
//        ( 0   0   s_z 0 )
//        ( 0   0   0   1 )
// The slide asks s_x, s_y, s_z ≠ 0; S accepts 0 (a flattening, not invertible) because
// the lessons show what that does to normals. A reflection ("tükröző mátrix") needs an
// ODD number of negative factors (erratum 1); two negatives are a rotation by π.
mat4 S(const vec3& s);
inline mat4 S(double s_x, double s_y, double s_z) { return S(vec3(s_x, s_y, s_z)); }

// Uniform scaling by s through w:
//   S_w(s) = ( 1 0 0 0   )
//            ( 0 1 0 0   )
//            ( 0 0 1 0   )
//            ( 0 0 0 1/s )
// Erratum 19: the slide writes diag(5,5,5,1) = diag(1,1,1,1/5). The matrices differ;
// the POINTS they produce are equal only after homogeneous_divide. Throws if s = 0.
mat4 S_w(double s);

// Scaling along three orthonormal directions f^x, f^y, f^z (the COLUMNS of F):
//   F = ( f^x f^y f^z 0 )        X = F S(s) Fᵀ
//       ( 0   0   0   1 )
// Throws std::domain_error if F is not orthonormal (tolerance rotation_tol).
mat4 scale_along(const mat3& F, const vec3& s);
mat4 scale_along(const vec3& f_x, const vec3& f_y, const vec3& f_z, const vec3& s);
// Scaling by k along the single direction u (normalised), 1 across it:
//   F = (u s t) from orthonormal_basis(u), X = F S(k, 1, 1) Fᵀ.
mat4 scale_along(const vec3& u, double k);

// ---------------------------------------------------------------------------------------
// Nyírás (shear)
// ---------------------------------------------------------------------------------------

enum class Axis { x, y, z };
inline int index(Axis a) { return static_cast<int>(a); }  // x → 0, y → 1, z → 2
char name(Axis a);                                        // x → 'x', ...

// H_ij(s): i = the coordinate changed, j = the coordinate it depends on; s at row i,
// column j. The slide's example:
//   H_xz(s) = ( 1 0 s 0 )      H_xz(s) p = (p_x + s p_z, p_y, p_z)
//             ( 0 1 0 0 )      H_ij(s)⁻¹ = H_ij(−s),  |H| = 1
//             ( 0 0 1 0 )
//             ( 0 0 0 1 )
// Throws std::invalid_argument if i = j.
mat4 H(Axis i, Axis j, double s);
inline mat4 H_xy(double s) { return H(Axis::x, Axis::y, s); }
inline mat4 H_xz(double s) { return H(Axis::x, Axis::z, s); }
inline mat4 H_yx(double s) { return H(Axis::y, Axis::x, s); }
inline mat4 H_yz(double s) { return H(Axis::y, Axis::z, s); }
inline mat4 H_zx(double s) { return H(Axis::z, Axis::x, s); }
inline mat4 H_zy(double s) { return H(Axis::z, Axis::y, s); }

// Two coordinates sheared by the third, k:
//   H'_ij(s, t) = H_ik(s) H_jk(t)
//   H'_xy(s, t) = ( 1 0 s 0 )
//                 ( 0 1 t 0 )
//                 ( 0 0 1 0 )
//                 ( 0 0 0 1 )
// Throws std::invalid_argument if i = j.
mat4 H2(Axis i, Axis j, double s, double t);

// "xz" → {Axis::x, Axis::z}, for a lesson's --shear option. Throws
// std::invalid_argument unless the name is one of xy, xz, yx, yz, zx, zy.
std::pair<Axis, Axis> shear_pair(const std::string& ij);

// ---------------------------------------------------------------------------------------
// Merevtest-transzformáció (rigid-body transform), inverz, normálvektorok
// ---------------------------------------------------------------------------------------

// X = T(t) R = ( r00 r01 r02 t_x )
//              ( r10 r11 r12 t_y )
//              ( r20 r21 r22 t_z )
//              ( 0   0   0   1   )
// True when the last row is (0 0 0 1) and R̄ (the upper 3×3) is a rotation:
// |R̄ᵀR̄ − I| ≤ tol entry-wise and det R̄ > 0 (so no mirror, no scale, no shear).
bool is_rigid(const mat4& X, double tol = rotation_tol);

// X⁻¹ = (T(t) R)⁻¹ = R⁻¹ T(t)⁻¹ = Rᵀ T(−t). Throws std::domain_error if X is not rigid.
mat4 rigid_inverse(const mat4& X);

// The block form: X = ( R̄  t )   X⁻¹ = ( R̄ᵀ  −R̄ᵀ t )
//                     ( 0ᵀ 1 )         ( 0ᵀ   1     )
// (the rows r_0,, r_1,, r_2, of R̄ become the columns of X⁻¹). Throws if X is not rigid.
mat4 rigid_inverse_block(const mat4& X);

// adj(A), the adjugate ("adjungált"): the transposed matrix of cofactors, so that
// A adj(A) = det(A) I. Defined for every A, singular or not.
mat3 adjoint(const mat3& A);
mat4 adjoint(const mat4& A);

// General inverse by the adjoint method ("Adjungált módszer", Cramer's rule):
//   M⁻¹ = adj(M) / det(M), det by cofactors.
// Throws std::domain_error "inverse_adjoint: matrix is singular (det = ...)" when
// |det| ≤ singular_tol · Π‖row_i‖ (the Hadamard bound, so the test is scale-free).
mat4 inverse_adjoint(const mat4& M);
mat3 inverse(const mat3& A);  // the same method, 3×3
inline mat4 inverse(const mat4& M) { return inverse_adjoint(M); }

// Normal matrix N = (M⁻¹)ᵀ, built from the upper-left 3×3 of M only (a 4×4 (M⁻¹)ᵀ
// applied to (n, 0) leaves a stray w). N n stays perpendicular to every transformed
// tangent M t; renormalise afterwards. Throws std::domain_error if the 3×3 is singular.
mat3 normal_matrix(const mat4& M);

// The slide's shortcut "the transposed adjoint of the upper 3×3, no division needed":
//   N = adj(M̄)ᵀ · sign(det M̄)
// Erratum 20: adj(M̄)ᵀ = det(M̄) (M̄⁻¹)ᵀ, so without sign(det) a mirror (det < 0) flips
// every normal inward. Same direction as normal_matrix, different length. Throws
// std::domain_error if M̄ is singular (then no normal direction exists).
mat3 normal_matrix_adjoint(const mat4& M);

// ---------------------------------------------------------------------------------------
// Vetítés (projection)
// ---------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------
// Euler-transzformáció (Euler transform): head h, pitch p, roll r
// ---------------------------------------------------------------------------------------

// E(h, p, r) = Rz(r) Rx(p) Ry(h)   (head about y applied first; equals
// glm::eulerAngleZXY(r, p, h), NOT glm::yawPitchRoll(h, p, r) = Ry Rx Rz)
//   = ( cos r cos h − sin r sin p sin h   −sin r cos p   cos r sin h + sin r sin p cos h )
//     ( sin r cos h + cos r sin p sin h    cos r cos p   sin r sin h − cos r sin p cos h )
//     ( −cos p sin h                        sin p         cos p cos h                    )
// (upper 3×3; the slide's extraction header calls this E(r, p, h): erratum 6)
mat4 E(double h, double p, double r);

// E⁻¹ = Eᵀ = Ry(−h) Rx(−p) Rz(−r).
mat4 E_inverse(double h, double p, double r);

// Gimbal lock, p = ±π/2 (sin p = ±1, the argument sin_p), simplified (errata 7, 8):
//   E(h, ±π/2, r) = ( cos(r ± h)  0   ±sin(r ± h) )
//                   ( sin(r ± h)  0   ∓cos(r ± h) )
//                   ( 0          ±1    0          )
// Only r ± h matters: h and r both turn about world z (erratum 10),
// E(h, π/2, r) = Rz(r + h) Rx(π/2). Throws std::invalid_argument unless sin_p = ±1.
mat4 E_gimbal_lock(double h, double r, int sin_p);

struct Euler {
  double h, p, r;    // head, pitch, roll, radians; p ∈ [−π/2, π/2], h, r ∈ (−π, π]
  bool gimbal_lock;  // true when cos p ≈ 0 and h was set to 0
};

// Paraméterek kinyerése (extracting h, p, r from F = E(h, p, r)), errata 6–9:
//   cos p ≠ 0:  h = atan2(−f20, f22),  p = arcsin(f21),  r = atan2(−f01, f11)
//   cos p = 0 (f01 = f11 = 0, taken as hypot(f01, f11) ≤ lock_tol):
//               h = 0,                 p = arcsin(f21),  r = atan2(f10, f00)
// The slide's arctan(−f20/f22) etc. lose the quadrant (erratum 9); f21 is clamped to
// [−1, 1] before arcsin. Accuracy: arcsin near ±1 gives p only to ~1e-8 (√ε), and in the
// lock branch the dropped part of F is ~cos p ≤ lock_tol, so E(extract_euler(F))
// reproduces F to ~1e-8 everywhere; p = ±π/2 ± 1e-7 is handled by either branch.
// Throws std::domain_error if F is not a rotation (tolerance rotation_tol).
Euler extract_euler(const mat3& F, double lock_tol = 1e-8);
Euler extract_euler(const mat4& F, double lock_tol = 1e-8);  // uses the upper 3×3

// ---------------------------------------------------------------------------------------
// Mátrix felbontás (matrix decomposition)
// ---------------------------------------------------------------------------------------

// The translation of an affine matrix: its last column (m03, m13, m23). Erratum 21: the
// slide says "the last column of the orthogonal matrix"; a 4×4 rigid matrix with t ≠ 0
// is not orthogonal.
vec3 translation_of(const mat4& M);

// The scale factors of M = T R S(s) (no shear): the lengths of the upper 3×3 columns,
// so always ≥ 0; a mirror shows up in is_reflection instead.
vec3 scale_of(const mat4& M);

// A mirror was applied: det of the upper 3×3 < 0, i.e. an odd number of negative scale
// factors (erratum 1).
bool is_reflection(const mat4& M);

// The rotation left after removing scale and shear ("a nyírások eltávolítása"): the
// upper 3×3 columns a0, a1, a2 orthonormalised by Gram–Schmidt,
//   q0 = a0/‖a0‖,  q1 ∝ a1 − (a1·q0) q0,  q2 ∝ a2 − (a2·q0) q0 − (a2·q1) q1,
// i.e. the Q of M̄ = Q U (U upper triangular). It is exact when M̄ = R S H with S a
// positive scale and H any product of H_xy, H_xz, H_yz (upper-triangular shears).
// If det M̄ < 0 the result is −Q, so it is always a rotation (the mirror is left to the
// scale). Returned as a 4×4 with no translation. Throws std::domain_error if M̄ is
// singular.
mat4 rotation_without_shear(const mat4& M);

// ---------------------------------------------------------------------------------------
// Forgatás tetszőleges tengely körül (rotation about an arbitrary axis)
// ---------------------------------------------------------------------------------------

struct Basis {
  vec3 r, s, t;  // orthonormal and right-handed: t = r × s
};

// v/‖v‖, the direction of any non-zero finite v however short or long: v is first scaled
// by a power of 2 that brings its largest |component| to [1, 2) (exact), so that ‖v‖² does
// not underflow (v = (1e-300, 1e-300, 0)) or overflow (1e300). Every function here that
// normalises an axis or a direction does it this way. Throws std::domain_error for v = 0
// (or a non-finite v).
vec3 unit(const vec3& v);

// The slide's stable basis: r normalised; s̄ = r with its smallest-|.| component set to
// 0, the other two swapped and the first of them negated:
//   |r_x| smallest: s̄ = (0, −r_z, r_y);  |r_y|: s̄ = (−r_z, 0, r_x);  |r_z|: (−r_y, r_x, 0)
// (ties go to the earlier axis); then s = s̄/‖s̄‖ (erratum 11: ‖s̄‖ ∈ [√(2/3), 1]) and
// t = r × s. Throws std::domain_error if r is zero (or not finite).
Basis orthonormal_basis(const vec3& r);

// X = Mᵀ Rx(α) M, M = ( rᵀ ; sᵀ ; tᵀ ) (rows r, s, t) from orthonormal_basis(r):
// M takes r to the x axis, Rx turns by α, Mᵀ takes it back. r need not be unit length
// (it is normalised); throws std::domain_error if r is zero.
mat4 R_axis_basis(const vec3& r, double alpha);

// Goldman's matrix, rotation by φ about the (normalised) axis r (equals glm::rotate);
// written with c = cos φ, s = sin φ, k = 1 − cos φ:
//   ( c + k r_x²          k r_x r_y − r_z s    k r_x r_z + r_y s )
//   ( k r_x r_y + r_z s    c + k r_y²          k r_y r_z − r_x s )
//   ( k r_x r_z − r_y s    k r_y r_z + r_x s    c + k r_z²       )
// Throws std::domain_error if r is zero.
mat4 R_goldman(const vec3& r, double phi);

// ---------------------------------------------------------------------------------------
// Kvaterniók (quaternions)
// ---------------------------------------------------------------------------------------

// q̂ = (q_v, q_w) = i q_x + j q_y + k q_z + q_w. The vector part v comes FIRST and the
// real part w LAST, as on the slides and in the lessons' JSON [x, y, z, w]. Build one as
// Quat{vec3(x, y, z), w}; never as four bare numbers.
struct Quat {
  vec3 v;    // q_v = (q_x, q_y, q_z), the imaginary part
  double w;  // q_w, the real part
};

inline Quat identity_quat() { return {vec3(0.0), 1.0}; }  // "Egység": î = (0, 1)

// q̂ r̂ = (q_v × r_v + r_w q_v + q_w r_v,  q_w r_w − q_v · r_v)   (not commutative)
Quat operator*(const Quat& q, const Quat& r);
Quat operator+(const Quat& q, const Quat& r);  // (q_v + r_v, q_w + r_w)
Quat operator-(const Quat& q, const Quat& r);
Quat operator-(const Quat& q);  // −q̂: the same rotation (erratum 12)
Quat operator*(double s, const Quat& q);
Quat operator*(const Quat& q, double s);

Quat conj(const Quat& q);  // q̂* = (−q_v, q_w)
double n(const Quat& q);   // n(q̂) = √(q̂ q̂*) = √(q_v·q_v + q_w²), the norm
double dot(const Quat& q, const Quat& r);  // q_x r_x + q_y r_y + q_z r_z + q_w r_w

// q̂⁻¹ = q̂* / n(q̂)². Throws std::domain_error for q̂ = 0.
Quat inverse(const Quat& q);
// q̂ / n(q̂). Throws std::domain_error for q̂ = 0.
Quat normalize(const Quat& q);

// The unit quaternion that rotates by `angle` about `axis` (normalised):
//   q̂ = (sin(angle/2) u, cos(angle/2))
// The slides write q̂ = (sin φ u_q, cos φ) and say it rotates by 2φ: their φ is HALF the
// rotation angle. Equals glm::angleAxis(angle, u). Throws std::domain_error if axis = 0.
Quat quat_from_axis_angle(const vec3& axis, double angle);

// The rotation angle of q̂ (or −q̂), in [0, π]: 2 atan2(‖q_v‖, |q_w|).
// Throws std::domain_error for q̂ = 0.
double rotation_angle(const Quat& q);

// For a unit q̂ = (sin φ u, cos φ) = e^{φ u}:
//   log q̂ = (φ u, 0),   q̂^t = (sin(φ t) u, cos(φ t)),   exp((φ u, 0)) = q̂.
// The general forms (any q̂ ≠ 0) are used, which reduce to those for unit q̂:
//   exp(q̂) = e^{q_w} (sin‖q_v‖ q_v/‖q_v‖, cos‖q_v‖)
//   log(q̂) = (φ q_v/‖q_v‖, ln n(q̂)),  φ = atan2(‖q_v‖, q_w) ∈ [0, π]
//   q̂^t    = n(q̂)^t (sin(φ t) u, cos(φ t))
// φ ∈ [0, π], so for q_w < 0 the power takes the long way round. log and pow throw
// std::domain_error for q̂ = 0 and for a negative real q̂ (q_v = 0, q_w < 0), whose
// axis u is undefined.
Quat exp_q(const Quat& q);
Quat log_q(const Quat& q);
Quat pow_q(const Quat& q, double t);

// Rotates the point (or vector) p: q̂ p̂ q̂⁻¹ with p̂ = (p, 0). Any q̂ ≠ 0 works; a unit
// q̂ = (sin φ u, cos φ) turns p by 2φ about u. Throws std::domain_error for q̂ = 0.
vec3 rotate(const Quat& q, const vec3& p);

// First q̂, then r̂: r̂ (q̂ p̂ q̂*) r̂* = (r̂ q̂) p̂ (r̂ q̂)*, so the composition is c = r̂ q̂.
inline Quat compose(const Quat& r, const Quat& q) { return r * q; }

// Quaternion → matrix, any q̂ ≠ 0, s = 2/n(q̂)² (erratum 13: the slide prints 2/n(q̂)):
//   M^q = ( 1 − s(q_y² + q_z²)  s(q_x q_y − q_w q_z)  s(q_x q_z + q_w q_y)  0 )
//         ( s(q_x q_y + q_w q_z)  1 − s(q_x² + q_z²)  s(q_y q_z − q_w q_x)  0 )
//         ( s(q_x q_z − q_w q_y)  s(q_y q_z + q_w q_x)  1 − s(q_x² + q_y²)  0 )
//         ( 0                     0                     0                   1 )
// Throws std::domain_error for q̂ = 0.
mat4 to_matrix(const Quat& q);

// The same with s = 2 for a unit q̂ (erratum 15: entry (1,1) is 1 − 2(q_x² + q_z²), the
// slide prints s). Equals glm::mat4_cast. Throws std::domain_error unless
// |n(q̂)² − 1| ≤ unit_tol (use to_matrix for other lengths).
mat4 to_matrix_unit(const Quat& q);

// Matrix → quaternion by the trace (M^q a rotation, the 4×4 trace with m33 = 1,
// erratum 14: tr(M^q) = 4 q_w²/n(q̂)²):
//   q_w = ½ √tr(M^q),  q_x = (m21 − m12)/(4 q_w),  q_y = (m02 − m20)/(4 q_w),
//   q_z = (m10 − m01)/(4 q_w)
// Loses accuracy as the angle nears π (q_w → 0, division by a small number); throws
// std::domain_error when tr ≤ 0 or M is not a rotation with m33 = 1.
Quat from_matrix_trace(const mat4& M);

// The numerically stable method: with t = q_w² − q_x² − q_y² − q_z² (erratum 16),
//   m00 = t + 2q_x², m11 = t + 2q_y², m22 = t + 2q_z², u = m00 + m11 + m22 = t + 2q_w²,
// the largest of m00, m11, m22, u names the largest component; it comes from
//   4q_x² = +m00 − m11 − m22 + m33      4q_y² = −m00 + m11 − m22 + m33
//   4q_z² = −m00 − m11 + m22 + m33      4q_w² = tr(M^q)
// and the others from the sums and differences of symmetric entries divided by it.
// The largest component comes out positive. Equals glm::quat_cast up to sign.
// Throws std::domain_error unless M is a rotation with m33 = 1.
Quat from_matrix_stable(const mat4& M);

// slerp by the slide's software formula, on the arc from q̂ to r̂ AS GIVEN (no sign flip):
//   slerp(q̂, r̂, t) = sin(φ(1 − t))/sin φ · q̂ + sin(φ t)/sin φ · r̂   (erratum 17: the
//   slide prints sin(φ(q − t)))
// with cos φ = q̂·r̂; φ is computed as 2 atan2(‖q̂ − r̂‖, ‖q̂ + r̂‖), the same angle but
// accurate near 0. For φ < 1e-6 it falls back to normalised lerp (sin φ → 0; the
// difference is O(φ³)). Throws std::domain_error unless q̂, r̂ are unit, or if r̂ ≈ −q̂
// (π − φ < 1e-6: no unique arc).
Quat slerp_formula(const Quat& q, const Quat& r, double t);

// slerp on the SHORT path: if q̂·r̂ < 0, r̂ is replaced by −r̂ (the same rotation) so the
// interpolation turns by at most π. Equals glm::slerp. Throws like slerp_formula.
Quat slerp(const Quat& q, const Quat& r, double t);

// The algebraic form ŝ(q̂, r̂, t) = (r̂ q̂⁻¹)^t q̂, for comparison: equals slerp_formula
// (no short path). Throws std::domain_error for r̂ = −q̂ ((−1)^t has no unique axis).
Quat slerp_algebraic(const Quat& q, const Quat& r, double t);

// Keys with consecutive signs aligned (q_i · q_{i+1} ≥ 0, each later key negated where
// needed): the same rotations, and squad then takes the short way between keys.
std::vector<Quat> align_signs(std::vector<Quat> keys);

// The squad control point ("érintőleges irányítottság") of key q̂_i:
//   â_i = q̂_i exp[ −(log(q̂_i⁻¹ q̂_{i−1}) + log(q̂_i⁻¹ q̂_{i+1})) / 4 ]
// q̂_{i−1} and q̂_{i+1} are first negated where needed to lie on q̂_i's side
// (q̂_i · q̂_{i±1} ≥ 0). Equals glm::intermediate for such keys. At the ends of a
// sequence pass q̂_prev = q̂_i (or q̂_next = q̂_i).
Quat squad_control(const Quat& q_prev, const Quat& q_i, const Quat& q_next);

// squad(q̂_i, q̂_{i+1}, â_i, â_{i+1}, t)
//   = slerp(slerp(q̂_i, q̂_{i+1}, t), slerp(â_i, â_{i+1}, t), 2t(1 − t))
// All three slerps are slerp_formula (no short path, like glm::squad): flipping signs
// inside would tear the curve between segments. Align the keys once beforehand
// (align_signs) and build â_i with squad_control. Passes through q̂_i at t = 0 and
// q̂_{i+1} at t = 1.
Quat squad(const Quat& q_i, const Quat& q_ip1, const Quat& a_i, const Quat& a_ip1, double t);

// The unit quaternion turning direction s into direction t (both normalised first):
//   e = s·t = cos 2φ (erratum 18: the slide prints a·t),
//   q̂ = ( (s × t)/√(2(1 + e)),  √(2(1 + e))/2 )
// √(2(1 + e)) is computed as ‖s + t‖ (equal for unit s, t; exact near e = −1).
// Opposite vectors (‖s + t‖ < 1e-8): a rotation by π about the perpendicular axis
// orthonormal_basis(s).s. Equals glm::rotation. Throws std::domain_error if s or t is 0.
Quat rotation_between(const vec3& s, const vec3& t);

// e = s·t = cos 2φ of s and t normalised, clamped to [−1, 1]: rounding can take the dot
// product of two unit vectors just past ±1 (s = (1, 1, 1)/√3, t = −s gives
// −1.0000000000000002), where arccos e and √(1 − e²) have no value and 1 + e < 0.
// Throws std::domain_error if s or t is 0.
double e_between(const vec3& s, const vec3& t);

// The same rotation as the printed matrix R(s, t) (from s to t, erratum 18):
//   ( e + h v_x²       h v_x v_y − v_z  h v_x v_z + v_y  0 )
//   ( h v_x v_y + v_z  e + h v_y²       h v_y v_z − v_x  0 )
//   ( h v_x v_z − v_y  h v_y v_z + v_x  e + h v_z²       0 )
//   ( 0                0                0                1 )
// v = s × t, e = s·t (e_between), h = (1 − e)/(v·v) = 1/(1 + e) (1 + e computed as ‖s + t‖²/2).
// Opposite vectors: 2uuᵀ − I with u = orthonormal_basis(s).s. Throws if s or t is 0.
mat4 R_between(const vec3& s, const vec3& t);

// Conversions to GLM. glm::dquat stores x, y, z, w but its 4-number constructor takes
// w FIRST: these copy the members by name, so no order is assumed.
glm::dquat to_glm(const Quat& q);
Quat from_glm(const glm::dquat& q);

// ---------------------------------------------------------------------------------------
// Vertex keveredés (vertex blending, skinning)
// ---------------------------------------------------------------------------------------

struct Bone {
  mat4 B;      // B_i(t): the bone's world transform in the current frame
  mat4 M_inv;  // M_i⁻¹: from model space into the bone's own space (bind pose inverse)
};

// u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,   Σ w_i = 1, w_i ≥ 0.
// p is a point (w = 1). The bones must be affine (last row 0 0 0 1), so u has w = 1.
// Throws std::invalid_argument if bones and w differ in size or are empty, if a weight
// is negative or not finite, or if |Σ w_i − 1| > 1e-9; std::domain_error if the
// result's w is not 1 (a bone is not affine).
vec3 blend(const std::vector<Bone>& bones, const std::vector<double>& w, const vec3& p);

// The per-vertex blended matrix Σ_i w_i B_i(t) M_i⁻¹ ("in practice B_i and M_i⁻¹ are
// concatenated"): blend(bones, w, p) = blend_matrix(bones, w) p. Same checks on w.
mat4 blend_matrix(const std::vector<Bone>& bones, const std::vector<double>& w);

// ---------------------------------------------------------------------------------------
// Comparing
// ---------------------------------------------------------------------------------------

// max_ij |a_ij − b_ij|, entry by entry.
double max_abs_diff(const mat4& A, const mat4& B);
double max_abs_diff(const mat3& A, const mat3& B);
double max_abs_diff(const vec4& a, const vec4& b);
double max_abs_diff(const vec3& a, const vec3& b);
double max_abs_diff(const Quat& a, const Quat& b);

}  // namespace slide
