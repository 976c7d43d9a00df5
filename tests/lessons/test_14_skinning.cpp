// 14_skinning: the bones in the JSON are the slide's B_i(t), M_i⁻¹; the GPU skin puts the
// forearm where Σ w_i B_i M_i⁻¹ says; linear blending collapses under a 180° twist.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include "../support/png.hpp"

#include <cmath>

using namespace hg::test;

namespace {

constexpr double l_0 = 1.6, l_1 = 1.6;  // the lesson's bone lengths (its panel prints l₀)

// The slide's bones for a bend θ and twist τ (degrees): the upper arm stays (B_0 = M_0 =
// I), the forearm's bind frame is M_1 = T(l_0) and it now hangs at B_1 = T(l_0) Rz(θ) Rx(τ).
std::vector<slide::Bone> slide_bones(double bend, double twist) {
  const glm::dmat4 B_1 =
      slide::T(l_0, 0, 0) * slide::Rz(glm::radians(bend)) * slide::Rx(glm::radians(twist));
  return {{glm::dmat4(1.0), slide::inverse(glm::dmat4(1.0))},
          {B_1, slide::inverse(slide::T(l_0, 0, 0))}};
}

// The pixel (column, row from the top) where `object`'s camera shows the world point p.
glm::ivec2 pixel(const hg::json::Value& object, int height, glm::dvec3 p) {
  const glm::dvec4 clip = hg::json::to_mat4(object.at("projection")) *
                          hg::json::to_mat4(object.at("view")) * glm::dvec4(p, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  const hg::json::Value& v = object.at("viewport");
  const double x = v.at(0).get<double>() + (ndc.x + 1) / 2 * v.at(2).get<double>();
  const double y = v.at(1).get<double>() + (ndc.y + 1) / 2 * v.at(3).get<double>();
  return {int(x), height - 1 - int(y)};
}

glm::vec3 colour_at(const hg::Image& image, glm::ivec2 at) {
  if (at.x < 0 || at.y < 0 || at.x >= image.width || at.y >= image.height) return glm::vec3(0);
  const unsigned char* rgb = image.at(at.x, at.y);
  return glm::vec3(rgb[0], rgb[1], rgb[2]) / 255.0f;
}

bool is_background(glm::vec3 c) {  // hg::color::background, up to antialiasing noise
  return glm::all(
      glm::lessThan(glm::abs(c - glm::vec3(0.965f, 0.960f, 0.945f)), glm::vec3(0.03f)));
}

// A plain 480x270 render with its JSON.
struct Render {
  hg::Image image;
  hg::json::Value frame;
};
Render render(const TempDir& dir, std::vector<std::string> args) {
  args.insert(args.begin(), {"--plain", "--size", "480x270"});
  const hg::json::Value doc = picture_and_json("14_skinning", dir, args);
  return {read_png(dir.path / "x.png"), doc.at("frames").at(0)};
}

}  // namespace

TEST_CASE("14_skinning: bones in the JSON are B_i(t) and M_i⁻¹ for --bend and --twist") {
  const std::vector<std::pair<double, double>> poses = {{90, 0},  {0, 0},   {150, 0},
                                                        {90, 90}, {0, 180}, {45, -120}};
  for (const auto& [bend, twist] : poses) {
    TempDir dir;
    const hg::json::Value doc = lesson_json(
        "14_skinning", dir, {"--bend", std::to_string(bend), "--twist", std::to_string(twist)});
    const hg::json::Value& bones = doc.at("frames").at(0).at("values").at("bones");
    const std::vector<slide::Bone> expected = slide_bones(bend, twist);
    const std::string pose =
        "bend " + std::to_string(bend) + ", twist " + std::to_string(twist);
    INFO(pose);
    REQUIRE(bones.size() == 2);
    CHECK(bones.at(0).at("name").get<std::string>() == "upper arm");
    CHECK(bones.at(1).at("name").get<std::string>() == "forearm");
    for (size_t i = 0; i < 2; ++i) {
      CHECK(slide::test::close(hg::json::to_mat4(bones.at(i).at("B")), expected[i].B, 1e-12));
      CHECK(slide::test::close(hg::json::to_mat4(bones.at(i).at("M_inv")), expected[i].M_inv,
                               1e-12));
    }
  }
}

TEST_CASE("14_skinning: the panel's matrices are B_1 M_1⁻¹ and the mid-elbow blend") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("14_skinning", dir, {"--bend", "70", "--twist", "40"});
  const hg::json::Value& values = doc.at("frames").at(0).at("values");
  const std::vector<slide::Bone> bones = slide_bones(70, 40);
  // What the shader gets as u_bones[1]: the slide's concatenation B_1(t) M_1⁻¹.
  CHECK(slide::test::close(hg::json::to_mat4(values.at("B_1_M_1_inv")),
                           bones[1].B * bones[1].M_inv, 1e-12));
  // Σ w_i B_i M_i⁻¹ with w = (1/2, 1/2), by the slide's blend_matrix.
  CHECK(slide::test::close(hg::json::to_mat4(values.at("elbow_blend")),
                           slide::blend_matrix(bones, {0.5, 0.5}), 1e-12));
}

