// 12 Gömbi lineáris interpoláció, squad (Spherical linear interpolation, squad)
//
// Slide: slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r
//   (erratum 17: printed sin(φ(q−t))); if q·r < 0, r → −r: the same rotation, the short
//   path. For keys q_0 … q_{n−1}, the control points
//     a_i = q_i exp[−(log(q_i⁻¹ q_{i−1}) + log(q_i⁻¹ q_{i+1}))/4]
//     squad(q_i, q_{i+1}, a_i, a_{i+1}, t)
//       = slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, a_{i+1}, t), 2t(1−t)).
//   The slide leaves the ends open; here the missing neighbour is the end key itself
//   (q_{−1} = q_0, q_n = q_{n−1}), so a_0 ≠ q_0 and, as the slide says, squad passes
//   through every q_i but through no a_i.
// The picture: a small airplane at the centre of a sphere, twice. An orientation shows
// as where it turns the nose on the sphere: the orange path for all t in [0, 1], a tick
// every 0.1; the red dot and line for this frame's t; small grey airplanes for the keys
// (green dots for the a_i). Left slerp; right a naive interpolation: --naive matrix mixes
// the entries, (1−t)M0 + tM1, so the airplane shrinks and its nose path cuts into the
// sphere; --naive euler mixes the angles of E(h, p, r): another path, at an uneven pace.
// --keys: squad left, slerp on every segment right, whose path turns sharply at each key.
// Left out on purpose: the algebraic form (r q⁻¹)^t q (equal to slerp; slides.hpp tests
// it) and camera orientations, whose tilting up vector the slide only mentions.
#include "base/error.hpp"      // hg::UsageError: a bad key names its option
#include "base/subscript.hpp"  // hg::subscript: q₀, a₁
#include "draw/arc_path.hpp"   // hg::traced, stroke, add_ticks: the nose path, its ticks
#include "lesson/lesson.hpp"   // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"     // slide::slerp, squad, squad_control, align_signs, E(h, p, r)

#include <algorithm>
#include <cmath>
#include <optional>

