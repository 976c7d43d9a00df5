// 05 Transzformációk összefűzése (Composition of transformations)
//
// Slide: "Mátrix szorzás nem kommutatív": the order of the transforms changes the result,
//   NM ≠ MN, and a product acts right to left:
//     T R S p = T(R(S p))      S first, then R, then T.
//   Here T = T(t), R = Ry(φ) (or Rx, Rz with --axis), S = S(s), each as on its own slide.
// The picture: the same T, R, S in two orders side by side (--order; default T R S beside
// R T S: T R against R T). The airplane after each step is a grey ghost, its nose labelled
// with the product so far (S, R S, T R S), blue after the last; the orange path is its
// nose: straight for S and T, an arc about the axis through the ORIGIN for R. R after T
// swings it round the origin, R before T turns it in place. The animation: a step a third.
// Erratum 2: the slide's "NM ≠ MN for any N, M" holds only in general; the panel shows two
// rotations about the same axis commuting, Ry(φ) Ry(30°) = Ry(30°) Ry(φ), beside T R ≠ R T.
// Left out on purpose: rotation about a point (lesson 02), taking a product apart (09).
#include "base/error.hpp"         // hg::UsageError: a bad --order names its option
#include "draw/ghosts_steps.hpp"  // hg::draw_steps: a product shown step by step
#include "lesson/lesson.hpp"      // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"        // slide::T, Rx, Ry, Rz, S, product_text, max_abs_diff

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

// --order "TRS,RTS": two different orders of the letters T, R and S, written as products.
std::array<std::string, 2> parse_order(std::string_view text) {
  const std::string all(text);
  const size_t comma = all.find(',');
  const std::array<std::string, 2> orders = {all.substr(0, comma),
                                             comma == all.npos ? "" : all.substr(comma + 1)};
  for (std::string order : orders) {
    std::sort(order.begin(), order.end());
    if (order != "RST")
      throw hg::UsageError("--order: \"" + all +
                           "\" is not two orders of T, R, S (e.g. TRS,RTS)");
  }
  if (orders[0] == orders[1])
    throw hg::UsageError("--order: \"" + all + "\" names the same order twice");
  return orders;
}

}  // namespace

