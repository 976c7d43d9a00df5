// 07 Ortogonális és perspektív vetítés (Orthographic and perspective projection)
//
// Slide: P_o = S(s)T(t) = | 2/(r−l) 0       0       −(r+l)/(r−l) |  box (l,b,n)–(r,t,f)
//                         | 0       2/(t−b) 0       −(t+b)/(t−b) |  → cube [−1,1]³
//                         | 0       0       2/(f−n) −(f+n)/(f−n) |
//                         | 0       0       0        1           |
//        P_p = | 2n/(r−l) 0        −(r+l)/(r−l)  0         |  frustum → cube [−1,1]³,
//              | 0        2n/(t−b) −(t+b)/(t−b)  0         |  then divide by q_w
//              | 0        0         (f+n)/(f−n) −2fn/(f−n) |  (signed planes 0 > n > f)
//              | 0        0         1            0         |
//        φ = 2 arctan(w/(2d));  r ≠ −l or t ≠ −b: an asymmetric frustum (stereo).
// Erratum 4: the printed P_p gives w_clip = z_eye < 0, so GL clips everything; we draw with
// −P_p, which is (erratum 5) glm::frustum(l,r,b,t,N,F) with positive N = −n, F = −f.
// The picture: top row, the view volume from outside (orange edges, grey near and far
// planes: the cube [−1,1]³ pulled back through V⁻¹P⁻¹) around two rows of identical
// columns; bottom row, what the camera sees through that P. The box keeps parallel lines
// parallel, the frustum makes them meet; the box has the frustum's cross-section at the
// scene's middle (distance d). --mode stereo: two off-axis frusta sharing the screen at
// --convergence, seen from above. Animation: the view widens, fovy from fovy/3 to --fovy
// (with --frustum the near rectangle from 1/3 to full size).
// Left out on purpose: clipping itself, the viewport and depth-range step, the simple P_O.
#include "base/error.hpp"  // hg::UsageError: option combinations the parser cannot see
#include "draw/scene_rectangle.hpp"  // hg::rectangle_edges: the screen the eyes share
#include "draw/volume.hpp"           // hg::volume, volume_labels: a view volume from outside
#include "lesson/lesson.hpp"         // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"  // slide::P_o, P_p, P_p_printed, fov, stereo_frustum, view_volume

#include <glm/gtc/matrix_transform.hpp>  // glm::lookAt for the cameras

#include <cmath>
#include <numbers>
#include <optional>

namespace {

constexpr double deg = std::numbers::pi / 180;  // degrees → radians

// Built once, so uploaded once: two rows of five identical columns
// and the floor strip under them, parallel lines along −z; the observed camera's body
// with its lens along +y (turned to look down −z when drawn).
struct Props {
  hg::Mesh columns, floor, camera;
};
const Props& props() {
  static const Props built = [] {
    Props p;
    for (float x : {-1.4f, 1.4f})
      for (float k : {0.0f, 1.0f, 2.0f, 3.0f, 4.0f})
        p.columns.add_box({x, 0.5f, -1.6f - 2.2f * k}, {0.25f, 0.5f, 0.25f}, glm::vec3(1));
    p.floor.add_box({0, -0.03f, -6.0f}, {2.1f, 0.03f, 5.4f}, glm::vec3(1));
    p.camera.add_box({0, -0.5f, 0}, {0.5f, 0.6f, 0.36f}, glm::vec3(1));
    p.camera.add_tube(0.1f, 0.9f, 0.16f, 0.4f, glm::vec3(1));
    for (hg::Mesh* m : {&p.columns, &p.floor, &p.camera}) m->finish();
    return p;
  }();
  return built;
}

// A camera the picture shows: its V and P, its volume's colour, the headings of its views.
struct Volume {
  std::string name;
  glm::dmat4 V, P;
  glm::vec3 colour;
  hg::Text outside, through;
};

}  // namespace

