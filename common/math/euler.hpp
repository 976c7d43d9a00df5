// euler.hpp: Euler-transzformáció (Euler transform): head h, pitch p, roll r; gimbal
// lock and extracting the angles.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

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

}  // namespace slide
