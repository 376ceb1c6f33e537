#include "shell/shell_solver.hpp"

#include "core/error.hpp"
#include "shell/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <omp.h>
#include <stdexcept>

namespace si::shell {

using detail::cross;
using detail::dot3;

namespace {

constexpr double kHg[4] = {1.0, -1.0, 1.0, -1.0}; // hourglass base vector

/// Scratch of one element between the strain pass and the force pass of a chunk.
struct ElemScratch {
  double e1[3], e2[3], e3[3];
  double b1[4], b2[4], g[4]; // shape-function derivatives, hourglass shape vector
  double xl[4], yl[4];       // local in-plane node coordinates
  double area;               // in-plane (projected) area, m^2
  double area_true;          // |r31 x r42| / 2
  double lmax;               // longest edge, m
  double v[4][6];            // nodal velocities (translations, rotations), global
  double dehg;               // hourglass energy increment, J
};

/// Elastic orthotropic plane stress in material axes; erosion by effective strain.
void elastic_points(const ElasticMaterial& m, std::size_t n, const double* e11, const double* e22,
                    const double* g12, double* s11, double* s22, double* s12,
                    std::uint8_t* failed) {
  const double nuba = m.prba, nuab = m.prba * m.ea / m.eb;
  const double d = 1.0 - nuab * nuba;
  const double q11 = m.ea / d, q22 = m.eb / d, q12 = nuba * m.ea / d, q66 = m.gab;
  const double ero2 = m.erosion_strain * m.erosion_strain;
  for (std::size_t i = 0; i < n; ++i) {
    if (ero2 > 0.0) {
      const double e12 = 0.5 * g12[i];
      const double eff2 =
          (4.0 / 3.0) * (e11[i] * e11[i] + e22[i] * e22[i] + e11[i] * e22[i] + e12 * e12);
      if (eff2 > ero2) failed[i] = 1;
    }
    const double alive = failed[i] ? 0.0 : 1.0;
    s11[i] = alive * (q11 * e11[i] + q12 * e22[i]);
    s22[i] = alive * (q12 * e11[i] + q22 * e22[i]);
    s12[i] = alive * q66 * g12[i];
  }
}

double pressure_at(const PressureLoad& p, double t, const double* xc) {
  double f = p.magnitude_Pa;
  if (p.rise_time_s > 0.0) f *= std::min(1.0, t / p.rise_time_s);
  if (p.decay_time_s > 0.0) f *= std::exp(-std::max(0.0, t - p.rise_time_s) / p.decay_time_s);
  if (p.radius_m > 0.0) {
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = xc[k] - (p.centre_m[k] + p.centre_velocity_m_s[k] * t);
      r2 += d * d;
    }
    if (r2 > p.radius_m * p.radius_m) return 0.0;
  }
  return f;
}

double curve_value(const std::vector<std::pair<double, double>>& c, double t) {
  if (c.empty()) return 1.0;
  if (t <= c.front().first) return c.front().second;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (t <= c[i].first) {
      const double s = (t - c[i - 1].first) / (c[i].first - c[i - 1].first);
      return c[i - 1].second + s * (c[i].second - c[i - 1].second);
    }
  return c.back().second;
}

/// Mean of the curve over [t0, t1] (exact for the piecewise-linear curve): a prescribed
/// velocity then integrates to exactly the prescribed displacement whatever the step.
double curve_mean(const std::vector<std::pair<double, double>>& c, double t0, double t1) {
  if (c.empty()) return 1.0;
  if (!(t1 > t0)) return curve_value(c, t0);
  std::vector<double> ts{t0};
  for (const auto& p : c)
    if (p.first > t0 && p.first < t1) ts.push_back(p.first);
  ts.push_back(t1);
  double integral = 0.0;
  for (std::size_t i = 1; i < ts.size(); ++i)
    integral += 0.5 * (curve_value(c, ts[i - 1]) + curve_value(c, ts[i])) * (ts[i] - ts[i - 1]);
  return integral / (t1 - t0);
}

} // namespace

ElasticMaterial ElasticMaterial::isotropic(double e_Pa, double nu, double rho_kg_m3) {
  ElasticMaterial m;
  m.density_kg_m3 = rho_kg_m3;
  m.ea = m.eb = e_Pa;
  m.prba = nu;
  m.gab = m.gbc = m.gca = e_Pa / (2.0 * (1.0 + nu));
  return m;
}

ShellSection section_from(const TargetConfig& target) {
  ShellSection s;
  s.thickness_m = target.thickness_m;
  s.layer_angles_deg = target.layer_angles_deg;
  if (s.layer_angles_deg.empty()) s.layer_angles_deg.assign(std::max(1, target.layers), 0.0);
  s.points = static_cast<int>(s.layer_angles_deg.size());
  return s;
}

ShellMaterial material_from(const TargetConfig& target) {
  ShellMaterial m;
  m.kind = MaterialKind::fabric58;
  m.fabric = target.resolved;
  return m;
}

void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p1 = z, p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[n - 1 - i] = z; // ascending
    w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

