// The panel says what the lesson computed: for every lesson, each matrix the panel prints
// is the JSON value its label names, entry by entry as printed (hg::format_entry, m_00,
// m_01, …, m_33), read from the JSON's listed text, not from pixels; the label is the
// one the lesson prints, and where it states a relation (X⁻¹ = Rᵀ T(−t), −P_p, T R S) the
// numbers keep it; the panel's important number lines print the JSON's numbers as the
// lesson formats them. A matrix the panel shows that is not listed here fails the test, so
// a new one gets its pair. One captioned run per case: 1280x720, --samples 0 (the text is
// what is checked).
#include "../support/close.hpp"
#include "../support/lesson.hpp"
#include "../support/panel.hpp"  // entries_after, matrix_labels, line_starting, captioned
#include "draw/captions.hpp"     // hg::format_entry, format_point, format_degrees, …

#include <glm/gtc/matrix_access.hpp>     // glm::row
#include <glm/gtc/matrix_transform.hpp>  // glm::frustum: the reference for "= glm::frustum"

#include <cmath>

using namespace hg::test;
using slide::test::close;

namespace {

// Frame 0 of `lesson` with `args`, captioned at the design size.
hg::json::Value panel_of(const std::string& lesson, std::vector<std::string> args = {}) {
  args.insert(args.end(), {"--samples", "0"});
  return captioned(lesson, "1280x720", args).at("frames").at(0);
}

// A number of the frame's "values".
double number(const hg::json::Value& frame, const std::string& key) {
  return frame.at("values").at(key).get<double>();
}

// A matrix of "values" as the panel frames it: 4 rows, or 3 rows (06_rigid_normals' N) in
// the upper left of the identity (slide::to_mat4).
glm::dmat4 shown_value(const hg::json::Value& frame, const std::string& key) {
  const hg::json::Value& rows = frame.at("values").at(key);
  if (rows.size() == 4) return hg::json::to_mat4(rows);
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] = rows.at(i).at(j).get<double>();
  return m;
}

// A matrix on the panel: its label as printed, and the key of the value it is in the JSON.
struct Shown {
  std::string label, key;
};

// Each of `shown` is printed after its label as its value, entry k = m_ij (i = k / 4,
// j = k % 4); and the panel prints no matrix that `shown` does not name.
void check_matrices(const hg::json::Value& frame, const std::vector<Shown>& shown) {
  for (const Shown& s : shown) {
    INFO("panel \"" << s.label << "\" against values." << s.key);
    const std::vector<std::string> entries = entries_after(frame, s.label);
    const glm::dmat4 m = shown_value(frame, s.key);
    const int n = int(frame.at("values").at(s.key).size());  // 4 rows, or 3 (06's N)
    REQUIRE(entries.size() == size_t(n * n));  // a 3×3 is printed as one, not in a 4×4
    for (int k = 0; k < n * n; ++k)
      CHECK_MESSAGE(entries[k] == hg::format_entry(m[k % n][k / n]), "m_" << k / n << k % n);
  }
  for (const std::string& label : matrix_labels(frame)) {
    bool known = false;
    for (const Shown& s : shown) known = known || s.label == label;
    CHECK_MESSAGE(known, "the panel prints matrix \"" << label << "\", which no pair checks");
  }
}

// The panel line that starts with `start`, cut to `expected`'s length: for a line whose
// tail is not the number checked.
std::string head_of_line(const hg::json::Value& frame, const std::string& start,
                         const std::string& expected) {
  return line_starting(frame, start).substr(0, expected.size());
}

std::string degrees(double value_in_degrees, int decimals) {
  return hg::format_degrees(glm::radians(value_in_degrees), decimals);
}

glm::dvec4 vec4(const hg::json::Value& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>(),
          v.at(3).get<double>()};
}

}  // namespace

