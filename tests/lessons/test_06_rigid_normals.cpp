// 06_rigid_normals: X⁻¹ = Rᵀ T(−t) equals the general inverse, N is (M̄⁻¹)ᵀ (checked
// against GLM and against the slide's reason for it: N n stays perpendicular to every
// transformed tangent), N_wrong is M̄, a mirror flips adj(M̄)ᵀ n (erratum 20), and the
// animation squashes the sphere from S(1, 1, 1).
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::translate, rotate, scale: the reference

#include <cmath>

using namespace hg::test;

namespace {

glm::dmat3 mat3_of(const hg::json::Value& rows) {  // 3 rows, m_ij = rows[i][j]
  REQUIRE(rows.size() == 3);
  glm::dmat3 A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[j][i] = rows.at(i).at(j).get<double>();
  return A;
}

// The vector an arrow object stands for: the arrow mesh runs along +y from 0 to 1, so the
// model's column 1 is the arrow's vector.
glm::dvec3 arrow_vector(const hg::json::Value& frame, const std::string& name) {
  return glm::dvec3(model_of(frame, name)[1]);
}

}  // namespace

TEST_CASE("06_rigid_normals: X⁻¹ = Rᵀ T(−t) is the inverse, N = (M̄⁻¹)ᵀ, N_wrong = M̄") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("06_rigid_normals", dir, {});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  // Defaults: s = (0.6, 1.8, 1), no shear, φ = 30° about y, t = (0.4, 2, −0.3).
  const glm::dvec3 t(0.4, 2, -0.3), s(0.6, 1.8, 1);
  const glm::dmat4 I(1.0);
  const glm::dmat4 R = glm::rotate(I, glm::radians(30.0), {0, 1, 0});
  const glm::dmat4 X = glm::translate(I, t) * R, M = X * glm::scale(I, s);
  const glm::dmat4 X_inv_rigid = hg::json::to_mat4(values.at("X_inv_rigid"));
  CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("X")), X) < 1e-15);
  // The slide's Rᵀ T(−t), written out with GLM; and the general inverse both ways.
  CHECK(slide::max_abs_diff(X_inv_rigid, glm::transpose(R) * glm::translate(I, -t)) < 1e-15);
  CHECK(slide::max_abs_diff(X_inv_rigid, glm::inverse(X)) < 1e-14);
  CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("X_inv")), glm::inverse(X)) < 1e-14);
  CHECK(hg::json::to_mat4(values.at("X_inv")) == slide::inverse_adjoint(X));
  CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("M")), M) < 1e-15);

  const glm::dmat3 N = mat3_of(values.at("N")), M_bar(M);
  CHECK(slide::max_abs_diff(N, glm::transpose(glm::inverse(M_bar))) < 1e-14);  // GLM
  CHECK(N == slide::normal_matrix(hg::json::to_mat4(values.at("M"))));
  CHECK(slide::max_abs_diff(glm::transpose(N) * M_bar, glm::dmat3(1.0)) < 1e-14);  // Nᵀ M̄ = I
  CHECK(mat3_of(values.at("N_wrong")) == glm::dmat3(hg::json::to_mat4(values.at("M"))));
  CHECK(values.at("det").get<double>() == doctest::Approx(0.6 * 1.8));

  // Arrow k stands on the circle z = 0 at angle kπ/8, where the tangent is (−sin, cos, 0):
  // the right normal is perpendicular to the transformed tangent, the wrong one is not.
  for (int k : {1, 3, 6}) {
    const double a = k * glm::pi<double>() / 8;
    const glm::dvec3 tangent = M_bar * glm::dvec3(-std::sin(a), std::cos(a), 0);
    const glm::dvec3 right = arrow_vector(frame, "N n " + std::to_string(k));
    const glm::dvec3 wrong = arrow_vector(frame, "M n " + std::to_string(k));
    CHECK(glm::length(right) == doctest::Approx(0.45));
    CHECK(std::abs(glm::dot(right, tangent)) < 1e-9);
    CHECK(std::abs(glm::dot(glm::normalize(wrong), glm::normalize(tangent))) > 0.2);
  }
  CHECK_FALSE(has_object(frame, "adj(M)T n 0"));  // no mirror: no inward arrows
}

TEST_CASE("06_rigid_normals: a mirror flips adj(M̄)ᵀ n inward; N keeps pointing out") {
  TempDir dir;
  const hg::json::Value doc = lesson_json(
      "06_rigid_normals", dir,
      {"--s", "-1.5,1,1", "--shear", "xz", "--h", "0.5", "--phi", "-60", "--t", "1,0.5,0"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  const glm::dmat4 M = slide::T({1, 0.5, 0}) * slide::Ry(glm::radians(-60.0)) *
                       slide::S(-1.5, 1, 1) * slide::H_xz(0.5);
  CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("M")), M) < 1e-15);
  CHECK(values.at("det").get<double>() == doctest::Approx(-1.5));  // det H = 1, det R = 1
  const glm::dmat3 N = mat3_of(values.at("N"));
  CHECK(slide::max_abs_diff(N, glm::transpose(glm::inverse(glm::dmat3(M)))) < 1e-14);
  // Erratum 20: adj(M̄)ᵀ = det(M̄) N, so with det < 0 it is −|det| N: each red arrow points
  // against the right one, into the sphere.
  for (int k : {0, 5, 12}) {
    const glm::dvec3 right = arrow_vector(frame, "N n " + std::to_string(k));
    const glm::dvec3 flipped = arrow_vector(frame, "adj(M)T n " + std::to_string(k));
    CHECK(glm::length(right + flipped) < 1e-9);
    // Outward: away from the centre M (0, 0, 0) = t at the point M n.
    const double a = k * glm::pi<double>() / 8;
    const glm::dvec3 p = slide::transform_point(M, {std::cos(a), std::sin(a), 0});
    CHECK(glm::dot(right, p - glm::dvec3(1, 0.5, 0)) > 0);
  }
}

TEST_CASE("06_rigid_normals: the animation squashes the sphere from S(1, 1, 1) to S(s)") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("06_rigid_normals", dir, {"--frames", "3"});
  const glm::dmat4 X = slide::T({0.4, 2, -0.3}) * slide::Ry(glm::radians(30.0));
  // Frame k of N = 3 is k/2 of the way: s = (1, 1, 1) + k/2 ((0.6, 1.8, 1) − (1, 1, 1)).
  const auto M = [&](size_t k) {
    return hg::json::to_mat4(doc.at("frames").at(k).at("values").at("M"));
  };
  CHECK(slide::max_abs_diff(M(0), X) < 1e-15);
  CHECK(slide::max_abs_diff(M(1), X * slide::S(0.8, 1.4, 1)) < 1e-15);
  CHECK(slide::max_abs_diff(M(2), X * slide::S(0.6, 1.8, 1)) < 1e-15);
  // X and its inverses do not move.
  CHECK(hg::json::to_mat4(doc.at("frames").at(1).at("values").at("X_inv_rigid")) ==
        slide::rigid_inverse(X));
}

TEST_CASE("06_rigid_normals: bad --s, --shear and --h exit 2 and touch no file") {
  check_rejected("06_rigid_normals", {"--s", "1,0.05,1"}, 2);  // N needs an invertible M̄
  check_rejected("06_rigid_normals", {"--shear", "xx"}, 2);
  check_rejected("06_rigid_normals", {"--h", "2.5"}, 2);
}
