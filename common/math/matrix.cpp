// matrix.cpp: a matrix from its rows and back, its parts, trace and determinant.
#include "math/matrix.hpp"

#include "math/internal.hpp"  // cofactor

namespace slide {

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

double det4(const mat4& M) {
  double det = 0.0;
  for (int j = 0; j < 4; ++j) det += at(M, 0, j) * cofactor(M, 0, j);  // expansion along row 0
  return det;
}

}  // namespace slide
