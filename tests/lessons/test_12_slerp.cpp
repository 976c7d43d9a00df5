// 12_slerp: the JSON's q0, q1, q and M_naive are the slide's quaternions, slerp, squad and
// the naive interpolations, for the options and along the animation; bad keys exit 2.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

using namespace hg::test;
using slide::Quat;

namespace {

Quat key(double x, double y, double z, double degrees) {
  return slide::quat_from_axis_angle({x, y, z}, glm::radians(degrees));
}

}  // namespace

TEST_CASE("12_slerp: q0 and q1 in the JSON are the keys of --from and --to") {
  struct Case {
    std::vector<std::string> args;
    Quat q0, q1;  // expected: quat_from_axis_angle with the FULL angle, in radians
  };
  const std::vector<Case> cases = {
      {{}, key(0, 1, 0, 150), key(0.46, -0.61, -0.65, 130)},  // the defaults
      {{"--from", "1,0,0,30", "--to", "0,0,2,-100"}, key(1, 0, 0, 30), key(0, 0, 1, -100)},
      {{"--from", "0,1,0,150", "--to", "0,1,0,510"}, key(0, 1, 0, 150), key(0, 1, 0, 510)},
      // An axis however short is one (issue 23).
      {{"--from", "1e-300,0,0,30", "--to", "0,0,1e-300,-100"},
       key(1, 0, 0, 30),
       key(0, 0, 1, -100)},
  };
  for (const Case& c : cases) {
    TempDir dir;
    const hg::json::Value values =
        lesson_json("12_slerp", dir, c.args).at("frames").at(0).at("values");
    CHECK(slide::test::close(quat(values.at("q0")), c.q0, 1e-15));
    CHECK(slide::test::close(quat(values.at("q1")), c.q1, 1e-15));
    CHECK(values.at("cos_phi").get<double>() == doctest::Approx(slide::dot(c.q0, c.q1)));
  }
}

TEST_CASE("12_slerp: q in the JSON is slide::slerp(q0, q1, t) for --t") {
  // --t itself once; the rest of t in [0, 1] along an animation (frame k at t = k/4).
  for (const char* to : {"0.46,-0.61,-0.65,130", "1,1,0,-170", "0,1,0,330"}) {
    TempDir dir;
    const hg::json::Value still =
        lesson_json("12_slerp", dir, {"--to", to, "--t", "0.9"}).at("frames").at(0);
    const hg::json::Value frames =
        lesson_json("12_slerp", dir, {"--to", to, "--frames", "5"}).at("frames");
    std::vector<std::pair<double, hg::json::Value>> cases = {{0.9, still.at("values")}};
    for (size_t k = 0; k < 5; ++k)
      cases.push_back({double(k) / 4.0, frames.at(k).at("values")});
    for (const auto& [t, values] : cases) {
      const Quat expected = slide::slerp(quat(values.at("q0")), quat(values.at("q1")), t);
      const std::string where = std::string("--to ") + to + " t " + std::to_string(t);
      INFO(where);
      CHECK(slide::test::close(quat(values.at("q")), expected, 1e-12));
      CHECK(slide::test::close(hg::json::to_mat4(values.at("M_q")),
                               slide::to_matrix_unit(expected), 1e-12));
    }
  }
}

TEST_CASE("12_slerp: keys more than 90 degrees apart take the short path (q1 -> -q1)") {
  TempDir dir;
  // The defaults: q0·q1 < 0, so slerp runs towards −q1 and at t = 1 ends at −q1.
  const hg::json::Value values =
      lesson_json("12_slerp", dir, {"--t", "1"}).at("frames").at(0).at("values");
  CHECK(values.at("cos_phi").get<double>() < 0);
  CHECK(values.at("short_path").get<bool>());
  CHECK(slide::test::close(quat(values.at("q")), -quat(values.at("q1")), 1e-12));
}

