// The remap: three directionally split sweeps (order alternating by cycle) carry the material
// and the nodal momentum from the Lagrangian grid back to the fixed one, then the kinetic energy
// the momentum remap loses goes into heat. A sweep's phases are free functions over its Sweep.
#include "euler/euler_solver.hpp"
#include "euler/kernels.hpp"

#include <algorithm>
#include <cmath>

namespace si::euler {
namespace {

using detail::kPure;
using detail::van_leer;
constexpr int kMaxMat = 16;

// One directional sweep along d: the solver's arrays it reads and writes, the active bricks and the
// strides of the cells (cs), of the faces normal to d (fs), of the node-CV faces (ps) and of the
// nodes (ns).
struct Sweep {
  const EulerSolver& solver;
  EulerState& st;
  const std::vector<MaterialModel>& mat;
  std::vector<std::vector<double>>&fv, &fm, &fe; // per material face fluxes
  std::vector<double>& fmass;                    // total mass flux
  std::array<std::vector<double>, 5>& psi;       // node-CV faces: mass, 3 momentum, KE fluxes
  std::vector<double>& dke;                      // remap kinetic energy loss per node
  const BrickSet& act;
  std::array<int, 3> n{0, 0, 0};
  std::array<FaceBc, 6> bc{};
  std::array<std::size_t, 3> cs{0, 0, 0}, fs{0, 0, 0}, ps{0, 0, 0}, ns{0, 0, 0};
  std::span<const double> dv{}; // Lagrangian face volume fluxes normal to d
  int nm = 0, filler = 0;
  double tiny = 0;
  bool second = true, par = true;

  void set_axis(int d) {
    cs = {1, static_cast<std::size_t>(n[0]),
          static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1])};
    int fd[3] = {n[0], n[1], n[2]};
    fd[d] += 1;
    fs = {1, static_cast<std::size_t>(fd[0]),
          static_cast<std::size_t>(fd[0]) * static_cast<std::size_t>(fd[1])};
    int pd[3] = {n[0] + 1, n[1] + 1, n[2] + 1};
    pd[d] += 1;
    ps = {1, static_cast<std::size_t>(pd[0]),
          static_cast<std::size_t>(pd[0]) * static_cast<std::size_t>(pd[1])};
    ns = {1, static_cast<std::size_t>(n[0] + 1),
          static_cast<std::size_t>(n[0] + 1) * static_cast<std::size_t>(n[1] + 1)};
    dv = st.face_flux(d);
  }
  std::size_t fidx(const int* ijk) const {
    return static_cast<std::size_t>(ijk[0]) + fs[1] * ijk[1] + fs[2] * ijk[2];
  }
  std::size_t cidx(const int* ijk) const {
    return static_cast<std::size_t>(ijk[0]) + cs[1] * ijk[1] + cs[2] * ijk[2];
  }
  std::size_t node(int i, int j, int k) const { return solver.node_index(i, j, k); }
  // Share of a donor's content that leaves through face f (volume flux dvol out of the donor)
  // when it also drains through its other d face in this sweep: the two shares add up to 1, so
  // no material volume goes negative.
  template <int D>
  double drain_share(std::size_t f, double dvol) const {
    const double dv_other = dv[dvol > 0 ? f - fs[D] : f + fs[D]];
    const double other_out = dvol > 0 ? std::max(-dv_other, 0.0) : std::max(dv_other, 0.0);
    return std::abs(dvol) / (std::abs(dvol) + other_out);
  }
};

