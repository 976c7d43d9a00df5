// shear.hpp: Nyírás (shear), H_ij(s).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

#include <string>
#include <utility>

namespace slide {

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

}  // namespace slide
