// 12 Gömbi lineáris interpoláció, squad (Spherical linear interpolation, squad)
//
// Slide: slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r
//   (erratum 17: printed sin(φ(q−t))); if q·r < 0, r → −r: the same rotation, the short
//   path. For keys q_0 … q_{n−1}, the control points
//     a_i = q_i exp[−(log(q_i⁻¹ q_{i−1}) + log(q_i⁻¹ q_{i+1}))/4]
//     squad(q_i, q_{i+1}, a_i, a_{i+1}, t)
//       = slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, a_{i+1}, t), 2t(1−t)).
//   The ends, open on the slide: q_{−1} = q_0, q_n = q_{n−1}; squad passes every q_i, no a_i.
// The picture: an airplane in a sphere, twice; an orientation is where it turns the nose
// on the sphere: the orange path for t in [0, 1], the red dot for this t, grey airplanes
// for the keys (green dots: a_i). Left slerp; right --naive matrix, the entries mixed (the
// airplane shrinks, its path cuts into the sphere), or euler, E(h, p, r) of the angles
// mixed (another path, at an uneven pace); --keys: squad beside slerp on every segment.
// Left out on purpose: (r q⁻¹)^t q (equal to slerp); camera orientations (a tilting up).
#include "base/subscript.hpp"     // hg::subscript: q₀, a₁
#include "draw/arc_path.hpp"      // hg::traced: the nose's path
#include "draw/scene_dot.hpp"     // hg::dot: the nose now, the control points
#include "draw/scene_sphere.hpp"  // hg::sphere_view, key_orientation, pointing: on a sphere
#include "lesson/lesson.hpp"      // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"        // slide::slerp, squad, squad_control, align_signs, E

