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
// The picture: top, the view volume from outside (the cube [−1,1]³ pulled back through
// V⁻¹P⁻¹) around two rows of columns; below, the camera's view through P. The box keeps
// parallel lines parallel, the frustum makes them meet; the box has the frustum's
// cross-section at the scene's middle (distance d). --mode stereo: two off-axis frusta
// sharing the screen at --convergence. Animation: the view widens from 1/3 to full size.
// Left out on purpose: clipping itself, the viewport and depth-range step, the simple P_O.
#include "draw/camera_views.hpp"     // hg::outside_and_through, stereo_views: two ways
#include "draw/shape_colonnade.hpp"  // hg::colonnade: two rows of columns, parallel lines
#include "lesson/lesson.hpp"         // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"  // slide::P_o, P_p, P_p_printed, fov, stereo_frustum, view_volume

#include <glm/gtc/matrix_transform.hpp>  // glm::lookAt for the cameras

#include <numbers>

constexpr double deg = std::numbers::pi / 180;  // degrees → radians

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
       .formula =
           {"P_o = S(s)T(t): box → [−1,1]³     P_p, then ÷ w: frustum → [−1,1]³",
            "P_o = S(s)T(t): téglatest → [−1,1]³     P_p, majd ÷ w: csonka gúla → [−1,1]³"},
       .summary = {"the view volumes of P_o and P_p, from outside and through",
                   "P_o és P_p nézeti térfogata kívülről és a kamerán át"}});
  lesson.option("--mode", "ortho, perspective, both side by side, or a stereo pair", mode,
                {"ortho", "perspective", "both", "stereo"});
  lesson.option("--fovy", "DEG", "vertical field of view φ", fovy, {1, 179});
  lesson.option("--near", "N", "near plane distance N > 0 (n = −N)", N, {0.01, 50});
  lesson.option("--far", "F", "far plane distance F > N (f = −F)", F, {0.02, 100});
  lesson.option("--frustum", "L,R,B,T", "asymmetric frustum at the near plane; none: --fovy's",
                frustum, 4, {-50, 50});
  lesson.option("--separation", "E", "stereo: eye separation", separation, {0, 4});
  lesson.option("--convergence", "D", "stereo: distance of the shared screen", convergence,
                {0.1, 100});
  lesson.require([&] { return F > N; }, "--far: must be greater than --near");
  auto window = [&](int i) { return (*frustum)[i]; };  // --frustum's l, r, b, t
  lesson.require([&] { return !frustum || (window(0) < window(1) && window(2) < window(3)); },
                 "--frustum: needs l < r and b < t");
  lesson.require([&] { return !frustum || mode != "stereo"; },
                 "--frustum: --mode stereo builds its own asymmetric frusta");

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const bool ortho = mode == "ortho" || mode == "both", stereo = mode == "stereo";
    const bool perspective = mode == "perspective" || mode == "both";
    // The camera being projected, above the floor and looking down the rows (−z in eye).
    const glm::dvec3 eye{0, 7, 2}, middle{0, 0.4, -6};
    const glm::dmat4 V = glm::lookAt(eye, middle, {0, 1, 0});
    const double d = glm::length(middle - eye);         // distance of the scene's middle
    const double widen = (1 + 2 * frame.progress) / 3;  // the animation widens the view
    const double phi = widen * fovy * deg, aspect = 4.0 / 3.0;  // this φ; the screen's w/h
    const std::vector<double> f = frustum.value_or(std::vector<double>(4));  // l, r, b, t
    const slide::Frustum p = frustum ? widen * slide::Frustum{f[0], f[1], f[2], f[3]}
                                     : slide::frustum_from_fovy(phi, aspect, N);
    // Signed planes n = −N, f = −F (erratum 5); drawn as is: it equals glm::frustum.
    const glm::dmat4 P_p = slide::minus_P_p(p.l, p.r, p.b, p.t, -N, -F);  // POI slide: P_p
    const slide::Frustum o = (d / N) * p;  // the box: the frustum's cross-section at distance d
    const glm::dmat4 P_o = slide::P_o(o.l, o.r, o.b, o.t, -N, -F);  // POI slide: P_o

    // The cameras shown: the box, the frustum, or the two eyes of a stereo pair.
    std::vector<hg::ShownCamera> cameras;
    if (ortho)
      cameras.push_back({"orthographic", V, P_o, hg::color::accent,
                         hg::Text("orthographic: the box", "ortogonális: téglatest"),
                         hg::Text("the camera's view through P_o", "a kamera képe P_o-val")});
    if (perspective)
      cameras.push_back({"perspective", V, P_p, hg::color::accent,
                         hg::Text("perspective: the frustum", "perspektív: csonka gúla"),
                         hg::Text("the camera's view through P_p", "a kamera képe P_p-vel")});
    for (int side = -1; stereo && side <= 1; side += 2) {  // the left eye, then the right
      const double offset = side * separation / 2;         // the eye's x in the camera's frame
      const slide::Frustum e = slide::stereo_frustum(phi, aspect, N, convergence, offset);
      const glm::dmat4 V_e = slide::T(-offset, 0, 0) * V;  // POI slide: the eye moved by offset
      cameras.push_back(
          hg::stereo_eye(side, V_e, slide::minus_P_p(e.l, e.r, e.b, e.t, -N, -F)));
    }

    // From outside on top, volumes and bodies framed alike, so sizes compare; through each below.
    const double screen = (p.r - p.l) / (p.t - p.b);  // the cameras' screens' width/height
    const hg::CameraShow how{.around = {eye + 1.2, eye - 1.2}, .aspect = screen};
    if (stereo)  // both eyes in one view from outside, the screen they share at distance D
      hg::stereo_views(frame, cameras, {V, convergence, phi, aspect}, how, hg::colonnade,
                       "columns", hg::mesh::colonnade());
    else
      hg::outside_and_through(frame, cameras, how, hg::colonnade);

    // The panel: the matrices drawn with, and where the slide's printed form differs.
    frame.value("fovy", (std::atan(p.t / N) - std::atan(p.b / N)) / deg);  // top to bottom
    frame.values({{"near", N}, {"far", F}, {"d", d}, {"frustum", {p.l, p.r, p.b, p.t}}});
    if (mode == "ortho") {  // the two factors of P_o, signed planes n = −N, f = −F
      const glm::dvec3 t{-(o.r + o.l) / 2, -(o.t + o.b) / 2, (N + F) / 2};  // −box centre
      frame.matrix("T", {"T(t), t = −box centre:", "T(t), t = −a doboz közepe:"}, slide::T(t));
      frame.matrix("S", {"S(s), s = 2/size:", "S(s), s = 2/méret:"},
                   slide::S(2 / (o.r - o.l), 2 / (o.t - o.b), 2 / (N - F)));
      frame.matrix("P_o", {"P_o = S(s)T(t), n = −N, f = −F:"}, P_o);
      frame.note({"parallel lines stay parallel", "a párhuzamosság megmarad"});
      frame.note("= glm::ortho(l, r, b, t, N, F)");
    } else if (ortho) {
      frame.matrix("P_o", {"P_o = S(s)T(t), n = −N, f = −F:"}, P_o);
    }
    if (perspective) {
      frame.matrix("P_p",
                   {"−P_p, drawn (= glm::frustum):", "−P_p, ezzel rajzolunk (= glm::frustum):"},
                   P_p);
      frame.matrix("P_p_printed",
                   {"P_p as printed (erratum 4):", "P_p, ahogy a dián áll (4. hiba):"},
                   slide::P_p_printed(p.l, p.r, p.b, p.t, -N, -F));  // −P_p
      frame.note(
          {"printed: w = z_eye < 0, all clipped", "a dián: w = z_szem < 0, mind levágva"},
          hg::color::x);
    }
    if (stereo) {
      frame.matrix("P_p_left", {"P_p left eye:", "P_p bal szem:"}, cameras[0].P);
      frame.matrix("P_p_right", {"P_p right eye:", "P_p jobb szem:"}, cameras[1].P);
      frame.note({"r ≠ −l: asymmetric, same screen", "r ≠ −l: aszimmetrikus, közös ernyő"});
      frame.note(
          {"eye views: T(±E/2, 0, 0) V, left +", "szemek nézete: T(±E/2, 0, 0) V, bal +"});
    }
    const double w = o.r - o.l, h = o.t - o.b;  // the screen seen at d: the box's
    if (!frustum && mode != "ortho") {          // POI slide: φ = 2 arctan(w/(2d)), both ways
      frame.note(
          {"fields of view, φ = 2 arctan(w/(2d)):", "látószögek, φ = 2 arctan(w/(2d)):"});
      frame.note(
          hg::Text{"  horizontal ", "  vízszintes "} + hg::format_degrees(slide::fov(w, d), 1) +
          hg::Text{", vertical ", ", függőleges "} + hg::format_degrees(slide::fov(h, d), 1));
    }
    if (frustum) frame.note({"r ≠ −l, t ≠ −b: asymmetric", "r ≠ −l, t ≠ −b: aszimmetrikus"});
  });
}
