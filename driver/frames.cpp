#include "driver/frames.hpp"

namespace si::driver {

GridFrame euler_grid_frame(const euler::EulerSolver& s) {
  GridFrame g;
  g.cells = s.grid().cells;
  g.origin = s.grid().origin;
  g.spacing = s.grid().spacing;
  const std::size_t nc = s.grid().num_cells();
  const double v0 = s.cell_volume();
  for (int m = 0; m < s.num_materials(); ++m) {
    FieldArray f{"vf_" + s.materials()[m].name, "1", 1, std::vector<double>(nc)};
    for (std::size_t c = 0; c < nc; ++c) f.values[c] = s.volume(m)[c] / v0;
    g.cell_fields.push_back(std::move(f));
  }
  FieldArray rho{"density", "kg/m^3", 1, std::vector<double>(nc, 0.0)};
  for (int m = 0; m < s.num_materials(); ++m)
    for (std::size_t c = 0; c < nc; ++c) rho.values[c] += s.mass(m)[c] / v0;
  g.cell_fields.push_back(std::move(rho));
  g.cell_fields.push_back({"pressure", "Pa", 1, {s.pressure().begin(), s.pressure().end()}});
  const std::size_t nn = s.num_nodes();
  FieldArray vel{"velocity", "m/s", 3, std::vector<double>(3 * nn)};
  for (std::size_t n = 0; n < nn; ++n)
    for (int d = 0; d < 3; ++d) vel.values[3 * n + d] = s.velocity(d)[n];
  g.point_fields.push_back(std::move(vel));
  return g;
}

std::shared_ptr<Frame> rigid_plate_frame(const euler::EulerSolver& s, double t_shift) {
  auto fr = std::make_shared<Frame>();
  fr->time = s.time() - t_shift;
  fr->cycle = s.cycle();
  fr->grid = euler_grid_frame(s);
  return fr;
}

std::shared_ptr<Frame> coupled_frame(const CoupledModel& m) {
  auto fr = std::make_shared<Frame>();
  fr->time = m.stepper->time();
  fr->cycle = m.stepper->cycle();
  ShellFrame sf;
  m.shell->fill_frame(sf);
  fr->shell = std::move(sf);
  fr->grid = euler_grid_frame(*m.euler);
  return fr;
}

} // namespace si::driver
