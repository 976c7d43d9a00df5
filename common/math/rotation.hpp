// rotation.hpp: Forgatás (rotation) about the axes, angle φ counter-clockwise by the
// right-hand rule, and about a point.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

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

}  // namespace slide