TEST_CASE("panel: 00_pipeline prints M and P = −P_p, and p at every stage") {
  const hg::json::Value frame = panel_of("00_pipeline");
  // The label carries φ, in [0°, 360°) (the JSON's phi runs on past a turn).
  const std::string M_label =
      "M = T(t) Ry(φ),  φ = " + degrees(std::fmod(number(frame, "phi"), 360), 0) + ":";
  check_matrices(frame, {{M_label, "M"}, {"P = −P_p, n = −N, f = −F (erratum 4):", "P"}});
  // "P = −P_p": the slide's printed frustum matrix negated (last row 0, 0, −1, 0), from the
  // lesson's constants: fovy 40°, aspect 4:3, N = 0.6, F = 4.2.
  const slide::Frustum fr = slide::frustum_from_fovy(glm::radians(40.0), 4.0 / 3, 0.6);
  CHECK(
      close(value(frame, "P"), -slide::P_p_printed(fr.l, fr.r, fr.b, fr.t, -0.6, -4.2), 1e-12));
  const hg::json::Value& values = frame.at("values");
  const glm::dvec4 p_world(vec3(values.at("p_world")), 1), p_eye(vec3(values.at("p_eye")), 1);
  CHECK(line_starting(frame, "M p = ") == "M p = " + hg::format_vector(p_world));
  CHECK(line_starting(frame, "V M p = ") == "V M p = " + hg::format_vector(p_eye));
  const std::string q = "q = P V M p = " + hg::format_vector(vec4(values.at("p_clip")));
  CHECK(line_starting(frame, "q = ") == q);
  const std::string ndc = "q / q_w = " + hg::format_vector({vec3(values.at("p_ndc")), 1});
  CHECK(line_starting(frame, "q / q_w = ") == ndc);
  const glm::dvec3 window = vec3(values.at("p_window"));
  char px[64];
  std::snprintf(px, sizeof px, "(%.0f, %.0f)", window.x, window.y);
  CHECK(line_starting(frame, "window ") ==
        "window " + std::string(px) + ", z = " + hg::format_entry(window.z));
}

TEST_CASE("panel: 01_translation prints T(t) and its inverse T(−t), and T moves p, not v") {
  const hg::json::Value frame = panel_of("01_translation");
  check_matrices(frame, {{"T(t) =", "T"}, {"T(t)⁻¹ = T(−t) =", "T_inv"}});
  const glm::dmat4 T = value(frame, "T");
  const glm::dvec3 t = slide::translation_of(T);
  CHECK(close(value(frame, "T_inv"), slide::T(-t), 1e-15));
  // p: the corner of the box the lesson marks (lessons/01_translation/main.cpp).
  const glm::dvec3 p = -0.5 * glm::sign(t) + 0.5 * (glm::dvec3(1) - glm::abs(glm::sign(t)));
  CHECK(line_starting(frame, "p′ = ") ==
        "p′ = T(t) p = " + hg::format_point(slide::transform_point(T, p)));
  CHECK(line_starting(frame, "T(t) v = ") ==
        "T(t) v = " + hg::format_vector(T * glm::dvec4(0, 1, 0, 0)));
}

namespace {

// 02_rotation's numbers: φ, the determinant and the trace, as the notes print them.
void check_rotation_numbers(const hg::json::Value& frame) {
  CHECK(line_starting(frame, "φ = ") == "φ = " + degrees(number(frame, "phi"), 1));
  CHECK(line_starting(frame, "|R| = ") == "|R| = " + hg::format_entry(number(frame, "det")));
  CHECK(line_starting(frame, "tr (3×3) = ") ==
        "tr (3×3) = 1 + 2 cos φ = " + hg::format_entry(number(frame, "trace")));
}

}  // namespace

TEST_CASE("panel: 02_rotation prints Ry(φ) and its inverse, its transpose") {
  const hg::json::Value frame = panel_of("02_rotation");
  check_matrices(frame, {{"Ry(φ) =", "R"}, {"Ry(φ)⁻¹ = Ry(φ)ᵀ = Ry(−φ) =", "R_inv"}});
  const glm::dmat4 R = value(frame, "R");
  CHECK(close(R, slide::Ry(glm::radians(number(frame, "phi"))), 1e-12));
  CHECK(close(value(frame, "R_inv"), glm::transpose(R), 1e-15));
  check_rotation_numbers(frame);
}

TEST_CASE("panel: 02_rotation with a pivot prints Rz(φ) and X = T(p) Rz(φ) T(−p)") {
  const hg::json::Value frame = panel_of("02_rotation", {"--axis", "z", "--pivot", "1.8,1,0"});
  check_matrices(frame, {{"Rz(φ) =", "R"}, {"X = T(p) Rz(φ) T(−p) =", "X"}});
  const glm::dmat4 R = value(frame, "R");
  const glm::dvec3 p(1.8, 1, 0);  // --pivot
  CHECK(close(R, slide::Rz(glm::radians(number(frame, "phi"))), 1e-12));
  CHECK(close(value(frame, "X"), slide::T(p) * R * slide::T(-p), 1e-12));
  check_rotation_numbers(frame);
  CHECK_FALSE(frame.at("values").at("pivot_on_axis").get<bool>());
  CHECK(has_text(frame, "Rz(φ) alone: about the origin"));
}

