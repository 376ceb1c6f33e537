#pragma once
// Internals shared by the renderer and the plots (not part of the si_render API).
#include "render/renderer.hpp"

class vtkRenderWindow;

namespace si::render::detail {

/// The window's back buffer as RGBA, top row first (call after Render()).
Image grab(vtkRenderWindow* window);

} // namespace si::render::detail
