// internal.hpp: what the formula files of math/ share and slides.hpp does not offer: the
// failure that names the function, numbers in its message, the checks of a direction, a
// singular matrix, a rotation and a unit quaternion, and the cofactor.
#pragma once

#include "math/quaternion.hpp"  // Quat, for require_unit

#include <string>

namespace slide {

// Fails loudly: every degenerate input ends here with the function's name and the cause.
[[noreturn]] void fail(const std::string& function, const std::string& why);
[[noreturn]] void bad_argument(const std::string& function, const std::string& why);

std::string number(double x);  // every digit of x (%.17g), for the messages

// v/‖v‖ (axis_angle.hpp's unit, named for the function that asks); a zero (or non-finite)
// vector has no direction.
vec3 unit(const vec3& v, const std::string& function, const std::string& what);

// Hadamard bound Π‖row_i‖ ≥ |det|, used to make the singularity test scale-free.
double row_norm_product(const mat3& A);
double row_norm_product(const mat4& A);
bool is_singular(double det, double hadamard);

// R is a rotation: RᵀR = I entry-wise within tol and det R = 1 within tol.
bool is_rotation(const mat3& R, double tol);
void require_rotation(const mat3& R, const std::string& function);

void require_unit(const Quat& q, const std::string& function, const std::string& what);

// C_ij = (−1)^(i+j) det(minor_ij)
double cofactor(const mat4& M, int i, int j);

}  // namespace slide
