// Unit tests of the Belytschko-Tsay shell: invariants (rigid motion, objectivity), the critical
// step formula, mass lumping, energy consistency of the forces, determinism over threads.
#include "core/error.hpp"
#include "shell/shell_solver.hpp"
#include "support_shell.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace si;
using namespace si::shell;

namespace {

ShellMaterial steel() {
  return test::isotropic(2.0e11, 0.3, 7800.0);
}
ShellSection section(double h, int points) {
  return test::single_layer(h, points);
}

/// Rotation matrix about a unit axis.
std::array<double, 9> rotation(std::array<double, 3> a, double angle) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (double& c : a) c /= n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {t * a[0] * a[0] + c,        t * a[0] * a[1] - s * a[2], t * a[0] * a[2] + s * a[1],
          t * a[0] * a[1] + s * a[2], t * a[1] * a[1] + c,        t * a[1] * a[2] - s * a[0],
          t * a[0] * a[2] - s * a[1], t * a[1] * a[2] + s * a[0], t * a[2] * a[2] + c};
}

/// A curved, distorted 3 x 3 patch (part of a cylinder, nodes jittered).
ShellMesh curved_patch() {
  ShellMesh m = test::roof_mesh(0.5, 0.3, 30.0, 3, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (std::size_t n = 0; n < m.num_nodes(); ++n) m.x[n] += u(rng), m.y[n] += u(rng);
  return m;
}

/// Random nodal velocities in (-1, 1) m/s and rotation rates in (-w, w) rad/s; returns the nodes.
test::NodeArrays random_motion(ShellSolver& s, unsigned seed, double w) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  test::NodeArrays na = test::nodes_of(s);
  for (std::size_t n = 0; n < s.num_nodes(); ++n) {
    na.vx[n] = u(rng), na.vy[n] = u(rng), na.vz[n] = u(rng);
    na.wx[n] = w * u(rng), na.wy[n] = w * u(rng), na.wz[n] = w * u(rng);
  }
  test::put_nodes(s, na);
  return na;
}

} // namespace

TEST(ShellUnit, GaussLegendreIntegratesPolynomials) {
  for (int n = 1; n <= 8; ++n) {
    std::vector<double> x, w;
    gauss_legendre(n, x, w);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], p);
      const double exact = (p % 2) ? 0.0 : 2.0 / (p + 1);
      EXPECT_NEAR(s, exact, 1e-13) << "n=" << n << " p=" << p;
    }
  }
}

TEST(ShellUnit, CriticalStepFormula) {
  // One a x b element: dt = safety * (A / longest side) / c, c = sqrt(E / (rho (1 - nu^2))).
  const double a = 0.02, b = 0.05;
  ShellMesh mesh = structured_rectangle(0, 0, a, b, 1, 1);
  ShellOptions opt;
  opt.dt_safety = 0.67;
  ShellSolver s(mesh, section(0.001, 2), steel(), opt);
  const double c = std::sqrt(2.0e11 / (7800.0 * (1 - 0.09)));
  EXPECT_NEAR(s.state().critical_dt()[0], (a * b / b) / c, 1e-15);
  EXPECT_NEAR(s.stable_dt(), 0.67 * a / c, 1e-15);
}

