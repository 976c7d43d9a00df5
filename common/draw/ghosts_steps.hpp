// A product of transforms shown step by step in one view, as it acts: right to left, one
// factor after another (T R S: S first, then R, then T). A grey ghost of the object after
// each finished step but the last, labelled with the product so far (S, R S); the object
// with the product up to now, labelled with the whole product once every step is done;
// and the path of one of its points through the steps, in orange. Each label names the
// place that point has reached: ghosts that share a centre (S and R S, both about the
// origin) are told apart by where their traced points lie.
#pragma once

#include "draw/view.hpp"

#include <functional>
#include <string>

namespace hg {

struct Steps {
  std::string factors;  // one letter per factor, as the product is written: "TRS"
  // The product after `steps` steps, 0 to factors.size(): 2.5 is two factors, then half
  // of the third (each grown from I).
  std::function<glm::dmat4(double steps)> product;
  double done;  // the steps done now
};

// The way of `point` (object space) under the product from 0 steps to steps.done: a thin
// tube of 24 pieces a step, to draw with the identity.
Mesh step_path(const Steps& steps, glm::dvec3 point);

// The ghosts and the object: ghost k is named with the product after k steps and
// `suffix` ("R S (TRS)"), the object `name` + suffix; each labelled at `point` (object
// space, the point step_path traces) as that step has moved it.
void draw_steps(View& view, const std::string& name, const Mesh& mesh, const Steps& steps,
                glm::dvec3 point, const std::string& suffix = "");

}  // namespace hg
