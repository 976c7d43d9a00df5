// translation.hpp: Eltolás (translation), T(t).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// T(t) = ( 1 0 0 t_x )      T(t)⁻¹ = T(−t)
//        ( 0 1 0 t_y )
//        ( 0 0 1 t_z )
//        ( 0 0 0 1   )
mat4 T(const vec3& t);
inline mat4 T(double t_x, double t_y, double t_z) { return T(vec3(t_x, t_y, t_z)); }

}  // namespace slide