// A nearly failed strip at a hole's rim is stretched far beyond its mesh size while its nodal
// rotational inertia stays scaled from the initial area; the out-of-plane hourglass mode, whose
// rotation arms are the current coordinates, then outruns the membrane step (the 424 x 97
// half-ring at 147.5 m/s: omega dt = 2.02, the energy error 4.38). Here: a 4 mm square steel
// element moved, stress-free, to 24 x 8 mm. Its step must follow that mode, and the mode, set
// going, must stay bounded.
TEST(ShellUnit, StretchedElementStepFollowsTheWarpModeAndStaysStable) {
  const double a0 = 0.004, h = 0.0032, rho = 7800.0;
  ShellMesh mesh = structured_rectangle(0, 0, a0, a0, 1, 1);
  ShellOptions opt;
  opt.dt_safety = 0.67;
  ShellSolver s(mesh, section(h, 3), steel(), opt);
  test::NodeArrays na = test::nodes_of(s);
  const double a = 6 * a0, b = 2 * a0;
  for (std::size_t n = 0; n < s.num_nodes(); ++n) na.x[n] *= 6, na.y[n] *= 2;
  // The out-of-plane hourglass pattern h = (1, -1, 1, -1) in the node order of the quad.
  const auto& q = s.quads()[0];
  const double hv[4] = {1e-3, -1e-3, 1e-3, -1e-3};
  for (int i = 0; i < 4; ++i) na.vz[static_cast<std::size_t>(q[i])] = hv[i];
  test::put_nodes(s, na);
  s.compute_forces(0.0);
  // omega^2 = C_w sum g^2 (1/m + arm^2 / I), C_w = k_s G t A (B.B) / 6 (docs/shell.md).
  const double G = 2.0e11 / (2 * 1.3), ks = 5.0 / 6.0;
  const double m = rho * h * a0 * a0 / 4, I = m * std::max(h * h / 12, a0 * a0 / 8);
  const double Cw = ks * G * h * (a * b) * (1 / (a * a) + 1 / (b * b)) / 6;
  const double arm2 = 0.25 * (0.25 * a * a + 0.25 * b * b);
  const double omega = std::sqrt(Cw * 4 * (1 / m + arm2 / I));
  const double c = std::sqrt(2.0e11 / (rho * (1 - 0.09)));
  const double membrane = a * b / std::sqrt(a * a + b * b) / c;
  ASSERT_LT(2 / omega, 0.5 * membrane); // the case this test is about
  EXPECT_NEAR(s.state().critical_dt()[0], 2 / omega, 1e-9 * (2 / omega));
  EXPECT_LT(s.stable_dt() * omega, 2.0);
  double vmax = 0;
  for (int it = 0; it < 400; ++it) {
    s.step();
    for (double v : s.state().vz()) vmax = std::max(vmax, std::abs(v));
  }
  EXPECT_LT(vmax, 1e-2); // a growing mode reaches any bound within a few dozen steps
}

// The hourglass forces must do exactly the work its energy books (Q . qdot): the membrane rates
// of a warped element hold the w gradient times the warp offsets, and their conjugate z forces
// were missing, so a folded element's hourglass fed its nodes energy its internal energy paid
// (-2 kJ on the 155 m/s half-ring). A free, strongly warped elastic element set moving at random:
// its internal energy (what the forces did, less the hourglass's share) stays the stored energy
// of an elastic material, never below zero.
TEST(ShellUnit, WarpedElementHourglassDoesTheWorkItsEnergyBooks) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.01, 0.01, 1, 1);
  const auto& q0 = mesh.quads[0];
  mesh.z[static_cast<std::size_t>(q0[0])] = 0.004, mesh.z[static_cast<std::size_t>(q0[2])] = 0.004;
  ShellSolver s(mesh, section(0.001, 3), steel(), {});
  random_motion(s, 11, 200.0);
  double low = 0, high = 0;
  for (int it = 0; it < 2000; ++it) {
    s.step();
    low = std::min(low, s.state().internal_energy()[0]);
    high = std::max(high, s.state().internal_energy()[0]);
  }
  ASSERT_GT(high, 0.0);
  EXPECT_GT(low, -1e-3 * high) << "internal energy " << low << " J, largest " << high << " J";
}

TEST(ShellUnit, LumpedMassAndInertia) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.3, 0.2, 6, 4);
  const double h = 0.004;
  ShellSolver s(mesh, section(h, 2), steel(), {});
  double m = 0, I = 0;
  for (std::size_t n = 0; n < s.num_nodes(); ++n) m += s.mass()[n], I += s.inertia()[n];
  EXPECT_NEAR(m, 7800.0 * h * 0.06, 1e-12 * m);
  const double A = 0.05 * 0.05; // element area
  EXPECT_NEAR(I, m * std::max(h * h / 12, A / 8), 1e-12 * I);
}