namespace {

using slide::Quat;
using Key = std::vector<double>;  // x, y, z, DEG: the axis and the full angle, degrees

Quat key_quat(const Key& k) {
  return slide::quat_from_axis_angle({k[0], k[1], k[2]}, glm::radians(k[3]));
}
// A key as typed (`typed`, given to `option`): its axis must have a direction.
void check_key(const Key& k, const std::string& option, std::string_view typed) {
  hg::require_direction({k[0], k[1], k[2]}, option, "the axis of " + hg::in_quotes(typed));
}
// --keys "x,y,z,DEG/x,y,z,DEG/x,y,z,DEG[/...]".
std::vector<Quat> parse_keys(const std::string& text) {
  std::vector<Quat> keys;
  for (size_t start = 0, end = 0; start <= text.size(); start = end + 1) {
    end = std::min(text.find('/', start), text.size());
    const std::string typed = text.substr(start, end - start);
    const Key k = hg::parse_list(typed, "--keys", 4, {-720, 720});
    check_key(k, "--keys", typed);
    keys.push_back(key_quat(k));
  }
  if (keys.size() < 3)
    throw hg::UsageError("--keys: " + hg::in_quotes(text) + " needs 3 or more keys");
  return keys;
}
hg::json::Value quats_json(const std::vector<Quat>& qs) {
  hg::json::Value list = hg::json::Value::array();
  for (const Quat& q : qs) list.push_back(hg::json::quat(q));
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  Key from{0, 1, 0, 150};                 // key q̂0: axis x,y,z and rotation angle, degrees
  Key to{0.46, -0.61, -0.65, 130};        // key q̂1
  double t = 0.5;                         // slerp's t of a still; animations run 0 → 1
  std::string naive = "matrix";           // the interpolation shown beside slerp
  std::optional<std::vector<Quat>> keys;  // --keys: three or more keys, for squad
  constexpr double radius = 1.2;          // of the sphere the nose path is drawn on
  constexpr double airplane = 0.5;        // the airplane's scale, small enough to show the path
  constexpr double key_size = 0.25;       // the keys' scale, at their noses on the sphere
  constexpr double room = 0.6;            // round the sphere, for the keys' airplanes and names
  hg::Lesson lesson(
      {.id = "12_slerp",
       .title = {"Spherical linear interpolation", "Gömbi lineáris interpoláció"},
       .formula = {"slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r"},
       .summary = {"an airplane turned by slerp beside a naive interpolation, "
                   "or by squad through three or more keys",
                   "egy repülő slerp-pel forgatva egy naiv interpoláció mellett, vagy squad "
                   "három vagy több kulcson át"}});
  const std::string axis_rule = "; its axis X,Y,Z " + hg::direction_rule();
  lesson.option("--from", "X,Y,Z,DEG",
                ("key q0: rotation by DEG about the axis X,Y,Z" + axis_rule).c_str(), from,
                {-720, 720});
  lesson.option("--to", "X,Y,Z,DEG",
                ("key q1 (DEG + 360 gives -q1, the same orientation)" + axis_rule).c_str(), to,
                {-720, 720});
  lesson.option("--t", "T", "slerp parameter t of a still (--keys: how far along all keys)", t,
                {0, 1});
  lesson.option("--naive",
                "the interpolation beside slerp: matrix = (1-t)M0 + tM1, euler = "
                "E(h, p, r) of the mixed angles",
                naive, {"matrix", "euler"});
  lesson.option("--keys", "X,Y,Z,DEG/X,Y,Z,DEG/X,Y,Z,DEG/...",
                ("three or more keys instead of --from/--to: squad beside slerp on every "
                 "segment; T runs over the segments in equal shares; each in [-720, 720], each "
                 "axis X,Y,Z " +
                 hg::direction_rule() + " (default off)")
                    .c_str(),
                [&](std::string_view text) { keys = parse_keys(std::string(text)); });
  lesson.check([&] {
    if (const auto typed = lesson.given("--from")) check_key(from, "--from", *typed);
    if (const auto typed = lesson.given("--to")) check_key(to, "--to", *typed);
  });

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The keys q_i. slerp takes the short path by itself; squad needs q_i·q_i+1 ≥ 0 first.
    const std::vector<Quat> q =
        keys ? slide::align_signs(*keys) : std::vector{key_quat(from), key_quat(to)};
    const size_t n = q.size();
    std::vector<Quat> a;  // squad's control points, with q_−1 = q_0 and q_n = q_n−1
    for (size_t i = 0; keys && i < n; ++i)  // POI slide: a_i
      a.push_back(slide::squad_control(q[i == 0 ? 0 : i - 1], q[i], q[std::min(i + 1, n - 1)]));
    // `along` runs 0 → 1 over all segments in equal shares: segment i and its own t.
    auto segment = [n](double along) {
      const size_t i = std::min(size_t(along * double(n - 1)), n - 2);
      return std::pair{i, along * double(n - 1) - double(i)};
    };
    auto interpolated = [&](double along) {  // left: slerp, or squad through the keys
      const auto [i, t_i] = segment(along);
      return keys ? slide::squad(q[i], q[i + 1], a[i], a[i + 1], t_i)  // POI slide: squad
                  : slide::slerp(q[0], q[1], t_i);                     // POI slide: slerp
    };
    const slide::mat4 M_0 = slide::to_matrix_unit(q[0]), M_1 = slide::to_matrix_unit(q[1]);
    const slide::Euler e_0 = slide::extract_euler(M_0), e_1 = slide::extract_euler(M_1);
    auto compared = [&](double along) {  // right: naive, or slerp on each segment alone
      const auto [i, t_i] = segment(along);
      if (keys) return slide::to_matrix_unit(slide::slerp(q[i], q[i + 1], t_i));
      if (naive == "matrix") return slide::mat4((1 - t_i) * M_0 + t_i * M_1);  // no rotation
      return slide::E((1 - t_i) * e_0.h + t_i * e_1.h, (1 - t_i) * e_0.p + t_i * e_1.p,
                      (1 - t_i) * e_0.r + t_i * e_1.r);
    };
    const double along = frame.animated ? frame.progress : t;
    const auto [i, t_i] = segment(along);
    const Quat q_t = interpolated(along);
    const slide::mat4 M_q = slide::to_matrix_unit(q_t), M_compared = compared(along);

    // Each view shows orientations by where they turn the nose, on a sphere of that radius:
    // the path for all t, the keys (and a_i) there, then the airplane and its nose now.
    const glm::dvec3 nose{0, 0, -radius};       // the traced point, on the nose's axis
    const glm::dvec3 seen_from{6.0, 4.3, 8.0};  // the cameras' direction from the centre
    const glm::dmat4 I(1.0);                    // paths are built in world space
    auto show = [&](hg::View& view, const std::string& which, auto model, bool controls) {
      const std::vector<glm::vec3> seen = hg::circle_edges(seen_from, radius + room);
      view.fit({seen.begin(), seen.end()},
               {.from = seen_from, .fovy_degrees = 28, .fill = 0.92});
      for (glm::dvec3 normal : {seen_from, glm::dvec3(0, 1, 0)})  // outline and equator
        if (!view.plain())
          view.lines(hg::circle_edges(normal, radius), glm::vec4(hg::color::grid, 1));
      // 100 steps per segment: a tick every 0.1 of its t.
      const std::vector<glm::vec3> points = hg::traced(model, nose, 100 * int(n - 1));
      hg::Mesh path = hg::stroke(points, {0.02f, hg::color::accent});
      hg::add_ticks(path, points, 10, 0.032f, hg::color::muted);
      view.draw("nose path" + which, frame.mesh(std::move(path)), I, hg::color::white);
      for (size_t k = 0; k < n; ++k) {  // keys that turn the nose alike get stacked labels
        const slide::mat4 M_k = slide::to_matrix_unit(q[k]);
        const glm::dvec3 tip = slide::transform_point(M_k, nose);
        view.ghost("key q" + std::to_string(k) + which, hg::mesh::airplane(),
                   slide::T(tip) * M_k * slide::S(key_size, key_size, key_size));
        view.label(tip, "q" + hg::subscript(k));
      }
      for (size_t k = 0; controls && k < n; ++k) {
        const glm::dvec3 tip = slide::transform_point(slide::to_matrix_unit(a[k]), nose);
        view.draw("control point a" + std::to_string(k), hg::mesh::sphere(),
                  slide::T(tip) * slide::S(0.05, 0.05, 0.05), hg::color::y);
        view.label(tip, "a" + hg::subscript(k), hg::color::y);
      }
      const slide::mat4 M = model(along);
      view.draw("airplane" + which, hg::mesh::airplane(),
                M * slide::S(airplane, airplane, airplane), hg::color::white);
      const glm::dvec3 dot = slide::transform_point(M, nose);  // the nose, on the sphere
      // The nose's direction: from the airplane's nose (z = −0.9 in the mesh) to the sphere.
      const std::vector<glm::vec3> ray{
          slide::transform_point(M, 0.9 * airplane / radius * nose), dot};
      view.draw("nose direction" + which, frame.mesh(hg::stroke(ray, {0.012f, hg::color::x})),
                I, hg::color::white);
      view.draw("nose at t" + which, hg::mesh::sphere(),
                slide::T(dot) * slide::S(0.07, 0.07, 0.07), hg::color::x);
    };
    auto [left, right] = frame.columns<2>();
    left.heading(keys ? "squad(qᵢ, qᵢ₊₁, aᵢ, aᵢ₊₁, t)" : "slerp(q₀, q₁, t)");
    right.heading(
        keys ? hg::Text{"slerp(qᵢ, qᵢ₊₁, t) on every segment",
                        "slerp(qᵢ, qᵢ₊₁, t) minden szakaszon"}
        : naive == "matrix"
            ? hg::Text{"naive: (1−t)·M₀ + t·M₁", "naiv: (1−t)·M₀ + t·M₁"}
            : hg::Text{"naive: interpolated Euler angles", "naiv: Euler-szögek interpolálása"});
    show(
        left, "", [&](double s) { return slide::to_matrix_unit(interpolated(s)); }, bool(keys));
    show(right, keys ? " (per segment)" : " (naive)", compared, false);

    frame.value("q0", hg::json::quat(q[i]));  // the keys of this segment
    frame.value("q1", hg::json::quat(q[i + 1]));
    frame.value("q", hg::json::quat(q_t));
    if (keys) {
      frame.formula("squad = slerp(slerp(qᵢ, qᵢ₊₁, t), slerp(aᵢ, aᵢ₊₁, t), 2t(1−t))");
      frame.value("keys", quats_json(q));
      frame.value("a", quats_json(a));
      frame.value("segment", int(i));
      frame.value("t_segment", t_i);
      frame.value("M_naive", hg::json::rows(M_compared));  // the panel has no room for it
      frame.note(hg::Text{"segment i = ", "szakasz: i = "} + std::to_string(i));
    }
    for (size_t k : {i, i + 1})
      frame.note("q" + hg::subscript(k) + " = " + hg::format_quat(q[k]));
    if (!keys) {
      const double cos_phi = slide::dot(q[0], q[1]);
      frame.value("cos_phi", cos_phi);
      frame.value("short_path", cos_phi < 0);  // slerp turned q1 into −q1
      frame.note("cos φ = q₀·q₁ = " + hg::format_entry(cos_phi));
      if (1 - std::abs(cos_phi) < 1e-9)
        frame.note({"q₁ = ±q₀: one orientation", "q₁ = ±q₀: ugyanaz az orientáció"},
                   hg::color::accent);
      else if (cos_phi < 0)
        frame.note({"< 0: q₁ → −q₁ (short path)", "< 0: q₁ → −q₁ (legrövidebb ív)"},
                   hg::color::accent);
    } else {
      frame.note("aᵢ = qᵢ exp[−(log(qᵢ⁻¹qᵢ₋₁)");
      frame.note("           + log(qᵢ⁻¹qᵢ₊₁))/4]");
      frame.note({"ends: q₋₁ = q₀, qₙ = qₙ₋₁", "a végeken: q₋₁ = q₀, qₙ = qₙ₋₁"});
      for (size_t k : {i, i + 1})
        frame.note("a" + hg::subscript(k) + " = " + hg::format_quat(a[k]), hg::color::y);
    }
    frame.note((keys ? "squad = " : "slerp = ") + hg::format_quat(q_t));
    frame.matrix("M_q", "M(q) =", M_q);
    if (!keys && naive == "matrix") {
      frame.matrix("M_naive", "(1−t)·M₀ + t·M₁ =", M_compared);
      frame.note(hg::Text("det = " + hg::format_entry(slide::det4(M_compared))) +
                 (slide::is_rigid(M_compared)
                      ? hg::Text()
                      : hg::Text{" (not a rotation)", " (nem forgatás)"}));
    } else if (!keys) {
      frame.matrix("M_naive", "E((1−t)·(h,p,r)₀ + t·(h,p,r)₁) =", M_compared);
      for (const auto& [k, e] : {std::pair{0, e_0}, std::pair{1, e_1}})  // what was mixed
        frame.note("(h,p,r)" + hg::subscript(k) + " = (" + hg::format_degrees(e.h, 0) + ", " +
                   hg::format_degrees(e.p, 0) + ", " + hg::format_degrees(e.r, 0) + ")");
    }
    // The legend, in the colours it names.
    frame.note({"orange: the nose's path, t = 0 → 1", "narancssárga: az orr útja, t = 0 → 1"},
               hg::color::accent);
    frame.note({"ticks: Δt = 0.1", "jelek: Δt = 0.1"}, hg::color::muted);
    frame.note(
        hg::Text{"red: the nose now, t = ", "piros: az orr most, t = "} + hg::format_entry(t_i),
        hg::color::x);
    const std::string q_i = keys ? "qᵢ" : "q₀, q₁";
    frame.note(hg::Text{"grey: the keys ", "szürke: a "} + q_i + hg::Text{"", " orientációk"},
               hg::color::muted);
    if (keys)
      frame.note({"green: the control points aᵢ", "zöld: az aᵢ kvaterniók"}, hg::color::y);
  });
}
