// 08_gimbal_lock: E, the extracted angles and the ring matrices in the JSON are the
// slide's (slides.hpp), the lock branch at p = ±90°, the animation's two halves.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <cmath>

using namespace hg::test;

namespace {

constexpr const char* name = "08_gimbal_lock";

double rad(double degrees) { return glm::radians(degrees); }

// The lesson's frame values and options as numbers.
struct Angles {
  double h, p, r;  // degrees
};

std::vector<std::string> args(Angles a) {
  return {"--h", std::to_string(a.h), "--p", std::to_string(a.p), "--r", std::to_string(a.r)};
}

glm::dvec3 extracted(const hg::json::Value& values) { return vec3(values.at("extracted")); }

bool gimbal_lock(const hg::json::Value& values) { return values.at("gimbal_lock").get<bool>(); }

// The option sets of the lesson: default-like lock, both locks, near lock, no lock, large.
const std::vector<Angles> cases = {{40, 90, 30},   {40, -90, 30},     {40, 89.99999, 30},
                                   {40, 0, 30},    {180, 45, -179.5}, {-180, -90, 180},
                                   {-135, 60, 170}};

}  // namespace

TEST_CASE("08_gimbal_lock: E in the JSON is slide::E(h, p, r) for --h --p --r") {
  for (const Angles a : cases) {
    const hg::json::Value& values = still(name, args(a)).at("values");
    INFO("h p r = " << a.h << " " << a.p << " " << a.r);
    // std::to_string prints 6 decimals: exact for every case above.
    CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("E")),
                              slide::E(rad(a.h), rad(a.p), rad(a.r))) < 1e-15);
  }
}

TEST_CASE("08_gimbal_lock: extracted is slide::extract_euler(E) in degrees") {
  for (const Angles a : cases) {
    const hg::json::Value& values = still(name, args(a)).at("values");
    const slide::Euler expected = slide::extract_euler(slide::E(rad(a.h), rad(a.p), rad(a.r)));
    INFO("h p r = " << a.h << " " << a.p << " " << a.r);
    const glm::dvec3 found = extracted(values);
    CHECK(found.x == doctest::Approx(glm::degrees(expected.h)).epsilon(1e-12));
    CHECK(found.y == doctest::Approx(glm::degrees(expected.p)).epsilon(1e-12));
    CHECK(found.z == doctest::Approx(glm::degrees(expected.r)).epsilon(1e-12));
    CHECK(gimbal_lock(values) == expected.gimbal_lock);
  }
}

TEST_CASE("08_gimbal_lock: away from the lock the extraction gives back h, p, r") {
  // Errata 6-9 (atan2, not arctan): every quadrant of h and r comes back.
  for (const Angles a : {Angles{40, 0, 30}, Angles{180, 45, -179.5}, Angles{-135, 60, 170},
                         Angles{-100, -30, -120}}) {
    const hg::json::Value& values = still(name, args(a)).at("values");
    INFO("h p r = " << a.h << " " << a.p << " " << a.r);
    const glm::dvec3 found = extracted(values);
    // h = 180 and −180 are the same angle; it comes back as 180 (SLIDE_ERRATA convention 4).
    CHECK(std::remainder(found.x - a.h, 360.0) == doctest::Approx(0).epsilon(1e-9));
    CHECK(found.y == doctest::Approx(a.p).epsilon(1e-9));
    CHECK(std::remainder(found.z - a.r, 360.0) == doctest::Approx(0).epsilon(1e-9));
    CHECK_FALSE(gimbal_lock(values));
    CHECK_FALSE(values.contains("E_gimbal_lock"));
  }
}

TEST_CASE("08_gimbal_lock: extracted h and r stay in (−180, 180], −180 comes back as 180") {
  // SLIDE_ERRATA convention 4. At --r −180 (p = 89.9, not the lock) atan2 meets −0 and
  // gave −180 before slide::extract_euler wrote it as 180 (issue 9).
  TempDir dir;
  const hg::json::Value values =
      lesson_json(name, dir, {"--h", "180", "--p", "89.9", "--r", "-180"})
          .at("frames")
          .at(0)
          .at("values");
  const glm::dvec3 found = extracted(values);
  CHECK_FALSE(gimbal_lock(values));
  CHECK(found.x == 180);
  CHECK(found.z == 180);
}