TEST_CASE("12_slerp: antipodal keys (angle + 360) are one orientation: nothing moves") {
  TempDir dir;
  const hg::json::Value doc = lesson_json(
      "12_slerp", dir, {"--from", "1,2,3,40", "--to", "1,2,3,400", "--frames", "5"});
  const glm::dmat4 M0 = slide::to_matrix_unit(key(1, 2, 3, 40));
  for (size_t k = 0; k < 5; ++k) {
    const hg::json::Value& frame = doc.at("frames").at(k);
    CHECK(slide::test::close(quat(frame.at("values").at("q1")),
                             -quat(frame.at("values").at("q0")), 1e-12));
    CHECK(slide::test::close(hg::json::to_mat4(frame.at("values").at("M_q")), M0, 1e-12));
    CHECK(slide::test::close(model_of(frame, "airplane"), M0 * slide::S(0.5, 0.5, 0.5), 1e-12));
    CHECK(slide::test::close(hg::json::to_mat4(frame.at("values").at("M_naive")), M0, 1e-12));
  }
}

TEST_CASE("12_slerp: equal keys give the key itself, no division by sin 0") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("12_slerp", dir, {"--from", "0,0,1,70", "--to", "0,0,1,70", "--t", "0.3"})
          .at("frames")
          .at(0)
          .at("values");
  CHECK(slide::test::close(quat(values.at("q")), key(0, 0, 1, 70), 1e-12));
}

TEST_CASE("12_slerp: keys 180 degrees apart: slerp turns by 90 at t = 0.5, the mix is flat") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("12_slerp", dir, {"--from", "0,1,0,0", "--to", "0,1,0,180"})
          .at("frames")
          .at(0)
          .at("values");
  // Expected: Ry(90°), the halfway rotation; (I + Ry(180°))/2 = diag(0, 1, 0, 1).
  CHECK(slide::test::close(hg::json::to_mat4(values.at("M_q")),
                           slide::Ry(glm::half_pi<double>()), 1e-12));
  CHECK(slide::test::close(
      hg::json::to_mat4(values.at("M_naive")),
      slide::from_rows({{{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}}}), 1e-12));
}

TEST_CASE("12_slerp: M_naive is (1-t)M0 + tM1 for --naive matrix, E(mixed h, p, r) for euler") {
  const std::vector<std::string> keys = {"--from",       "0,1,0,150", "--to",
                                         "1,-1,0.5,120", "--t",       "0.3"};
  const glm::dmat4 M0 = slide::to_matrix_unit(key(0, 1, 0, 150));
  const glm::dmat4 M1 = slide::to_matrix_unit(key(1, -1, 0.5, 120));
  TempDir dir;
  std::vector<std::string> args = keys;
  const hg::json::Value matrix = lesson_json("12_slerp", dir, args).at("frames").at(0);
  CHECK(slide::test::close(hg::json::to_mat4(matrix.at("values").at("M_naive")),
                           0.7 * M0 + 0.3 * M1, 1e-12));
  args.insert(args.end(), {"--naive", "euler"});
  const hg::json::Value euler = lesson_json("12_slerp", dir, args).at("frames").at(0);
  const slide::Euler a = slide::extract_euler(M0), b = slide::extract_euler(M1);
  const glm::dmat4 E =
      slide::E(0.7 * a.h + 0.3 * b.h, 0.7 * a.p + 0.3 * b.p, 0.7 * a.r + 0.3 * b.r);
  CHECK(slide::test::close(hg::json::to_mat4(euler.at("values").at("M_naive")), E, 1e-12));
  // The slerp side is the same in both.
  CHECK(hg::json::to_mat4(euler.at("values").at("M_q")) ==
        hg::json::to_mat4(matrix.at("values").at("M_q")));
}

TEST_CASE("12_slerp: the airplanes are drawn with M(q) and M_naive, the keys at their noses") {
  TempDir dir;
  const hg::json::Value frame = lesson_json("12_slerp", dir, {"--t", "0.4"}).at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  // The airplane at half size (the lesson's `airplane`), so that the nose path shows.
  const glm::dmat4 half = slide::S(0.5, 0.5, 0.5);
  CHECK(slide::test::close(model_of(frame, "airplane"),
                           hg::json::to_mat4(values.at("M_q")) * half, 1e-12));
  CHECK(slide::test::close(model_of(frame, "airplane (naive)"),
                           hg::json::to_mat4(values.at("M_naive")) * half, 1e-12));
  // A small ghost of key i (scale 0.25), turned by M(q_i), sits where its nose points:
  // M(q_i)(0, 0, −1.2), on the sphere of radius R = 1.2.
  for (const char* name : {"q0", "q1"}) {
    const glm::dmat4 M_i = slide::to_matrix_unit(quat(values.at(name)));
    const glm::dvec3 tip = slide::transform_point(M_i, {0, 0, -1.2});
    const glm::dmat4 expected = slide::T(tip) * M_i * slide::S(0.25, 0.25, 0.25);
    CHECK(slide::test::close(model_of(frame, std::string("key ") + name), expected, 1e-12));
    CHECK(slide::test::close(model_of(frame, std::string("key ") + name + " (naive)"), expected,
                             1e-12));
  }
  // The red dot is at the nose of the interpolated airplane.
  const glm::dvec3 dot =
      slide::transform_point(hg::json::to_mat4(values.at("M_q")), {0, 0, -1.2});
  CHECK(slide::test::close(slide::transform_point(model_of(frame, "nose at t"), {0, 0, 0}), dot,
                           1e-12));
}