TEST_CASE("panel: 02_rotation with the pivot on the axis: X = R, and the left says the same") {
  // Issue 22: --axis y --pivot 0,1.5,0 gives X = R, but the left was headed as if wrong.
  const hg::json::Value frame = panel_of("02_rotation", {"--axis", "y", "--pivot", "0,1.5,0"});
  CHECK(frame.at("values").at("pivot_on_axis").get<bool>());
  CHECK(close(value(frame, "X"), value(frame, "R"), 1e-12));
  CHECK(has_text(frame, "Ry(φ) alone: the same here"));
  CHECK_FALSE(has_text(frame, "Ry(φ) alone: about the origin"));
}

TEST_CASE("panel: 03_scaling prints S(s) and its determinant, a product of the options") {
  const hg::json::Value frame = panel_of("03_scaling");
  check_matrices(frame, {{"S(s) =", "S"}});
  const glm::dvec3 s = vec3(frame.at("values").at("s"));
  CHECK(value(frame, "S") == slide::S(s));
  CHECK(line_starting(frame, "s = ") == "s = " + hg::format_point(s));
  // Printed with noise 0: the determinant is never rounding error (lessons/03_scaling).
  CHECK(line_starting(frame, "|S| = ") ==
        "|S| = s_x s_y s_z = " + hg::format_entry(number(frame, "det"), 0));
  // The legend tells the see-through ghost from the grey back face (issue 22).
  // (The panel breaks the line after the ";".)
  CHECK(line_starting(frame, "cream: ") == "cream: front, grey: back;");
  CHECK(has_text(frame, "see-through: before S"));
}

TEST_CASE("panel: 03_scaling along a frame prints S(s), F and X = F S(s) Fᵀ") {
  const hg::json::Value frame = panel_of("03_scaling", {"--s", "1.8,1,1", "--frame", "1,1,0"});
  check_matrices(frame,
                 {{"S(s) =", "S"}, {"F = (fˣ fʸ fᶻ) =", "F"}, {"X = F S(s) Fᵀ =", "F_S_Ft"}});
  const glm::dmat4 F = value(frame, "F");
  CHECK(close(value(frame, "F_S_Ft"), F * value(frame, "S") * glm::transpose(F), 1e-12));
}

TEST_CASE("panel: 03_scaling uniform prints S(s) beside diag(1, 1, 1, 1/s)") {
  const hg::json::Value frame = panel_of("03_scaling", {"--s", "2,2,2"});
  check_matrices(frame, {{"S(s) =", "S"}, {"diag(1, 1, 1, 1/s) =", "S_w"}});
  const glm::dmat4 S_w = value(frame, "S_w");
  CHECK(S_w == slide::S_w(2));
  const glm::dvec4 p{1.5, 1.8, 0.7, 1.0};  // the F's top corner (lessons/03_scaling)
  CHECK(line_starting(frame, "diag(1,1,1,1/s) p = ") ==
        "diag(1,1,1,1/s) p = " + hg::format_vector(S_w * p));
}

TEST_CASE("panel: 04_shear prints H_xz(s) and its inverse H_xz(−s)") {
  const hg::json::Value frame = panel_of("04_shear");
  check_matrices(frame, {{"H_xz(s) =", "H"}, {"H_xz(s)⁻¹ = H_xz(−s) =", "H_inv"}});
  const double s = number(frame, "s");
  CHECK(close(value(frame, "H"), slide::H_xz(s), 1e-15));
  CHECK(close(value(frame, "H_inv"), slide::H_xz(-s), 1e-15));
  CHECK(line_starting(frame, "x′ = ") == "x′ = x + " + hg::format_entry(s) + "·z");
  CHECK(line_starting(frame, "|H| = ") == "|H| = " + hg::format_entry(number(frame, "det")));
}