TEST(ShellUnit, RigidBodyVelocityGivesNoStrainOrForce) {
  ShellMesh mesh = curved_patch();
  ShellSolver s(mesh, section(0.002, 3), steel(), {});
  const std::array<double, 3> w{0.3, -1.2, 0.7}, v0{2.0, -1.0, 0.5};
  test::NodeArrays na = test::nodes_of(s);
  for (std::size_t n = 0; n < s.num_nodes(); ++n) {
    const double r[3] = {na.x[n], na.y[n], na.z[n]};
    na.vx[n] = v0[0] + w[1] * r[2] - w[2] * r[1];
    na.vy[n] = v0[1] + w[2] * r[0] - w[0] * r[2];
    na.vz[n] = v0[2] + w[0] * r[1] - w[1] * r[0];
    na.wx[n] = w[0], na.wy[n] = w[1], na.wz[n] = w[2];
  }
  test::put_nodes(s, na);
  s.compute_forces(1e-4);
  double emax = 0, fmax = 0, hmax = 0;
  for (double e : s.state().point_strains()) emax = std::max(emax, std::abs(e));
  for (double f : s.state().internal_forces()) fmax = std::max(fmax, std::abs(f));
  for (double q : s.state().hourglass_forces()) hmax = std::max(hmax, std::abs(q));
  for (double g : s.state().shear_strains()) emax = std::max(emax, std::abs(g));
  EXPECT_LT(emax, 1e-17);
  EXPECT_LT(fmax, 1e-5); // N; a strain of 1e-4 would give ~1e4 N here
  EXPECT_LT(hmax, 1e-5);
}

TEST(ShellUnit, FiniteRotationRotatesForces) {
  // Objectivity: strain a patch, rotate every node by a finite rotation, the stored co-rotational
  // state must give the rotated nodal forces.
  ShellMesh mesh = curved_patch();
  ShellSolver s(mesh, section(0.002, 3), steel(), {});
  test::NodeArrays na = random_motion(s, 7, 20.0);
  s.compute_forces(1e-5);
  for (auto* v : {&na.vx, &na.vy, &na.vz, &na.wx, &na.wy, &na.wz}) v->assign(s.num_nodes(), 0.0);
  test::put_nodes(s, na);
  s.compute_forces(0.0);
  const auto fint = s.state().internal_forces();
  const std::vector<double> f0(fint.begin(), fint.end());
  const auto R = rotation({1.0, 2.0, -0.5}, 0.9);
  for (std::size_t n = 0; n < s.num_nodes(); ++n) {
    const double r[3] = {na.x[n], na.y[n], na.z[n]};
    na.x[n] = R[0] * r[0] + R[1] * r[1] + R[2] * r[2];
    na.y[n] = R[3] * r[0] + R[4] * r[1] + R[5] * r[2];
    na.z[n] = R[6] * r[0] + R[7] * r[1] + R[8] * r[2];
  }
  test::put_nodes(s, na);
  s.compute_forces(0.0);
  double fscale = 0, err = 0;
  for (std::size_t n = 0; n < s.num_nodes(); ++n)
    for (int part = 0; part < 2; ++part) {
      const double* a = &f0[6 * n + 3 * part];
      for (int i = 0; i < 3; ++i) {
        const double rf = R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2];
        err = std::max(err, std::abs(rf - s.state().internal_forces()[6 * n + 3 * part + i]));
        fscale = std::max(fscale, std::abs(a[i]));
      }
    }
  ASSERT_GT(fscale, 1.0);
  EXPECT_LT(err, 1e-10 * fscale);
}

TEST(ShellUnit, InternalEnergyMatchesStrainEnergy) {
  // Forces and energy are consistent: the work of the nodal forces (trapezoid of f.v) over a
  // linear ramp of a random smooth deformation equals 1/2 integral of sigma:eps (+ hourglass).
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 4, 2);
  const double h = 0.002, E = 2.0e11, nu = 0.3;
  ShellOptions opt;
  opt.hourglass = {0.0, 0.0, 0.0}; // pure element energy
  ShellSolver s(mesh, section(h, 3), steel(), opt);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  std::vector<double> v(6 * s.num_nodes());
  for (double& x : v) x = u(rng);
  const double dt = 1e-7;
  test::NodeArrays na = test::nodes_of(s);
  for (int it = 0; it < 10; ++it) {
    for (std::size_t n = 0; n < s.num_nodes(); ++n) {
      na.vx[n] = v[6 * n], na.vy[n] = v[6 * n + 1], na.vz[n] = v[6 * n + 2];
      na.wx[n] = 10 * v[6 * n + 3], na.wy[n] = 10 * v[6 * n + 4], na.wz[n] = 10 * v[6 * n + 5];
    }
    test::put_nodes(s, na);
    s.compute_forces(dt);
    for (std::size_t n = 0; n < s.num_nodes(); ++n)
      na.x[n] += dt * na.vx[n], na.y[n] += dt * na.vy[n], na.z[n] += dt * na.vz[n];
    test::put_nodes(s, na);
  }
  double work = 0, strain_energy = 0;
  const double q = E / (1 - nu * nu), G = E / (2 * (1 + nu));
  std::vector<double> z, w;
  gauss_legendre(3, z, w);
  for (std::size_t e = 0; e < s.num_elements(); ++e) {
    work += s.state().internal_energy()[e];
    double ue = 0;
    for (int k = 0; k < 3; ++k) {
      const double* p = &s.state().point_strains()[3 * (3 * e + k)];
      const double sxx = q * (p[0] + nu * p[1]), syy = q * (p[1] + nu * p[0]), txy = G * p[2];
      ue += 0.5 * w[k] * 0.5 * h * (sxx * p[0] + syy * p[1] + txy * p[2]);
    }
    const double g2 = s.state().shear_strains()[2 * e] * s.state().shear_strains()[2 * e] +
                      s.state().shear_strains()[2 * e + 1] * s.state().shear_strains()[2 * e + 1];
    ue += 0.5 * 5.0 / 6.0 * G * h * g2;
    strain_energy += ue * 0.05 * 0.05;
  }
  ASSERT_GT(strain_energy, 0.0);
  EXPECT_NEAR(work / strain_energy, 1.0, 1e-4);
}