ShellMesh structured_rectangle(double x0, double y0, double lx, double ly, int nx, int ny) {
  ShellMesh m;
  const int nnx = nx + 1;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      m.x.push_back(x0 + lx * i / nx);
      m.y.push_back(y0 + ly * j / ny);
      m.z.push_back(0.0);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = i + j * nnx;
      m.quads.push_back({a, a + 1, a + 1 + nnx, a + nnx});
      m.fibre.push_back({1.0, 0.0, 0.0});
    }
  NodeSet xmin{"edge_xmin", {}}, xmax{"edge_xmax", {}}, ymin{"edge_ymin", {}},
      ymax{"edge_ymax", {}}, all{"edge_all", {}};
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int a = i + j * nnx;
      if (i == 0) xmin.nodes.push_back(a);
      if (i == nx) xmax.nodes.push_back(a);
      if (j == 0) ymin.nodes.push_back(a);
      if (j == ny) ymax.nodes.push_back(a);
      if (i == 0 || i == nx || j == 0 || j == ny) all.nodes.push_back(a);
    }
  m.node_sets = {xmin, xmax, ymin, ymax, all};
  return m;
}

ShellSolver::ShellSolver(const ShellMesh& mesh, const ShellSection& section,
                         const ShellMaterial& material, const ShellOptions& options)
    : section_(section), material_(material), options_(options) {
  const std::size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  if (ne == 0) throw InputError("", 0, "mesh", "shell mesh has no elements");
  if (!(section.thickness_m > 0.0))
    throw InputError("", 0, "thickness_m", "shell thickness must be > 0");
  if (section.layer_angles_deg.empty())
    throw InputError("", 0, "layer_angles_deg", "at least one layer is needed");
  if (options.chunk < 1) throw InputError("", 0, "chunk", "chunk must be >= 1");
  for (const auto& q : mesh.quads)
    for (int n : q)
      if (n < 0 || static_cast<std::size_t>(n) >= nn)
        throw InputError("", 0, "quads", "node index out of range");

  // Material constants: wave speed for the step, moduli for hourglass and transverse shear.
  double rho = 0.0;
  if (material.kind == MaterialKind::elastic) {
    const auto& m = material.elastic;
    if (!(m.ea > 0 && m.eb > 0 && m.gab > 0 && m.gbc > 0 && m.gca > 0 && m.density_kg_m3 > 0))
      throw InputError("", 0, "material", "elastic moduli and density must be > 0");
    const double nuab = m.prba * m.ea / m.eb;
    if (!(nuab * m.prba < 1.0))
      throw InputError("", 0, "prba", "nu_ab nu_ba must be < 1 (positive-definite stiffness)");
    rho = m.density_kg_m3;
    const double d = 1.0 - nuab * m.prba;
    e_max_ = std::max(m.ea, m.eb) / d;
    wave_speed_ = std::sqrt(e_max_ / rho);
    shear_g13_ = m.gca;
    shear_g23_ = m.gbc;
  } else {
    fabric_model_ = prepare_fabric58(material.fabric);
    const auto& c = material.fabric;
    rho = c.density_kg_m3;
    wave_speed_ = fabric58_wave_speed(fabric_model_);
    e_max_ = wave_speed_ * wave_speed_ * rho;
    shear_g13_ = c.gca;
    shear_g23_ = c.gbc;
    if (options_.erosion_min_dt_s <= 0.0) options_.erosion_min_dt_s = c.tsize;
  }
  g_max_ = std::max(shear_g13_, shear_g23_);

  // Through-thickness rule.
  const int nl = static_cast<int>(section.layer_angles_deg.size());
  npt_ = section.points > 0 ? section.points : nl;
  if (section.rule == ThicknessRule::gauss) {
    gauss_legendre(npt_, zeta_, weight_);
  } else {
    if (npt_ != nl) throw InputError("", 0, "points", "layer_midpoints needs one point per layer");
    zeta_.resize(npt_);
    weight_.assign(npt_, 2.0 / npt_);
    for (int k = 0; k < npt_; ++k) zeta_[k] = -1.0 + (2.0 * k + 1.0) / npt_;
  }
  for (int k = 0; k < npt_; ++k) {
    const int layer = std::clamp(static_cast<int>((zeta_[k] + 1.0) * 0.5 * nl), 0, nl - 1);
    const double a = 2.0 * section.layer_angles_deg[layer] * std::numbers::pi / 180.0;
    cos2a_.push_back(std::cos(a));
    sin2a_.push_back(std::sin(a));
  }

  // Nodes.
  nx_ = x0_ = mesh.x;
  ny_ = y0_ = mesh.y;
  nz_ = z0_ = mesh.z;
  vx_.assign(nn, 0.0), vy_.assign(nn, 0.0), vz_.assign(nn, 0.0);
  wx_.assign(nn, 0.0), wy_.assign(nn, 0.0), wz_.assign(nn, 0.0);
  mass_.assign(nn, 0.0), inertia_.assign(nn, 0.0);
  fint_.assign(6 * nn, 0.0), fext_.assign(3 * nn, 0.0), fspr_.assign(3 * nn, 0.0);
  reaction_.assign(3 * nn, 0.0);
  dof_mask_.assign(nn, 0u);

  // Elements: fibre angle in the initial frame, lumped mass and rotational inertia.
  quads_ = mesh.quads;
  cos2f_.assign(ne, 1.0), sin2f_.assign(ne, 0.0);
  efor_.assign(24 * ne, 0.0), eext_.assign(12 * ne, 0.0), res_.assign(8 * ne, 0.0);
  hgq_.assign(5 * ne, 0.0), gam_.assign(2 * ne, 0.0);
  eint_.assign(ne, 0.0), ehg_.assign(ne, 0.0), wext_.assign(ne, 0.0), dte_.assign(ne, 0.0);
  eroded_.assign(ne, 0);
  const double h = section.thickness_m;
  std::vector<double> size0(ne); // characteristic length sqrt(A0): the fabric's crack band
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& q = quads_[e];
    double p[4][3];
    for (int i = 0; i < 4; ++i) p[i][0] = nx_[q[i]], p[i][1] = ny_[q[i]], p[i][2] = nz_[q[i]];
    double r31[3], r42[3], e3[3], s1[3];
    for (int k = 0; k < 3; ++k) {
      r31[k] = p[2][k] - p[0][k];
      r42[k] = p[3][k] - p[1][k];
      s1[k] = p[1][k] - p[0][k] + p[2][k] - p[3][k];
    }
    cross(r31, r42, e3);
    const double n2 = std::sqrt(dot3(e3, e3));
    if (!(n2 > 0.0)) throw InputError("", 0, "quads", "degenerate element " + std::to_string(e));
    const double area = 0.5 * n2;
    size0[e] = std::sqrt(area);
    for (double& c : e3) c /= n2;
    const double s13 = dot3(s1, e3);
    double e1[3] = {s1[0] - s13 * e3[0], s1[1] - s13 * e3[1], s1[2] - s13 * e3[2]}, e2[3];
    const double l1 = std::sqrt(dot3(e1, e1));
    for (double& c : e1) c /= l1;
    cross(e3, e1, e2);
    if (e < mesh.fibre.size()) {
      const auto& f = mesh.fibre[e];
      const double phi = std::atan2(dot3(f.data(), e2), dot3(f.data(), e1));
      cos2f_[e] = std::cos(2.0 * phi);
      sin2f_[e] = std::sin(2.0 * phi);
    }
    const double m4 = 0.25 * rho * h * area;
    // Rotational inertia scaled so that rotations never govern the step (docs/shell.md).
    const double alpha = std::max(h * h / 12.0, area / 8.0);
    for (int i = 0; i < 4; ++i) {
      mass_[q[i]] += m4;
      inertia_[q[i]] += m4 * alpha;
    }
  }

  // Node -> element corner adjacency, in element order (a fixed gather order).
  node_ptr_.assign(nn + 1, 0);
  for (const auto& q : quads_)
    for (int n : q) ++node_ptr_[n + 1];
  for (std::size_t i = 0; i < nn; ++i) node_ptr_[i + 1] += node_ptr_[i];
  node_slot_.resize(node_ptr_[nn]);
  std::vector<int> fill(node_ptr_.begin(), node_ptr_.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)
    for (int i = 0; i < 4; ++i) node_slot_[fill[quads_[e][i]]++] = static_cast<int>(4 * e + i);

  init_points(size0);
  compute_forces(0.0); // critical steps of the initial geometry
}