TEST_CASE("panel: 04_shear of two prints H′_xy(s, t) = H_xz(s) H_yz(t) and its inverse") {
  const hg::json::Value frame = panel_of("04_shear", {"--s", "0.8", "--t", "0.5"});
  check_matrices(frame, {{"H′_xy(s, t) = H_xz(s) H_yz(t) =", "H"},
                         {"H′_xy(s, t)⁻¹ = H′_xy(−s, −t) =", "H_inv"}});
  const double s = number(frame, "s"), t = number(frame, "t");
  const glm::dmat4 H = value(frame, "H");
  CHECK(close(H, slide::H_xz(s) * slide::H_yz(t), 1e-15));
  CHECK(close(value(frame, "H_inv") * H, glm::dmat4(1.0), 1e-15));
  CHECK(line_starting(frame, "y′ = ") == "y′ = y + " + hg::format_entry(t) + "·z");
}

TEST_CASE("panel: 05_composition prints each order's product under its own order") {
  const hg::json::Value frame = panel_of("05_composition");
  check_matrices(frame, {{"T R S =", "TRS"}, {"R T S =", "RTS"}});
  const glm::dmat4 T = value(frame, "T"), R = value(frame, "R"), S = value(frame, "S");
  CHECK(close(value(frame, "TRS"), T * R * S, 1e-15));
  CHECK(close(value(frame, "RTS"), R * T * S, 1e-15));
  // The orders shown, left against right (issue 22: it printed T R − R T whatever they were).
  CHECK(line_starting(frame, "max |T R S − R T S| = ") ==
        "max |T R S − R T S| = " + hg::format_entry(number(frame, "orders_max_diff")));
  CHECK(number(frame, "orders_max_diff") == slide::max_abs_diff(T * R * S, R * T * S));
  CHECK(line_starting(frame, "max |difference| = ") ==
        "max |difference| = " + hg::format_entry(number(frame, "same_axis_max_diff")));
  CHECK(line_starting(frame, "T R S: S after R").empty());  // S acts first: no shear
}

TEST_CASE("panel: 05_composition compares the orders shown, and says where S after R shears") {
  // Uniform S commutes with R: T R S and T S R are the same matrix.
  const hg::json::Value same =
      panel_of("05_composition", {"--order", "TRS,TSR", "--s", "1.5,1.5,1.5"});
  CHECK(number(same, "orders_max_diff") < 1e-12);
  CHECK(line_starting(same, "max |T R S − T S R| = ") ==
        "max |T R S − T S R| = 0.00: the same");
  CHECK(line_starting(same, "T S R: S after R").empty());  // a uniform S keeps right angles
  // The gallery's SRT variant: a non-uniform S after R shears the airplane.
  const hg::json::Value srt =
      panel_of("05_composition", {"--order", "TRS,SRT", "--phi", "60", "--t", "1.5,0,1"});
  CHECK(line_starting(srt, "S R T: ") == "S R T: S after R shears");
  CHECK(line_starting(srt, "T R S: ").empty());
}

TEST_CASE("panel: 06_rigid_normals prints X⁻¹, M and N = (M̄⁻¹)ᵀ") {
  const hg::json::Value frame = panel_of("06_rigid_normals");
  check_matrices(frame, {{"X⁻¹ = Rᵀ T(−t) =", "X_inv_rigid"},
                         {"M = T(t) Ry(φ) S(s) =", "M"},
                         {"N = (M̄⁻¹)ᵀ, M̄ = 3×3 of M:", "N"}});
  CHECK(close(value(frame, "X_inv_rigid") * value(frame, "X"), glm::dmat4(1.0), 1e-12));
  const glm::dmat3 M_bar = slide::upper3x3(value(frame, "M"));
  CHECK(close(slide::upper3x3(shown_value(frame, "N")), glm::transpose(glm::inverse(M_bar)),
              1e-12));
  CHECK(line_starting(frame, "adj(M̄)ᵀ = ") ==
        "adj(M̄)ᵀ = det(M̄) N,  det M̄ = " + hg::format_entry(number(frame, "det")));
}

namespace {

// 07_projection's fields of view of a symmetric frustum, 2 arctan(size/(2N)) at the near
// plane, as the note prints them.
void check_fields_of_view(const hg::json::Value& frame) {
  const hg::json::Value& lrbt = frame.at("values").at("frustum");
  const double l = lrbt.at(0).get<double>(), r = lrbt.at(1).get<double>(),
               b = lrbt.at(2).get<double>(), t = lrbt.at(3).get<double>();
  const double N = number(frame, "near");
  CHECK(line_starting(frame, "  horizontal ") ==
        "  horizontal " + hg::format_degrees(2 * std::atan((r - l) / (2 * N)), 1) +
            ", vertical " + degrees(number(frame, "fovy"), 1));
  CHECK(degrees(number(frame, "fovy"), 1) ==
        hg::format_degrees(2 * std::atan((t - b) / (2 * N)), 1));
}

}  // namespace

