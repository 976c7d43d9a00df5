// 12 Gömbi lineáris interpoláció, squad (Spherical linear interpolation, squad)
//
// Slide: slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r
//   (erratum 17: printed sin(φ(q−t))); if q·r < 0, r → −r: the same rotation, the short
//   path. Three or more keys: a_i = q_i exp[−(log(q_i⁻¹q_i−1) + log(q_i⁻¹q_i+1))/4],
//   squad(q_i, q_i+1, a_i, a_i+1, t)
//     = slerp(slerp(q_i, q_i+1, t), slerp(a_i, a_i+1, t), 2t(1−t)).
// The picture: one airplane twice, between the same keys (small grey ghosts). Left
// slerp; right a naive interpolation: --naive matrix mixes the entries, (1−t)M0 + tM1, so
// the airplane shrinks and its nose cuts through the sphere; --naive euler mixes the
// angles of E(h, p, r): another path, at an uneven pace. The orange curve is where the
// nose points for all t in [0, 1], drawn on a sphere, with a tick every 0.1; the red dot
// is this frame's t. --keys (three or more): squad left, slerp per segment right, whose
// path bends sharply at every key.
// Left out on purpose: the algebraic form (r q⁻¹)^t q (equal to slerp; slides.hpp tests
// it) and camera orientations, whose tilting up vector the slide only mentions.
#include "error.hpp"   // hg::UsageError: a bad key names its option
#include "lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "slides.hpp"  // slide::slerp, squad, squad_control, align_signs, E(h, p, r)

#include <algorithm>
#include <cmath>
#include <optional>

namespace {

using slide::Quat;
using Key = std::vector<double>;  // x, y, z, DEG: the axis and the full angle, degrees

Quat key_quat(const Key& k, const std::string& option) {
  if (glm::length(glm::dvec3(k[0], k[1], k[2])) < 1e-9)
    throw hg::UsageError(option + ": the axis 0,0,0 has no direction");
  return slide::quat_from_axis_angle({k[0], k[1], k[2]}, glm::radians(k[3]));
}

// --keys "x,y,z,DEG/x,y,z,DEG/x,y,z,DEG[/...]".
std::vector<Quat> parse_keys(const std::string& text) {
  std::vector<Quat> keys;
  for (size_t start = 0, end = 0; start <= text.size(); start = end + 1) {
    end = std::min(text.find('/', start), text.size());
    const Key k = hg::parse_list(text.substr(start, end - start), "--keys", 4, {-720, 720});
    keys.push_back(key_quat(k, "--keys"));
  }
  if (keys.size() < 3) throw hg::UsageError("--keys: \"" + text + "\" needs 3 or more keys");
  return keys;
}

// A polyline as a thin orange tube, with a small dark box at every tick-th point.
hg::Mesh tube_path(const std::vector<glm::vec3>& points, size_t tick) {
  hg::Mesh path;
  path.add_path(points, 0.02f, hg::color::accent);
  for (size_t k = 0; k < points.size(); k += tick)
    path.add_box(points[k], glm::vec3(0.032f), hg::color::muted);
  return path;
}

// A circle of radius R about the origin, perpendicular to n, as GL line pairs.
std::vector<glm::vec3> circle(glm::dvec3 n, double R) {
  const slide::Basis b = slide::orthonormal_basis(n);
  std::vector<glm::vec3> points;
  for (int k = 0; k < 192; ++k) {
    const double a = glm::pi<double>() * ((k + 1) / 2) / 48;  // k = 2e, 2e + 1: e → e + 1
    points.push_back(glm::vec3(R * (std::cos(a) * b.s + std::sin(a) * b.t)));
  }
  return points;
}

hg::json::Value quat_json(const Quat& q) {
  return hg::json::Value::array({q.v.x, q.v.y, q.v.z, q.w});
}
hg::json::Value quats_json(const std::vector<Quat>& qs) {
  hg::json::Value list = hg::json::Value::array();
  for (const Quat& q : qs) list.push_back(quat_json(q));
  return list;
}
std::string quat_text(const Quat& q) {  // [x, y, z, w], as in the JSON
  return "[" + hg::format_entry(q.v.x) + ", " + hg::format_entry(q.v.y) + ", " +
         hg::format_entry(q.v.z) + ", " + hg::format_entry(q.w) + "]";
}
std::string sub(size_t i) {  // ₀, ₁, ...
  const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  return i < 10 ? digits[i] : std::to_string(i);
}

}  // namespace

