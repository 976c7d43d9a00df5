// 01 Eltolás (Translation)
//
// Slide: T(t) = T(t_x, t_y, t_z) = | 1 0 0 t_x |      p' = T(t) p = (p_x + t_x,
//                                  | 0 1 0 t_y |                    p_y + t_y,
//                                  | 0 0 1 t_z |                    p_z + t_z, 1)
//                                  | 0 0 0  1  |      T(t)^-1 = T(-t)
// The picture: the grey ghost is the cube in object space, at the origin; the blue cube
// is the same cube drawn with T(t); the orange arrow is t itself. The animation slides t
// from 0 to --t, so the cube travels along the arrow while the matrix panel counts.
// Left out on purpose: rotation and scaling (lessons 02 and 03); the inverse is only
// printed, as T(-t), to be checked against the panel.
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"    // slide::T, the slide's matrix built row by row

int main(int argc, char** argv) {
  glm::dvec3 t{2.0, 1.0, -1.5};  // translation vector t, scene units

  hg::Lesson lesson({.id = "01_translation",
                     .title = {"Translation", "Eltolás"},
                     .formula = {"p′ = T(t) p = p + t,    T(t)⁻¹ = T(−t)"},
                     .summary = {"a cube moved by the translation matrix T(t)",
                                 "egy kocka, amelyet a T(t) eltolási mátrix mozgat el"}});
  lesson.option("--t", "X,Y,Z", "translation vector t", t, {-4, 4});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    const glm::dvec3 t_now = frame.progress * t;  // the animation runs t from 0 to --t
    const glm::dmat4 T = slide::T(t_now);         // POI slide: T(t)
    // One corner of the cube, before and after: p' = T(t) p = p + t. It is the corner that
    // faces back along t, so its way to p′ stays outside the moved cube.
    const glm::dvec3 p = -0.5 * glm::sign(t) + 0.5 * (glm::dvec3(1) - glm::abs(glm::sign(t)));
    const glm::dvec3 p_moved = slide::transform_point(T, p);
    // A direction (w = 0) has no position to move: T(t) v = v.
    const glm::dvec4 v{0, 1, 0, 0}, v_moved = T * v;  // POI slide: T(t) (v, 0) = (v, 0)

    // The axes with their names and the cube all the way to --t stay in the picture, the
    // same in every frame.
    std::vector<glm::dvec3> seen = {{1.9, 0, 0}, {0, 1.9, 0}, {0, 0, 1.9}};
    for (const glm::dvec3& corner : hg::corners(glm::dvec3(-0.5), glm::dvec3(0.5)))
      seen.insert(seen.end(), {corner, corner + t});
    frame.fit(seen);
    frame.ground();
    frame.axes();
    frame.ghost("cube (object space)", hg::mesh::cube(), glm::dmat4(1.0));
    frame.draw("cube", hg::mesh::cube(), T);
    frame.arrow("t", p, p_moved, hg::color::accent);  // the corner's way: the vector t
    frame.label(p + 0.5 * t_now, "t", hg::color::accent);
    frame.label(p, "p");
    frame.label(p_moved, "p′");

    frame.matrix("T", {"T(t) ="}, T);
    frame.matrix("T_inv", {"T(t)⁻¹ = T(−t) ="}, slide::T(-t_now));
    frame.note("p = " + hg::format_point(p));
    frame.note("p′ = T(t) p = " + hg::format_point(p_moved));
    frame.note({"a direction (w = 0) does not move:", "egy irány (w = 0) nem mozdul:"});
    frame.note("v = " + hg::format_vector(v));
    frame.note("T(t) v = " + hg::format_vector(v_moved));
  });
}