void ShellSolver::fix(const std::string& name, std::span<const int> nodes, unsigned mask) {
  prescribe_velocity(name, nodes, mask, {0, 0, 0, 0, 0, 0});
}

void ShellSolver::prescribe_velocity(const std::string& name, std::span<const int> nodes,
                                     unsigned mask, std::array<double, 6> value,
                                     std::vector<std::pair<double, double>> curve) {
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (!(curve[i].first > curve[i - 1].first))
      throw InputError("", 0, name, "velocity curve times must increase");
  FixSet s{name, {nodes.begin(), nodes.end()}, mask & dof_all, value, std::move(curve)};
  for (int n : s.nodes) {
    if (n < 0 || static_cast<std::size_t>(n) >= nx_.size())
      throw InputError("", 0, name, "node index out of range");
    dof_mask_[n] |= s.mask;
    fixed_nodes_.push_back(n);
  }
  std::sort(fixed_nodes_.begin(), fixed_nodes_.end());
  fixed_nodes_.erase(std::unique(fixed_nodes_.begin(), fixed_nodes_.end()), fixed_nodes_.end());
  fixes_.push_back(std::move(s));
}

void ShellSolver::add_pressure(const PressureLoad& load) {
  pressures_.push_back(load);
  compute_forces(0.0);
}

void ShellSolver::add_nodal_force(int node, std::array<double, 3> force_N, double rise_time_s) {
  if (node < 0 || static_cast<std::size_t>(node) >= nx_.size())
    throw InputError("", 0, "nodal_force", "node index out of range");
  nodal_forces_.push_back({node, force_N, rise_time_s});
  apply_nodal_forces();
}

void ShellSolver::apply_nodal_forces() {
  for (const auto& f : nodal_forces_) {
    const double r = f.rise > 0.0 ? std::min(1.0, time_ / f.rise) : 1.0;
    for (int k = 0; k < 3; ++k) fext_[3 * f.node + k] += r * f.f[k];
  }
}

void ShellSolver::set_velocity(std::span<const double> vx, std::span<const double> vy,
                               std::span<const double> vz) {
  if (vx.size() != nx_.size() || vy.size() != nx_.size() || vz.size() != nx_.size())
    throw std::invalid_argument("set_velocity: one value per node");
  vx_.assign(vx.begin(), vx.end());
  vy_.assign(vy.begin(), vy.end());
  vz_.assign(vz.begin(), vz.end());
}