TEST_CASE("12_slerp: the animation runs t from 0 to 1, ignoring --t") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("12_slerp", dir, {"--frames", "5", "--t", "0.9"});
  for (size_t k = 0; k < 5; ++k) {
    const hg::json::Value& values = doc.at("frames").at(k).at("values");
    const double t = double(k) / 4;  // frame k of N = 5 has t = k/(N-1)
    CHECK(slide::test::close(quat(values.at("q")),
                             slide::slerp(quat(values.at("q0")), quat(values.at("q1")), t),
                             1e-12));
  }
  const hg::json::Value& first = doc.at("frames").at(0).at("values");
  const hg::json::Value& last = doc.at("frames").at(4).at("values");
  CHECK(slide::test::close(hg::json::to_mat4(first.at("M_q")),
                           slide::to_matrix_unit(quat(first.at("q0"))), 1e-12));
  CHECK(slide::test::close(hg::json::to_mat4(last.at("M_q")),
                           slide::to_matrix_unit(quat(last.at("q1"))), 1e-12));
}

TEST_CASE("12_slerp: --keys runs squad through every key, with the slide's control points") {
  const std::string keys = "0,1,0,120/0.07,0.9,-0.42,162/-0.06,-0.94,-0.34,161/0,0,1,-60";
  std::vector<Quat> q = slide::align_signs({key(0, 1, 0, 120), key(0.07, 0.9, -0.42, 162),
                                            key(-0.06, -0.94, -0.34, 161), key(0, 0, 1, -60)});
  // Expected: a_i = squad_control(q_i−1, q_i, q_i+1); at the ends the missing neighbour
  // is the end key itself, q_−1 = q_0 and q_4 = q_3.
  const std::vector<Quat> a = {
      slide::squad_control(q[0], q[0], q[1]), slide::squad_control(q[0], q[1], q[2]),
      slide::squad_control(q[1], q[2], q[3]), slide::squad_control(q[2], q[3], q[3])};
  TempDir dir;
  const hg::json::Value doc = lesson_json("12_slerp", dir, {"--keys", keys, "--frames", "13"});
  for (size_t k = 0; k < 13; ++k) {
    const hg::json::Value& values = doc.at("frames").at(k).at("values");
    const double t = double(k) / 12;
    // Three segments in equal shares: segment i = floor(3t) (the last holds t = 1).
    const size_t i = std::min<size_t>(size_t(3 * t), 2);
    const double u = 3 * t - double(i);
    INFO("frame " << k);
    REQUIRE(values.at("keys").size() == 4);
    for (size_t j = 0; j < 4; ++j) {
      CHECK(slide::test::close(quat(values.at("keys").at(j)), q[j], 1e-12));
      CHECK(slide::test::close(quat(values.at("a").at(j)), a[j], 1e-12));
    }
    CHECK(values.at("segment").get<double>() == double(i));
    CHECK(slide::test::close(quat(values.at("q0")), q[i], 1e-12));
    CHECK(slide::test::close(quat(values.at("q1")), q[i + 1], 1e-12));
    CHECK(slide::test::close(quat(values.at("q")),
                             slide::squad(q[i], q[i + 1], a[i], a[i + 1], u), 1e-12));
    // The right view: slerp on the same segment.
    CHECK(slide::test::close(hg::json::to_mat4(values.at("M_naive")),
                             slide::to_matrix_unit(slide::slerp(q[i], q[i + 1], u)), 1e-12));
    CHECK(slide::test::close(model_of(doc.at("frames").at(k), "airplane (per segment)"),
                             hg::json::to_mat4(values.at("M_naive")) * slide::S(0.5, 0.5, 0.5),
                             1e-12));  // the airplane at half size
    if (k % 4 == 0)                    // t = 0, 1/3, 2/3, 1: squad passes through key k/4
      CHECK(slide::test::close(hg::json::to_mat4(values.at("M_q")),
                               slide::to_matrix_unit(q[k / 4]), 1e-9));
  }
}

