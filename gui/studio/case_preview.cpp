#include "studio/case_preview.hpp"

#include "meshing/targets.hpp"
#include "studio/synthetic_run.hpp"

namespace si::studio {

si::Frame case_preview(const si::Case& c) {
  si::Frame f;
  if (c.target.kind != si::TargetKind::rigid_plate) {
    const si::ShellMesh m = si::meshing::make_target(c.target);
    si::ShellFrame s;
    s.x = m.x;
    s.y = m.y;
    s.z = m.z;
    s.quads = m.quads;
    s.eroded.assign(m.quads.size(), 0);
    f.shell = std::move(s);
  }
  f.grid = synthetic_grid(c, 0.0);
  return f;
}

} // namespace si::studio