TEST_CASE("panel: 06_rigid_normals under a uniform scale says M n keeps the direction") {
  // Issue 22: with --s 1.5,1.5,1.5 both views are the same; the left was headed "wrong".
  const hg::json::Value uniform = panel_of("06_rigid_normals", {"--s", "1.5,1.5,1.5"});
  CHECK(uniform.at("values").at("similarity").get<bool>());
  CHECK(has_text(uniform, "n′ = M n: same direction; normalise"));
  CHECK_FALSE(has_text(uniform, "n′ = M n: wrong"));
  const hg::json::Value squashed = panel_of("06_rigid_normals");
  CHECK_FALSE(squashed.at("values").at("similarity").get<bool>());
  CHECK(has_text(squashed, "n′ = M n: wrong"));
}

TEST_CASE("panel: 07_projection prints P_o, −P_p as drawn and the printed P_p") {
  const hg::json::Value frame = panel_of("07_projection");  // --mode both
  check_matrices(frame, {{"P_o = S(s)T(t), n = −N, f = −F:", "P_o"},
                         {"−P_p, drawn (= glm::frustum):", "P_p"},
                         {"P_p as printed (erratum 4):", "P_p_printed"}});
  // The labels name the sign: what is drawn is the printed matrix negated, entry by entry.
  const glm::dmat4 P_p = value(frame, "P_p");
  CHECK(close(value(frame, "P_p_printed"), -P_p, 1e-15));
  const hg::json::Value& lrbt = frame.at("values").at("frustum");
  const glm::dmat4 frustum =
      glm::frustum(lrbt.at(0).get<double>(), lrbt.at(1).get<double>(), lrbt.at(2).get<double>(),
                   lrbt.at(3).get<double>(), number(frame, "near"), number(frame, "far"));
  CHECK(close(P_p, frustum, 1e-12));
  check_fields_of_view(frame);
}

TEST_CASE("panel: 07_projection ortho prints T(t), S(s) and P_o = S(s) T(t)") {
  const hg::json::Value frame = panel_of("07_projection", {"--mode", "ortho"});
  check_matrices(frame, {{"T(t), t = −box centre:", "T"},
                         {"S(s), s = 2/size:", "S"},
                         {"P_o = S(s)T(t), n = −N, f = −F:", "P_o"}});
  CHECK(close(value(frame, "P_o"), value(frame, "S") * value(frame, "T"), 1e-12));
}

TEST_CASE("panel: 07_projection stereo prints each eye's P_p") {
  const hg::json::Value frame = panel_of("07_projection", {"--mode", "stereo"});
  check_matrices(frame, {{"P_p left eye:", "P_p_left"}, {"P_p right eye:", "P_p_right"}});
  // Asymmetric, one screen: the eyes' frusta differ only where r + l enters (m_02).
  const glm::dmat4 left = value(frame, "P_p_left"), right = value(frame, "P_p_right");
  CHECK(left[2][0] == doctest::Approx(-right[2][0]));
  CHECK(left[2][0] != 0);
  check_fields_of_view(frame);
}

TEST_CASE("panel: 08_gimbal_lock prints E(h, p, r) and the angles extracted from it") {
  const hg::json::Value frame = panel_of("08_gimbal_lock");
  check_matrices(frame, {{"E(h, p, r) =", "E"}});
  // The defaults h = 60°, p = 90°, r = 45°, which the ring lines print.
  CHECK(line_starting(frame, "inner ring (y): ") == "inner ring (y): h = 60.0°");
  CHECK(close(value(frame, "E"),
              slide::E(glm::radians(60.0), glm::radians(90.0), glm::radians(45.0)), 1e-12));
  const hg::json::Value& hpr = frame.at("values").at("extracted");
  const std::string extracted = "h = " + degrees(hpr.at(0).get<double>(), 1) +
                                "  p = " + degrees(hpr.at(1).get<double>(), 1) +
                                "  r = " + degrees(hpr.at(2).get<double>(), 1);
  CHECK(line_starting(frame, "h = ") == extracted);
}

