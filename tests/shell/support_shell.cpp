#include "support_shell.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace si::shell::test {

ShellSection single_layer(double h, int points) {
  ShellSection s;
  s.thickness_m = h;
  s.layer_angles_deg = {0.0};
  s.points = points;
  return s;
}

ShellMaterial isotropic(double E, double nu, double rho) {
  ShellMaterial m;
  m.elastic = ElasticMaterial::isotropic(E, nu, rho);
  return m;
}

std::pair<double, double> clamped_plate_pressure_alpha(int n) {
  // Mass damping near critical for the first mode, load ramped over one period, 5 periods.
  const double a = 1.0, h = 0.01, E = 2.0e11, nu = 0.3, rho = 7800.0, q = 150.0;
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double omega1 = 35.99 * std::sqrt(D / (rho * h));
  ShellMesh mesh = structured_rectangle(0, 0, a, a, n, n);
  ShellOptions opt;
  opt.mass_damping_per_s = 2.0 * omega1;
  ShellSolver s(mesh, single_layer(h, 2), isotropic(E, nu, rho), opt);
  s.fix("edges", mesh.find_set("edge_all")->nodes, dof_all);
  PressureLoad p;
  p.magnitude_Pa = q;
  p.rise_time_s = 2 * std::numbers::pi / omega1;
  s.add_pressure(p);
  s.run_until(5 * p.rise_time_s);
  const int centre = n / 2 + (n / 2) * (n + 1);
  const double w = -(s.state().z()[centre] - s.initial_z()[centre]);
  const Energies e = s.energies();
  return {w * D / (q * a * a * a * a), e.hourglass / e.internal};
}

std::pair<double, double> pinched_cylinder(int n) {
  // Octant: phi in [0, 90 deg] from the loaded generator, y from the loaded section (y = 0) to a
  // diaphragm (y = L/2). Symmetry planes x = 0 (phi = 0), z = -R (phi = 90 deg), y = 0.
  ShellMesh mesh = roof_mesh(300.0, 300.0, 90.0, n, n);
  ShellOptions opt;
  opt.kinetic_damping = true;
  ShellSolver s(mesh, single_layer(3.0, 2), isotropic(3e6, 0.3, 1.0), opt);
  s.fix("phi0", mesh.find_set("crown")->nodes, dof_x | dof_ry | dof_rz);
  s.fix("phi90", mesh.find_set("free_edge")->nodes, dof_z | dof_rx | dof_ry);
  s.fix("midspan", mesh.find_set("midspan")->nodes, dof_y | dof_rx | dof_rz);
  s.fix("diaphragm", mesh.find_set("diaphragm")->nodes, dof_x | dof_z);
  s.add_nodal_force(0, {0.0, 0.0, -0.25}); // a quarter of the unit load, radially inwards
  double last = 0;
  for (int block = 0; block < 2000; ++block) {
    for (int i = 0; i < 500; ++i) s.step();
    const double w = -(s.state().z()[0] - s.initial_z()[0]);
    if (block > 5 && std::abs(w - last) < 1e-6 * std::abs(w)) break;
    last = w;
  }
  const Energies e = s.energies();
  return {-(s.state().z()[0] - s.initial_z()[0]), e.hourglass / e.internal};
}

ShellMesh patch_mesh() {
  ShellMesh m;
  m.x = {0.0, 0.24, 0.24, 0.0, 0.04, 0.18, 0.16, 0.08};
  m.y = {0.0, 0.0, 0.12, 0.12, 0.02, 0.03, 0.08, 0.08};
  m.z.assign(8, 0.0);
  m.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  m.fibre.assign(5, {1.0, 0.0, 0.0});
  m.node_sets = {{"boundary", {0, 1, 2, 3}}, {"interior", {4, 5, 6, 7}}};
  return m;
}

ShellMesh roof_mesh(double radius, double length, double angle_deg, int n_arc, int n_axial) {
  ShellMesh m;
  const double a = angle_deg * std::numbers::pi / 180.0;
  const int na = n_arc + 1;
  NodeSet crown{"crown", {}}, edge{"free_edge", {}}, mid{"midspan", {}}, dia{"diaphragm", {}};
  for (int j = 0; j <= n_axial; ++j)
    for (int i = 0; i <= n_arc; ++i) {
      const double phi = a * i / n_arc;
      m.x.push_back(radius * std::sin(phi));
      m.y.push_back(length * j / n_axial);
      m.z.push_back(radius * (std::cos(phi) - 1.0));
      const int n = i + j * na;
      if (i == 0) crown.nodes.push_back(n);
      if (i == n_arc) edge.nodes.push_back(n);
      if (j == 0) mid.nodes.push_back(n);
      if (j == n_axial) dia.nodes.push_back(n);
    }
  for (int j = 0; j < n_axial; ++j)
    for (int i = 0; i < n_arc; ++i) {
      const int n = i + j * na;
      m.quads.push_back({n, n + 1, n + 1 + na, n + na});
      m.fibre.push_back({0.0, 1.0, 0.0});
    }
  m.node_sets = {crown, edge, mid, dia};
  return m;
}