TEST_CASE("14_skinning: each bone arrow lies on its frame's x axis, within the bone") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("14_skinning", dir, {"--bend", "120", "--twist", "30"});
  const std::vector<slide::Bone> bones = slide_bones(120, 30);
  const double lengths[2] = {l_0, l_1};
  const char* names[2] = {"bone 0 upper arm", "bone 1 forearm"};
  for (const char* kind : {"rigid", "blend"})
    for (size_t i = 0; i < 2; ++i) {
      const hg::json::Value& arrow =
          object(doc.at("frames").at(0), std::string(names[i]) + " (" + kind + ")");
      const glm::dmat4 model = hg::json::to_mat4(arrow.at("model"));
      // The arrow mesh runs from (0,0,0) to (0,1,0); in bone space both ends are on x.
      for (const glm::dvec3 end : {glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0)}) {
        const glm::dvec3 in_bone =
            slide::transform_point(slide::inverse(bones[i].B) * model, end);
        CHECK(std::abs(in_bone.y) < 1e-9);
        CHECK(std::abs(in_bone.z) < 1e-9);
        CHECK(in_bone.x >= 0);
        CHECK(in_bone.x <= lengths[i]);
      }
    }
}

TEST_CASE("14_skinning: --mode both puts rigid left and blend right; one mode fills the view") {
  TempDir dir;
  const hg::json::Value both = lesson_json("14_skinning", dir, {}).at("frames").at(0);
  // lesson_json renders 160x90 --plain: two 80-pixel panels side by side.
  CHECK(object(both, "skin (rigid)").at("viewport").at(0).get<double>() == 0);
  CHECK(object(both, "skin (rigid)").at("viewport").at(2).get<double>() == 80);
  CHECK(object(both, "skin (blend)").at("viewport").at(0).get<double>() == 80);
  CHECK(object(both, "skin (blend)").at("viewport").at(2).get<double>() == 80);
  // The skin is defined in model space = world: all motion is in u_bones.
  CHECK(model_of(both, "skin (blend)") == glm::dmat4(1.0));
  for (const char* mode : {"rigid", "blend"}) {
    TempDir one;
    const hg::json::Value frame =
        lesson_json("14_skinning", one, {"--mode", mode}).at("frames").at(0);
    size_t skins = 0;
    for (const hg::json::Value& o : frame.at("objects"))
      skins += o.at("name").get<std::string>().rfind("skin", 0) == 0;
    CHECK(skins == 1);
    CHECK(
        object(frame, std::string("skin (") + mode + ")").at("viewport").at(2).get<double>() ==
        160);
  }
}

TEST_CASE("14_skinning: the animation runs from the bind pose to --bend and --twist") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("14_skinning", dir, {"--bend", "120", "--twist", "-60", "--frames", "5"});
  for (size_t k = 0; k < 5; ++k) {
    const double t = double(k) / 4;  // frame k of N = 5 has t = k/(N-1)
    const hg::json::Value& values = doc.at("frames").at(k).at("values");
    CHECK(values.at("bend").get<double>() == doctest::Approx(120 * t));
    CHECK(values.at("twist").get<double>() == doctest::Approx(-60 * t));
    CHECK(slide::test::close(hg::json::to_mat4(values.at("bones").at(1).at("B")),
                             slide_bones(120 * t, -60 * t)[1].B, 1e-12));
  }
  // t = 0 is the bind pose: B_i = M_i, so every B_i M_i⁻¹ is the identity.
  CHECK(slide::test::close(
      hg::json::to_mat4(doc.at("frames").at(0).at("values").at("B_1_M_1_inv")), glm::dmat4(1.0),
      1e-12));
}

TEST_CASE("14_skinning: the GPU skin puts the forearm where B_1 M_1⁻¹ moves it") {
  TempDir dir;
  const Render r = render(dir, {"--mode", "blend", "--bend", "90"});
  const hg::json::Value& skin = object(r.frame, "skin (blend)");
  const slide::Bone forearm = slide_bones(90, 0)[1];
  // A bind-pose skin point on the forearm (w_1 = 1), between the front and top seams.
  const double x = l_0 + 0.9, radius = 0.32 - 0.025 * x;
  const glm::dvec3 p(x, radius * std::cos(glm::radians(45.0)),
                     radius * std::sin(glm::radians(45.0)));
  const glm::dvec3 u = slide::blend(slide_bones(90, 0), {0.0, 1.0}, p);  // u = B_1 M_1⁻¹ p
  CHECK(slide::test::close(u, slide::transform_point(forearm.B * forearm.M_inv, p), 1e-12));
  const glm::vec3 there = colour_at(r.image, pixel(skin, 270, u));
  CHECK_MESSAGE(there.r > there.b + 0.15f,
                "no orange forearm at u: " << there.r << " " << there.b);
  // Where the bind pose had it, the forearm has left: background.
  CHECK(is_background(colour_at(r.image, pixel(skin, 270, p))));
}

TEST_CASE("14_skinning: a 180° twist collapses the blended elbow; the rigid one stays") {
  // Mid-elbow, w = (1/2, 1/2): ½(I + Rx(π)) flattens y and z (the candy wrapper).
  TempDir a, b;
  const glm::dvec3 near_axis(l_0, 0.22, 0);  // inside the unbent skin (radius 0.28 there)
  const Render blend = render(a, {"--mode", "blend", "--bend", "0", "--twist", "180"});
  CHECK(is_background(
      colour_at(blend.image, pixel(object(blend.frame, "skin (blend)"), 270, near_axis))));
  const Render rigid = render(b, {"--mode", "rigid", "--bend", "0", "--twist", "180"});
  CHECK_FALSE(is_background(
      colour_at(rigid.image, pixel(object(rigid.frame, "skin (rigid)"), 270, near_axis))));
}

TEST_CASE("14_skinning: bad --bend, --twist and --mode values exit 2 and touch no file") {
  check_rejected("14_skinning", {"--bend", "-10"}, 2);
  check_rejected("14_skinning", {"--bend", "200"}, 2);
  check_rejected("14_skinning", {"--twist", "181"}, 2);
  check_rejected("14_skinning", {"--mode", "foo"}, 2);
}