int main(int argc, char** argv) {
  glm::dvec3 t{2.2, 0, 1.2};                           // translation vector t, off the x axis
  double phi = 90;                                     // rotation angle φ, degrees
  std::string axis = "y";                              // the axis R turns about
  glm::dvec3 s{1.5, 1, 0.7};                           // scale factors s_x, s_y, s_z
  std::array<std::string, 2> orders = {"TRS", "RTS"};  // left, right

  hg::Lesson lesson(
      {.id = "05_composition",
       .title = {"Composition of transformations", "Transzformációk összefűzése"},
       .formula = {"T R S p = T(R(S p)),    in general  N M ≠ M N",
                   "T R S p = T(R(S p)),    általában  N M ≠ M N"},
       .summary = {"the same T, R, S multiplied in two orders, step by step",
                   "ugyanaz a T, R, S két sorrendben összeszorozva, lépésről lépésre"}});
  lesson.option("--t", "X,Y,Z", "translation vector t of T(t)", t, {-4, 4});
  lesson.option("--phi", "DEG", "rotation angle φ of R", phi, {-180, 180});
  lesson.option("--axis", "the axis R turns about (R = Rx, Ry or Rz)", axis, {"x", "y", "z"});
  lesson.option("--s", "X,Y,Z", "scale factors of S(s), each non-zero", s, {-3, 3});
  lesson.option("--order", "ABC,DEF",
                "two orders of T, R, S as products, left and right (default TRS,RTS)",
                [&](std::string_view text) { orders = parse_order(text); });
  lesson.check([&] {
    if (s.x == 0 || s.y == 0 || s.z == 0)
      throw hg::UsageError("--s: each factor must be non-zero");
  });

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    auto R_of = [&](double angle) {  // R(φ) about the chosen axis
      return axis == "x" ? slide::Rx(angle) : axis == "y" ? slide::Ry(angle) : slide::Rz(angle);
    };
    // The three matrices of the slide, each from its own slide.
    const glm::dmat4 T = slide::T(t), R = R_of(glm::radians(phi)), S = slide::S(s);
    // One factor, a fraction u of the way from I: what the animation applies step by step.
    auto factor = [&](char c, double u) {
      return c == 'T'   ? slide::T(u * t)
             : c == 'R' ? R_of(u * glm::radians(phi))
                        : slide::S(glm::dvec3(1) + u * (s - 1.0));
    };
    // The product after `steps` steps (2.5: two factors, then half of the third); the
    // rightmost letter acts first.
    auto product = [&](const std::string& order, double steps) {
      glm::dmat4 M(1.0);
      for (int k = 0; k < 3; ++k) M = factor(order[2 - k], std::clamp(steps - k, 0.0, 1.0)) * M;
      return M;
    };
    const double steps = 3 * frame.progress;  // the animation: S, R, T (or the given order)
    // The airplane's nose is the traced point; the camera keeps both orders' every step.
    const glm::dvec3 nose{0, 0, -0.9};
    const std::vector<glm::dvec3> box = hg::corners({-1, -0.4, -0.9}, {1, 0.5, 0.9});
    std::vector<glm::dvec3> seen = {{0, 1.7, 0}};
    for (const std::string& order : orders)
      for (int k = 0; k <= 12; ++k)
        for (const glm::dvec3& c : box)
          seen.push_back(slide::transform_point(product(order, 0.25 * k), c));
    auto views = frame.columns<2>();
    for (int v = 0; v < 2; ++v) {
      hg::View& view = views[v];
      const std::string& order = orders[v];
      const std::string which = " (" + order + ")";
      view.heading(hg::Text(slide::product_text(order)) + hg::Text{":  first ", ":  először "} +
                   order.substr(2, 1) + hg::Text{", then ", ", majd "} + order.substr(1, 1) +
                   hg::Text{", last ", ", végül "} + order.substr(0, 1));
      view.fit(seen, {.from = {4.5, 6.5, 4.0}, .fill = 0.95});
      view.ground(3.5);
      view.axes(1.6);
      // POI slide: M = the three matrices multiplied in this order, e.g. T R S, step by step
      const hg::Steps M = {order, [&](double k) { return product(order, k); }, steps};
      view.draw("nose path" + which, frame.mesh(hg::step_path(M, nose)), glm::dmat4(1.0),
                hg::color::white);
      view.label(nose, "p", hg::color::accent);
      hg::draw_steps(view, "airplane", hg::mesh::airplane(), M, nose, which);
    }
    frame.value("T", hg::json::rows(T));
    frame.value("R", hg::json::rows(R));
    frame.value("S", hg::json::rows(S));
    for (const std::string& order : orders)
      frame.matrix(order, slide::product_text(order) + " =", product(order, steps));
    frame.value("steps", steps);
    frame.note("t = " + hg::format_point(t) +
               ",  φ = " + hg::format_degrees(glm::radians(phi), 0) + "  (R" + axis + ")");
    frame.note("s = " + hg::format_point(s));
    // T R ≠ R T; erratum 2: about one axis rotations commute; the two orders shown compared.
    const double TR_RT = slide::max_abs_diff(T * R, R * T);
    const glm::dmat4 R_30 = R_of(glm::radians(30.0));
    const double R_R30 = slide::max_abs_diff(R * R_30, R_30 * R);
    frame.value("TR_RT_max_diff", TR_RT);
    frame.value("same_axis_max_diff", R_R30);
    const double apart = slide::max_abs_diff(product(orders[0], 3), product(orders[1], 3));
    frame.value("orders_max_diff", apart);  // left against right: 0 where they commute
    frame.note("max |" + slide::product_text(orders[0]) + " − " +
                   slide::product_text(orders[1]) + "| = " + hg::format_entry(apart) +
                   (apart < 1e-12 ? hg::Text{": the same", ": ugyanaz"} : hg::Text()),
               hg::color::accent);
    const bool shear = !slide::keeps_right_angles(slide::upper3x3(S * R));  // S after R
    for (const std::string& o : orders)
      if (shear && o.find('S') < o.find('R'))
        frame.note(slide::product_text(o) + hg::Text{": S after R shears", ": R után S nyír"});
    frame.note("R" + axis + "(φ) R" + axis + "(30°) = R" + axis + "(30°) R" + axis + "(φ):");
    frame.note(
        {"same axis: they commute (erratum 2)", "azonos tengely: felcserélhetők (2. hiba)"});
    frame.note(hg::Text{"max |difference| = ", "max |eltérés| = "} + hg::format_entry(R_R30),
               hg::color::muted);
  });
}
