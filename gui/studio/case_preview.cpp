#include "studio/case_preview.hpp"

#include "driver/coupled_run.hpp"
#include "driver/run_case.hpp"
#include "meshing/targets.hpp"

#include <cmath>

namespace si::studio {

si::Frame case_preview(const si::Case& c) {
  si::Frame f;
  // The grid the run will use (the driver's own sizing), with the projectile marked by its
  // cells' centres: a preview, not the run's sub-sampled volume fractions.
  const bool rigid = c.target.kind == si::TargetKind::rigid_plate;
  const si::GridSpec g =
      rigid ? si::driver::make_rigid_plate_model(c).grid : si::driver::coupled_grid(c);
  const double nose = rigid ? si::driver::clear_standoff_m(c) : c.projectile.standoff_m;
  const double ax = rigid ? 0.0 : c.projectile.aim_point_m[0];
  const double ay = rigid ? 0.0 : c.projectile.aim_point_m[1];
  if (!rigid) {
    const si::ShellMesh m = si::meshing::make_target(c.target);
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
  const double r = 0.5 * c.projectile.diameter_m, h = g.spacing[0];
  si::FieldArray vf{"vf_gelatin", "1", 1, {}};
  vf.values.reserve(g.num_cells());
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        const double x = g.origin[0] + (i + 0.5) * h, y = g.origin[1] + (j + 0.5) * h;
        const double z = g.origin[2] + (k + 0.5) * h;
        const bool in =
            std::hypot(x - ax, y - ay) < r && z > nose && z < nose + c.projectile.length_m;
        vf.values.push_back(in ? 1.0 : 0.0);
      }
  gf.cell_fields.push_back(std::move(vf));
  f.grid = std::move(gf);
  return f;
}

} // namespace si::studio