int main(int argc, char** argv) {
  hg::AxisAngle from{{0, 1, 0}, 150};              // key q̂0: about the axis, degrees
  hg::AxisAngle to{{0.46, -0.61, -0.65}, 130};     // key q̂1
  double t = 0.5;                                  // slerp's t of a still; animations 0 → 1
  std::string naive = "matrix";                    // the interpolation shown beside slerp
  std::optional<std::vector<hg::AxisAngle>> keys;  // --keys: three or more, for squad
  constexpr double radius = 1.2, room = 0.6;       // the sphere of the nose path; room round it
  constexpr double airplane = 0.5, key_size = 0.25;  // small enough to show the path
  const hg::Fit seen{.from = {6.0, 4.3, 8.0}, .fovy_degrees = 28, .fill = 0.92};  // camera
  hg::Lesson lesson(
      {.id = "12_slerp",
       .title = {"Spherical linear interpolation", "Gömbi lineáris interpoláció"},
       .formula = {"slerp(q, r, t) = sin(φ(1−t))/sin φ · q + sin(φt)/sin φ · r,   cos φ = q·r"},
       .summary = {"an airplane turned by slerp beside a naive interpolation, or by squad",
                   "egy repülő slerp-pel forgatva egy naiv interpoláció mellett, vagy squad"}});
  lesson.rotation("--from", "key q0: rotation by DEG about the axis X,Y,Z", from, {-720, 720});
  lesson.rotation("--to", "key q1 (DEG + 360: -q1, the same orientation)", to, {-720, 720});
  lesson.option("--t", "T", "slerp's t of a still (--keys: how far along the keys)", t, {0, 1});
  lesson.option("--naive", "interpolation beside slerp: (1-t)M0 + tM1, or E(h, p, r) mixed",
                naive, {"matrix", "euler"});
  lesson.rotations("--keys", "keys for squad, not --from/--to; T runs through them evenly",
                   keys, {-720, 720}, 3);

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // The keys q_i. slerp takes the short path by itself; squad needs q_i·q_i+1 ≥ 0 first.
    std::vector<slide::Quat> q;
    for (const hg::AxisAngle& k : keys ? *keys : std::vector{from, to}) q.push_back(k.quat());
    if (keys) q = slide::align_signs(q);
    const size_t n = q.size();
    const std::vector<slide::Quat> a = slide::squad_controls(q);  // POI slide: a_i (squad)
    auto interpolated = [&](double along) {  // left: slerp, or squad through the keys
      const auto [i, t_i] = slide::segment_at(n, along);
      return keys ? slide::squad(q[i], q[i + 1], a[i], a[i + 1], t_i)  // POI slide: squad
                  : slide::slerp(q[0], q[1], t_i);                     // POI slide: slerp
    };
    const slide::mat4 M_0 = slide::to_matrix_unit(q[0]), M_1 = slide::to_matrix_unit(q[1]);
    const slide::Euler e_0 = slide::extract_euler(M_0), e_1 = slide::extract_euler(M_1);
    auto compared = [&](double along) {  // right: naive, or slerp on each segment alone
      const auto [i, t_i] = slide::segment_at(n, along);
      if (keys) return slide::to_matrix_unit(slide::slerp(q[i], q[i + 1], t_i));
      if (naive == "matrix") return slide::mat4((1 - t_i) * M_0 + t_i * M_1);  // no rotation
      return slide::E((1 - t_i) * e_0.h + t_i * e_1.h, (1 - t_i) * e_0.p + t_i * e_1.p,
                      (1 - t_i) * e_0.r + t_i * e_1.r);
    };
    const double along = frame.animated ? frame.progress : t;
    const auto [i, t_i] = slide::segment_at(n, along);
    const slide::Quat q_t = interpolated(along);
    const slide::mat4 M_q = slide::to_matrix_unit(q_t), M_compared = compared(along);

    // Each view: the nose's path for all t, the keys (and a_i), the airplane and its nose now.
    const glm::dvec3 nose{0, 0, -radius};  // the traced point, on the nose's axis
    auto show = [&](hg::View& view, const std::string& which, auto model, bool controls) {
      hg::sphere_view(view, radius, room, {0, 1, 0}, seen);
      view.path("nose path" + which, hg::traced(model, nose, 100 * int(n - 1)),  // ticks: 0.1
                {.radius = 0.02f,
                 .colour = hg::color::accent,
                 .ticks = {.every = 10, .half = 0.032f, .colour = hg::color::muted}});
      for (size_t k = 0; k < n; ++k)  // keys that turn the nose alike get stacked labels
        hg::key_orientation(view, "key q" + std::to_string(k) + which,
                            slide::to_matrix_unit(q[k]), nose, key_size,
                            "q" + hg::subscript(k));
      for (size_t k = 0; controls && k < n; ++k)
        hg::dot(view, "control point a" + std::to_string(k),
                slide::transform_point(slide::to_matrix_unit(a[k]), nose), 0.05, hg::color::y,
                "a" + hg::subscript(k));
      hg::pointing(view, which, model(along), nose, airplane);  // the airplane now, its nose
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

    frame.quat("q0", "q" + hg::subscript(i) + " = ", q[i]);  // the keys of this segment
    frame.quat("q1", "q" + hg::subscript(i + 1) + " = ", q[i + 1]);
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
      frame.formula("squad = slerp(slerp(qᵢ, qᵢ₊₁, t), slerp(aᵢ, aᵢ₊₁, t), 2t(1−t))");
      frame.value("keys", hg::json::quats(q));
      frame.value("a", hg::json::quats(a));
      frame.value("segment", int(i));
      frame.value("t_segment", t_i);
      frame.value("M_naive", hg::json::rows(M_compared));  // the panel has no room for it
      frame.note("aᵢ = qᵢ exp[−(log(qᵢ⁻¹qᵢ₋₁) + log(qᵢ⁻¹qᵢ₊₁))/4]");
      frame.note({"ends: q₋₁ = q₀, qₙ = qₙ₋₁", "a végeken: q₋₁ = q₀, qₙ = qₙ₋₁"});
      for (size_t k : {i, i + 1})
        frame.note("a" + hg::subscript(k) + " = " + hg::format_quat(a[k]), hg::color::y);
    }
    frame.quat("q", keys ? "squad = " : "slerp = ", q_t);
    frame.matrix("M_q", "M(q) =", M_q);
    if (!keys && naive == "matrix") {
      frame.matrix("M_naive", "(1−t)·M₀ + t·M₁ =", M_compared);
      frame.note("det = " + hg::format_entry(slide::det4(M_compared)));
      if (!slide::is_rigid(M_compared)) frame.note({"not a rotation", "nem forgatás"});
    } else if (!keys) {
      frame.matrix("M_naive", "E((1−t)·(h,p,r)₀ + t·(h,p,r)₁) =", M_compared);
      for (const auto& [k, e] : {std::pair{0, e_0}, std::pair{1, e_1}})  // what was mixed
        frame.note("(h,p,r)" + hg::subscript(k) + " = " + hg::format_euler(e.h, e.p, e.r, 0));
    }
    frame.note({"orange: the nose's path, t = 0 → 1", "narancssárga: az orr útja, t = 0 → 1"},
               hg::color::accent);
    frame.note({"ticks: Δt = 0.1", "jelek: Δt = 0.1"}, hg::color::muted);
    frame.note(
        hg::Text{"red: the nose now, t = ", "piros: az orr most, t = "} + hg::format_entry(t_i),
        hg::color::x);
    frame.note(keys ? hg::Text{"grey: the keys qᵢ", "szürke: a qᵢ orientációk"}
                    : hg::Text{"grey: the keys q₀, q₁", "szürke: a q₀, q₁ orientációk"},
               hg::color::muted);
    if (keys)
      frame.note({"green: the control points aᵢ", "zöld: az aᵢ kvaterniók"}, hg::color::y);
  });
}