int main(int argc, char** argv) {
  Key from{0, 1, 0, 150};                 // key q̂0: axis x,y,z and rotation angle, degrees
  Key to{0.46, -0.61, -0.65, 130};        // key q̂1
  double t = 0.5;                         // slerp parameter of a still; animations run 0 → 1
  std::string naive = "matrix";           // the interpolation shown beside slerp
  std::optional<std::vector<Quat>> keys;  // --keys: three or more keys, for squad
  const double R = 1.2;                   // radius of the sphere the nose path is drawn on

  const std::string formula =
      "slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r";
  hg::Lesson lesson({.id = "12_slerp",
                     .title = {"Spherical linear interpolation", "Gömbi lineáris interpoláció"},
                     .formula = {formula, formula},
                     .summary = "an airplane turned by slerp beside a naive interpolation, "
                                "or by squad through three or more keys"});
  lesson.option("--from", "X,Y,Z,DEG", "key q0: rotation by DEG about the axis X,Y,Z", from,
                {-720, 720});
  lesson.option("--to", "X,Y,Z,DEG", "key q1 (DEG + 360 gives -q1, the same orientation)", to,
                {-720, 720});
  lesson.option("--t", "T", "slerp parameter t of a still", t, {0, 1});
  lesson.option("--naive",
                "the interpolation beside slerp: matrix = (1-t)M0 + tM1, euler = "
                "E(h, p, r) of the mixed angles",
                naive, {"matrix", "euler"});
  lesson.option("--keys", "X,Y,Z,DEG/X,Y,Z,DEG/X,Y,Z,DEG/...",
                "three or more keys instead of --from/--to: squad beside slerp per segment; "
                "t runs over the segments in equal shares (default off)",
                [&](std::string_view text) { keys = parse_keys(std::string(text)); });
  lesson.check([&] { key_quat(from, "--from"), key_quat(to, "--to"); });  // no zero axis

  return lesson.run(argc, argv, [&](hg::Frame& f) {
    const double t_now = f.animated ? f.t : t;
    std::vector<Quat> q;                          // the keys q_i
    std::function<Quat(double)> interpolated;     // left: slerp or squad, t → q
    std::function<slide::mat4(double)> compared;  // right: t → model matrix
    hg::Text heading[2], compared_label;
    f.note("t = " + hg::format_entry(t_now));
    if (!keys) {
      q = {key_quat(from, "--from"), key_quat(to, "--to")};
      interpolated = [q](double s) { return slide::slerp(q[0], q[1], s); };  // POI slide
      const slide::mat4 M0 = slide::to_matrix_unit(q[0]), M1 = slide::to_matrix_unit(q[1]);
      const slide::Euler a = slide::extract_euler(M0), b = slide::extract_euler(M1);
      if (naive == "matrix") {
        compared = [=](double s) { return (1 - s) * M0 + s * M1; };  // not a rotation
        heading[1] = {"naive: (1−t)·M₀ + t·M₁", "naiv: (1−t)·M₀ + t·M₁"};
        compared_label = {"(1−t)·M₀ + t·M₁ =", "(1−t)·M₀ + t·M₁ ="};
      } else {
        compared = [=](double s) {
          return slide::E((1 - s) * a.h + s * b.h, (1 - s) * a.p + s * b.p,
                          (1 - s) * a.r + s * b.r);
        };
        heading[1] = {"naive: Euler angles mixed", "naiv: Euler-szögek keverése"};
        const std::string E_label = "E((1−t)·(h,p,r)₀ + t·(h,p,r)₁) =";
        compared_label = {E_label, E_label};
      }
      heading[0] = {"slerp(q₀, q₁, t)", "slerp(q₀, q₁, t)"};
      const double cos_phi = slide::dot(q[0], q[1]);
      f.value("q0", quat_json(q[0]));
      f.value("q1", quat_json(q[1]));
      f.value("cos_phi", cos_phi);
      f.value("short_path", cos_phi < 0);  // slerp turned q1 into −q1
      f.note("q₀ = " + quat_text(q[0]));
      f.note("q₁ = " + quat_text(q[1]));
      f.note("cos φ = q₀·q₁ = " + hg::format_entry(cos_phi));
      if (cos_phi < 0)
        f.note(f.tr({"< 0: q₁ → −q₁ (short path)", "< 0: q₁ → −q₁ (rövidebb ív)"}),
               hg::color::accent);
      if (1 - std::abs(cos_phi) < 1e-9)
        f.note(f.tr({"q₁ = ±q₀: one orientation", "q₁ = ±q₀: ugyanaz az orientáció"}),
               hg::color::accent);
      if (naive == "euler")  // the angles that were mixed
        for (const auto& [i, e] : {std::pair{0, a}, std::pair{1, b}})
          f.note("(h,p,r)" + sub(i) + " = (" + hg::format_degrees(e.h, 0) + ", " +
                 hg::format_degrees(e.p, 0) + ", " + hg::format_degrees(e.r, 0) + ")");
    } else {
      q = slide::align_signs(*keys);  // q_i·q_i+1 ≥ 0: squad's short way
      std::vector<Quat> a;            // the control points a_i; at the ends the key itself
      for (size_t i = 0, n = q.size(); i < n; ++i)
        a.push_back(slide::squad_control(q[i ? i - 1 : 0], q[i], q[std::min(i + 1, n - 1)]));
      auto segment = [n = q.size()](double s) {  // global t → segment i and its own t′
        const size_t i = std::min(size_t(s * double(n - 1)), n - 2);
        return std::pair{i, s * double(n - 1) - double(i)};
      };
      interpolated = [=](double s) {
        const auto [i, u] = segment(s);
        return slide::squad(q[i], q[i + 1], a[i], a[i + 1], u);  // POI slide: squad
      };
      compared = [=](double s) {
        const auto [i, u] = segment(s);
        return slide::to_matrix_unit(slide::slerp(q[i], q[i + 1], u));
      };
      heading[0] = {"squad", "squad"};
      heading[1] = {"slerp per segment", "szakaszonkénti slerp"};
      compared_label = {"slerp(qᵢ, qᵢ₊₁, t′) =", "slerp(qᵢ, qᵢ₊₁, t′) ="};
      const auto [i, u] = segment(t_now);
      f.value("keys", quats_json(q));
      f.value("a", quats_json(a));
      f.value("segment", int(i));
      f.value("t_segment", u);
      f.value("q0", quat_json(q[i]));  // the keys of this segment
      f.value("q1", quat_json(q[i + 1]));
      f.note(f.tr({"segment i = ", "szakasz: i = "}) + std::to_string(i) +
             ", t′ = " + hg::format_entry(u));
      for (size_t k = 0; k < q.size() && k < 6; ++k)  // the panel has room for six
        f.note("q" + sub(k) + " = " + quat_text(q[k]));
    }
    auto model = [&](int side, double s) {
      return side == 0 ? slide::to_matrix_unit(interpolated(s)) : compared(s);
    };

    const glm::vec3 white = hg::color::white;  // keeps the airplane's own colours
    const glm::dvec3 nose{0, 0, -R};  // the traced point: the nose direction, at radius R
    const hg::Viewport scene = f.scene();
    for (int side = 0; side < 2; ++side) {
      const std::string which = side == 0 ? "" : keys ? " (per segment)" : " (naive)";
      const hg::Viewport view{scene.x + side * scene.width / 2, scene.y, scene.width / 2,
                              scene.height};
      f.camera = hg::look_at({6.0, 4.3, 8.0}, {0, 0.3, 0}, view, 28);
      f.heading(view, f.tr(heading[side]));
      if (!f.options.plain) {  // the sphere's outline and equator: a reference, like a grid
        f.lines(circle(f.camera.eye(), R), glm::vec4(hg::color::grid, 1));
        f.lines(circle({0, 1, 0}, R), glm::vec4(hg::color::grid, 1));
      }
      std::vector<glm::vec3> points;
      for (int k = 0; k <= 100; ++k)
        points.push_back(glm::vec3(slide::transform_point(model(side, k / 100.0), nose)));
      f.draw("nose path" + which, f.mesh(tube_path(points, 10)), glm::dmat4(1.0), white);
      std::vector<std::pair<glm::dvec3, std::string>> tips;  // keys pointing alike: one label
      for (size_t i = 0; i < q.size(); ++i) {  // each key small, where its nose points
        const slide::mat4 M_i = slide::to_matrix_unit(q[i]);
        const glm::dvec3 tip = slide::transform_point(M_i, nose);
        f.ghost("key q" + std::to_string(i) + which, hg::mesh::airplane(),
                slide::T(tip) * M_i * slide::S(0.3, 0.3, 0.3));
        auto same = std::find_if(tips.begin(), tips.end(),
                                 [&](auto& l) { return glm::length(l.first - tip) < 1e-3; });
        if (same == tips.end())
          tips.push_back({tip, "q" + sub(i)});
        else
          same->second += " = q" + sub(i);
      }
      for (const auto& [tip, text] : tips) f.label(tip * 1.22, text);
      const slide::mat4 M = model(side, t_now);
      f.draw("airplane" + which, hg::mesh::airplane(), M, white);
      f.draw("nose at t" + which, hg::mesh::sphere(),
             slide::T(slide::transform_point(M, nose)) * slide::S(0.07, 0.07, 0.07),
             hg::color::x);
    }

    const Quat q_t = interpolated(t_now);
    const slide::mat4 M_compared = compared(t_now);
    f.value("q", quat_json(q_t));
    f.note(f.tr(heading[0]) + " =");
    f.note("    " + quat_text(q_t));
    f.matrix("M_q", {"M(q) =", "M(q) ="}, slide::to_matrix_unit(q_t));
    f.matrix("M_naive", compared_label, M_compared);
    if (!keys && naive == "matrix")
      f.note(
          "det = " + hg::format_entry(slide::det4(M_compared)) +
          (slide::is_rigid(M_compared) ? "" : f.tr({" (not a rotation)", " (nem forgatás)"})));
  });
}
