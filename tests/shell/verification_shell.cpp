// Verification of the Belytschko-Tsay shell against closed-form references
// (../shared/reference/verification.md): patch tests, clamped plate frequency and deflection,
// Scordelis-Lo roof, energy conservation, edge springs, erosion.
#include "shell/shell_solver.hpp"
#include "support_shell.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

using namespace si;
using namespace si::shell;

namespace {

ShellSection section(double h, int points) {
  return test::single_layer(h, points);
}
ShellMaterial iso(double E, double nu, double rho) {
  return test::isotropic(E, nu, rho);
}

std::vector<int> all_nodes(std::size_t n) {
  std::vector<int> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

void expect_hourglass_small(const ShellSolver& s, const char* what) {
  const Energies e = s.energies();
  EXPECT_LT(e.hourglass, 0.05 * std::abs(e.internal)) << what;
  std::printf("[%s] hourglass/internal = %.3e\n", what, e.hourglass / e.internal);
}

} // namespace

// The reference is linear; the element is geometrically nonlinear, with an O(strain) difference.
// The displacement field is therefore scaled by kScale (strains ~1e-7) and stresses by 1/kScale.
constexpr double kScale = 1e-4;

TEST(ShellVerification, MembranePatch) {
  // Corners move with u = 1e-3 (x + y/2), v = 1e-3 (y + x/2); the distorted interior is free and
  // found by dynamic relaxation. Exact: sx = sy = 1333.3, txy = 400 in every element.
  ShellMesh mesh = test::patch_mesh();
  ShellOptions opt;
  opt.kinetic_damping = true;
  ShellSolver s(mesh, section(0.001, 2), iso(1e6, 0.25, 1.0), opt);
  const double T = 2e-3; // ramp time: boundary nodes move at constant speed, then stop
  for (int n : mesh.find_set("boundary")->nodes) {
    const double x = mesh.x[n], y = mesh.y[n];
    const double vx = kScale * 1e-3 * (x + y / 2) / T, vy = kScale * 1e-3 * (y + x / 2) / T;
    s.prescribe_velocity(std::to_string(n), std::vector<int>{n}, dof_all, {vx, vy, 0, 0, 0, 0},
                         {{T, 1.0}, {T * (1 + 1e-9), 0.0}});
  }
  s.fix("all_z", all_nodes(8), dof_z | dof_rotations);
  s.run_until(40 * T);
  double worst = 0;
  for (std::size_t e = 0; e < 5; ++e) {
    const double h = 0.001;
    const auto g = test::global_resultants(s, e);
    const double sx = g[0] / h / kScale, sy = g[1] / h / kScale, txy = g[2] / h / kScale;
    const double ref = 1e6 / (1 - 0.0625) * 1.25e-3; // 1333.33
    worst = std::max(
        {worst, std::abs(sx / ref - 1), std::abs(sy / ref - 1), std::abs(txy / 400.0 - 1)});
  }
  std::printf("[membrane patch] worst relative stress error = %.3e\n", worst);
  EXPECT_LT(worst, 1e-6);
  for (int n : mesh.find_set("interior")->nodes) {
    const double x = mesh.x[n], y = mesh.y[n];
    EXPECT_NEAR((s.state().x()[n] - x) / kScale, 1e-3 * (x + y / 2), 1e-6 * 1e-3 * 0.24);
    EXPECT_NEAR((s.state().y()[n] - y) / kScale, 1e-3 * (y + x / 2), 1e-6 * 1e-3 * 0.24);
  }
}

TEST(ShellVerification, BendingPatch) {
  // Every node follows w = 1e-3 (x^2 + xy + y^2) / 2 with the Mindlin rotations of that field
  // (theta_x = w_y, theta_y = -w_x). Constant curvature in every distorted element:
  // M = -D (w_xx + nu w_yy) = -1.111e-7, Mxy = -D (1 - nu) w_xy = -3.333e-8 (M = int z sigma dz).
  ShellMesh mesh = test::patch_mesh();
  ShellSolver s(mesh, section(0.001, 2), iso(1e6, 0.25, 1.0), {});
  const double T = 1e-3;
  for (std::size_t n = 0; n < 8; ++n) {
    const double x = mesh.x[n], y = mesh.y[n];
    const double w = kScale * 1e-3 * (x * x + x * y + y * y) / 2;
    const double wx = kScale * 1e-3 * (x + y / 2), wy = kScale * 1e-3 * (y + x / 2);
    s.prescribe_velocity(std::to_string(n), std::vector<int>{static_cast<int>(n)}, dof_all,
                         {0, 0, w / T, wy / T, -wx / T, 0}, {{T, 1.0}, {T * (1 + 1e-9), 0.0}});
  }
  s.run_until(1.5 * T);
  const double D = 1e6 * 1e-9 / (12 * (1 - 0.0625));
  const double mref = -D * 1.25e-3, mxyref = -D * 0.75 * 0.5e-3;
  double worst = 0;
  for (std::size_t e = 0; e < 5; ++e) {
    const auto g = test::global_resultants(s, e);
    const double mx = g[3] / kScale, my = g[4] / kScale, mxy = g[5] / kScale;
    worst = std::max(
        {worst, std::abs(mx / mref - 1), std::abs(my / mref - 1), std::abs(mxy / mxyref - 1)});
  }
  std::printf("[bending patch] Mx ref %.4e, Mxy ref %.4e, worst relative error = %.3e\n", mref,
              mxyref, worst);
  EXPECT_NEAR(mref, -1.111e-7, 1e-10);
  EXPECT_NEAR(mxyref, -3.333e-8, 1e-11);
  EXPECT_LT(worst, 1e-6);
}

namespace {

struct PlateRun {
  double lambda;
  double hg_ratio;
  double drift;
};

/// Clamped square plate a = 1, h = 0.01, steel; free vibration from the initial velocity
/// sin^2(pi x) sin^2(pi y); frequency from the zero crossings of the modal coordinate.
PlateRun clamped_plate_frequency(int n, double periods) {
  const double a = 1.0, h = 0.01, E = 2.0e11, nu = 0.3, rho = 7800.0;
  ShellMesh mesh = structured_rectangle(0, 0, a, a, n, n);
  ShellSolver s(mesh, section(h, 2), iso(E, nu, rho), {});
  s.fix("edges", mesh.find_set("edge_all")->nodes, dof_all);
  std::vector<double> vx(s.num_nodes(), 0.0), vy = vx, vz = vx, wx = vx, wy = vx, wz = vx;
  const double k = std::numbers::pi / a;
  for (std::size_t i = 0; i < s.num_nodes(); ++i) {
    const double sx = std::sin(k * mesh.x[i]), sy = std::sin(k * mesh.y[i]);
    const double cx = std::cos(k * mesh.x[i]), cy = std::cos(k * mesh.y[i]);
    vz[i] = 1e-3 * sx * sx * sy * sy;
    wx[i] = 1e-3 * sx * sx * 2 * k * sy * cy; // rotation rates of the same field
    wy[i] = -1e-3 * 2 * k * sx * cx * sy * sy;
  }
  s.set_velocity(vx, vy, vz);
  s.set_angular_velocity(wx, wy, wz);
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double omega_ref = 35.99 / (a * a) * std::sqrt(D / (rho * h));
  const double t_end = periods * 2 * std::numbers::pi / omega_ref;
  std::vector<double> t, w;
  const double e0 = s.energies().kinetic;
  double drift = 0;
  while (s.time() < t_end) {
    s.step();
    t.push_back(s.time());
    // Mass-weighted projection on the initial shape: higher modes, nearly M-orthogonal to it,
    // barely show, so the zero crossings are those of the first mode.
    double q = 0;
    for (std::size_t i = 0; i < s.num_nodes(); ++i)
      q += s.mass()[i] * vz[i] * (s.state().z()[i] - s.initial_z()[i]);
    w.push_back(q);
    if (s.cycle() % 50 == 0) drift = std::max(drift, std::abs(s.energies().error()) / e0);
  }
  const double omega = 2 * std::numbers::pi / test::mean_period(t, w);
  const Energies en = s.energies();
  return {omega * a * a * std::sqrt(rho * h / D), en.hourglass / en.internal, drift};
}

} // namespace

TEST(ShellVerification, ClampedPlateFirstFrequencyConverges) {
  // Leissa: lambda = omega a^2 sqrt(rho h / D) = 35.99 for the clamped square plate.
  double prev_err = 1e9;
  for (int n : {10, 20, 40}) {
    const PlateRun r = clamped_plate_frequency(n, n == 40 ? 1.6 : 2.1);
    const double err = std::abs(r.lambda / 35.99 - 1);
    std::printf("[clamped plate %dx%d] lambda = %.4f (error %.3f %%), hourglass/internal %.2e\n", n,
                n, r.lambda, 100 * err, r.hg_ratio);
    EXPECT_LT(err, prev_err) << "error must fall under refinement";
    if (prev_err < 1e8) {
      const double order = std::log2(prev_err / err);
      std::printf("[clamped plate] observed order %.2f\n", order);
      // Measured 1.74 then 1.06 with the shear-scaled, rotation-coupled w-hourglass (2.2 with
      // the plain BT w-hourglass, which fails the Scordelis-Lo roof by +51 %): at least first.
      EXPECT_GT(order, 0.9);
    }
    EXPECT_LT(r.hg_ratio, 0.05);
    prev_err = err;
    if (n == 40) {
      EXPECT_LT(err, 0.02);
    }
  }
}

TEST(ShellVerification, ClampedPlateUniformPressure) {
  // w_max = alpha q a^4 / D, alpha = 0.00126 (nu = 0.3), by dynamic relaxation. Small load:
  // w/h ~ 1e-3 (linear reference). 40 x 40: validation_shell.cpp.
  const auto [alpha, hg] = test::clamped_plate_pressure_alpha(20);
  std::printf("[clamped plate pressure 20x20] alpha = %.6f (ref 0.00126, error %.2f %%), "
              "hourglass/internal %.2e\n",
              alpha, 100 * (alpha / 0.00126 - 1), hg);
  EXPECT_NEAR(alpha / 0.00126, 1.0, 0.03);
  EXPECT_LT(hg, 0.05);
}

TEST(ShellVerification, ScordelisLoRoof) {
  // R = 25, L = 50, t = 0.25, 40 deg, E = 4.32e8, nu = 0, 90 per unit area downwards, rigid
  // diaphragms at the ends. Quarter model; free-edge midspan vertical deflection 0.3024 (linear:
  // the load is scaled by 1e-3, the deflection by 1e3, since 0.3 is 1.2 thicknesses).
  const double R = 25, L = 50, t = 0.25;
  double prev = 0;
  for (int n : {8, 16}) {
    ShellMesh mesh = test::roof_mesh(R, L / 2, 40.0, n, n);
    ShellOptions opt;
    opt.kinetic_damping = true;
    ShellSolver s(mesh, section(t, 2), iso(4.32e8, 0.0, 100.0), opt);
    s.fix("diaphragm", mesh.find_set("diaphragm")->nodes, dof_x | dof_z);
    s.fix("midspan", mesh.find_set("midspan")->nodes, dof_y | dof_rx | dof_rz);
    s.fix("crown", mesh.find_set("crown")->nodes, dof_x | dof_ry | dof_rz);
    PressureLoad g;
    g.magnitude_Pa = 90.0 * 1e-3;
    g.follower = false;
    g.direction = {0, 0, -1};
    s.add_pressure(g);
    const int tip = mesh.find_set("free_edge")->nodes.front(); // phi = 40 deg, y = 0
    double last = 0;
    for (int block = 0; block < 400; ++block) {
      for (int i = 0; i < 500; ++i) s.step();
      const double w = -(s.state().z()[tip] - s.initial_z()[tip]) * 1e3;
      if (block > 4 && std::abs(w - last) < 1e-6 * std::abs(w)) break;
      last = w;
    }
    const double w = -(s.state().z()[tip] - s.initial_z()[tip]) * 1e3;
    std::printf("[Scordelis-Lo %dx%d] w = %.5f (ref 0.3024, error %.2f %%), cycles %lld\n", n, n, w,
                100 * (w / 0.3024 - 1), s.cycle());
    expect_hourglass_small(s, "Scordelis-Lo");
    if (n == 16) {
      EXPECT_NEAR(w / 0.3024, 1.0, 0.05);
      EXPECT_LT(std::abs(w / 0.3024 - 1), std::abs(prev / 0.3024 - 1) + 0.005);
    }
    prev = w;
  }
}

TEST(ShellVerification, PinchedCylinder) {
  // Radial displacement under the load 1.82488e-5 (32 x 32: validation_shell.cpp).
  double prev = 1e9;
  for (int n : {8, 16}) {
    const auto [w, hg] = test::pinched_cylinder(n);
    const double err = std::abs(w / 1.82488e-5 - 1);
    std::printf("[pinched cylinder %dx%d] w = %.5e (ratio %.4f), hourglass/internal %.2e\n", n, n,
                w, w / 1.82488e-5, hg);
    EXPECT_LT(err, prev);
    EXPECT_LT(hg, 0.05);
    prev = err;
  }
  EXPECT_LT(prev, 0.05);
}

TEST(ShellVerification, CurvedTubeBendsAsABeam) {
  // Curved facets in membrane shear and hoop action: a long thin tube (R = 1, L = 20, t = 0.02,
  // nu = 0) on end diaphragms under its weight q per area deflects as a Timoshenko beam,
  // 5 w L^4 / (384 E I) (1 + 384 E I / (40 L^2 G A_s)), I = pi R^3 t, A_s = pi R t, w = 2 pi R q.
  // Half model in the arc (symmetry at x = 0), half in length; mean of top and bottom deflection
  // (removes the ovalisation).
  const double R = 1, L = 20, t = 0.02, E = 1e9, q = 1e-3, pi = std::numbers::pi;
  const double I = pi * R * R * R * t, w = q * 2 * pi * R;
  const double ref = 5 * w * std::pow(L, 4) / (384 * E * I) *
                     (1 + 384 * E * I / (40 * L * L * (E / 2) * pi * R * t));
  double prev = 1e9;
  for (int n : {12, 24}) {
    ShellMesh mesh = test::roof_mesh(R, L / 2, 180.0, n, 5 * n / 3);
    ShellOptions opt;
    opt.kinetic_damping = true;
    ShellSolver s(mesh, section(t, 2), iso(E, 0.0, 1000.0), opt);
    s.fix("diaphragm", mesh.find_set("diaphragm")->nodes, dof_x | dof_z);
    s.fix("midspan", mesh.find_set("midspan")->nodes, dof_y | dof_rx | dof_rz);
    s.fix("top", mesh.find_set("crown")->nodes, dof_x | dof_ry | dof_rz);
    s.fix("bottom", mesh.find_set("free_edge")->nodes, dof_x | dof_ry | dof_rz);
    PressureLoad g;
    g.magnitude_Pa = q;
    g.follower = false;
    s.add_pressure(g);
    const int top = mesh.find_set("crown")->nodes[0], bot = mesh.find_set("free_edge")->nodes[0];
    double last = 0;
    for (int block = 0; block < 200; ++block) {
      for (int i = 0; i < 500; ++i) s.step();
      const double d = -(s.state().z()[top] - s.initial_z()[top]);
      if (block > 3 && std::abs(d - last) < 1e-6 * std::abs(d)) break;
      last = d;
    }
    const double d =
        -0.5 * (s.state().z()[top] - s.initial_z()[top] + s.state().z()[bot] - s.initial_z()[bot]);
    const double err = std::abs(d / ref - 1);
    std::printf("[tube %dx%d] deflection %.5e (beam %.5e, error %.2f %%), cycles %lld\n", n,
                5 * n / 3, d, ref, 100 * err, s.cycle());
    EXPECT_LT(err, 0.02);
    EXPECT_LT(err, prev);
    prev = err;
    expect_hourglass_small(s, "tube");
  }
}

TEST(ShellVerification, FreeVibrationEnergyDrift) {
  // No damping: total energy (kinetic + internal + hourglass) constant within 0.5 % over 1000
  // periods of the highest mode (T_max ~ pi dt_crit). Initial velocity mixes low and high modes.
  const double a = 0.5, h = 0.005;
  ShellMesh mesh = structured_rectangle(0, 0, a, a, 12, 12);
  ShellSolver s(mesh, section(h, 3), iso(7e10, 0.33, 2700.0), {});
  s.fix("edges", mesh.find_set("edge_all")->nodes, dof_all);
  std::vector<double> vx(s.num_nodes()), vy(s.num_nodes()), vz(s.num_nodes());
  for (std::size_t i = 0; i < s.num_nodes(); ++i) {
    const double x = std::numbers::pi * mesh.x[i] / a, y = std::numbers::pi * mesh.y[i] / a;
    vz[i] = 0.1 * std::sin(x) * std::sin(y) + 0.03 * std::sin(5 * x) * std::sin(4 * y);
    vx[i] = 0.05 * std::sin(2 * x) * std::sin(3 * y);
    vy[i] = 0.05 * std::sin(6 * x) * std::sin(y);
  }
  s.set_velocity(vx, vy, vz);
  const double dt_crit = s.stable_dt() / 0.67;
  const double t_end = 1000 * std::numbers::pi * dt_crit;
  const double e0 = s.energies().total();
  double drift = 0, hgmax = 0;
  while (s.time() < t_end) {
    s.step();
    if (s.cycle() % 20 == 0) {
      const Energies e = s.energies();
      drift = std::max(drift, std::abs(e.total() - e0) / e0);
      hgmax = std::max(hgmax, e.hourglass / std::max(e.internal, 1e-30));
    }
  }
  std::printf("[free vibration] cycles %lld, max energy drift %.3e, max hourglass/internal %.3e\n",
              s.cycle(), drift, hgmax);
  EXPECT_LT(drift, 0.005);
  expect_hourglass_small(s, "free vibration");
}

TEST(ShellVerification, EdgeSpringsSlipAtTheYieldForce) {
  // A strip pulled at its right edge, its left edge held by in-plane springs (k, Fy per node):
  // the spring forces never exceed Fy, the edge slips once Fy is reached, total reaction 3 Fy.
  const double lx = 0.2, ly = 0.05, h = 0.002;
  ShellMesh mesh = structured_rectangle(0, 0, lx, ly, 8, 2);
  ShellSolver s(mesh, section(h, 2), iso(7e10, 0.3, 2700.0), {});
  SpringConfig cfg;
  cfg.stiffness_N_m = 2e6;
  cfg.yield_force_N = 500.0;
  cfg.directions = "inplane";
  const auto& left = mesh.find_set("edge_xmin")->nodes;
  s.add_springs("left_springs", left, cfg);
  s.fix("plane", all_nodes(s.num_nodes()), dof_z | dof_rotations);
  s.fix("pin_y", std::vector<int>{0}, dof_y);
  const double v = 0.5; // m/s: quasi-static (wave transit 40 us, run 4 ms)
  s.prescribe_velocity("pull", mesh.find_set("edge_xmax")->nodes, dof_x, {v, 0, 0, 0, 0, 0},
                       {{0.0, 0.0}, {2e-4, 1.0}});
  double fmax_node = 0;
  bool slipped_at_yield = false;
  while (s.time() < 4e-3) {
    s.step();
    const auto r = s.set_reaction("left_springs");
    fmax_node = std::max(fmax_node, std::abs(r[0]));
    const double u_left = s.state().x()[left[1]] - s.initial_x()[left[1]];
    if (u_left > 2 * cfg.yield_force_N / cfg.stiffness_N_m) slipped_at_yield = true;
    ASSERT_LE(std::abs(r[0]), 3 * cfg.yield_force_N * (1 + 1e-12));
  }
  const auto r = s.set_reaction("left_springs");
  const auto pull = s.set_reaction("pull");
  std::printf("[springs] left reaction %.3f N (3 Fy = %.1f), pull reaction %.3f N, slip %.3e m\n",
              r[0], 3 * cfg.yield_force_N, pull[0],
              s.state().x()[left[1]] - s.initial_x()[left[1]]);
  EXPECT_TRUE(slipped_at_yield);
  EXPECT_NEAR(r[0], -3 * cfg.yield_force_N, 1e-9 * cfg.yield_force_N);
  EXPECT_NEAR(pull[0], 3 * cfg.yield_force_N, 0.05 * cfg.yield_force_N);
  const Energies e = s.energies();
  EXPECT_LT(std::abs(e.error()), 0.01 * e.external_work);
}

TEST(ShellVerification, ErosionRemovesFailedElements) {
  // A strip pulled in x (nu = 0): the effective strain (2/sqrt(3)) e11 reaches the erosion strain
  // 0.01 at e11 = 0.00866; the element is removed from the force pass, its internal
  // energy moves to the eroded energy and the balance still closes.
  const double lx = 0.1, ly = 0.02, h = 0.002;
  ShellMesh mesh = structured_rectangle(0, 0, lx, ly, 5, 1);
  ShellMaterial mat = iso(7e10, 0.0, 2700.0);
  mat.elastic.erosion_strain = 0.01;
  ShellSolver s(mesh, section(h, 2), mat, {});
  s.fix("plane", all_nodes(s.num_nodes()), dof_z | dof_y | dof_rotations);
  s.fix("left", mesh.find_set("edge_xmin")->nodes, dof_x);
  const double v = 1.0;
  s.prescribe_velocity("pull", mesh.find_set("edge_xmax")->nodes, dof_x, {v, 0, 0, 0, 0, 0},
                       {{0.0, 0.0}, {1e-4, 1.0}});
  double strain_at_erosion = -1, eint_before = 0;
  while (s.time() < 2e-3 && s.eroded_count() == 0) {
    eint_before = s.energies().internal;
    s.step();
    if (s.eroded_count() > 0) {
      const int right = mesh.find_set("edge_xmax")->nodes.front();
      strain_at_erosion = (s.state().x()[right] - s.initial_x()[right]) / lx;
    }
  }
  ASSERT_GT(s.eroded_count(), 0u);
  for (int i = 0; i < 200; ++i) s.step();
  const Energies e = s.energies();
  const double expected = std::sqrt(3.0) / 2 * 0.01;
  std::printf("[erosion] mean strain at erosion %.5f (criterion %.5f), eroded %zu, eroded energy "
              "%.4f J (internal before %.4f J), energy error %.2e J\n",
              strain_at_erosion, expected, s.eroded_count(), e.eroded, eint_before, e.error());
  EXPECT_NEAR(strain_at_erosion, expected, 0.03 * expected);
  EXPECT_GT(e.eroded, 0.0);
  for (std::size_t el = 0; el < s.num_elements(); ++el) {
    if (!s.state().eroded()[el]) continue;
    for (int k = 0; k < 24; ++k)
      EXPECT_EQ(s.state().element_forces()[24 * el + k], 0.0); // out of the force pass
  }
  EXPECT_LT(std::abs(e.error()), 0.02 * e.external_work);
  ShellFrame f;
  s.fill_frame(f);
  std::size_t flagged = 0;
  for (auto x : f.eroded) flagged += x;
  EXPECT_EQ(flagged, s.eroded_count());
}