void ShellSolver::compute_forces(double dt) {
  const std::size_t ne = quads_.size();
  const std::size_t chunk = static_cast<std::size_t>(options_.chunk);
  const long long nchunks = static_cast<long long>((ne + chunk - 1) / chunk);
  const int npt = npt_;
  const double h = section_.thickness_m, hw = 0.5 * h;
  const double ks = section_.shear_factor;
  const auto& hg = options_.hourglass;
  const double cm_fac = hg.membrane * e_max_ * h / 8.0;
  const double cb_fac = hg.bending * e_max_ * h * h * h / 192.0;
  const double cw_fac = hg.warp * ks * g_max_ * h / 6.0; // x A B.B: transverse-shear scale
  const double g13s = 0.5 * (shear_g13_ + shear_g23_), g13d = 0.5 * (shear_g13_ - shear_g23_);
  const bool fabric = material_.kind == MaterialKind::fabric58;
  std::uint8_t* failed = fabric ? fabric_state_.failed.data() : pfailed_.data();
  const double min_dt = options_.erosion_min_dt_s;
  const double t = time_;
  const bool loads = !pressures_.empty();
  const int nthreads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  const std::size_t parallel_min = static_cast<std::size_t>(std::max(0, options_.parallel_min));
  double dtmin = std::numeric_limits<double>::infinity();
  long long bad = -1;

#pragma omp parallel num_threads(nthreads) if (ne >= parallel_min) reduction(min                   \
                                                                             : dtmin)              \
    reduction(max                                                                                  \
              : bad)
  {
    std::vector<ElemScratch> es(chunk);
    std::vector<double> buf(8 * chunk * npt);
    double* m11 = buf.data();
    double* m22 = m11 + chunk * npt;
    double* m12 = m22 + chunk * npt;
    double* s11 = m12 + chunk * npt;
    double* s22 = s11 + chunk * npt;
    double* s12 = s22 + chunk * npt;
    double* c2t = s12 + chunk * npt; // cos 2 theta, sin 2 theta of each point's material axes
    double* s2t = c2t + chunk * npt;

#pragma omp for schedule(static)
    for (long long c = 0; c < nchunks; ++c) {
      const std::size_t e0 = c * chunk, e1 = std::min(ne, e0 + chunk);
      // Pass 1: frame, strain rates, strain update, hourglass, material-axis strains.
      for (std::size_t e = e0; e < e1; ++e) {
        const std::size_t l = e - e0;
        double* pe11 = m11 + l * npt;
        double* pe22 = m22 + l * npt;
        double* pe12 = m12 + l * npt;
        if (eroded_[e]) {
          for (int k = 0; k < npt; ++k) pe11[k] = pe22[k] = pe12[k] = 0.0;
          continue;
        }
        ElemScratch& s = es[l];
        const auto& q = quads_[e];
        double X[4][3], V[4][3], W[4][3];
        for (int i = 0; i < 4; ++i) {
          const int n = q[i];
          X[i][0] = nx_[n], X[i][1] = ny_[n], X[i][2] = nz_[n];
          V[i][0] = vx_[n], V[i][1] = vy_[n], V[i][2] = vz_[n];
          W[i][0] = wx_[n], W[i][1] = wy_[n], W[i][2] = wz_[n];
          for (int k = 0; k < 3; ++k) s.v[i][k] = V[i][k], s.v[i][3 + k] = W[i][k];
        }
        double r31[3], r42[3], s1[3], xc[3];
        for (int k = 0; k < 3; ++k) {
          r31[k] = X[2][k] - X[0][k];
          r42[k] = X[3][k] - X[1][k];
          s1[k] = X[1][k] - X[0][k] + X[2][k] - X[3][k];
          xc[k] = 0.25 * (X[0][k] + X[1][k] + X[2][k] + X[3][k]);
        }
        cross(r31, r42, s.e3);
        const double nn = std::sqrt(dot3(s.e3, s.e3));
        s.area_true = 0.5 * nn;
        for (double& v : s.e3) v /= nn;
        const double s13 = dot3(s1, s.e3);
        for (int k = 0; k < 3; ++k) s.e1[k] = s1[k] - s13 * s.e3[k];
        const double l1 = std::sqrt(dot3(s.e1, s.e1));
        for (double& v : s.e1) v /= l1;
        cross(s.e3, s.e1, s.e2);
        double xl[4], yl[4], vl[4][3], wl[4][3];
        double lmax2 = 0.0;
        for (int i = 0; i < 4; ++i) {
          const double d[3] = {X[i][0] - xc[0], X[i][1] - xc[1], X[i][2] - xc[2]};
          xl[i] = dot3(s.e1, d);
          yl[i] = dot3(s.e2, d);
          vl[i][0] = dot3(s.e1, V[i]), vl[i][1] = dot3(s.e2, V[i]), vl[i][2] = dot3(s.e3, V[i]);
          wl[i][0] = dot3(s.e1, W[i]), wl[i][1] = dot3(s.e2, W[i]), wl[i][2] = dot3(s.e3, W[i]);
          const int j = (i + 1) & 3;
          const double ex = X[j][0] - X[i][0], ey = X[j][1] - X[i][1], ez = X[j][2] - X[i][2];
          lmax2 = std::max(lmax2, ex * ex + ey * ey + ez * ez);
        }
        const double a2 = (xl[2] - xl[0]) * (yl[3] - yl[1]) - (xl[3] - xl[1]) * (yl[2] - yl[0]);
        if (!(a2 > 0.0) || !std::isfinite(a2)) {
          bad = std::max(bad, static_cast<long long>(e));
          for (int k = 0; k < npt; ++k) pe11[k] = pe22[k] = pe12[k] = 0.0;
          s.area = 0.0;
          continue;
        }
        s.area = 0.5 * a2;
        s.lmax = std::sqrt(lmax2);
        const double ia2 = 1.0 / a2;
        s.b1[0] = (yl[1] - yl[3]) * ia2, s.b1[1] = (yl[2] - yl[0]) * ia2;
        s.b1[2] = (yl[3] - yl[1]) * ia2, s.b1[3] = (yl[0] - yl[2]) * ia2;
        s.b2[0] = (xl[3] - xl[1]) * ia2, s.b2[1] = (xl[0] - xl[2]) * ia2;
        s.b2[2] = (xl[1] - xl[3]) * ia2, s.b2[3] = (xl[2] - xl[0]) * ia2;
        double dxx = 0, dyy = 0, gxy = 0, kxx = 0, kyy = 0, kxy = 0, gxz = 0, gyz = 0;
        double hx = 0, hy = 0, wxs = 0, wys = 0;
        for (int i = 0; i < 4; ++i) {
          dxx += s.b1[i] * vl[i][0];
          dyy += s.b2[i] * vl[i][1];
          gxy += s.b2[i] * vl[i][0] + s.b1[i] * vl[i][1];
          kxx += s.b1[i] * wl[i][1];
          kyy -= s.b2[i] * wl[i][0];
          kxy += s.b2[i] * wl[i][1] - s.b1[i] * wl[i][0];
          gxz += s.b1[i] * vl[i][2];
          gyz += s.b2[i] * vl[i][2];
          wxs += wl[i][0];
          wys += wl[i][1];
          hx += kHg[i] * xl[i];
          hy += kHg[i] * yl[i];
        }
        gxz += 0.25 * wys;
        gyz -= 0.25 * wxs;
        gam_[2 * e] += gxz * dt;
        gam_[2 * e + 1] += gyz * dt;

        // Hourglass (Flanagan-Belytschko shape vector, stiffness form; docs/shell.md). On a
        // warped element a rigid rotation about e1/e2 moves the off-plane nodes in-plane; that
        // part (rotation from the w gradient times the warp offset) is removed first. The w rate
        // is taken against the rotations so that constant-curvature fields do not load it.
        double wr1 = 0.0, wr2 = 0.0;
        for (int i = 0; i < 4; ++i) wr1 += s.b2[i] * vl[i][2], wr2 -= s.b1[i] * vl[i][2];
        double qd[5] = {0, 0, 0, 0, 0}, bb = 0.0;
        for (int i = 0; i < 4; ++i) {
          s.g[i] = kHg[i] - hx * s.b1[i] - hy * s.b2[i];
          const double d[3] = {X[i][0] - xc[0], X[i][1] - xc[1], X[i][2] - xc[2]};
          const double zl = dot3(s.e3, d);
          qd[0] += s.g[i] * (vl[i][0] - wr2 * zl);
          qd[1] += s.g[i] * (vl[i][1] + wr1 * zl);
          qd[2] += s.g[i] * (vl[i][2] - 0.5 * (yl[i] * wl[i][0] - xl[i] * wl[i][1]));
          s.xl[i] = xl[i], s.yl[i] = yl[i];
          qd[3] += s.g[i] * wl[i][0];
          qd[4] += s.g[i] * wl[i][1];
          bb += s.b1[i] * s.b1[i] + s.b2[i] * s.b2[i];
        }
        const double cst[5] = {cm_fac * s.area * bb, cm_fac * s.area * bb, cw_fac * s.area * bb,
                               cb_fac * s.area * bb, cb_fac * s.area * bb};
        double* Q = &hgq_[5 * e];
        double de = 0.0;
        for (int k = 0; k < 5; ++k) {
          const double qn = Q[k] + cst[k] * qd[k] * dt;
          de += 0.5 * (Q[k] + qn) * qd[k] * dt;
          Q[k] = qn;
        }
        s.dehg = de;

        // Points: total strain in the element frame, then in the layer's material axes.
        const double cf = cos2f_[e], sf = sin2f_[e];
        double* ps = &pstrain_[3 * e * npt];
        for (int k = 0; k < npt; ++k) {
          const double z = zeta_[k] * hw;
          double& exx = ps[3 * k];
          double& eyy = ps[3 * k + 1];
          double& exy = ps[3 * k + 2];
          exx += (dxx + z * kxx) * dt;
          eyy += (dyy + z * kyy) * dt;
          exy += (gxy + z * kxy) * dt;
          const double C = cf * cos2a_[k] - sf * sin2a_[k];
          const double S = sf * cos2a_[k] + cf * sin2a_[k];
          c2t[l * npt + k] = C;
          s2t[l * npt + k] = S;
          const double mm = 0.5 * (exx + eyy), dd = 0.5 * (exx - eyy);
          pe11[k] = mm + dd * C + 0.5 * exy * S;
          pe22[k] = mm - dd * C - 0.5 * exy * S;
          pe12[k] = -2.0 * dd * S + exy * C;
        }
      }

      // Pass 2: material, one call per chunk (no per-point branches on the material kind).
      const std::size_t p0 = e0 * npt, pn = (e1 - e0) * npt;
      if (fabric)
        fabric58_update(fabric_model_, fabric_state_, p0, pn, m11, m22, m12, s11, s22, s12);
      else
        elastic_points(material_.elastic, pn, m11, m22, m12, s11, s22, s12, failed + p0);

      // Pass 3: resultants, nodal forces, energies, step, erosion.
      for (std::size_t e = e0; e < e1; ++e) {
        const std::size_t l = e - e0;
        if (eroded_[e]) continue;
        const ElemScratch& s = es[l];
        if (!(s.area > 0.0)) continue;
        double N[3] = {0, 0, 0}, M[3] = {0, 0, 0}, gs[3] = {0, 0, 0};
        int nfail = 0;
        for (int k = 0; k < npt; ++k) {
          const std::size_t p = l * npt + k;
          const double C = c2t[p], S = s2t[p];
          const double sm = 0.5 * (s11[p] + s22[p]), sd = 0.5 * (s11[p] - s22[p]);
          const double sxx = sm + sd * C - s12[p] * S;
          const double syy = sm - sd * C + s12[p] * S;
          const double txy = sd * S + s12[p] * C;
          const double w = weight_[k] * hw, wz = w * zeta_[k] * hw;
          N[0] += w * sxx, N[1] += w * syy, N[2] += w * txy;
          M[0] += wz * sxx, M[1] += wz * syy, M[2] += wz * txy;
          const int f = failed[e0 * npt + p];
          nfail += f;
          const double wa = f ? 0.0 : w * ks; // failed points carry no transverse shear
          gs[0] += wa * (g13s + g13d * C);
          gs[1] += wa * (g13s - g13d * C);
          gs[2] += wa * g13d * S;
        }
        const double gxz = gam_[2 * e], gyz = gam_[2 * e + 1];
        const double Qx = gs[0] * gxz + gs[2] * gyz, Qy = gs[2] * gxz + gs[1] * gyz;
        double* r = &res_[8 * e];
        r[0] = N[0], r[1] = N[1], r[2] = N[2], r[3] = M[0], r[4] = M[1], r[5] = M[2];
        r[6] = Qx, r[7] = Qy;

        const double A = s.area;
        const double* Q = &hgq_[5 * e];
        const auto& qn = quads_[e];
        double* fo = &efor_[24 * e];
        double pold = 0.0, pnew = 0.0;
        for (int i = 0; i < 4; ++i) {
          const double b1 = s.b1[i], b2 = s.b2[i], g = s.g[i];
          const double fx = A * (b1 * N[0] + b2 * N[2]) + Q[0] * g;
          const double fy = A * (b2 * N[1] + b1 * N[2]) + Q[1] * g;
          const double fz = A * (b1 * Qx + b2 * Qy) + Q[2] * g;
          const double mx =
              A * (-b2 * M[1] - b1 * M[2] - 0.25 * Qy) + Q[3] * g - 0.5 * Q[2] * g * s.yl[i];
          const double my =
              A * (b1 * M[0] + b2 * M[2] + 0.25 * Qx) + Q[4] * g + 0.5 * Q[2] * g * s.xl[i];
          const double* v = s.v[i];
          double f[6];
          for (int k = 0; k < 3; ++k) {
            f[k] = fx * s.e1[k] + fy * s.e2[k] + fz * s.e3[k];
            f[3 + k] = mx * s.e1[k] + my * s.e2[k];
          }
          for (int k = 0; k < 6; ++k) {
            pold += fo[6 * i + k] * v[k];
            pnew += f[k] * v[k];
            fo[6 * i + k] = f[k];
          }
        }
        const double de = 0.5 * dt * (pold + pnew);
        ehg_[e] += s.dehg;
        eint_[e] += de - s.dehg;

        if (loads) {
          double xc[3] = {0, 0, 0};
          for (int i = 0; i < 4; ++i)
            xc[0] += 0.25 * nx_[qn[i]], xc[1] += 0.25 * ny_[qn[i]], xc[2] += 0.25 * nz_[qn[i]];
          double fn[3] = {0, 0, 0};
          for (const auto& pl : pressures_) {
            const double p = pressure_at(pl, t, xc) * 0.25 * s.area_true;
            for (int k = 0; k < 3; ++k) fn[k] += pl.follower ? -p * s.e3[k] : p * pl.direction[k];
          }
          double* fe = &eext_[12 * e];
          double w = 0.0;
          for (int i = 0; i < 4; ++i) {
            const double* v = s.v[i];
            for (int k = 0; k < 3; ++k) {
              w += 0.5 * dt * (fe[3 * i + k] + fn[k]) * v[k];
              fe[3 * i + k] = fn[k];
            }
          }
          wext_[e] += w;
        }

        const double dte = s.area / (s.lmax * wave_speed_);
        dte_[e] = dte;
        if (nfail == npt || (min_dt > 0.0 && dte < min_dt)) {
          eroded_[e] = 1; // removed from forces and step; its nodes keep their mass
          std::fill_n(fo, 24, 0.0);
          std::fill_n(&eext_[12 * e], 12, 0.0);
          std::fill_n(r, 8, 0.0);
          continue;
        }
        dtmin = std::min(dtmin, dte);
      }
    }

    // Nonlocal erosion: next step's averaged strains from this step's (one-step lag).
    if (fabric_model_.nonlocal) {
#pragma omp for schedule(static)
      for (std::size_t e = 0; e < ne; ++e)
        nonlocal_average(nonlocal_, eroded_, npt, fabric_state_.eps_eff, fabric_state_.eps_nl, e,
                         e + 1, fabric_state_.failed);
    }
    // Gather per node in the fixed adjacency order: race-free and thread-count independent.
    const long long nn = static_cast<long long>(nx_.size());
#pragma omp for schedule(static)
    for (long long n = 0; n < nn; ++n) {
      double f[6] = {0, 0, 0, 0, 0, 0}, fe[3] = {0, 0, 0};
      for (int j = node_ptr_[n]; j < node_ptr_[n + 1]; ++j) {
        const int slot = node_slot_[j];
        const double* fo = &efor_[6 * static_cast<std::size_t>(slot)];
        for (int k = 0; k < 6; ++k) f[k] += fo[k];
        if (loads) {
          const double* x = &eext_[3 * static_cast<std::size_t>(slot)];
          for (int k = 0; k < 3; ++k) fe[k] += x[k];
        }
      }
      for (int k = 0; k < 6; ++k) fint_[6 * n + k] = f[k];
      for (int k = 0; k < 3; ++k) fext_[3 * n + k] = fe[k];
    }
  }

  finish_forces(bad, dtmin);
}