// Material fluxes through face f = ijk on the domain boundary (a = ijk[d] is 0 or n[d]).
template <int D>
void boundary_face_flux(const Sweep& sw, const int* ijk, std::size_t f, double dvol) {
  EulerState& st = sw.st;
  constexpr int d = D;
  const int nm = sw.nm, filler = sw.filler;
  const auto& n = sw.n;
  const int a = ijk[d];
  const double adv = std::abs(dvol), sgn = dvol > 0 ? 1.0 : -1.0;
  double fvm[kMaxMat];
  const FaceBc b = sw.bc[2 * d + (a == 0 ? 0 : 1)];
  if (b == FaceBc::wall) return;
  int cijk[3] = {ijk[0], ijk[1], ijk[2]};
  if (a == n[d]) cijk[d] -= 1;
  const std::size_t ci = sw.cidx(cijk);
  const bool outward = (a == 0) ? dvol < 0 : dvol > 0;
  double vc = 0;
  for (int m = 0; m < nm; ++m) vc += st.volume(m)[ci];
  // Only outward flow has a donor (inward at a == 0 the "other" face would be a = -1).
  const double share = outward ? sw.drain_share<D>(f, dvol) : 1.0;
  double fmsum = 0;
  for (int m = 0; m < nm; ++m) {
    bool all = false;
    if (outward) {
      fvm[m] = adv * st.volume(m)[ci] / vc;
      if (fvm[m] >= share * st.volume(m)[ci]) fvm[m] = share * st.volume(m)[ci], all = true;
    } else {
      fvm[m] = (m == filler) ? adv : 0.0;
    }
    sw.fv[m][f] = sgn * fvm[m];
    if (sw.mat[m].kind != MaterialKind::empty && st.volume(m)[ci] > 0.0 && fvm[m] > 0.0 &&
        st.mass(m)[ci] > 0.0) {
      const double fmv =
          sgn * (all ? share * st.mass(m)[ci] : fvm[m] * st.mass(m)[ci] / st.volume(m)[ci]);
      sw.fm[m][f] = fmv;
      sw.fe[m][f] = all ? sgn * share * st.energy(m)[ci] : fmv * st.energy(m)[ci] / st.mass(m)[ci];
      fmsum += fmv;
    }
  }
  sw.fmass[f] = fmsum;
}

// Material fluxes through the interior face f = ijk.
template <int Ax>
void interior_face_flux(const Sweep& sw, const int* ijk, std::size_t f, double dvol) {
  EulerState& st = sw.st;
  constexpr int d = Ax, d1 = (Ax + 1) % 3, d2 = (Ax + 2) % 3;
  const int nm = sw.nm, filler = sw.filler;
  const bool second = sw.second;
  const auto& n = sw.n;
  const double adv = std::abs(dvol), sgn = dvol > 0 ? 1.0 : -1.0;
  double fvm[kMaxMat];
  // Interior face: donor D upstream, acceptor A downstream, U upstream of the donor.
  int dijk[3] = {ijk[0], ijk[1], ijk[2]};
  if (dvol > 0) dijk[d] -= 1;
  const std::size_t D = sw.cidx(dijk);
  const std::size_t A = dvol > 0 ? sw.cidx(ijk) : D - sw.cs[d];
  const int au = dvol > 0 ? dijk[d] - 1 : dijk[d] + 1;
  const bool has_u = au >= 0 && au < n[d];
  const std::size_t U = has_u ? (dvol > 0 ? D - sw.cs[d] : D + sw.cs[d]) : D;
  double VD = 0, VA = 0, VU = 0;
  for (int m = 0; m < nm; ++m) VD += st.volume(m)[D], VA += st.volume(m)[A], VU += st.volume(m)[U];
  double sum = 0;
  for (int m = 0; m < nm; ++m) {
    fvm[m] = 0.0;
    if (m == filler) continue;
    const double vd = st.volume(m)[D];
    if (vd <= kPure * VD) continue;
    const double aD = vd / VD;
    if (aD >= 1.0 - kPure) {
      fvm[m] = adv;
      sum += adv;
      continue;
    }
    // Hirt-Nichols donor-acceptor: when the interface lies across the flow (its normal
    // along d) the downwind fraction decides what leaves first, which keeps it sharp.
    const double aA = st.volume(m)[A] / VA, aU = st.volume(m)[U] / VU;
    const double gd = std::abs(aA - aU);
    double gt = 0;
    for (int t : {d1, d2}) {
      int p[3] = {dijk[0], dijk[1], dijk[2]}, q[3] = {dijk[0], dijk[1], dijk[2]};
      p[t] = std::min(p[t] + 1, n[t] - 1);
      q[t] = std::max(q[t] - 1, 0);
      const std::size_t cp = sw.cidx(p), cq = sw.cidx(q);
      double vp = 0, vq = 0;
      for (int mm = 0; mm < nm; ++mm) vp += st.volume(mm)[cp], vq += st.volume(mm)[cq];
      gt = std::max(gt, std::abs(st.volume(m)[cp] / vp - st.volume(m)[cq] / vq));
    }
    const double aAD = gd >= gt ? aA : aD;
    const double cf = std::max((1.0 - aAD) * adv - (1.0 - aD) * VD, 0.0);
    fvm[m] = std::min(aAD * adv + cf, vd);
    sum += fvm[m];
  }
  if (sum > adv) {
    const double s = adv / sum;
    for (int m = 0; m < nm; ++m) fvm[m] *= s;
    sum = adv;
  }
  fvm[filler] = std::max(adv - sum, 0.0);
  const double nu = std::min(adv / VD, 1.0);
  const double share = sw.drain_share<Ax>(f, dvol);
  double fmsum = 0;
  for (int m = 0; m < nm; ++m) {
    const double md = st.mass(m)[D], vd = st.volume(m)[D];
    bool all = false;
    if (fvm[m] >= share * vd) {
      fvm[m] = share * vd;
      all = true;
    }
    sw.fv[m][f] = sgn * fvm[m];
    if (sw.mat[m].kind == MaterialKind::empty || fvm[m] <= 0.0) continue;
    if (!(md > 0.0) || !(vd > 0.0)) continue;
    if (all) {
      // The material leaves the donor (through this face, or through both faces in
      // the shares of their volume fluxes): mass and energy go in the same shares as
      // the volume, so what stays behind is round-off, which refresh() removes.
      sw.fm[m][f] = sgn * share * md;
      sw.fe[m][f] = sgn * share * st.energy(m)[D];
      fmsum += sgn * share * md;
      continue;
    }
    double rho_f = md / vd, e_f = st.energy(m)[D] / md;
    if (second && has_u && st.volume(m)[U] >= (1.0 - 1e-6) * VU &&
        st.volume(m)[A] >= (1.0 - 1e-6) * VA && vd >= (1.0 - 1e-6) * VD && st.mass(m)[U] > 0 &&
        st.mass(m)[A] > 0) {
      const double rD = rho_f, rU = st.mass(m)[U] / st.volume(m)[U],
                   rA = st.mass(m)[A] / st.volume(m)[A];
      const double eD = e_f, eU = st.energy(m)[U] / st.mass(m)[U],
                   eA = st.energy(m)[A] / st.mass(m)[A];
      rho_f = rD + 0.5 * van_leer(rD - rU, rA - rD) * (1.0 - nu);
      e_f = eD + 0.5 * van_leer(eD - eU, eA - eD) * (1.0 - nu);
    }
    double fmv = fvm[m] * rho_f, fev = fmv * e_f;
    if (fmv >= share * md) {
      // The reconstructed density would take more than the donor's share of its mass.
      fmv = share * md, fev = share * st.energy(m)[D];
    }
    sw.fm[m][f] = sgn * fmv;
    sw.fe[m][f] = sgn * fev;
    fmsum += sgn * fmv;
  }
  sw.fmass[f] = fmsum;
}