TEST_CASE("08_gimbal_lock: at p = ±90 the lock branch gives h = 0 and r = r ± h") {
  // Slide "cos p = 0": h := 0, r = atan2(f10, f00); E(h, ±π/2, r) = Rz(r ± h) Rx(±π/2).
  for (const Angles a : {Angles{40, 90, 30}, Angles{40, -90, 30}, Angles{-150, 90, 120}}) {
    const hg::json::Value& values = still(name, args(a)).at("values");
    INFO("h p r = " << a.h << " " << a.p << " " << a.r);
    const int sin_p = a.p > 0 ? 1 : -1;
    const glm::dvec3 found = extracted(values);
    CHECK(gimbal_lock(values));
    CHECK(found.x == 0);
    CHECK(found.y == doctest::Approx(a.p).epsilon(1e-9));
    CHECK(std::remainder(found.z - (a.r + sin_p * a.h), 360.0) ==
          doctest::Approx(0).epsilon(1e-9));
    const glm::dmat4 E = hg::json::to_mat4(values.at("E"));
    CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("E_gimbal_lock")),
                              slide::E_gimbal_lock(rad(a.h), rad(a.r), sin_p)) < 1e-15);
    CHECK(slide::max_abs_diff(E, slide::E_gimbal_lock(rad(a.h), rad(a.r), sin_p)) < 1e-12);
    CHECK(slide::max_abs_diff(E, slide::Rz(rad(a.r + sin_p * a.h)) * slide::Rx(rad(a.p))) <
          1e-12);
  }
}

TEST_CASE("08_gimbal_lock: near the lock (p = 89.99999) h and r stay apart") {
  // cos p = 1.7e-7 is above extract_euler's lock tolerance 1e-8: the general branch.
  TempDir dir;
  const hg::json::Value doc =
      lesson_json(name, dir, {"--h", "40", "--p", "89.99999", "--r", "30"});
  const hg::json::Value& values = doc.at("frames").at(0).at("values");
  const glm::dvec3 found = extracted(values);
  CHECK_FALSE(gimbal_lock(values));
  CHECK(found.x == doctest::Approx(40).epsilon(1e-6));
  CHECK(found.y == doctest::Approx(89.99999).epsilon(1e-6));  // arcsin near 1: ~√ε
  CHECK(found.z == doctest::Approx(30).epsilon(1e-6));
}

TEST_CASE("08_gimbal_lock: rings drawn with Rz(r), Rz(r) Rx(p), E; the airplane with E") {
  for (const Angles a : {Angles{40, 90, 30}, Angles{-135, 60, 170}}) {
    const hg::json::Value& frame = still(name, args(a));
    const double h = rad(a.h), p = rad(a.p), r = rad(a.r);
    const glm::dmat4 E = slide::E(h, p, r);
    CHECK(slide::max_abs_diff(model_of(frame, "outer ring r (about z)"), slide::Rz(r)) < 1e-15);
    CHECK(slide::max_abs_diff(model_of(frame, "middle ring p (about x)"),
                              slide::Rz(r) * slide::Rx(p)) < 1e-15);
    CHECK(slide::max_abs_diff(model_of(frame, "inner ring h (about y)"), E) < 1e-15);
    CHECK(slide::max_abs_diff(model_of(frame, "airplane"), E) < 1e-15);
  }
}

