// The stock meshes the lessons share: built once, on first use.
#pragma once

#include "draw/mesh.hpp"

namespace hg::mesh {

const Mesh& cube();      // the unit cube [-0.5, 0.5]^3, one soft colour
const Mesh& arrow();     // +y from 0 to 1: shaft and head
const Mesh& airplane();  // nose at -z, wings along x, fin up +y: orientation at a glance
const Mesh& sphere();    // unit sphere

}  // namespace hg::mesh
