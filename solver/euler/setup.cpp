// Set-up: materials, void and velocities of the cells and nodes, initialise(); and analytic
// initial volume fractions (sphere, cylinder) by sub-sampling each cell, the set-ups of tests and
// of the rigid-plate driver without a Gmsh mesh.
#include "euler/euler_solver.hpp"

#include <algorithm>
#include <stdexcept>

namespace si::euler {

// ------------------------------------------------------------------------------------ set-up
void EulerSolver::set_material(std::size_t c, int m, double fraction, double rho, double e) {
  st_.volume(m)[c] = fraction * v0_;
  st_.mass(m)[c] = mat_[m].kind == MaterialKind::empty ? 0.0 : fraction * v0_ * rho;
  st_.energy(m)[c] = st_.mass(m)[c] * e;
}

void EulerSolver::fill_void() {
  for (std::size_t c = 0; c < nc_; ++c) {
    double v = 0;
    for (int m = 0; m < nm_; ++m)
      if (m != filler_) v += st_.volume(m)[c];
    if (v > v0_) {
      // Over-full cell (overlapping set-up): scale down the others so volumes close.
      for (int m = 0; m < nm_; ++m)
        if (m != filler_) {
          const double s = v0_ / v;
          st_.volume(m)[c] *= s;
        }
      v = v0_;
    }
    const double rest = v0_ - v;
    if (mat_[filler_].kind == MaterialKind::empty) {
      st_.volume(filler_)[c] = rest;
    } else if (st_.volume(filler_)[c] <= 0 && rest > 0) {
      throw std::invalid_argument("fill_void: no void material and an unfilled cell");
    }
  }
}

void EulerSolver::set_node_velocity(std::size_t n, double ux, double uy, double uz) {
  st_.velocity(0)[n] = ux, st_.velocity(1)[n] = uy, st_.velocity(2)[n] = uz;
}

void EulerSolver::set_velocity_where_mass(double ux, double uy, double uz) {
  compute_nodal_mass();
  for (std::size_t n = 0; n < nn_; ++n)
    if (st_.node_mass()[n] > tiny_mass_) set_node_velocity(n, ux, uy, uz);
}

void EulerSolver::initialise() {
  const auto ux = st_.velocity(0), uy = st_.velocity(1), uz = st_.velocity(2);
  compute_nodal_mass();
  update_active(true);
  const std::array<double, 3> before = momentum();
  for (std::size_t n = 0; n < nn_; ++n)
    if (!(st_.node_mass()[n] > tiny_mass_)) ux[n] = uy[n] = uz[n] = 0.0;
  apply_velocity_bc(false);
  const std::array<double, 3> after = momentum();
  totals_ = Totals{};
  totals_.outflow_mass_kg.assign(nm_, 0.0);
  totals_.debris_mass_kg.assign(nm_, 0.0);
  for (int d = 0; d < 3; ++d) {
    totals_.initial_momentum_N_s[d] = before[d];
    totals_.discarded_momentum_N_s[d] = before[d] - after[d];
  }
  cell_pass();
  dt_initial_ = dt_next_;
  initialised_ = true;
}

// ------------------------------------------------------------------- analytic initialisers
namespace {
template <class Inside>
std::vector<double> fractions(const GridSpec& g, int samples, Inside inside) {
  std::vector<double> f(g.num_cells(), 0.0);
  const int s = std::max(1, samples);
  const double w = 1.0 / (static_cast<double>(s) * s * s);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        int cnt = 0;
        for (int c = 0; c < s; ++c)
          for (int b = 0; b < s; ++b)
            for (int a = 0; a < s; ++a) {
              const double x = g.origin[0] + (i + (a + 0.5) / s) * g.spacing[0];
              const double y = g.origin[1] + (j + (b + 0.5) / s) * g.spacing[1];
              const double z = g.origin[2] + (k + (c + 0.5) / s) * g.spacing[2];
              cnt += inside(x, y, z) ? 1 : 0;
            }
        f[g.index(i, j, k)] = cnt * w;
      }
  return f;
}
} // namespace

std::vector<double> sphere_fractions(const GridSpec& g, std::array<double, 3> c, double r,
                                     int samples) {
  return fractions(g, samples, [&](double x, double y, double z) {
    const double dx = x - c[0], dy = y - c[1], dz = z - c[2];
    return dx * dx + dy * dy + dz * dz <= r * r;
  });
}

std::vector<double> cylinder_fractions(const GridSpec& g, double x0, double y0, double r, double z0,
                                       double z1, int samples) {
  return fractions(g, samples, [&](double x, double y, double z) {
    const double dx = x - x0, dy = y - y0;
    return dx * dx + dy * dy <= r * r && z >= z0 && z <= z1;
  });
}

} // namespace si::euler
