// A point of the slide drawn as a small sphere, with its name beside it: a vertex followed
// through the spaces, a control point.
#pragma once

#include "base/text.hpp"
#include "draw/view.hpp"

#include <string>

namespace hg {

// The unit sphere scaled to `radius` at `at`, a lesson object `name` in the JSON; with a
// label, the label beside it (View::label: it finds its own place around the point).
void dot(View& view, const std::string& name, glm::dvec3 at, double radius, glm::vec3 colour,
         const Text& label = {});

}  // namespace hg