TEST_CASE("08_gimbal_lock: the shared axis of h and r (world z) is drawn in the lock only") {
  // Erratum 10: at p = ±90° h and r both turn about world z; the picture draws that axis.
  for (const Angles a :
       {Angles{40, 90, 30}, Angles{40, -90, 30}, Angles{40, 89.99999, 30}, Angles{40, 0, 30}}) {
    const hg::json::Value& frame = still(name, args(a));
    INFO("h p r = " << a.h << " " << a.p << " " << a.r);
    bool drawn = false;
    for (const hg::json::Value& o : frame.at("objects"))
      drawn = drawn || o.at("name").get<std::string>() == "shared axis of h and r (world z)";
    CHECK(drawn == gimbal_lock(frame.at("values")));
  }
}

TEST_CASE("08_gimbal_lock: the nose cone rides the airplane and points along E (0, 0, −1)") {
  for (const Angles a : {Angles{40, 90, 30}, Angles{-135, 60, 170}}) {
    const hg::json::Value& frame = still(name, args(a));
    const glm::dmat4 E = slide::E(rad(a.h), rad(a.p), rad(a.r));
    const glm::dmat4 cone = model_of(frame, "nose cone");
    // The cone mesh runs along its +y from base to tip: E's nose direction −z.
    const glm::dvec3 along = slide::transform_direction(cone, {0, 1, 0});
    CHECK(slide::max_abs_diff(glm::normalize(along),
                              slide::transform_direction(E, {0, 0, -1})) < 1e-12);
  }
}

TEST_CASE("08_gimbal_lock: the animation turns h in the first half, then r") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json(name, dir, {"--h", "40", "--p", "60", "--r", "-20", "--frames", "5"});
  // t = k/4: h = 40·min(2t, 1), r = −20·max(2t − 1, 0), p stays 60.
  const double h[5] = {0, 20, 40, 40, 40}, r[5] = {0, 0, 0, -10, -20};
  for (size_t k = 0; k < 5; ++k) {
    const hg::json::Value& frame = doc.at("frames").at(k);
    INFO("frame " << k);
    const glm::dmat4 E = slide::E(rad(h[k]), rad(60), rad(r[k]));
    CHECK(slide::max_abs_diff(hg::json::to_mat4(frame.at("values").at("E")), E) < 1e-15);
    CHECK(slide::max_abs_diff(model_of(frame, "outer ring r (about z)"), slide::Rz(rad(r[k]))) <
          1e-15);
  }
}

TEST_CASE("08_gimbal_lock: at p = 90 turning h and turning r are the same motion") {
  // Each quarter of the animation turns one angle by 20°. In the lock both steps are the
  // same world rotation Rz(20°) (erratum 10): E_{k+1} E_kᵀ is equal for the h and r steps.
  auto step = [](const hg::json::Value& doc, size_t k) {
    return hg::json::to_mat4(doc.at("frames").at(k + 1).at("values").at("E")) *
           glm::transpose(hg::json::to_mat4(doc.at("frames").at(k).at("values").at("E")));
  };
  TempDir locked, unlocked;
  const hg::json::Value lock =
      lesson_json(name, locked, {"--h", "40", "--p", "90", "--r", "40", "--frames", "5"});
  CHECK(slide::max_abs_diff(step(lock, 0), step(lock, 2)) < 1e-12);  // h step = r step
  CHECK(slide::max_abs_diff(step(lock, 0), slide::Rz(rad(20))) < 1e-12);
  const hg::json::Value no_lock =
      lesson_json(name, unlocked, {"--h", "40", "--p", "0", "--r", "40", "--frames", "5"});
  CHECK(slide::max_abs_diff(step(no_lock, 0), step(no_lock, 2)) > 0.1);  // Ry(20°) vs Rz(20°)
}

TEST_CASE("08_gimbal_lock: angles out of range, NaN and junk exit 2 and touch no file") {
  // p ∈ [−90, 90], h and r ∈ [−180, 180] (degrees); junk and NaN are common/'s
  // (tests/unit/test_cli.cpp).
  for (const char* bad : {"91", "-90.5"}) check_rejected(name, {"--p", bad}, 2);
  check_rejected(name, {"--h", "181"}, 2);
  check_rejected(name, {"--r", "-180.5"}, 2);
}