TEST_CASE(
    "12_slerp: --keys: an end control point is the slide's a_i with the end key repeated") {
  // q_−1 = q_0: log(q_0⁻¹ q_0) = 0, so a_0 = q_0 exp[−log(q_0⁻¹ q_1)/4], a quarter of the
  // way from q_0 away from q_1; likewise a_2 = q_2 exp[−log(q_2⁻¹ q_1)/4]. Not the key itself.
  const Quat q0 = key(0, 1, 0, 0), q1 = key(1, 0, 0, 90), q2 = key(0, 0, 1, 120);
  TempDir dir;
  const hg::json::Value values =
      lesson_json("12_slerp", dir, {"--keys", "0,1,0,0/1,0,0,90/0,0,1,120"})
          .at("frames")
          .at(0)
          .at("values");
  const Quat a0 = quat(values.at("a").at(0)), a2 = quat(values.at("a").at(2));
  CHECK(slide::test::close(a0, q0 * slide::exp_q(-0.25 * slide::log_q(slide::inverse(q0) * q1)),
                           1e-12));
  CHECK(slide::test::close(a2, q2 * slide::exp_q(-0.25 * slide::log_q(slide::inverse(q2) * q1)),
                           1e-12));
  CHECK(std::abs(slide::dot(a0, q0)) < 1 - 1e-3);  // a_0 ≠ ±q_0
  CHECK(std::abs(slide::dot(a2, q2)) < 1 - 1e-3);
}

TEST_CASE("12_slerp: --keys: the green dots are where each a_i turns the nose") {
  TempDir dir;
  const hg::json::Value frame =
      lesson_json("12_slerp", dir, {"--keys", "0,1,0,0/1,0,0,90/0,0,1,120/0,1,0,200"})
          .at("frames")
          .at(0);
  for (size_t k = 0; k < 4; ++k) {
    // Expected: M(a_k)(0, 0, −1.2), the nose on the sphere of radius R = 1.2.
    const glm::dmat4 M_a = slide::to_matrix_unit(quat(frame.at("values").at("a").at(k)));
    const glm::dvec3 tip = slide::transform_point(M_a, {0, 0, -1.2});
    const glm::dmat4 dot = model_of(frame, "control point a" + std::to_string(k));
    CHECK(slide::test::close(slide::transform_point(dot, {0, 0, 0}), tip, 1e-12));
  }
}

TEST_CASE("12_slerp: bad keys and t exit 2 and touch no file") {
  // The axis-angle and key syntax is this lesson's own; junk and NaN in a number are
  // common/'s (tests/unit/test_cli.cpp).
  for (const char* bad : {"0,0,0,30", "1,0,0,800"})
    check_rejected("12_slerp", {"--from", bad}, 2);
  check_rejected("12_slerp", {"--to", "1,0,30"}, 2);
  check_rejected("12_slerp", {"--t", "1.5"}, 2);
  check_rejected("12_slerp", {"--naive", "nlerp"}, 2);
  for (const char* bad : {"0,1,0,0/0,1,0,90", "0,1,0,0/0,0,0,90/1,0,0,30", "0,1,0,0//1,0,0,30"})
    check_rejected("12_slerp", {"--keys", bad}, 2);
  check_rejected("12_slerp", {"--keys"}, 2);  // no value
}

TEST_CASE("12_slerp: a key with a zero axis: the error quotes the key as typed") {
  CHECK(check_rejected("12_slerp", {"--to", "0,0,0,30"}, 2)
            .err.find("--to: the axis of \"0,0,0,30\" has no direction (") !=
        std::string::npos);
  CHECK(check_rejected("12_slerp", {"--keys", "0,1,0,0/0,0,0,90/1,0,0,30"}, 2)
            .err.find("--keys: the axis of \"0,0,0,90\" has no direction (") !=
        std::string::npos);
}