// 1. Material fluxes through the faces normal to D. Templated on the direction (here and below)
// so the strides and the boundary tests are fixed at compile time.
template <int D>
void material_fluxes(const Sweep& sw) {
  const int nm = sw.nm;
  const auto& n = sw.n;
  const auto dv = sw.dv;
  // Both faces of every active cell (closed walk): update_cells reads them all.
  constexpr Along az = D == 2 ? Along::face : Along::cell, ay = D == 1 ? Along::face : Along::cell,
                  ax = D == 0 ? Along::face : Along::cell;
  sw.act.for_rows(az, ay, ax, sw.par, [&](int k, int j, int i0, int i1) {
    const int r0[3] = {i0, j, k};
    const std::size_t f0 = sw.fidx(r0), f1 = f0 + static_cast<std::size_t>(i1 - i0);
    // A run's faces are consecutive: clear them in one stream per array.
    for (int m = 0; m < nm; ++m) {
      std::fill(sw.fv[m].begin() + f0, sw.fv[m].begin() + f1, 0.0);
      std::fill(sw.fm[m].begin() + f0, sw.fm[m].begin() + f1, 0.0);
      std::fill(sw.fe[m].begin() + f0, sw.fe[m].begin() + f1, 0.0);
    }
    std::fill(sw.fmass.begin() + f0, sw.fmass.begin() + f1, 0.0);
    for (int i = i0; i < i1; ++i) {
      const std::size_t f = f0 + static_cast<std::size_t>(i - i0);
      const double dvol = dv[f];
      if (dvol == 0.0) continue;
      const int ijk[3] = {i, j, k};
      const int a = ijk[D];
      if (a == 0 || a == n[D])
        boundary_face_flux<D>(sw, ijk, f, dvol);
      else
        interior_face_flux<D>(sw, ijk, f, dvol);
    }
  });
}