std::array<double, 6> global_resultants(const ShellSolver& s, std::size_t e) {
  // e1 as the solver defines it: the mean of edges 0-1 and 3-2, in the element plane.
  const auto& q = s.quads()[e];
  const double ex =
      s.state().x()[q[1]] - s.state().x()[q[0]] + s.state().x()[q[2]] - s.state().x()[q[3]];
  const double ey =
      s.state().y()[q[1]] - s.state().y()[q[0]] + s.state().y()[q[2]] - s.state().y()[q[3]];
  const double l = std::hypot(ex, ey), c = ex / l, sn = ey / l;
  std::array<double, 6> out{};
  for (int part = 0; part < 2; ++part) {
    const double* r = &s.state().resultants()[8 * e + 3 * part];
    const double xx = r[0], yy = r[1], xy = r[2];
    out[3 * part] = c * c * xx + sn * sn * yy - 2 * c * sn * xy;
    out[3 * part + 1] = sn * sn * xx + c * c * yy + 2 * c * sn * xy;
    out[3 * part + 2] = c * sn * (xx - yy) + (c * c - sn * sn) * xy;
  }
  return out;
}

double mean_period(const std::vector<double>& t, const std::vector<double>& s) {
  std::vector<double> cross;
  for (std::size_t i = 1; i < s.size(); ++i)
    if ((s[i - 1] < 0.0) != (s[i] < 0.0))
      cross.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-s[i - 1]) / (s[i] - s[i - 1]));
  if (cross.size() < 2) throw std::runtime_error("mean_period: fewer than two crossings");
  return 2.0 * (cross.back() - cross.front()) / (cross.size() - 1);
}

NodeArrays nodes_of(const ShellSolver& s) {
  const ShellState& st = s.state();
  const auto copy = [](std::span<const double> v) {
    return std::vector<double>(v.begin(), v.end());
  };
  return {copy(st.x()),  copy(st.y()),  copy(st.z()),  copy(st.vx()), copy(st.vy()),
          copy(st.vz()), copy(st.wx()), copy(st.wy()), copy(st.wz())};
}

void put_nodes(ShellSolver& s, const NodeArrays& a) {
  s.set_positions(a.x, a.y, a.z);
  s.set_velocity(a.vx, a.vy, a.vz);
  s.set_angular_velocity(a.wx, a.wy, a.wz);
}

/// A fabric plate on elastic-plastic edge springs under a strong central pressure: damage,
/// failed points, eroded elements and slipping springs within a few hundred steps.
ShellSolver& damaged_plate(std::unique_ptr<ShellSolver>& keep, bool nonlocal) {
  ShellMesh mesh = structured_rectangle(-0.05, -0.05, 0.1, 0.1, 16, 16);
  ShellSection sec;
  sec.thickness_m = 0.0032;
  sec.layer_angles_deg = {0, 60, -60};
  ShellMaterial mat;
  mat.kind = MaterialKind::fabric58;
  mat.fabric.erods = 0.06;
  ShellOptions opt;
  opt.threads = 2;
  opt.parallel_min = 0; // the threaded paths too
  opt.mass_damping_per_s = 50.0;
  if (nonlocal) opt.nonlocal_radius_m = 0.01;
  keep = std::make_unique<ShellSolver>(mesh, sec, mat, opt);
  ShellSolver& s = *keep;
  SpringConfig springs;
  springs.stiffness_N_m = 2.0e6;
  springs.yield_force_N = 200.0;
  s.add_springs("edge_all", mesh.find_set("edge_all")->nodes, springs);
  s.fix("corner", std::vector<int>{0}, dof_rotations);
  PressureLoad p;
  p.magnitude_Pa = 3.0e8;
  p.radius_m = 0.02;
  p.rise_time_s = 1e-5;
  s.add_pressure(p);
  return s;
}

} // namespace si::shell::test
