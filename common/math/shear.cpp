// shear.cpp: the shears H_ij, H'_ij and the names of --shear.
#include "math/shear.hpp"

#include "math/internal.hpp"  // bad_argument

namespace slide {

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

}  // namespace slide