TEST(ShellUnit, ErodesElementsBelowMinimumStep) {
  // Two elements, one 10x smaller: with TSIZE between their steps only the small one erodes.
  ShellMesh mesh;
  mesh.x = {0, 0.1, 0.1, 0, 0.11, 0.11};
  mesh.y = {0, 0, 0.1, 0.1, 0, 0.1};
  mesh.z.assign(6, 0.0);
  mesh.quads = {{0, 1, 2, 3}, {1, 4, 5, 2}};
  const double c = std::sqrt(2.0e11 / (7800.0 * 0.91));
  ShellOptions opt;
  opt.erosion_min_dt_s = 0.05 / c;
  ShellSolver s(mesh, section(0.001, 2), steel(), opt);
  EXPECT_EQ(s.state().eroded()[0], 0);
  EXPECT_EQ(s.state().eroded()[1], 1);
  EXPECT_NEAR(s.stable_dt(), opt.dt_safety * 0.1 / c, 1e-15);
}

TEST(ShellUnit, InplaceSpringsAreNormalToTheEdge) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 4, 2);
  ShellSolver s(mesh, section(0.001, 2), steel(), {});
  SpringConfig cfg;
  s.add_springs("left", mesh.find_set("edge_xmin")->nodes, cfg);
  // Pull the left edge by a known amount: each spring's force is -k u along x, none along y.
  test::NodeArrays na = test::nodes_of(s);
  for (int n : mesh.find_set("edge_xmin")->nodes) na.x[n] -= 1e-5;
  test::put_nodes(s, na);
  s.step();
  const auto r = s.set_reaction("left");
  EXPECT_GT(r[0], 0.0);
  EXPECT_NEAR(r[1], 0.0, 1e-9 * r[0]);
}

// Friction springs (docs/case-format.md): yield = faces x mu x clamp line load x tributary edge
// length, so the yield forces of one edge add up to faces x mu x q x L, corner nodes carry half
// an element edge per spring, and the stick stiffness is yield / slip at yield.
TEST(ShellUnit, FrictionSpringsYieldFromTheClamp) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 4, 2);
  ShellSolver s(mesh, section(0.001, 2), steel(), {});
  SpringConfig cfg;
  cfg.model = "friction";
  cfg.friction_coefficient = 0.3;
  cfg.clamp_line_load_N_m = 1.0e5;
  cfg.clamped_faces = 2;
  cfg.slip_at_yield_m = 1.0e-8;                         // any pull beyond 10 nm slides
  const auto& left = mesh.find_set("edge_xmin")->nodes; // 3 nodes along 0.1 m
  s.add_springs("left", left, cfg);
  // Pull the edge far beyond the stick slip: every spring sits at its yield force.
  test::NodeArrays na = test::nodes_of(s);
  for (int n : left) na.x[n] -= 1e-4;
  test::put_nodes(s, na);
  s.step();
  const double per_m = 2 * 0.3 * 1.0e5; // 60 kN per metre of clamped edge
  EXPECT_NEAR(std::abs(s.set_reaction("left")[0]), per_m * 0.1, 1e-9 * per_m);
  cfg.model = "bogus";
  EXPECT_THROW(s.add_springs("x", left, cfg), si::InputError);
}