// 3. Cell update, material by material along each run (straight, vectorisable streams).
template <int D>
void update_cells(const Sweep& sw) {
  EulerState& st = sw.st;
  const int nm = sw.nm;
  const std::size_t fsd = sw.fs[D];
  sw.act.for_rows(Along::cell, Along::cell, Along::cell, sw.par, [&](int k, int j, int i0, int i1) {
    const int r0[3] = {i0, j, k};
    const std::size_t c0 = sw.cidx(r0), fl0 = sw.fidx(r0);
    const int len = i1 - i0;
    for (int m = 0; m < nm; ++m) {
      const double* fvl = sw.fv[m].data() + fl0;
      const double* fvh = fvl + fsd;
      double* vol = st.volume(m).data() + c0;
      for (int q = 0; q < len; ++q) vol[q] += fvl[q] - fvh[q];
      if (sw.mat[m].kind == MaterialKind::empty) continue;
      const double *fml = sw.fm[m].data() + fl0, *fml_h = fml + fsd;
      const double *fel = sw.fe[m].data() + fl0, *fel_h = fel + fsd;
      double* mass = st.mass(m).data() + c0;
      double* ener = st.energy(m).data() + c0;
      for (int q = 0; q < len; ++q) mass[q] += fml[q] - fml_h[q];
      for (int q = 0; q < len; ++q) ener[q] += fel[q] - fel_h[q];
    }
  });
}