double ShellSolver::step() {
  const std::size_t nn = nx_.size();
  if (!started_) {
    started_ = true;
    update_springs();
    acc_.initial_kinetic = kinetic_energy(true);
    kinetic_prev_ = kinetic_energy(false);
  }
  const double dt = options_.dt_fixed_s > 0.0 ? options_.dt_fixed_s : dt_next_;
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw SolverError("shell: invalid time step " + std::to_string(dt) +
                      " at t = " + std::to_string(time_) + " s");
  const double dta = 0.5 * (dt_prev_ + dt);
  const double alpha = options_.mass_damping_per_s;
  const double c0 = 1.0 - 0.5 * alpha * dta, c1 = 1.0 / (1.0 + 0.5 * alpha * dta);
  const int nthreads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  const std::size_t parallel_min = static_cast<std::size_t>(std::max(0, options_.parallel_min));
  const long long nnl = static_cast<long long>(nn);
  double* vel[6] = {vx_.data(), vy_.data(), vz_.data(), wx_.data(), wy_.data(), wz_.data()};

  // Damping dissipation uses the old and new velocities: keep the old ones when damping.
  std::vector<double> vold;
  if (alpha > 0.0) {
    vold.resize(6 * nn);
    for (std::size_t n = 0; n < nn; ++n)
      for (int k = 0; k < 6; ++k) vold[6 * n + k] = vel[k][n];
  }

  // Free velocities: v(n+1/2) = v(n-1/2) + dt a(n).
#pragma omp parallel for num_threads(nthreads) if (nn >= parallel_min) schedule(static)
  for (long long n = 0; n < nnl; ++n) {
    const double m = mass_[n], I = inertia_[n];
    if (!(m > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const double f = fext_[3 * n + k] + fspr_[3 * n + k] - fint_[6 * n + k];
      vel[k][n] = (c0 * vel[k][n] + dta * f / m) * c1;
      const double fr = -fint_[6 * n + 3 + k];
      vel[3 + k][n] = (c0 * vel[3 + k][n] + dta * fr / I) * c1;
    }
  }
  if (alpha > 0.0) {
    for (std::size_t n = 0; n < nn; ++n)
      for (int k = 0; k < 6; ++k) {
        const double vm = 0.5 * (vold[6 * n + k] + vel[k][n]);
        acc_.damping += alpha * (k < 3 ? mass_[n] : inertia_[n]) * vm * vm * dt;
      }
  }

  // Constraints: the reaction is what it takes to impose the prescribed velocity.
  for (int n : fixed_nodes_) reaction_[3 * n] = reaction_[3 * n + 1] = reaction_[3 * n + 2] = 0.0;
  for (const auto& s : fixes_) {
    const double ramp = curve_mean(s.curve, time_, time_ + dt); // v(n+1/2) acts over the step
    for (int n : s.nodes)
      for (int k = 0; k < 6; ++k) {
        if (!(s.mask & (1u << k))) continue;
        const double vp = ramp * s.value[k];
        const double mk = k < 3 ? mass_[n] : inertia_[n];
        const double r = mk * (vp - vel[k][n]) / dta;
        vel[k][n] = vp;
        if (k < 3) reaction_[3 * n + k] += r;
        acc_.external_work += r * vp * dt;
      }
  }

  for (const auto& f : nodal_forces_) { // work of the nodal forces: trapezoid in time
    const double r0 = f.rise > 0.0 ? std::min(1.0, time_ / f.rise) : 1.0;
    const double r1 = f.rise > 0.0 ? std::min(1.0, (time_ + dt) / f.rise) : 1.0;
    const int n = f.node;
    acc_.external_work +=
        0.5 * (r0 + r1) * dt * (f.f[0] * vx_[n] + f.f[1] * vy_[n] + f.f[2] * vz_[n]);
  }
#pragma omp parallel for num_threads(nthreads) if (nn >= parallel_min) schedule(static)
  for (long long n = 0; n < nnl; ++n) {
    nx_[n] += dt * vx_[n];
    ny_[n] += dt * vy_[n];
    nz_[n] += dt * vz_[n];
  }
  time_ += dt;
  ++cycle_;

  // Spring energy is stored (1/2 F^2 / k) plus plastic dissipation (F_y x slip).
  update_springs();
  compute_forces(dt);
  dt_prev_ = dt;

  if (options_.kinetic_damping) {
    const double ke = kinetic_energy(false);
    if (ke < kinetic_prev_) {
      acc_.damping += ke;
      for (auto* v : vel) std::fill_n(v, nn, 0.0);
      kinetic_prev_ = 0.0;
      // Restart as from rest, v(1/2) = dt/2 a: a full-step restart halves the stability limit.
      dt_prev_ = 0.0;
    } else {
      kinetic_prev_ = ke;
    }
  }
  return dt;
}

void ShellSolver::run_until(double t_end_s, long long max_cycles) {
  long long n = 0;
  while (time_ < t_end_s * (1.0 - 1e-12) && (max_cycles <= 0 || n < max_cycles)) {
    step();
    ++n;
  }
}

double ShellSolver::kinetic_energy(bool synchronised) const {
  // Central difference conserves 1/2 v(n-1/2).M v(n+1/2) + U(n) exactly for linear systems; the
  // next half-step velocity is predicted from the current forces (constrained DOFs: as they are).
  const double dta = synchronised && started_ ? 0.5 * (dt_prev_ + dt_next_) : 0.0;
  const double* vel[6] = {vx_.data(), vy_.data(), vz_.data(), wx_.data(), wy_.data(), wz_.data()};
  double ke = 0.0;
  for (std::size_t n = 0; n < nx_.size(); ++n) {
    const double m = mass_[n], I = inertia_[n];
    if (!(m > 0.0)) continue;
    for (int k = 0; k < 6; ++k) {
      const double mk = k < 3 ? m : I;
      const double f = (k < 3 ? fext_[3 * n + k] + fspr_[3 * n + k] : 0.0) - fint_[6 * n + k];
      const double vn = (dof_mask_[n] & (1u << k)) ? vel[k][n] : vel[k][n] + dta * f / mk;
      ke += 0.5 * mk * vel[k][n] * vn;
    }
  }
  return ke;
}

Energies ShellSolver::energies() const {
  Energies en = acc_;
  en.kinetic = kinetic_energy(true);
  double ei = 0.0, eh = 0.0, er = 0.0, we = 0.0;
  for (std::size_t e = 0; e < quads_.size(); ++e) {
    if (eroded_[e])
      er += eint_[e] + ehg_[e];
    else
      ei += eint_[e], eh += ehg_[e];
    we += wext_[e];
  }
  en.internal = ei;
  en.hourglass = eh;
  en.eroded = er;
  en.external_work += we;
  double stored = 0.0;
  for (const auto& s : springs_) stored += 0.5 * s.force * s.force / s.k;
  en.spring += stored;
  return en;
}

std::size_t ShellSolver::memory_bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&nx_,
                        &ny_,
                        &nz_,
                        &x0_,
                        &y0_,
                        &z0_,
                        &vx_,
                        &vy_,
                        &vz_,
                        &wx_,
                        &wy_,
                        &wz_,
                        &mass_,
                        &inertia_,
                        &fint_,
                        &fext_,
                        &fspr_,
                        &reaction_,
                        &cos2f_,
                        &sin2f_,
                        &efor_,
                        &eext_,
                        &res_,
                        &hgq_,
                        &gam_,
                        &eint_,
                        &ehg_,
                        &wext_,
                        &dte_,
                        &pstrain_,
                        &fabric_state_.wa,
                        &fabric_state_.wb,
                        &fabric_state_.ws,
                        &fabric_state_.eps_eff,
                        &fabric_state_.wa_t,
                        &fabric_state_.wa_c,
                        &fabric_state_.wb_t,
                        &fabric_state_.wb_c,
                        &fabric_state_.ka_t,
                        &fabric_state_.ka_c,
                        &fabric_state_.kb_t,
                        &fabric_state_.kb_c,
                        &fabric_state_.ks,
                        &fabric_state_.band})
    b += v->capacity() * sizeof(double);
  b += eroded_.capacity() + pfailed_.capacity() + fabric_state_.failed.capacity();
  b += quads_.capacity() * sizeof(quads_[0]) + dof_mask_.capacity() * sizeof(unsigned);
  b += (node_ptr_.capacity() + node_slot_.capacity()) * sizeof(int);
  return b;
}

