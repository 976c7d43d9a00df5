// matrix.hpp: the numbers of every formula: vectors and matrices in double precision, a
// matrix built from its rows as the slides print it, its entries, trace and determinant.
#pragma once

#include <glm/glm.hpp>  // dvec3, dvec4, dmat3, dmat4

#include <array>

namespace slide {

using vec3 = glm::dvec3;
using vec4 = glm::dvec4;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;

// A matrix as its rows, m_ij = rows[i][j]: the slides' layout and the JSON layout.
using Rows4 = std::array<std::array<double, 4>, 4>;
using Rows3 = std::array<std::array<double, 3>, 3>;

// Tolerances used by the checks of every section (all relative to entries of size ~1).
inline constexpr double singular_tol = 1e-12;  // |det| ≤ this · Π‖row_i‖: singular
inline constexpr double rotation_tol = 1e-9;   // |RᵀR − I|, |det R − 1|: still a rotation
inline constexpr double unit_tol = 1e-9;       // |n(q)² − 1|: still a unit quaternion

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

}  // namespace slide
