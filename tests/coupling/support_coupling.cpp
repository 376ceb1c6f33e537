#include "support_coupling.hpp"

#include <cmath>

namespace si::coupling::test {

Rig make_rig(const RigParams& p) {
  Rig s;
  const double h = p.cell_m;
  GridSpec g;
  const int nl = static_cast<int>(std::lround(p.half_width_m / h));
  const int kb = static_cast<int>(std::lround(p.below_m / h));
  const int ka = static_cast<int>(std::lround(p.above_m / h));
  g.cells = {2 * nl, 2 * nl, kb + ka};
  g.spacing = {h, h, h};
  g.origin = {-nl * h, -nl * h, -kb * h};
  const euler::MaterialModel gel = euler::hugoniot_material("gelatin", p.rho0, p.c0, p.s_hugoniot);
  std::array<euler::FaceBc, 6> bc;
  bc.fill(euler::FaceBc::outflow);
  s.euler = std::make_unique<euler::EulerSolver>(
      g, std::vector<euler::MaterialModel>{gel, euler::void_material()}, bc);
  const auto frac =
      p.sphere ? euler::sphere_fractions(g, {0, 0, p.standoff_m + p.radius_m}, p.radius_m, 4)
               : euler::cylinder_fractions(g, 0, 0, p.radius_m, p.standoff_m,
                                           p.standoff_m + p.length_m, 4);
  for (std::size_t c = 0; c < frac.size(); ++c)
    if (frac[c] > 1e-12) s.euler->set_material(c, 0, std::min(1.0, frac[c]), p.rho0, 0.0);
  s.euler->fill_void();
  s.euler->set_velocity_where_mass(0, 0, -p.velocity_m_s);
  s.euler->initialise();
  s.projectile_mass = s.euler->total_mass(0);

  const double w = p.half_width_m;
  ShellMesh mesh =
      shell::structured_rectangle(-w, -w, 2 * w, 2 * w, p.plate_elements, p.plate_elements);
  shell::ShellSection sec;
  sec.thickness_m = p.plate_thickness_m;
  sec.layer_angles_deg = {0, 0, 0};
  shell::ShellMaterial mat;
  mat.kind = shell::MaterialKind::elastic;
  mat.elastic = shell::ElasticMaterial::isotropic(p.plate_E, 0.3, p.plate_density);
  mat.elastic.erosion_strain = p.erosion_strain;
  s.shell = std::make_unique<shell::ShellSolver>(mesh, sec, mat);
  const auto* all = mesh.find_set("edge_all");
  if (p.fixed_edges) s.shell->fix("edge_all", all->nodes, shell::dof_all);
  if (p.spring_yield_N > 0) {
    SpringConfig springs;
    springs.stiffness_N_m = p.spring_stiffness_N_m;
    springs.yield_force_N = p.spring_yield_N;
    springs.directions = "xyz";
    s.shell->add_springs("edge_springs", all->nodes, springs);
  }
  s.stepper = std::make_unique<CoupledStepper>(*s.euler, *s.shell, p.coupling);
  return s;
}

double mass_below(const euler::EulerSolver& e, double cell_m) {
  const GridSpec& g = e.grid();
  double m = 0;
  for (int k = 0; k < g.cells[2]; ++k) {
    const double zc = g.origin[2] + (k + 0.5) * g.spacing[2];
    if (zc >= -cell_m) continue;
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) m += e.mass(0)[g.index(i, j, k)];
  }
  return m;
}

} // namespace si::coupling::test