std::size_t ShellSolver::eroded_count() const {
  return static_cast<std::size_t>(std::count(eroded_.begin(), eroded_.end(), std::uint8_t{1}));
}

std::array<double, 3> ShellSolver::set_reaction(const std::string& name) const {
  std::array<double, 3> r{0, 0, 0};
  bool found = false;
  for (const auto& s : fixes_) {
    if (s.name != name) continue;
    found = true;
    for (int n : s.nodes)
      for (int k = 0; k < 3; ++k)
        if (s.mask & (1u << k)) r[k] += reaction_[3 * n + k];
  }
  for (const auto& ss : spring_sets_) {
    if (ss.name != name) continue;
    found = true;
    for (std::size_t i = ss.first; i < ss.first + ss.count; ++i) {
      const auto& s = springs_[i];
      r[0] += s.force * s.dx, r[1] += s.force * s.dy, r[2] += s.force * s.dz;
    }
  }
  if (!found) throw std::invalid_argument("set_reaction: no set named " + name);
  return r;
}

std::vector<std::string> ShellSolver::reaction_set_names() const {
  std::vector<std::string> names;
  for (const auto& s : fixes_) names.push_back(s.name);
  for (const auto& s : spring_sets_) names.push_back(s.name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

void ShellSolver::add_history_columns(History& h) const {
  h.add_column("time", "s");
  h.add_column("dt", "s");
  h.add_column("kinetic_energy", "J");
  h.add_column("internal_energy", "J");
  h.add_column("hourglass_energy", "J");
  h.add_column("eroded_energy", "J");
  h.add_column("spring_energy", "J");
  h.add_column("damping_energy", "J");
  h.add_column("external_work", "J");
  h.add_column("total_energy", "J");
  h.add_column("energy_error", "J");
  h.add_column("eroded_elements", "1");
  const std::vector<std::string> names = reaction_set_names();
  for (const auto& n : names)
    for (const char* c : {"_Fx", "_Fy", "_Fz"}) h.add_column("reaction_" + n + c, "N");
}

void ShellSolver::record_history(History& h) const {
  const Energies en = energies();
  std::vector<double> row{time_,       dt_prev_,     en.kinetic,
                          en.internal, en.hourglass, en.eroded,
                          en.spring,   en.damping,   en.external_work,
                          en.total(),  en.error(),   static_cast<double>(eroded_count())};
  const std::vector<std::string> names = reaction_set_names();
  for (const auto& n : names) {
    const auto r = set_reaction(n);
    row.insert(row.end(), r.begin(), r.end());
  }
  h.append(row);
}

} // namespace si::shell