TEST(ShellUnit, BitwiseIdenticalForOneAndTwoThreads) {
  auto run = [](int threads) {
    ShellMesh mesh = structured_rectangle(-0.1, -0.1, 0.2, 0.2, 16, 16);
    ShellMaterial mat;
    mat.kind = MaterialKind::fabric58;
    ShellSection sec;
    sec.thickness_m = 0.0032;
    sec.layer_angles_deg = {0, 60, -60, 0, 60, -60};
    ShellOptions opt;
    opt.threads = threads;
    opt.chunk = 16;
    opt.parallel_min = 0; // parallel loops even on this small mesh
    ShellSolver s(mesh, sec, mat, opt);
    s.fix("edges", mesh.find_set("edge_all")->nodes, dof_all);
    PressureLoad p;
    p.magnitude_Pa = 2.0e7;
    p.radius_m = 0.04;
    p.rise_time_s = 2e-5;
    p.decay_time_s = 1e-4;
    s.add_pressure(p);
    for (int i = 0; i < 300; ++i) s.step();
    return s;
  };
  const ShellSolver a = run(1), b = run(2);
  ASSERT_EQ(a.state().z().size(), b.state().z().size());
  EXPECT_EQ(std::memcmp(a.state().z().data(), b.state().z().data(),
                        a.state().z().size() * sizeof(double)),
            0);
  EXPECT_EQ(std::memcmp(a.state().x().data(), b.state().x().data(),
                        a.state().x().size() * sizeof(double)),
            0);
  EXPECT_EQ(std::memcmp(a.state().internal_forces().data(), b.state().internal_forces().data(),
                        a.state().internal_forces().size() * sizeof(double)),
            0);
  EXPECT_EQ(a.energies().internal, b.energies().internal);
  double dmax = 0;
  for (double w : a.state().fabric().wa) dmax = std::max(dmax, w);
  EXPECT_GT(dmax, 0.0); // the load damages the plate: the damage path is covered
}

TEST(ShellUnit, FrameHasTheDocumentedFields) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 4, 2);
  ShellSolver s(mesh, section(0.001, 2), steel(), {});
  ShellFrame f;
  s.fill_frame(f);
  EXPECT_EQ(f.quads.size(), 8u);
  EXPECT_EQ(f.eroded.size(), 8u);
  auto has = [](const std::vector<FieldArray>& v, const char* n) {
    for (const auto& a : v)
      if (a.name == n) return true;
    return false;
  };
  for (const char* n : {"displacement", "velocity"}) EXPECT_TRUE(has(f.point_fields, n)) << n;
  for (const char* n : {"damage_a", "damage_b", "damage_s", "damage_mean", "damage_a_ip1",
                        "failed_layers", "eroded", "N_xx", "M_xy", "Q_y"})
    EXPECT_TRUE(has(f.cell_fields, n)) << n;
  History h;
  s.fix("left", mesh.find_set("edge_xmin")->nodes, dof_all);
  s.add_history_columns(h);
  s.record_history(h);
  EXPECT_NE(h.find("reaction_left_Fx"), nullptr);
  EXPECT_NE(h.find("energy_error"), nullptr);
}