int main(int argc, char** argv) {
  std::string mode = "both";                   // which projections are shown
  double fovy = 45;                            // vertical field of view φ, degrees
  double N = 1;                                // near plane distance (n = −N), scene units
  double F = 16;                               // far plane distance (f = −F), scene units
  std::optional<std::vector<double>> frustum;  // l,r,b,t at the near plane; none: from fovy
  double separation = 1.2;                     // stereo: distance between the eyes, scene units
  double convergence = 9.8;                    // stereo: distance of the shared screen

  hg::Lesson lesson(
      {.id = "07_projection",
       .title = {"Orthographic and perspective", "Ortogonális és perspektív vetítés"},
       .formula = {"P_o = S(s)T(t): box → [−1,1]³     "
                   "P_p, then ÷ w: frustum → [−1,1]³",
                   "P_o = S(s)T(t): téglatest → [−1,1]³     "
                   "P_p, majd ÷ w: csonka gúla → [−1,1]³"},
       .summary = {"the view volumes of P_o and P_p, from outside and through",
                   "P_o és P_p nézeti térfogata kívülről és a kamerán át"}});
  lesson.option("--mode", "ortho, perspective, both side by side, or a stereo pair", mode,
                {"ortho", "perspective", "both", "stereo"});
  lesson.option("--fovy", "DEG", "vertical field of view φ", fovy, {1, 179});
  lesson.option("--near", "N", "near plane distance N > 0 (n = −N)", N, {0.01, 50});
  lesson.option("--far", "F", "far plane distance F > N (f = −F)", F, {0.02, 100});
  lesson.option("--frustum", "L,R,B,T",
                "asymmetric frustum at the near plane, each in "
                "[-50, 50], instead of the symmetric one from --fovy (default off)",
                [&](std::string_view text) {
                  frustum = hg::parse_list(text, "--frustum", 4, {-50, 50});
                });
  lesson.option("--separation", "E", "stereo: eye separation", separation, {0, 4});
  lesson.option("--convergence", "D", "stereo: distance of the shared screen", convergence,
                {0.1, 100});

  lesson.check([&] {
    if (F <= N) throw hg::UsageError("--far: must be greater than --near");
    if (frustum && ((*frustum)[0] >= (*frustum)[1] || (*frustum)[2] >= (*frustum)[3]))
      throw hg::UsageError("--frustum: needs l < r and b < t");
    if (frustum && mode == "stereo")
      throw hg::UsageError("--frustum: --mode stereo builds its own asymmetric frusta");
  });

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const bool symmetric = !frustum, stereo = mode == "stereo";
    const bool ortho = mode == "ortho" || mode == "both";
    const bool perspective = mode == "perspective" || mode == "both";

    // The camera being projected, above the floor and looking down the rows (−z in eye).
    const glm::dvec3 eye{0, 7, 2}, middle{0, 0.4, -6};
    const glm::dmat4 V = glm::lookAt(eye, middle, {0, 1, 0});  // world → eye
    const double d = glm::length(middle - eye);                // distance of the scene's middle
    const double widen =
        (1 + 2 * frame.progress) / 3;       // the animation widens the view: 1/3 → 1
    const double phi = widen * fovy * deg;  // φ of this frame, radians
    const double aspect = 4.0 / 3.0;        // of the camera's screen, symmetric case
    const std::vector<double> f = frustum.value_or(std::vector<double>(4));  // --frustum
    const slide::Frustum p =
        symmetric ? slide::frustum_from_fovy(phi, aspect, N)
                  : slide::Frustum{widen * f[0], widen * f[1], widen * f[2], widen * f[3]};
    // Signed planes n = −N, f = −F (erratum 5); drawn as is: it equals glm::frustum.
    const glm::dmat4 P_p = slide::P_p(p.l, p.r, p.b, p.t, -N, -F);  // POI slide: P_p
    const glm::dmat4 P_printed = slide::P_p_printed(p.l, p.r, p.b, p.t, -N, -F);  // −P_p
    const double k = d / N;  // the box has the frustum's cross-section at distance d
    const slide::Frustum o{k * p.l, k * p.r, k * p.b, k * p.t};
    const glm::dmat4 P_o = slide::P_o(o.l, o.r, o.b, o.t, -N, -F);  // POI slide: P_o

    // The cameras shown: the box, the frustum, or the two eyes of a stereo pair.
    std::vector<Volume> volumes;
    if (ortho)
      volumes.push_back({"orthographic", V, P_o, hg::color::accent,
                         hg::Text("orthographic: the box", "ortogonális: téglatest"),
                         hg::Text("the camera's view through P_o", "a kamera képe P_o-val")});
    if (perspective)
      volumes.push_back({"perspective", V, P_p, hg::color::accent,
                         hg::Text("perspective: the frustum", "perspektív: csonka gúla"),
                         hg::Text("the camera's view through P_p", "a kamera képe P_p-vel")});
    for (int side : {-1, 1}) {  // left, right
      if (!stereo) break;
      const double offset = side * separation / 2;  // the eye's x in the camera's frame
      const slide::Frustum e = slide::stereo_frustum(phi, aspect, N, convergence, offset);
      const glm::dmat4 V_e = slide::T(-offset, 0, 0) * V;  // POI slide: the eye moved by offset
      volumes.push_back(
          {side < 0 ? "left eye" : "right eye", V_e, slide::P_p(e.l, e.r, e.b, e.t, -N, -F),
           side < 0 ? hg::color::x : hg::color::z,
           hg::Text("stereo: two asymmetric frusta", "sztereó: két aszimmetrikus csonka gúla"),
           side < 0
               ? hg::Text("left eye (grey: the right eye's)", "bal szem (szürke: a jobb szemé)")
               : hg::Text("right eye (grey: the left eye's)",
                          "jobb szem (szürke: a bal szemé)")});
    }

    // Views from outside on top (one per volume, or one for the stereo pair), the cameras'
    // own views below. One framing for every view from outside, so the volumes' sizes
    // compare; stereo is seen from above the eyes (their up axis, forward to the right).
    auto [top, bottom] = frame.rows<2>();
    std::vector<hg::View> outside = top.columns(stereo ? 1 : int(volumes.size()));
    std::vector<hg::View> through = bottom.columns(int(volumes.size()));
    std::vector<glm::dvec3> framing;
    for (const Volume& v : volumes) {
      for (glm::vec3 e : hg::cube_edges(slide::view_volume(v.V, v.P))) framing.push_back(e);
      framing.insert(framing.end(), {eye + 1.2, eye - 1.2});
    }
    const glm::dmat4 V_inv = slide::rigid_inverse(V);  // eye → world
    const hg::Fit from_outside =
        stereo ? hg::Fit{.from = slide::transform_direction(V_inv, {0, 1, 0}),
                         .up = {-1, 0, 0},
                         .fovy_degrees = 30}
               : hg::Fit{.from = {1, 0.6, 0.45}, .fovy_degrees = 30};
    auto scene = [&](hg::View& view, const std::string& where) {
      view.draw("columns" + where, props().columns, glm::dmat4(1.0));
      view.draw("floor" + where, props().floor, glm::dmat4(1.0), {0.80f, 0.80f, 0.78f});
    };

    for (size_t i = 0; i < volumes.size(); ++i) {
      const Volume& v = volumes[i];
      const bool first = i < outside.size();  // the first volume drawn in its view
      // From outside: the volume is the cube [−1,1]³ pulled back to world space.
      hg::View& out = outside[std::min(i, outside.size() - 1)];
      const std::string out_name = " (" + (stereo ? mode : v.name) + ", outside)";
      if (first) {
        out.fit(framing, from_outside);
        out.heading(v.outside);
        scene(out, out_name);
        hg::volume_labels(out, v.V, v.P);
      }
      out.draw("camera: " + v.name + out_name, props().camera,
               slide::rigid_inverse(v.V) * slide::Rx(-std::numbers::pi / 2), v.colour * 0.8f);
      hg::volume(out, v.V, v.P, v.colour, v.name + out_name);
      if (stereo && first) {  // the screen both eyes share, at distance D
        const double h = convergence * std::tan(phi / 2), a = aspect * h;
        out.lines(hg::rectangle_edges(V_inv, -a, a, -h, h, -convergence),
                  glm::vec4(hg::color::accent, 1));
        out.label(slide::transform_point(V_inv, {a, h, -convergence}),
                  {"shared screen", "közös ernyő"}, hg::color::accent);
      }

      // Through the camera: its own V and P, on a screen of the frustum's aspect.
      const double screen = (p.r - p.l) / (p.t - p.b);
      hg::View& in = through[i];
      in.through(v.V, v.P, screen);
      in.heading(v.through);
      scene(in, " (" + v.name + ", camera)");
      in.border(v.colour);
      if (stereo) {  // the other eye's columns over this eye's: the shift is the parallax
        const Volume& other = volumes[1 - i];
        hg::View over = in.on_top();
        over.through(other.V, other.P, screen);
        over.ghost("columns (" + other.name + ", over " + v.name + ")", props().columns,
                   glm::dmat4(1.0));
      }
    }

    // The panel: the matrices drawn with, and where the slide's printed form differs.
    frame.value("fovy",
                (std::atan(p.t / N) - std::atan(p.b / N)) / deg);  // top to bottom plane
    frame.value("near", N);
    frame.value("far", F);
    frame.value("d", d);
    frame.value("frustum", hg::json::Value::array({p.l, p.r, p.b, p.t}));
    if (mode == "ortho") {  // the two factors of P_o, signed planes n = −N, f = −F
      const glm::dvec3 t{-(o.r + o.l) / 2, -(o.t + o.b) / 2, (N + F) / 2};  // −box centre
      frame.matrix("T", {"T(t), t = −box centre:", "T(t), t = −a doboz közepe:"}, slide::T(t));
      frame.matrix("S", {"S(s), s = 2/size:", "S(s), s = 2/méret:"},
                   slide::S(2 / (o.r - o.l), 2 / (o.t - o.b), 2 / (N - F)));
    }
    if (ortho) frame.matrix("P_o", {"P_o = S(s)T(t), n = −N, f = −F:"}, P_o);
    if (mode == "ortho") {
      frame.note({"parallel lines stay parallel", "a párhuzamosság megmarad"});
      frame.note("= glm::ortho(l, r, b, t, N, F)");
    }
    if (perspective) {
      frame.matrix("P_p",
                   {"P_p, drawn (= glm::frustum):", "P_p, ezzel rajzolunk (= glm::frustum):"},
                   P_p);
      frame.matrix("P_p_printed", {"P_p as printed = −P_p:", "P_p, ahogy a dián áll = −P_p:"},
                   P_printed);
      frame.note(
          {"printed: w = z_eye < 0, all clipped", "a dián: w = z_szem < 0, mind levágva"},
          hg::color::x);
    }
    if (stereo) {
      frame.matrix("P_p_left", {"P_p left eye:", "P_p bal szem:"}, volumes[0].P);
      frame.matrix("P_p_right", {"P_p right eye:", "P_p jobb szem:"}, volumes[1].P);
      frame.note({"r ≠ −l: asymmetric, same screen", "r ≠ −l: aszimmetrikus, közös ernyő"});
      frame.note(
          {"eye views: T(±E/2, 0, 0) V, left +", "szemek nézete: T(±E/2, 0, 0) V, bal +"});
    }
    if (symmetric && mode != "ortho") {  // POI slide: φ = 2 arctan(w/(2d)), both ways
      const double w = k * (p.r - p.l), h = k * (p.t - p.b);  // the screen seen at d
      frame.note(
          {"fields of view, φ = 2 arctan(w/(2d)):", "látószögek, φ = 2 arctan(w/(2d)):"});
      frame.note(
          hg::Text{"  horizontal ", "  vízszintes "} + hg::format_degrees(slide::fov(w, d), 1) +
          hg::Text{", vertical ", ", függőleges "} + hg::format_degrees(slide::fov(h, d), 1));
    }
    if (!symmetric) frame.note({"r ≠ −l, t ≠ −b: asymmetric", "r ≠ −l, t ≠ −b: aszimmetrikus"});
  });
}
