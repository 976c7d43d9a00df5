// slides.hpp: the formulas of the lecture "Geometriai transzformációk" (geometric
// transformations; Real-Time Rendering, "Transforms"), one function per formula.
//
// Read this next to docs/slides/transformations.hu.md and docs/SLIDE_ERRATA.md ("erratum N").
//
// Conventions (docs/SLIDE_ERRATA.md, "Conventions"):
//   - Double precision throughout. Angles are in RADIANS (lessons print degrees).
//   - Column vectors, x' = M x; a product acts right to left: T R S p = T(R(S p)).
//   - Matrices in math/ are written ROW BY ROW, exactly as printed on the slides
//     (from_rows). GLM stores columns, so slide m_ij is GLM's M[j][i]; use at(M, i, j).
//   - Eye space is right-handed and the camera looks down −z with +y up.
//   - Quaternions are (q_v, q_w): the vector part first, the real part w last.
//   - Degenerate input (a singular matrix, a zero axis, r = l, ...) throws
//     std::domain_error naming the function and the cause; a malformed argument (a bad
//     shear name, weights that do not sum to 1) throws std::invalid_argument.
//     No function returns NaN silently.
//   - In every .cpp of math/, the line that is a slide's formula carries a "slide:" marker.
//
// Each section of the slides is a file of math/, included here in the slides' order.
#pragma once

// In the slides' order, which clang-format would sort away:
// clang-format off
#include "math/matrix.hpp"         // vec3, mat4; a matrix from its rows, entries, trace, det
#include "math/homogeneous.hpp"    // point, direction, homogeneous_divide
#include "math/translation.hpp"    // T
#include "math/rotation.hpp"       // Rx, Ry, Rz, rotate_about_point
#include "math/scaling.hpp"        // S, S_w, scale_along
#include "math/shear.hpp"          // Axis, H, H_xz, ..., H2, shear_pair
#include "math/concatenation.hpp"  // product_text: T R S, acting right to left
#include "math/rigid_normals.hpp"  // is_rigid, rigid_inverse, adjoint, inverse, normal_matrix
#include "math/projection.hpp"     // P_O, P_o, P_simple, P_p, P_p_gl, fov, frustums, viewport
#include "math/euler.hpp"          // E(h, p, r), E_inverse, E_gimbal_lock, extract_euler
#include "math/decomposition.hpp"  // the translation, scale, mirror and rotation of a matrix
#include "math/axis_angle.hpp"     // unit, Basis, orthonormal_basis, R_axis_basis, R_goldman
#include "math/quaternion.hpp"     // Quat, its algebra, exp/log/pow, to_matrix, from_matrix_*
#include "math/slerp.hpp"          // slerp_formula, slerp, slerp_algebraic, align_signs, squad
#include "math/rotate_to.hpp"      // rotation_between, e_between, R_between
#include "math/blending.hpp"       // Bone, blend, blend_matrix
#include "math/difference.hpp"     // max_abs_diff
// clang-format on