// The per-point strain fields are the state's total strains (element frame), layer by layer: a
// stretch rate with a bending rate about y gives exx linear through the thickness (the
// fields strain_ip1 .. strain_ip3 at the bottom, middle and top points), eyy and gxy zero.
TEST(ShellUnit, FrameStrainFieldsAreThePointStrainsLayerByLayer) {
  ShellMesh mesh = structured_rectangle(0, 0, 0.2, 0.1, 4, 2);
  ShellSolver s(mesh, section(0.004, 3), steel(), {});
  test::NodeArrays na = test::nodes_of(s);
  const double a = 2.0, k = 50.0; // 1/s stretch rate, 1/(m s) curvature rate
  for (std::size_t n = 0; n < s.num_nodes(); ++n) {
    na.vx[n] = a * na.x[n];
    na.vz[n] = -0.5 * k * na.x[n] * na.x[n];
    na.wy[n] = k * na.x[n]; // the rotation that keeps the normals normal (Kirchhoff)
  }
  test::put_nodes(s, na);
  const double dt = 1e-6;
  s.compute_forces(dt);
  ShellFrame f;
  s.fill_frame(f);
  const FieldArray* ip[3] = {nullptr, nullptr, nullptr};
  for (const auto& c : f.cell_fields)
    for (int l = 0; l < 3; ++l)
      if (c.name == "strain_ip" + std::to_string(l + 1)) ip[l] = &c;
  for (int l = 0; l < 3; ++l) {
    ASSERT_NE(ip[l], nullptr) << l;
    ASSERT_EQ(ip[l]->components, 3);
    ASSERT_EQ(ip[l]->values.size(), 3 * s.num_elements());
  }
  const auto ps = s.state().point_strains();
  for (std::size_t e = 0; e < s.num_elements(); ++e)
    for (int l = 0; l < 3; ++l)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(ip[l]->values[3 * e + c], ps[3 * (3 * e + l) + c]) << e << " " << l << " " << c;
  // Middle point: the stretch alone; the outer two differ by the bending, symmetrically.
  const double mid = ip[1]->values[0], bot = ip[0]->values[0], top = ip[2]->values[0];
  EXPECT_NEAR(mid, a * dt, 1e-3 * a * dt);
  EXPECT_GT(std::abs(top - bot), 0.01 * a * dt);
  EXPECT_NEAR(0.5 * (top + bot), mid, 1e-6 * a * dt);
  EXPECT_NEAR(ip[1]->values[1], 0.0, 1e-3 * a * dt);
  EXPECT_NEAR(ip[1]->values[2], 0.0, 1e-3 * a * dt);
}

TEST(ShellUnit, MovingDecayingPressurePatch) {
  // Nodes held: the summed pressure force is p0 exp(-t / tau) times the area of the elements
  // whose centre lies within the radius of the moving centre c(t) = c0 + v t, along -z.
  ShellMesh mesh = structured_rectangle(-0.1, -0.1, 0.2, 0.2, 20, 20);
  ShellOptions opt;
  opt.dt_fixed_s = 1e-6;
  ShellSolver s(mesh, section(0.002, 2), steel(), opt);
  std::vector<int> all(s.num_nodes());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  s.fix("all", all, dof_all);
  PressureLoad p;
  p.magnitude_Pa = 1e6;
  p.decay_time_s = 5e-5;
  p.radius_m = 0.03;
  p.centre_velocity_m_s = {1000.0, 0.0, 0.0};
  s.add_pressure(p);
  for (int i = 0; i < 40; ++i) s.step();
  const double t = s.time(), cx = 1000.0 * t;
  double area = 0;
  for (std::size_t e = 0; e < s.num_elements(); ++e) {
    double x = 0, y = 0;
    for (int n : s.quads()[e]) x += 0.25 * mesh.x[n], y += 0.25 * mesh.y[n];
    if ((x - cx) * (x - cx) + y * y <= 0.03 * 0.03) area += 0.01 * 0.01;
  }
  double fz = 0, fx = 0;
  for (std::size_t n = 0; n < s.num_nodes(); ++n)
    fz += s.state().external_forces()[3 * n + 2], fx += s.state().external_forces()[3 * n];
  EXPECT_NEAR(t, 40e-6, 1e-15);
  EXPECT_GT(area, 0.0);
  EXPECT_NEAR(fz, -1e6 * std::exp(-t / 5e-5) * area, 1e-9 * std::abs(fz));
  EXPECT_NEAR(fx, 0.0, 1e-9 * std::abs(fz));
}

TEST(ShellUnit, CaseLaminateMapsToSectionAndMaterial) {
  TargetConfig target;
  target.layer_angles_deg = {0, 60, -60};
  const ShellSection sec = section_from(target);
  EXPECT_EQ(sec.points, 3);
  EXPECT_DOUBLE_EQ(sec.thickness_m, target.thickness_m);
  EXPECT_EQ(material_from(target).kind, MaterialKind::fabric58);
}

namespace {
/// The solver's nonlocal path over every intact element: the live rows, then their average.
void nonlocal_average_all(const si::shell::NonlocalWeights& W, std::span<const std::uint8_t> eroded,
                          int npt, std::span<const double> m, std::span<double> avg,
                          std::span<const std::uint8_t> failed = {}) {
  std::vector<int> active;
  for (std::size_t e = 0; e < eroded.size(); ++e)
    if (!eroded[e]) active.push_back(static_cast<int>(e));
  const auto rows = si::shell::nonlocal_rows(W, eroded, active);
  si::shell::nonlocal_average_rows(rows, npt, m, avg, 0, active.size(), failed);
}
} // namespace