// 4. Node-centred mass and momentum fluxes. The node's control volume spans from the centre of
// the cell below to the centre of the cell above in D; its faces carry (phi_low + phi_high) / 8
// from each of the (up to) four transverse cells, which keeps the nodal masses equal to the 1/8
// sums of the new cell masses.
template <int D>
void node_fluxes(const Sweep& sw) {
  constexpr int d = D, d1 = (D + 1) % 3, d2 = (D + 2) % 3;
  const EulerState& st = sw.st;
  const bool second = sw.second;
  const auto& n = sw.n;
  const double tiny = sw.tiny;
  const double* const u[3] = {st.velocity(0).data(), st.velocity(1).data(), st.velocity(2).data()};
  const double* const nmass = st.node_mass().data();
  const double* const fmass = sw.fmass.data();
  double* const psi = sw.psi[0].data();
  double* const gx = sw.psi[1].data();
  double* const gy = sw.psi[2].data();
  double* const gz = sw.psi[3].data();
  double* const gk = sw.psi[4].data();
  const std::size_t fsd = sw.fs[d], fs1 = sw.fs[1], fs2 = sw.fs[2], nsd = sw.ns[d];
  const std::size_t ps1 = sw.ps[1], ps2 = sw.ps[2];
  // Node-CV faces along D walked closed (update_nodes reads both of each active node's).
  constexpr Along az = D == 2 ? Along::psi : Along::node, ay = D == 1 ? Along::psi : Along::node,
                  ax = D == 0 ? Along::psi : Along::node;
  sw.act.for_rows(az, ay, ax, sw.par, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const int pijk[3] = {i, j, k};
      const std::size_t pidx = static_cast<std::size_t>(i) + ps1 * j + ps2 * k;
      const int p = pijk[d];
      // Mass flux through this node-CV face (between node p-1 and node p): the four
      // transverse cells in the order b2, b1 (the sum's order is part of the result).
      double s = 0;
      const bool low_b = p == 0, high_b = p == n[d] + 1;
      const int col = low_b ? 0 : (high_b ? n[d] - 1 : p - 1);
      const int fcol = low_b ? 0 : (high_b ? n[d] : col);
      const double w = low_b || high_b ? 0.25 : 0.125;
      const std::size_t add = low_b || high_b ? 0 : fsd;
      const bool inner =
          !low_b && !high_b && pijk[d1] > 0 && pijk[d1] < n[d1] && pijk[d2] > 0 && pijk[d2] < n[d2];
      if (inner) {
        // All four cells in the grid: no bounds, and an inactive cell (whose faces hold another
        // sweep's values) adds an exact +0 instead of being skipped, which leaves s unchanged
        // to the bit (no term is -0: mass fluxes start at +0 and sum non-(-0) values).
        for (int b2 = 0; b2 < 2; ++b2)
          for (int b1 = 0; b1 < 2; ++b1) {
            int fijk[3];
            fijk[d1] = pijk[d1] - 1 + b1, fijk[d2] = pijk[d2] - 1 + b2, fijk[d] = col;
            const bool on = sw.act.cell_active(fijk[0], fijk[1], fijk[2]);
            const std::size_t fl =
                static_cast<std::size_t>(fijk[0]) + fs1 * fijk[1] + fs2 * fijk[2];
            const double t = 0.125 * (fmass[fl] + fmass[fl + fsd]);
            s += on ? t : 0.0;
          }
      } else {
        const int c2lo = std::max(pijk[d2] - 1, 0), c2hi = std::min(pijk[d2], n[d2] - 1);
        const int c1lo = std::max(pijk[d1] - 1, 0), c1hi = std::min(pijk[d1], n[d1] - 1);
        for (int c2 = c2lo; c2 <= c2hi; ++c2)
          for (int c1 = c1lo; c1 <= c1hi; ++c1) {
            int fijk[3];
            fijk[d1] = c1, fijk[d2] = c2, fijk[d] = col;
            // Only active cells had their faces written in this sweep (the rest is void).
            if (!sw.act.cell_active(fijk[0], fijk[1], fijk[2])) continue;
            fijk[d] = fcol;
            const std::size_t fl =
                static_cast<std::size_t>(fijk[0]) + fs1 * fijk[1] + fs2 * fijk[2];
            // A face on the domain boundary counts once, with weight 1/4.
            s += add == 0 ? w * fmass[fl] : w * (fmass[fl] + fmass[fl + add]);
          }
      }
      psi[pidx] = s;
      if (s == 0.0) {
        gx[pidx] = gy[pidx] = gz[pidx] = gk[pidx] = 0.0;
        continue;
      }
      // Upwind node velocity, van Leer limited (first order next to massless nodes/edges).
      int nijk[3] = {i, j, k};
      const int up = s > 0 ? (low_b ? 0 : p - 1) : (high_b ? n[d] : p);
      nijk[d] = up;
      const std::size_t nup = sw.node(nijk[0], nijk[1], nijk[2]);
      double uf[3] = {u[0][nup], u[1][nup], u[2][nup]};
      if (second && !low_b && !high_b) {
        const int uu = s > 0 ? p - 2 : p + 1;
        if (uu >= 0 && uu <= n[d]) {
          // Downwind and upwind-of-upwind nodes, one node either side of nup along D.
          const std::size_t ndn = s > 0 ? nup + nsd : nup - nsd;
          const std::size_t nuu = s > 0 ? nup - nsd : nup + nsd;
          const double mu = nmass[nup];
          if (mu > tiny && nmass[ndn] > tiny && nmass[nuu] > tiny) {
            const double nu = std::min(std::abs(s) / mu, 1.0);
            for (int c = 0; c < 3; ++c) {
              const double a0 = u[c][nup] - u[c][nuu], a1 = u[c][ndn] - u[c][nup];
              uf[c] = u[c][nup] + 0.5 * van_leer(a0, a1) * (1.0 - nu);
            }
          }
        }
      }
      gx[pidx] = s * uf[0];
      gy[pidx] = s * uf[1];
      gz[pidx] = s * uf[2];
      gk[pidx] = 0.5 * s * (uf[0] * uf[0] + uf[1] * uf[1] + uf[2] * uf[2]);
    }
  });
}

// 6. Node update: new mass and momentum, u = P / M.
template <int D>
void update_nodes(const Sweep& sw) {
  EulerState& st = sw.st;
  const double tiny = sw.tiny;
  double* const u[3] = {st.velocity(0).data(), st.velocity(1).data(), st.velocity(2).data()};
  double* const nmass = st.node_mass().data();
  double* const dke = sw.dke.data();
  const double *psi = sw.psi[0].data(), *gx = sw.psi[1].data(), *gy = sw.psi[2].data(),
               *gz = sw.psi[3].data(), *gk = sw.psi[4].data();
  const std::size_t psd = sw.ps[D], ps1 = sw.ps[1], ps2 = sw.ps[2];
  sw.act.for_rows(Along::node, Along::node, Along::node, sw.par, [&](int k, int j, int i0, int i1) {
    const std::size_t nd0 = sw.node(i0, j, k),
                      pl0 = static_cast<std::size_t>(i0) + ps1 * j + ps2 * k;
    for (int q = 0; q < i1 - i0; ++q) {
      const std::size_t nd = nd0 + q, pl = pl0 + q, pr = pl + psd;
      const double m0 = nmass[nd];
      const double m1 = m0 + psi[pl] - psi[pr];
      const double px = m0 * u[0][nd] + gx[pl] - gx[pr];
      const double py = m0 * u[1][nd] + gy[pl] - gy[pr];
      const double pz = m0 * u[2][nd] + gz[pl] - gz[pr];
      const double ke0 =
          0.5 * m0 * (u[0][nd] * u[0][nd] + u[1][nd] * u[1][nd] + u[2][nd] * u[2][nd]) + gk[pl] -
          gk[pr];
      double vx = 0, vy = 0, vz = 0;
      if (m1 > tiny) {
        vx = px / m1, vy = py / m1, vz = pz / m1;
      }
      // In place: the fluxes above already read every neighbour this node needs.
      u[0][nd] = vx, u[1][nd] = vy, u[2][nd] = vz;
      nmass[nd] = m1;
      dke[nd] += ke0 - 0.5 * std::max(m1, 0.0) * (vx * vx + vy * vy + vz * vz);
    }
  });
}

} // namespace