namespace {

// 09_decomposition's recovered numbers, as the notes print them.
void check_decomposition_numbers(const hg::json::Value& frame) {
  const glm::dmat4 S = value(frame, "S");
  CHECK(line_starting(frame, "t = last column = ") ==
        "t = last column = " + hg::format_point(slide::translation_of(value(frame, "T"))));
  CHECK(line_starting(frame, "S = ") ==
        "S = diag" + hg::format_point({S[0][0], S[1][1], S[2][2]}));
  const std::string det = "det M̄ = " + hg::format_entry(number(frame, "det"));
  CHECK(head_of_line(frame, "det M̄ = ", det) == det);
}

}  // namespace

TEST_CASE("panel: 09_decomposition prints the composed M and the recovered R") {
  const hg::json::Value frame = panel_of("09_decomposition");
  check_matrices(frame, {{"M (composed) =", "M"}, {"R (Gram–Schmidt) =", "R"}});
  const glm::dmat4 M = value(frame, "M");
  CHECK(close(value(frame, "T") * value(frame, "R") * value(frame, "S"), M, 1e-12));
  check_decomposition_numbers(frame);
}

TEST_CASE("panel: 09_decomposition names a left-handed frame where a step mirrors") {
  // Issue 22: the mirror variant's steps drew a left-handed frame and did not say so.
  const hg::json::Value mirror = panel_of("09_decomposition", {"--s", "1.2,-0.8,1"});
  for (const char* heading : {"M, at once: left-handed", "1. S: left-handed",
                              "2. R S: left-handed", "3. T R S = M: left-handed"})
    CHECK_MESSAGE(has_text(mirror, heading), heading);
  CHECK_FALSE(has_text(panel_of("09_decomposition"), "left-handed"));
}

TEST_CASE("panel: 09_decomposition with shear prints M, R and H = S⁻¹ Rᵀ M̄") {
  const hg::json::Value frame = panel_of("09_decomposition", {"--shear", "yx", "--h", "0.7"});
  check_matrices(
      frame, {{"M (composed) =", "M"}, {"R (Gram–Schmidt) =", "R"}, {"H = S⁻¹ Rᵀ M̄ =", "H"}});
  const glm::dmat4 M = value(frame, "M"), R = value(frame, "R"), S = value(frame, "S");
  CHECK(close(value(frame, "H"),
              slide::to_mat4(glm::inverse(slide::upper3x3(S)) *
                             glm::transpose(slide::upper3x3(R)) * slide::upper3x3(M)),
              1e-12));
  check_decomposition_numbers(frame);
}

TEST_CASE("panel: 10_axis_angle prints M, X = Mᵀ Rx(α) M and Goldman's R") {
  const hg::json::Value frame = panel_of("10_axis_angle");
  // The formula line says X = R, not M = R (issue 22).
  CHECK(text_of(frame, "formula") ==
        "X = Mᵀ Rx(α) M = R(r, φ) (Goldman), α = φ;   M = (rᵀ; sᵀ; tᵀ)");
  // The JSON calls X = Mᵀ Rx(α) M "R" (docs/LESSON_CONTRACT.md); the panel prints the
  // slide's name X beside Goldman's R.
  check_matrices(frame, {{"M = (rᵀ; sᵀ; tᵀ) =", "M"},
                         {"X = Mᵀ Rx(α) M =", "R"},
                         {"R (Goldman), φ = α:", "R_goldman"}});
  const double alpha = glm::radians(number(frame, "phi"));
  const glm::dmat4 M = value(frame, "M");
  const glm::dvec3 r = vec3(frame.at("values").at("r"));
  CHECK(close(value(frame, "R"), glm::transpose(M) * slide::Rx(alpha) * M, 1e-12));
  CHECK(close(value(frame, "R_goldman"), slide::R_goldman(r, alpha), 1e-12));
  CHECK(close(glm::dvec3(glm::row(M, 0)), r, 0));  // M's first row is r
  CHECK(line_starting(frame, "r normalised: ") == "r normalised: " + hg::format_point(r));
  const std::string angle = "α = φ = " + degrees(number(frame, "phi"), 0) + ",";
  CHECK(head_of_line(frame, "α = φ = ", angle) == angle);
}