// Nonlocal weights over a disk of radius h_ref / 2 (h_ref = 6.096 mm, the paper's plate
// element): on the paper's 100 x 100 mesh every element sees itself alone (the law is MAT 58's
// there); on 200 x 200 an interior element sees itself and its 8 neighbours, symmetrically, with
// weights summing to 1; an eroded neighbour drops out of the average.
TEST(ShellUnit, NonlocalWeightsAverageOverTheSameDisk) {
  const double side = 0.6096, r = 0.5 * side / 100;
  auto weights = [&](int n) {
    const si::ShellMesh m = si::shell::structured_rectangle(0, 0, side, side, n, n);
    return si::shell::nonlocal_weights(m.quads, m.x, m.y, m.z, r);
  };
  const auto w100 = weights(100);
  for (std::size_t e = 0; e < 100 * 100; ++e) {
    ASSERT_EQ(w100.ptr[e + 1] - w100.ptr[e], 1u) << e;
    EXPECT_EQ(w100.elem[w100.ptr[e]], static_cast<int>(e));
    EXPECT_EQ(w100.w[w100.ptr[e]], 1.0);
  }
  const auto w200 = weights(200);
  const std::size_t e = 100 * 200 + 100; // interior
  ASSERT_EQ(w200.ptr[e + 1] - w200.ptr[e], 9u);
  double sum = 0, self = 0, edge[4], corner[4];
  int ne = 0, nc = 0;
  for (std::size_t k = w200.ptr[e]; k < w200.ptr[e + 1]; ++k) {
    sum += w200.w[k];
    const int o = w200.elem[k], di = o % 200 - 100, dj = o / 200 - 100;
    if (di == 0 && dj == 0)
      self = w200.w[k];
    else if (di == 0 || dj == 0)
      edge[ne++] = w200.w[k];
    else
      corner[nc++] = w200.w[k];
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  ASSERT_EQ(ne, 4);
  ASSERT_EQ(nc, 4);
  for (int k = 1; k < 4; ++k) {
    EXPECT_EQ(edge[k], edge[0]);
    EXPECT_EQ(corner[k], corner[0]);
  }
  EXPECT_GT(self, edge[0]);
  EXPECT_GT(edge[0], corner[0]);
  EXPECT_GT(corner[0], 0.0);
  // A uniform field stays uniform; an eroded neighbour is left out and the rest renormalised.
  const std::size_t n200 = 200 * 200;
  std::vector<std::uint8_t> eroded(n200, 0);
  std::vector<double> m(n200, 0.03), avg(n200, 0.0);
  const auto average = [&] { // the solver's path: the live rows, then their average
    const int one = static_cast<int>(e);
    const auto rows = si::shell::nonlocal_rows(w200, eroded, std::span<const int>(&one, 1));
    si::shell::nonlocal_average_rows(rows, 1, m, avg, 0, 1);
  };
  average();
  EXPECT_NEAR(avg[e], 0.03, 1e-17);
  m[e + 1] = 1.0; // a hot neighbour raises the average by its weight ...
  average();
  EXPECT_NEAR(avg[e], 0.03 + edge[0] * 0.97, 1e-15);
  eroded[e + 1] = 1; // ... until it erodes
  average();
  EXPECT_NEAR(avg[e], 0.03, 1e-17);
}

// Nonlocal averaging on a quarter model with its mirror planes equals the whole mesh's average:
// a field symmetric about x = 0 and y = 0, averaged over a 25 mm disk (several elements), on the
// 20 x 20 whole plate and on its 10 x 10 quarter with mirrors. Without the mirrors the disks of
// the elements along the planes are cut, and the averages there differ.
TEST(ShellUnit, NonlocalMirrorPlanesGiveTheWholeMeshsAverage) {
  const double a = 0.3, r = 0.025;
  const si::ShellMesh full = si::shell::structured_rectangle(-a, -a, 2 * a, 2 * a, 20, 20);
  const si::ShellMesh quarter = si::shell::structured_rectangle(0, 0, a, a, 10, 10);
  const auto field = [](const si::ShellMesh& m, std::size_t e) {
    double cx = 0, cy = 0;
    for (int n : m.quads[e]) cx += 0.25 * m.x[n], cy += 0.25 * m.y[n];
    return std::exp(-(cx * cx + 2 * cy * cy) / 0.01) + 0.1 * std::abs(cx); // symmetric
  };
  const auto averaged = [&](const si::ShellMesh& m, std::array<bool, 2> mirror) {
    const auto W = si::shell::nonlocal_weights(m.quads, m.x, m.y, m.z, r, mirror);
    std::vector<double> f(m.num_elements()), avg(m.num_elements());
    for (std::size_t e = 0; e < f.size(); ++e) f[e] = field(m, e);
    std::vector<std::uint8_t> eroded(f.size(), 0);
    nonlocal_average_all(W, eroded, 1, f, avg);
    return avg;
  };
  const auto whole = averaged(full, {false, false});
  const auto mirrored = averaged(quarter, {true, true});
  const auto cut = averaged(quarter, {false, false});
  double worst = 0, worst_cut = 0;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const double w = whole[static_cast<std::size_t>((j + 10) * 20 + i + 10)];
      worst = std::max(worst, std::abs(mirrored[static_cast<std::size_t>(j * 10 + i)] - w));
      worst_cut = std::max(worst_cut, std::abs(cut[static_cast<std::size_t>(j * 10 + i)] - w));
    }
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(worst_cut, 1e-2); // the test can tell
}