void EulerSolver::remap(double /*dt*/) {
  // Active nodes start the sweeps with no remap energy; masses are those of the cells.
  act_.for_rows(Along::node, Along::node, Along::node, par_, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) dke_[node_index(i, j, k)] = 0.0;
  });
  // Alternate the sweep order each cycle so the splitting error does not favour one axis.
  if (cycle_ % 2 == 0) {
    sweep(0), sweep(1), sweep(2);
  } else {
    sweep(2), sweep(1), sweep(0);
  }
  apply_velocity_bc(true);
  deposit_remap_ke();
}

void EulerSolver::sweep(int d) {
  Sweep sw{*this, st_, mat_, fv_, fm_, fe_, fmass_, psi_, dke_, act_};
  sw.n = grid_.cells, sw.bc = bc_;
  sw.nm = nm_, sw.filler = filler_, sw.tiny = tiny_mass_;
  sw.second = opt_.second_order, sw.par = par_;
  sw.set_axis(d);
  const auto phases = [&]<int D>() {
    material_fluxes<D>(sw);
    tally_outflow_materials(D, sw.fs); // 2. boundary tallies (serial, deterministic)
    update_cells<D>(sw);
    node_fluxes<D>(sw);
    tally_outflow_momentum(D, sw.ps); // 5. boundary momentum and kinetic energy (serial)
    update_nodes<D>(sw);
  };
  if (d == 0)
    phases.template operator()<0>();
  else if (d == 1)
    phases.template operator()<1>();
  else
    phases.template operator()<2>();
}

void EulerSolver::deposit_remap_ke() {
  const auto corner = corner_offsets();
  // The momentum remap loses kinetic energy (it averages velocities); optionally it becomes
  // heat in the cells around each node, shared by each cell's share of the nodal mass.
  const auto [k0, k1] = act_.planes(Along::node);
  double* ke_plane = plane_sums(); // remap KE loss: all nodes, massless nodes
  act_.for_planes(k0, k1, par_, [&](int k) {
    double total = 0, lost = 0;
    act_.rows(k, Along::node, Along::node, Along::node, [&](int j, int i0, int i1) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t nd = node_index(i, j, k);
        total += dke_[nd];
        if (!(st_.node_mass()[nd] > tiny_mass_)) lost += dke_[nd];
      }
    });
    ke_plane[2 * (k - k0)] = total, ke_plane[2 * (k - k0) + 1] = lost;
  });
  double ke[2] = {0, 0};
  add_plane_sums(k1 - k0, 2, ke);
  totals_.remap_ke_J += ke[0];
  if (!opt_.ke_to_internal) return;
  totals_.remap_ke_lost_J += ke[1];
  act_.for_rows(Along::cell, Along::cell, Along::cell, par_, [&](int k, int j, int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      const std::size_t c = grid_.index(i, j, k);
      double mc = 0;
      for (int m : massive_) mc += st_.mass(m)[c];
      if (!(mc > 0.0)) continue;
      double e = 0;
      for (int a = 0; a < 8; ++a) {
        const std::size_t nd = node_index(i, j, k) + corner[a];
        if (st_.node_mass()[nd] > tiny_mass_) e += dke_[nd] * (0.125 * mc) / st_.node_mass()[nd];
      }
      for (int m : massive_) st_.energy(m)[c] += e * st_.mass(m)[c] / mc;
    }
  });
}

} // namespace si::euler