TEST_CASE("panel: 11_quaternion prints M^q of q, and q, q⁻¹ and p′") {
  const hg::json::Value frame = panel_of("11_quaternion");
  check_matrices(frame, {{"M^q =", "M_q"}});
  const hg::json::Value& values = frame.at("values");
  const slide::Quat q = quat(values.at("q"));
  CHECK(close(value(frame, "M_q"), slide::to_matrix(q), 1e-12));
  // The slide's φ, half the turn θ = 2φ that --phi gives (issue 22: as in lesson 13).
  CHECK(text_of(frame, "formula") ==
        "p̂′ = q̂ p̂ q̂⁻¹,   q̂ = (sin φ u, cos φ),   θ = 2φ,   n(q̂) = 1");
  CHECK(number(frame, "theta") == 2 * number(frame, "phi"));
  CHECK(line_starting(frame, "θ = ") ==
        "θ = 2φ = " + degrees(number(frame, "theta"), 1) +
            " (--phi),  φ = " + degrees(number(frame, "phi"), 1));
  CHECK(line_starting(frame, "q̂ = ") ==
        "q̂ = " + hg::format_quat(q) + ",  n(q̂) = " + hg::format_entry(slide::n(q)));
  CHECK(line_starting(frame, "q̂⁻¹ = ") ==
        "q̂⁻¹ = q̂* = " + hg::format_quat(quat(values.at("q_inv"))));
  CHECK(line_starting(frame, "p′ = ") ==
        "p′ = q̂ p̂ q̂⁻¹ = " + hg::format_point(vec3(values.at("p_rotated"))));
  CHECK(line_starting(frame, "p ∥ u").empty());
  CHECK(line_starting(frame, "M^q p = ") ==
        "M^q p = " + hg::format_point(vec3(values.at("M_q_p"))));
}

TEST_CASE("panel: 11_quaternion with p along u says p is unchanged, one arrow") {
  const hg::json::Value frame = panel_of("11_quaternion", {"--p", "0.5,2,0.7"});
  CHECK(line_starting(frame, "p ∥ u") == "p ∥ u: unchanged, p′ = p");
  CHECK_FALSE(has_object(frame, "p"));  // p′ = p: the arrows would lie on each other
  CHECK(has_object(frame, "p′"));
}

namespace {

// 12_slerp's numbers: the keys, cos φ and the interpolated q, as the notes print them.
void check_slerp_numbers(const hg::json::Value& frame) {
  const hg::json::Value& values = frame.at("values");
  const slide::Quat q = quat(values.at("q"));
  CHECK(close(value(frame, "M_q"), slide::to_matrix(q), 1e-12));
  CHECK(line_starting(frame, "q₀ = ") == "q₀ = " + hg::format_quat(quat(values.at("q0"))));
  CHECK(line_starting(frame, "q₁ = ") == "q₁ = " + hg::format_quat(quat(values.at("q1"))));
  CHECK(line_starting(frame, "cos φ = ") ==
        "cos φ = q₀·q₁ = " + hg::format_entry(number(frame, "cos_phi")));
  CHECK(line_starting(frame, "slerp = ") == "slerp = " + hg::format_quat(q));
}

}  // namespace

TEST_CASE("panel: 12_slerp prints M(q) beside the mixed matrices and its determinant") {
  const hg::json::Value frame = panel_of("12_slerp");
  check_matrices(frame, {{"M(q) =", "M_q"}, {"(1−t)·M₀ + t·M₁ =", "M_naive"}});
  check_slerp_numbers(frame);
  const std::string det = "det = " + hg::format_entry(slide::det4(value(frame, "M_naive")));
  CHECK(head_of_line(frame, "det = ", det) == det);
}

TEST_CASE("panel: 12_slerp against Euler angles prints M(q) beside E of the mixed angles") {
  const hg::json::Value frame = panel_of("12_slerp", {"--naive", "euler", "--t", "0.3"});
  check_matrices(frame, {{"M(q) =", "M_q"}, {"E((1−t)·(h,p,r)₀ + t·(h,p,r)₁) =", "M_naive"}});
  check_slerp_numbers(frame);
}

