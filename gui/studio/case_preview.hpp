#pragma once
// What the case describes, before running: the target mesh from meshing/ and the projectile as
// its initial gelatin volume fraction, as a frame the results view can show.
#include "core/case.hpp"
#include "core/frame.hpp"

namespace si::studio {

/// Frame at t = 0: shell = the meshed target (none for a rigid plate), grid = a small grid
/// holding the projectile cylinder (sampled analytically; the solver meshes it with Gmsh).
si::Frame case_preview(const si::Case& c);

} // namespace si::studio