// erosion_measure_max: the largest effective strain over the points of intact elements (what
// ERODS is compared with), and its element; an eroded element drops out.
TEST(ShellUnit, ErosionMeasureMaxIsTheLargestIntactPointStrain) {
  const si::ShellMesh m = si::shell::structured_rectangle(0, 0, 0.1, 0.1, 4, 4);
  si::shell::ShellSection sec;
  sec.thickness_m = 0.003;
  sec.layer_angles_deg = {0, 0};
  si::shell::ShellMaterial mat;
  mat.kind = si::shell::MaterialKind::fabric58;
  si::shell::ShellSolver s(m, sec, mat, {});
  EXPECT_EQ(s.erosion_measure_max().first, 0.0);
  ShellSnapshot snap; // the state is read-only; a snapshot is the way to edit it
  s.save_state(snap);
  auto& e = snap.state.fabric().eps_eff;
  for (std::size_t p = 0; p < e.size(); ++p) e[p] = 1e-3 * static_cast<double>(p % 7);
  e[2 * 5 + 1] = 0.04; // element 5, second point
  e[2 * 9] = 0.03;     // element 9
  s.restore_state(snap);
  auto [v, where] = s.erosion_measure_max();
  EXPECT_EQ(v, 0.04);
  EXPECT_EQ(where, 5);
  s.erode_element(5);
  std::tie(v, where) = s.erosion_measure_max();
  EXPECT_EQ(v, 0.03);
  EXPECT_EQ(where, 9);
}

// Local completion: once a point of an element has failed, the element's other points compare
// their own strain (if larger than the average), so a half-failed element cannot survive
// crushed while its neighbourhood's average stays low.
TEST(ShellUnit, NonlocalFailureCompletesOnTheLocalStrain) {
  si::shell::NonlocalWeights W;
  W.ptr = {0, 2, 4};
  W.elem = {0, 1, 0, 1};
  W.w = {0.5, 0.5, 0.5, 0.5};
  const std::vector<std::uint8_t> eroded(2, 0);
  const std::vector<double> m{0.2, 0.01, 0.0, 0.0}; // element 0: points 0.2 and 0.01
  std::vector<double> avg(4, 0.0);
  std::vector<std::uint8_t> failed(4, 0);
  nonlocal_average_all(W, eroded, 2, m, avg, failed);
  EXPECT_DOUBLE_EQ(avg[0], 0.1); // nothing failed: the plain average
  EXPECT_DOUBLE_EQ(avg[1], 0.005);
  failed[1] = 1; // element 0 has started to fail
  nonlocal_average_all(W, eroded, 2, m, avg, failed);
  EXPECT_DOUBLE_EQ(avg[0], 0.2); // its own strain now, where larger
  EXPECT_DOUBLE_EQ(avg[1], 0.01);
  EXPECT_DOUBLE_EQ(avg[2], 0.1); // element 1 (nothing failed) keeps the average
}
