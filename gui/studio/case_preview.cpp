#include "studio/case_preview.hpp"

#include "driver/run.hpp"
#include "meshing/targets.hpp"

namespace si::studio {

si::Frame case_preview(const si::Case& c) {
  si::Frame f;
  // The grid the run will use (the driver's own sizing) and the projectile in it as the run
  // places it (analytic 4^3 sub-sampling of the cylinder, not the Gmsh mesh).
  const bool rigid = c.target.kind == si::TargetKind::rigid_plate;
  const si::GridSpec g =
      rigid ? si::driver::make_rigid_plate_model(c).grid : si::driver::coupled_grid(c);
  si::Case placed = c;
  if (rigid) placed.projectile.standoff_m = si::driver::clear_standoff_m(c);
  if (!rigid) {
    const si::ShellMesh m = si::meshing::make_target(c.target, c.euler.symmetry);
    si::ShellFrame s;
    s.x = m.x;
    s.y = m.y;
    s.z = m.z;
    s.quads = m.quads;
    s.eroded.assign(m.quads.size(), 0);
    f.shell = std::move(s);
  }
  si::GridFrame gf;
  gf.cells = g.cells;
  gf.origin = g.origin;
  gf.spacing = g.spacing;
  gf.cell_fields.push_back(
      {"vf_gelatin", "1", 1, si::driver::projectile_fractions(placed, g, false)});
  f.grid = std::move(gf);
  return f;
}

} // namespace si::studio
