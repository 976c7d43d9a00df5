// 09_decomposition: the JSON's M is T(t) R(r, φ) S(s) H_ij(h) as composed by GLM; T, R, S,
// H are what the slide's method recovers (the last column, Gram–Schmidt, the rest's
// diagonal), they multiply back to M, and a reflection shows as det < 0.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::translate, rotate, scale: the reference

#include <cmath>
#include <sstream>

using namespace hg::test;

namespace {

// M = T(t) R(r, φ) S(s), composed by GLM (φ in degrees).
glm::dmat4 composed(glm::dvec3 t, glm::dvec3 r, double phi, glm::dvec3 s) {
  const glm::dmat4 I(1.0);
  return glm::translate(I, t) * glm::rotate(I, glm::radians(phi), r) * glm::scale(I, s);
}

// R is a rotation: Rᵀ R = I and det R = 1 (the slide's properties).
void check_rotation(const glm::dmat4& R) {
  CHECK(slide::test::close(glm::transpose(R) * R, glm::dmat4(1.0), 1e-12));
  CHECK(std::abs(slide::det4(R) - 1) < 1e-12);
}

}  // namespace

TEST_CASE("09_decomposition: without shear, T, R, S come back as composed") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("09_decomposition", dir, {"--frames", "3"});
  // The defaults: --t 1.4,0.3,-0.8 --axis 0.3,1,0.2 --phi 40 --s 1.4,0.7,1.
  const glm::dvec3 t(1.4, 0.3, -0.8), r(0.3, 1, 0.2), s(1.4, 0.7, 1.0);
  const glm::dmat4 R_expected = glm::rotate(glm::dmat4(1.0), glm::radians(40.0), r);
  const hg::json::Value& frame = doc.at("frames").at(2);
  const hg::json::Value& values = frame.at("values");
  CHECK(slide::test::close(value(frame, "M"), composed(t, r, 40, s), 1e-15));
  CHECK(slide::test::close(value(frame, "T"), slide::T(t), 0.0));  // the last column
  CHECK(slide::test::close(value(frame, "R"), R_expected, 1e-12));
  CHECK(slide::test::close(value(frame, "S"), slide::S(s), 1e-12));
  CHECK(slide::test::close(value(frame, "H"), glm::dmat4(1.0), 1e-12));
  // det M̄ = det R · s_x s_y s_z = 0.98; no reflection; the column lengths are s.
  CHECK(values.at("det").get<double>() == doctest::Approx(1.4 * 0.7 * 1.0).epsilon(1e-12));
  CHECK_FALSE(values.at("reflection").get<bool>());
  CHECK(values.at("same_factors").get<bool>());
  CHECK(slide::test::close(value(frame, "M_rebuilt"), value(frame, "M"), 1e-12));
  // The middle frame grows each step's factor halfway from I: view 2 shows R at φ/2
  // (slerp from the identity) after S, view 3 T(t/2) after R S.
  const hg::json::Value& middle = doc.at("frames").at(1);
  const glm::dmat4 R_half = glm::rotate(glm::dmat4(1.0), glm::radians(20.0), r);
  CHECK(slide::test::close(model_of(middle, "box (2)"), R_half * slide::S(s), 1e-12));
  CHECK(slide::test::close(model_of(middle, "box (3)"),
                           slide::T(0.5 * t) * R_expected * slide::S(s), 1e-12));
  CHECK(slide::test::close(model_of(middle, "box (0)"), composed(t, r, 40, s), 1e-12));
}

TEST_CASE("09_decomposition: a reflection shows as det < 0, and the mirror goes to S") {
  TempDir dir;
  const hg::json::Value frame =
      lesson_json("09_decomposition", dir, {"--s", "1.2,-0.8,1", "--phi", "-65"})
          .at("frames")
          .at(0);
  const hg::json::Value& values = frame.at("values");
  // det M̄ = det R · (1.2 · −0.8 · 1) = −0.96 (erratum 1: one negative factor, a mirror).
  CHECK(values.at("det").get<double>() == doctest::Approx(-0.96).epsilon(1e-12));
  CHECK(values.at("reflection").get<bool>());
  // R stays a rotation (−Q of Gram–Schmidt), so S = −(the column lengths): three negatives.
  const glm::dmat4 R = value(frame, "R");
  check_rotation(R);
  const hg::json::Value& lengths = values.at("column_lengths");
  CHECK(slide::test::close(value(frame, "S"),
                           slide::S(-lengths.at(0).get<double>(), -lengths.at(1).get<double>(),
                                    -lengths.at(2).get<double>()),
                           1e-12));
  CHECK(slide::test::close(slide::S(1.2, 0.8, 1),
                           slide::S(lengths.at(0).get<double>(), lengths.at(1).get<double>(),
                                    lengths.at(2).get<double>()),
                           1e-12));
  CHECK_FALSE(values.at("same_factors").get<bool>());  // R differs from the composed one
  CHECK(slide::test::close(value(frame, "M_rebuilt"), value(frame, "M"), 1e-12));
}