TEST_CASE("panel: 13_rotate_to prints R(s, t) = M^q, and e, u and q") {
  const hg::json::Value frame = panel_of("13_rotate_to");
  CHECK(text_of(frame, "formula") ==
        "q̂ = ((s × t)/√(2(1+e)), √(2(1+e))/2),   e = s·t = cos 2φ = cos θ");
  check_matrices(frame, {{"R(s, t) =", "R"}});
  const hg::json::Value& values = frame.at("values");
  const slide::Quat q = quat(values.at("q"));
  const glm::dmat4 R = value(frame, "R");
  const glm::dvec3 s = vec3(values.at("s")), t = vec3(values.at("t"));
  CHECK(close(R, slide::to_matrix(q), 1e-12));
  CHECK(close(slide::transform_direction(R, s), t, 1e-12));
  CHECK(line_starting(frame, "s = ") == "s = " + hg::format_point(s));
  CHECK(line_starting(frame, "t = ") == "t = " + hg::format_point(t));
  CHECK(line_starting(frame, "e = ") ==
        "e = s·t = cos 2φ = " + hg::format_entry(number(frame, "e")));
  CHECK(line_starting(frame, "θ = ") == "θ = 2φ = " + degrees(number(frame, "theta"), 1));
  CHECK(line_starting(frame, "u = ") ==
        "u = (s × t)/‖s × t‖ = " + hg::format_point(vec3(values.at("u"))));
  CHECK(line_starting(frame, "q̂ = ") == "q̂ = " + hg::format_quat(q));
  // A plain number where one fits (issue 22): 0.896, not 8.96e-01.
  const double one_plus_e = 1 + number(frame, "e");
  CHECK(line_starting(frame, "here 1 + e") ==
        "here 1 + e = ‖s + t‖²/2 = " + hg::format_number(one_plus_e));
  CHECK(hg::format_number(one_plus_e).find('e') == std::string::npos);
}

TEST_CASE("panel: 13_rotate_to nearly opposite prints the digits that tell it from opposite") {
  const hg::json::Value frame = panel_of("13_rotate_to", {"--s", "1,0,0", "--t", "-1,3e-7,0"});
  const double e = number(frame, "e");
  CHECK(line_starting(frame, "t = ") == "t = (-1.00, 3.0e-07, 0.00)");
  CHECK(line_starting(frame, "e = ") == "e = s·t = cos 2φ = −1 + " + hg::format_small(1 + e));
  CHECK(line_starting(frame, "e = ") == "e = s·t = cos 2φ = −1 + 4.5e-14");
  CHECK(line_starting(frame, "θ = ") ==
        "θ = 2φ = 180° − " + hg::format_small(180 - number(frame, "theta")) + "°");
}

TEST_CASE("panel: 13_rotate_to with t along s says no rotation, not a u of 0/0") {
  const hg::json::Value frame = panel_of("13_rotate_to", {"--s", "1,0,0", "--t", "2,0,0"});
  CHECK(frame.at("values").at("same").get<bool>());
  CHECK(line_starting(frame, "s = t") == "s = t: no rotation");
  CHECK(line_starting(frame, "q̂ = ") == "q̂ = [0.00, 0.00, 0.00, 1.00]");
  CHECK(line_starting(frame, "u = ").empty());  // (s × t)/‖s × t‖ is 0/0 here
  // The t arrow is not hidden under s: it alone is drawn, named for both.
  CHECK(has_object(frame, "t"));
  CHECK_FALSE(has_object(frame, "s"));
  CHECK(has_text(frame, "s = t = R(s, t) s"));
}

TEST_CASE("panel: 14_skinning prints B₁, B₁ M₁⁻¹ and their blend with the identity") {
  const hg::json::Value frame = panel_of("14_skinning");
  check_matrices(frame, {{"B₁(t) = T(l₀) Rz(θ) Rx(τ) =", "B_1"},
                         {"B₁(t) M₁⁻¹ (u_bones[1]) =", "B_1_M_1_inv"},
                         {"Σ wᵢ Bᵢ Mᵢ⁻¹,  w₀ = w₁ = ½:", "elbow_blend"}});
  const hg::json::Value& bones = frame.at("values").at("bones");
  glm::dmat4 skin[2];  // B_i M_i⁻¹
  for (int i = 0; i < 2; ++i)
    skin[i] =
        hg::json::to_mat4(bones.at(i).at("B")) * hg::json::to_mat4(bones.at(i).at("M_inv"));
  CHECK(close(value(frame, "B_1"), hg::json::to_mat4(bones.at(1).at("B")), 0));
  CHECK(close(value(frame, "B_1_M_1_inv"), skin[1], 1e-15));
  CHECK(close(value(frame, "elbow_blend"), 0.5 * skin[0] + 0.5 * skin[1], 1e-15));
  const std::string det = "det = " + hg::format_entry(number(frame, "elbow_blend_det"));
  CHECK(head_of_line(frame, "det = ", det) == det);
  CHECK(slide::det4(value(frame, "elbow_blend")) ==
        doctest::Approx(number(frame, "elbow_blend_det")).epsilon(1e-12));
}