TEST_CASE("09_decomposition: an upper-triangular shear H_xz comes back exactly") {
  TempDir dir;
  const hg::json::Value frame =
      lesson_json("09_decomposition", dir, {"--shear", "xz", "--h", "0.5"}).at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  const glm::dvec3 t(1.4, 0.3, -0.8), r(0.3, 1, 0.2), s(1.4, 0.7, 1.0);
  CHECK(slide::test::close(value(frame, "M"), composed(t, r, 40, s) * slide::H_xz(0.5), 1e-15));
  CHECK(slide::test::close(value(frame, "H"), slide::H_xz(0.5), 1e-12));
  CHECK(slide::test::close(value(frame, "S"), slide::S(s), 1e-12));
  CHECK(slide::test::close(value(frame, "R"),
                           glm::rotate(glm::dmat4(1.0), glm::radians(40.0), r), 1e-12));
  CHECK(values.at("same_factors").get<bool>());
  CHECK(slide::test::close(value(frame, "M_rebuilt"), value(frame, "M"), 1e-12));
}

TEST_CASE("09_decomposition: a lower shear H_yx gives other factors, the same M") {
  TempDir dir;
  const hg::json::Value frame =
      lesson_json("09_decomposition", dir, {"--shear", "yx", "--h", "0.7"}).at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  const glm::dmat4 H = value(frame, "H");
  check_rotation(value(frame, "R"));
  // H is upper triangular with ones on the diagonal: a product of H_xy, H_xz, H_yz.
  for (int i = 0; i < 3; ++i) {
    CHECK(slide::at(H, i, i) == doctest::Approx(1.0).epsilon(1e-12));
    for (int j = 0; j < i; ++j) CHECK(std::abs(slide::at(H, i, j)) < 1e-12);
  }
  CHECK(std::abs(slide::at(H, 0, 1)) > 0.1);  // the shear moved above the diagonal
  CHECK_FALSE(values.at("same_factors").get<bool>());
  CHECK(slide::test::close(value(frame, "M_rebuilt"), value(frame, "M"), 1e-12));
}

TEST_CASE("09_decomposition: a zero scale factor or a bad shear name exits 2") {
  check_rejected("09_decomposition", {"--s", "1,0,1"}, 2);
  check_rejected("09_decomposition", {"--shear", "xx"}, 2);
}

TEST_CASE("09_decomposition: --help states the bound on --s that the check enforces") {
  // Field report (issue 23): 0.01 was refused while --help said only "non-zero".
  const std::string rule = "[-3, -0.05] ∪ [0.05, 3]";
  const Run r = check_rejected("09_decomposition", {"--s", "0.01,3,3"}, 2);
  CHECK(r.err.find("--s: \"0.01\" is outside " + rule) != std::string::npos);
  std::string help;  // as one line: --help wraps its prose at 100 columns
  std::istringstream words(run({lesson("09_decomposition"), "--help"}).out);
  for (std::string word; words >> word;) help += word + " ";
  CHECK(help.find("--s X,Y,Z") != std::string::npos);
  CHECK(help.find("each in " + rule) != std::string::npos);
  check_rejected("09_decomposition", {"--s", "-0.049,1,1"}, 2);
  CHECK(still("09_decomposition", {"--s", "0.05,-3,1"}).at("values").at("det").get<double>() ==
        doctest::Approx(-0.15));  // the bounds themselves are in; det = s_x s_y s_z
}

TEST_CASE("09_decomposition: an axis however short has its direction (issue 23)") {
  // R(r, φ) about 1e-300,1e-300,0 is the rotation about (1, 1, 0)/√2: Goldman's matrix.
  const hg::json::Value& frame = still("09_decomposition", {"--axis", "1e-300,1e-300,0"});
  CHECK(slide::test::close(value(frame, "R"),
                           slide::R_goldman(glm::dvec3(1, 1, 0), glm::radians(40.0)), 1e-15));
  CHECK(check_rejected("09_decomposition", {"--axis", "0,0,0"}, 2)
            .err.find("--axis: \"0,0,0\" has no direction (") != std::string::npos);
}
