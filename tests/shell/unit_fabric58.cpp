// Single-point tests of the MAT 58-like fabric law (docs/fabric58.md): slopes, peaks, floors,
// unloading, no healing, erosion (both criteria), inconsistent-data warnings, FS = +1 interaction,
// plane-stress Poisson coupling, a finite-difference tangent, and the kernel against a slow
// reference on random strain paths.
#include "core/error.hpp"
#include "shell/fabric58.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <vector>

namespace {

using si::Fabric58;
using si::shell::Fabric58Model;
using si::shell::Fabric58State;

using Vec3 = std::array<double, 3>; // [e11, e22, g12] or [s11, s22, s12]

Vec3 update(const Fabric58Model& md, Fabric58State& st, const Vec3& e) {
  Vec3 s{};
  si::shell::fabric58_update(md, st, 0, 1, &e[0], &e[1], &e[2], &s[0], &s[1], &s[2]);
  return s;
}

Fabric58State fresh() {
  Fabric58State st;
  st.resize(1);
  return st;
}

/// Uniaxial stress along `dir` (0 = a, 1 = b; 2 = pure shear): the lateral strain is solved so
/// that the lateral stress vanishes (Newton on trial copies of the history), then committed.
Vec3 drive(const Fabric58Model& md, Fabric58State& st, int dir, double strain,
           Vec3* strain_out = nullptr) {
  if (dir == 2) return update(md, st, {0.0, 0.0, strain});
  const int lat = 1 - dir;
  Vec3 e{0.0, 0.0, 0.0};
  e[dir] = strain;
  Vec3 s{};
  Fabric58State trial;
  for (int it = 0; it < 30; ++it) {
    trial = st;
    s = update(md, trial, e);
    const double da = 1.0 - (e[0] >= 0 ? trial.wa_t[0] : trial.wa_c[0]);
    const double db = 1.0 - (e[1] >= 0 ? trial.wb_t[0] : trial.wb_c[0]);
    double c[9];
    si::shell::fabric58_secant_stiffness(md, da, db, 1.0, c);
    const double c_ll = c[4 * lat];
    if (std::abs(s[lat]) < 1e-9 * std::abs(s[dir]) + 1e-3) break;
    e[lat] -= s[lat] / c_ll;
  }
  st = trial;
  if (strain_out) *strain_out = e;
  return s;
}

struct Direction {
  const char* name;
  int dir;     ///< 0 = a, 1 = b, 2 = shear
  double sign; ///< +1 tension, -1 compression
};

constexpr Direction kDirections[] = {{"a tension", 0, 1.0}, {"a compression", 0, -1.0},
                                     {"b tension", 1, 1.0}, {"b compression", 1, -1.0},
                                     {"shear", 2, 1.0},     {"shear negative", 2, -1.0}};

struct DirectionData {
  double modulus, strength, eps_m, slim;
  double damage(const Fabric58State& st, int dir, double sign) const {
    if (dir == 2) return st.ws[0];
    if (dir == 0) return sign > 0 ? st.wa_t[0] : st.wa_c[0];
    return sign > 0 ? st.wb_t[0] : st.wb_c[0];
  }
};

DirectionData data_for(const Fabric58Model& md, const Direction& d) {
  const Fabric58& c = md.card;
  if (d.dir == 0)
    return d.sign > 0 ? DirectionData{c.ea, c.xt, md.e11t, c.slimt1}
                      : DirectionData{c.ea, c.xc, md.e11c, c.slimc1};
  if (d.dir == 1)
    return d.sign > 0 ? DirectionData{c.eb, c.yt, md.e22t, c.slimt2}
                      : DirectionData{c.eb, c.yc, md.e22c, c.slimc2};
  return DirectionData{c.gab, c.sc, md.gms, c.slims};
}

} // namespace

TEST(Fabric58, Table1WarnsForLongitudinalTensionAndShearOnly) {
  const Fabric58 card; // the defaults are Table 1
  const auto md = si::shell::prepare_fabric58(card);
  ASSERT_EQ(md.warnings.size(), 2u);
  auto has = [&](const char* key) {
    return std::count_if(md.warnings.begin(), md.warnings.end(), [&](const std::string& w) {
      return w.find(std::string(key) + " given") != std::string::npos;
    });
  };
  EXPECT_EQ(has("E11T"), 1);
  EXPECT_EQ(has("GMS"), 1);
  EXPECT_EQ(has("E11C"), 0);
  EXPECT_EQ(has("E22T"), 0);
  EXPECT_EQ(has("E22C"), 0);
  for (const auto& w : md.warnings) std::printf("  warning: %s\n", w.c_str());
  // The warning names the given and the used values.
  EXPECT_NE(md.warnings[0].find("0.017"), std::string::npos);
  EXPECT_NE(md.warnings[0].find("0.019542"), std::string::npos);
  // The card is untouched; derived values are separate.
  EXPECT_EQ(md.card.e11t, 0.017);
  EXPECT_EQ(md.card.gms, 0.012);
  EXPECT_DOUBLE_EQ(md.e11t, 1.1 * card.xt / card.ea);
  EXPECT_DOUBLE_EQ(md.gms, 1.1 * card.sc / card.gab);
  EXPECT_EQ(md.e11c, card.e11c);
  EXPECT_EQ(md.e22t, card.e22t);
  EXPECT_EQ(md.e22c, card.e22c);
  auto near = [](double a, double b) { EXPECT_NEAR(a / b, 1.0, 1e-12); };
  near(md.m11t, 1.0 / std::log(1.1));
  near(md.m11c, 1.0 / std::log(card.ea * card.e11c / card.xc));
  near(md.m22t, 1.0 / std::log(card.eb * card.e22t / card.yt));
  near(md.m22c, 1.0 / std::log(card.eb * card.e22c / card.yc));
  near(md.m12, 1.0 / std::log(1.1));
}

TEST(Fabric58, BadCardsAreInputErrors) {
  auto key_of = [](Fabric58 c) {
    try {
      si::shell::prepare_fabric58(c);
    } catch (const si::InputError& e) {
      return e.key();
    }
    return std::string("<none>");
  };
  Fabric58 c;
  c.ea = -1.0;
  EXPECT_EQ(key_of(c), "EA");
  c = Fabric58{};
  c.slimt1 = 1.5;
  EXPECT_EQ(key_of(c), "SLIMT1");
  c = Fabric58{};
  c.fs = 2;
  EXPECT_EQ(key_of(c), "FS");
  c = Fabric58{};
  c.tau1 = 1e8;
  EXPECT_EQ(key_of(c), "GAMMA1");
  c = Fabric58{};
  c.prba = 1.2;
  EXPECT_EQ(key_of(c), "PRBA");
  EXPECT_EQ(key_of(Fabric58{}), "<none>");
}

// Legacy post_peak = drop, each direction: slope E, peak X at eps_m (effective where raised),
// floor SLIM x X right after the peak, unloading along the damaged secant through the origin,
// reloading without healing.
TEST(Fabric58, SinglePointEachDirectionLegacyDrop) {
  Fabric58 card;
  card.post_peak = si::Fabric58PostPeak::drop; // the named legacy option: floor from the peak on
  const auto md = si::shell::prepare_fabric58(card);
  for (const auto& d : kDirections) {
    SCOPED_TRACE(d.name);
    const DirectionData dd = data_for(md, d);
    Fabric58State st = fresh();
    const int n = 1000; // steps to eps_m
    const double de = dd.eps_m / n;
    double peak = 0.0, peak_strain = 0.0, at_eps_m = 0.0, w_prev = 0.0;
    double first_slope = 0.0;
    for (int k = 1; k <= 2 * n; ++k) {
      const double eps = k * de;
      const Vec3 s = drive(md, st, d.dir, d.sign * eps);
      const double sig = d.sign * s[d.dir]; // magnitude along the loading
      if (k == 1) first_slope = sig / eps;
      if (sig > peak * (1.0 + 1e-12)) peak_strain = eps; // first strain reaching the peak
      peak = std::max(peak, sig);
      if (k == n - 1) at_eps_m = sig; // last step below eps_m (k = n may round past it)
      const double w = dd.damage(st, d.dir, d.sign);
      ASSERT_GE(w, w_prev) << "damage decreased at step " << k;
      w_prev = w;
      if (k > n) {
        ASSERT_NEAR(sig, dd.slim * dd.strength, 1e-9 * dd.strength) << "floor at step " << k;
      }
    }
    EXPECT_NEAR(first_slope / dd.modulus, 1.0, 1e-6);
    const double peak_err = (peak - dd.strength) / dd.strength;
    const double at_err = (at_eps_m - dd.strength) / dd.strength;
    EXPECT_LT(std::abs(peak_err), 0.005);
    EXPECT_LT(std::abs(at_err), 0.005);
    EXPECT_NEAR(peak_strain, dd.eps_m, 1.5 * de);
    std::printf("  %-15s slope err %.2e  peak err %+.2e at eps %.6f (eps_m %.6f)  err at eps_m "
                "%+.2e  floor %.4g MPa\n",
                d.name, first_slope / dd.modulus - 1.0, peak_err, peak_strain, dd.eps_m, at_err,
                dd.slim * dd.strength / 1e6);

    // Unload to zero: constant secant = damaged modulus, zero stress at zero strain.
    const double w_max = dd.damage(st, d.dir, d.sign);
    const double secant = (1.0 - w_max) * dd.modulus;
    EXPECT_NEAR(secant * 2.0 * dd.eps_m, dd.slim * dd.strength, 1e-9 * dd.strength);
    for (int k = 2 * n - 1; k >= 0; --k) {
      const double eps = k * de;
      const Vec3 s = drive(md, st, d.dir, d.sign * eps);
      const double sig = d.sign * s[d.dir];
      ASSERT_NEAR(sig, secant * eps, 1e-9 * dd.strength) << "unloading step " << k;
      ASSERT_EQ(dd.damage(st, d.dir, d.sign), w_max);
    }
    // Reload beyond the previous maximum: secant until 2 eps_m, then the floor; no healing.
    for (int k = 1; k <= 3 * n; ++k) {
      const double eps = k * de;
      const Vec3 s = drive(md, st, d.dir, d.sign * eps);
      const double sig = d.sign * s[d.dir];
      const double expect = k <= 2 * n ? secant * eps : dd.slim * dd.strength;
      ASSERT_NEAR(sig, expect, 1e-9 * dd.strength) << "reloading step " << k;
      ASSERT_GE(dd.damage(st, d.dir, d.sign), w_max);
    }
  }
}

// The raised strain is honoured exactly: with the card's own (inconsistent) E11T the peak would
// be missed; with 1.1 X/E the curve peaks at X there.
TEST(Fabric58, ConsistentCardKeepsItsStrain) {
  Fabric58 c;
  c.e11t = 0.02; // EA x 0.02 = 900 MPa > 800 MPa: no warning, used as given
  const auto md = si::shell::prepare_fabric58(c);
  EXPECT_EQ(md.e11t, 0.02);
  Fabric58State st = fresh();
  double peak = 0.0;
  for (int k = 1; k <= 1000; ++k) peak = std::max(peak, drive(md, st, 0, k * 0.02 / 1000)[0]);
  EXPECT_NEAR(peak / c.xt, 1.0, 0.005);
}

TEST(Fabric58, ShearTwoPartCurve) {
  Fabric58 c;
  c.gms = 0.02;
  c.tau1 = 0.8 * c.sc;
  c.gamma1 = 0.012; // GAB x 0.012 = 213 MPa > TAU1 = 202 MPa
  const auto md = si::shell::prepare_fabric58(c);
  ASSERT_EQ(md.warnings.size(), 1u); // E11T only: the shear law (GAMMA1, TAU1) is consistent
  EXPECT_NE(md.warnings[0].find("E11T given"), std::string::npos);
  Fabric58State st = fresh();
  double tau_g1 = 0.0, tau_mid = 0.0, tau_gms = 0.0, peak1 = 0.0;
  const int n = 2000;
  for (int k = 1; k <= n; ++k) {
    const double g = k * (2.0 * c.gms) / n;
    const double t = drive(md, st, 2, g)[2];
    if (g <= c.gamma1 + 1e-15) peak1 = std::max(peak1, t);
    if (std::abs(g - c.gamma1) < 1e-12) tau_g1 = t;
    if (std::abs(g - 0.016) < 1e-12) tau_mid = t;
    if (std::abs(g - c.gms) < 1e-12) tau_gms = t;
  }
  EXPECT_NEAR(tau_g1 / c.tau1, 1.0, 1e-9);
  EXPECT_NEAR(peak1 / c.tau1, 1.0, 0.005);
  EXPECT_NEAR(tau_mid / (0.5 * (c.tau1 + c.sc)), 1.0, 1e-9);
  EXPECT_NEAR(tau_gms / c.sc, 1.0, 1e-9);
}

TEST(Fabric58, PlaneStressPoissonCouplingMatchesOrthotropicCompliance) {
  const Fabric58 c;
  const auto md = si::shell::prepare_fabric58(c);
  // Compliance written from the engineering constants (S12 = -nu_ba / EB = -nu_ab / EA).
  const double nu_ab = c.prba * c.ea / c.eb;
  EXPECT_NEAR(-nu_ab / c.ea, -c.prba / c.eb, 1e-25);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5e6, 5e6); // elastic: damage below 1e-18
  for (int k = 0; k < 100; ++k) {
    const Vec3 s{u(rng), u(rng), u(rng)};
    const Vec3 e{s[0] / c.ea - c.prba * s[1] / c.eb, -nu_ab * s[0] / c.ea + s[1] / c.eb,
                 s[2] / c.gab};
    Fabric58State st = fresh();
    const Vec3 got = update(md, st, e);
    for (int j = 0; j < 3; ++j) ASSERT_NEAR(got[j], s[j], 1e-9 * 5e6) << "component " << j;
  }
  // Uniaxial stress along b: e_a / e_b = -PRBA.
  Fabric58State st = fresh();
  Vec3 e{};
  const Vec3 s = drive(md, st, 1, 1e-4, &e);
  EXPECT_NEAR(e[0] / e[1], -c.prba, 1e-9);
  EXPECT_NEAR(s[1] / e[1], c.eb, 1e-9 * c.eb);
  // Uniaxial stress along a: e_b / e_a = -nu_ab.
  st = fresh();
  const Vec3 sa = drive(md, st, 0, 1e-4, &e);
  EXPECT_NEAR(e[1] / e[0], -nu_ab, 1e-9);
  EXPECT_NEAR(sa[0] / e[0], c.ea, 1e-9 * c.ea);
}

TEST(Fabric58, FiniteDifferenceTangent) {
  const auto md = si::shell::prepare_fabric58(Fabric58{});
  auto fd_tangent = [&](const Fabric58State& base, const Vec3& e0, double h) {
    std::array<double, 9> t{};
    for (int j = 0; j < 3; ++j) {
      Vec3 ep = e0, em = e0;
      ep[j] += h;
      em[j] -= h;
      Fabric58State a = base, b = base;
      const Vec3 sp = update(md, a, ep), sm = update(md, b, em);
      for (int i = 0; i < 3; ++i) t[3 * i + j] = (sp[i] - sm[i]) / (2 * h);
    }
    return t;
  };
  // Elastic range.
  double c[9];
  si::shell::fabric58_secant_stiffness(md, 1, 1, 1, c);
  const auto t0 = fd_tangent(fresh(), {1e-4, -5e-5, 2e-4}, 1e-7);
  double max_err = 0.0;
  for (int k = 0; k < 9; ++k) max_err = std::max(max_err, std::abs(t0[k] - c[k]) / md.card.eb);
  EXPECT_LT(max_err, 1e-6);
  // The elastic stiffness is the inverse of the compliance.
  const double nu_ab = md.nu_ab, nu_ba = md.nu_ba;
  EXPECT_NEAR(c[0] * (1.0 / md.card.ea) + c[1] * (-nu_ab / md.card.ea), 1.0, 1e-12);
  EXPECT_NEAR(c[0] * (-nu_ba / md.card.eb) + c[1] * (1.0 / md.card.eb), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c[1], c[3]);
  std::printf("  elastic FD tangent max error %.2e (relative to EB)\n", max_err);

  // Damaged state (inside the unloading region the tangent is the damaged secant).
  Fabric58State st = fresh();
  update(md, st, {0.03, 0.015, 0.02}); // beyond the a-tension, b-tension and shear peaks
  const Vec3 e0{0.01, 0.004, 0.005};
  const auto t1 = fd_tangent(st, e0, 1e-7);
  si::shell::fabric58_secant_stiffness(md, 1 - st.wa_t[0], 1 - st.wb_t[0], 1 - st.ws[0], c);
  max_err = 0.0;
  for (int k = 0; k < 9; ++k) max_err = std::max(max_err, std::abs(t1[k] - c[k]) / md.card.eb);
  EXPECT_LT(max_err, 1e-6);
}

TEST(Fabric58, SmoothSurfaceInteractionReducesPeak) {
  Fabric58 c;
  const auto faceted = si::shell::prepare_fabric58(c);
  c.fs = 1;
  const auto smooth = si::shell::prepare_fabric58(c);
  // Uniaxial: FS = +1 peaks at XT like FS = -1.
  Fabric58State st = fresh();
  double peak = 0.0;
  for (int k = 1; k <= 1000; ++k)
    peak = std::max(peak, drive(smooth, st, 0, k * smooth.e11t / 1000)[0]);
  EXPECT_NEAR(peak / c.xt, 1.0, 0.005);
  // Combined e11 and g12 (proportional): FS = +1 peaks lower in s11, FS = -1 does not.
  auto combined_peak = [&](const Fabric58Model& md) {
    Fabric58State s1 = fresh();
    double p = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      const double e = k * 2.0 * md.e11t / 2000;
      p = std::max(p, update(md, s1, {e, -md.nu_ab * e, 0.5 * e})[0]);
    }
    return p;
  };
  const double p_fac = combined_peak(faceted), p_smooth = combined_peak(smooth);
  std::printf("  combined e11 + g12 = e11/2: peak s11 FS=-1 %.1f MPa, FS=+1 %.1f MPa (XT %.1f)\n",
              p_fac / 1e6, p_smooth / 1e6, c.xt / 1e6);
  EXPECT_LT(p_smooth, 0.95 * p_fac);
  EXPECT_LT(p_smooth, 0.95 * c.xt);
}

TEST(Fabric58, ErosionMaximumStrain) {
  Fabric58 c;
  c.erods = 0.05; // default criterion: maximum strain, every limit = ERODS
  c.efail22c = 0.03;
  const auto md = si::shell::prepare_fabric58(c);
  struct Case {
    Vec3 dir;
    double limit;
  };
  const Case cases[] = {{{1, 0, 0}, 0.05},  {{-1, 0, 0}, 0.05}, {{0, 1, 0}, 0.05},
                        {{0, -1, 0}, 0.03}, {{0, 0, 1}, 0.05},  {{0, 0, -1}, 0.05}};
  for (const auto& cs : cases) {
    Fabric58State st = fresh();
    auto at = [&](double x) {
      return update(md, st, {cs.dir[0] * x, cs.dir[1] * x, cs.dir[2] * x});
    };
    at(0.999 * cs.limit);
    EXPECT_EQ(st.failed[0], 0);
    const Vec3 s = at(1.001 * cs.limit);
    EXPECT_EQ(st.failed[0], 1);
    EXPECT_EQ(s[0], 0.0);
    EXPECT_EQ(s[1], 0.0);
    EXPECT_EQ(s[2], 0.0);
    const Vec3 s2 = at(0.1 * cs.limit); // failed forever
    EXPECT_EQ(st.failed[0], 1);
    EXPECT_EQ(s2[0] * s2[0] + s2[1] * s2[1] + s2[2] * s2[2], 0.0);
  }
}

TEST(Fabric58, ErosionEffectiveStrain) {
  Fabric58 c;
  c.erods = 0.05;
  c.erosion = si::Fabric58Erosion::effective_strain;
  const auto md = si::shell::prepare_fabric58(c);
  // Pure shear: eps_eff = (2/sqrt 3)(g/2) -> fails at g = sqrt(3) ERODS.
  // Uniaxial strain: eps_eff = (2/sqrt 3) e11 -> fails at e11 = sqrt(3)/2 ERODS (below the
  // maximum-strain limit, which is off here).
  const Vec3 paths[] = {{0, 0, std::sqrt(3.0)}, {std::sqrt(3.0) / 2, 0, 0}};
  for (const auto& p : paths) {
    Fabric58State st = fresh();
    update(md, st, {0.999 * c.erods * p[0], 0.0, 0.999 * c.erods * p[2]});
    EXPECT_EQ(st.failed[0], 0);
    EXPECT_NEAR(st.eps_eff[0], 0.999 * c.erods, 1e-15);
    const Vec3 s = update(md, st, {1.001 * c.erods * p[0], 0.0, 1.001 * c.erods * p[2]});
    EXPECT_EQ(st.failed[0], 1);
    EXPECT_EQ(std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]), 0.0);
  }
  // Default card: erosion off, nothing fails even at large strain.
  const auto md0 = si::shell::prepare_fabric58(Fabric58{});
  Fabric58State st = fresh();
  update(md0, st, {0.5, -0.5, 0.5});
  EXPECT_EQ(st.failed[0], 0);
}

TEST(Fabric58, WaveSpeed) {
  const Fabric58 c;
  const auto md = si::shell::prepare_fabric58(c);
  const double nu_ab = c.prba * c.ea / c.eb;
  EXPECT_DOUBLE_EQ(si::shell::fabric58_wave_speed(md),
                   std::sqrt(c.eb / (c.density_kg_m3 * (1.0 - nu_ab * c.prba))));
}

namespace {

/// Uniaxial-stress curve along b (tension) from 0 to eps_max in n steps: strains and stresses.
struct Curve {
  std::vector<double> eps, sig;
  int failed_at = -1; ///< first step with the point failed
};

Curve b_tension_curve(const Fabric58Model& md, double h, double eps_max, int n) {
  Fabric58State st = fresh();
  si::shell::fabric58_set_element_size(md, st, 0, 1, h);
  Curve c;
  for (int k = 0; k <= n; ++k) {
    const double e = eps_max * k / n;
    const Vec3 s = drive(md, st, 1, e);
    c.eps.push_back(e);
    c.sig.push_back(s[1]);
    if (st.failed[0] && c.failed_at < 0) c.failed_at = k;
  }
  return c;
}

/// Energy density under the curve beyond eps_from up to (not including) failure, J/m^3.
double post_peak_work(const Curve& c, double eps_from) {
  double w = 0.0;
  const int end = c.failed_at < 0 ? static_cast<int>(c.eps.size()) : c.failed_at;
  for (int k = 1; k < end; ++k)
    if (c.eps[k - 1] >= eps_from) w += 0.5 * (c.sig[k] + c.sig[k - 1]) * (c.eps[k] - c.eps[k - 1]);
  return w;
}

} // namespace

// MAT 58's softening branch (hand-computed, Table 1 b-tension: E 45.57 GPa, YT 455.7 MPa,
// E22T 0.012, so r_m = 1.2 and m = 1 / ln 1.2): 301.4 MPa at eps = 0.016, the SLIMT2 floor
// (45.57 MPa) reached at eps = 0.0200, not at the peak strain.
TEST(Fabric58, SofteningBranchBTension) {
  const Fabric58 card; // post_peak = softening is the default
  const auto md = si::shell::prepare_fabric58(card);
  const int n = 25000;
  const Curve c = b_tension_curve(md, card.h_ref_m, 0.025, n); // 1e-6 per step
  double at16 = 0.0, floor_at = -1.0, peak = 0.0;
  for (int k = 0; k <= n; ++k) {
    if (std::abs(c.eps[k] - 0.016) < 1e-12) at16 = c.sig[k];
    peak = std::max(peak, c.sig[k]);
    if (floor_at < 0 && c.eps[k] > 0.012 && c.sig[k] <= 0.1 * card.yt * (1 + 1e-12))
      floor_at = c.eps[k];
    if (k > 0 && c.eps[k] > 0.012) {
      ASSERT_LE(c.sig[k], c.sig[k - 1] * (1 + 1e-12)) << k;
    }
  }
  std::printf("  b tension: %.2f MPa at 0.016, floor from eps = %.5f, peak %.2f MPa\n", at16 / 1e6,
              floor_at, peak / 1e6);
  EXPECT_NEAR(at16 / 1e6, 301.4, 0.1);
  EXPECT_NEAR(floor_at, 0.0200, 1e-4);
  EXPECT_NEAR(peak / card.yt, 1.0, 1e-6);
  EXPECT_NEAR(c.sig.back(), 0.1 * card.yt, 1e-9 * card.yt); // held at the floor
}

// MAT 58's ERODS > 0: the volume-preserving effective strain reaches ERODS at e = ERODS / 2 in
// equal-biaxial stretch and at e11 = ERODS sqrt(3) / 2 in uniaxial strain. ERODS < 0: the full
// tensor with e33 = -nu / (1 - nu) (e11 + e22), nu = PRBA = 0.27: uniaxial strain gives
// eps_eff = 0.81831 e11 (hand-computed), so failure at e11 = |ERODS| / 0.81831.
TEST(Fabric58, ErosionMat58EffectiveStrain) {
  struct Path {
    double erods;
    Vec3 dir;
    double at; ///< multiple of |ERODS| along dir where the point fails
  };
  const Path paths[] = {{0.05, {1, 1, 0}, 0.5},
                        {0.05, {1, 0, 0}, std::sqrt(3.0) / 2},
                        {-0.05, {1, 0, 0}, 1.0 / 0.81831}};
  for (const auto& p : paths) {
    Fabric58 c;
    c.erods = p.erods;
    c.erosion = si::Fabric58Erosion::effective_strain;
    const auto md = si::shell::prepare_fabric58(c);
    const double lim = std::abs(p.erods) * p.at;
    for (double f : {0.9999, 1.0001}) {
      Fabric58State st = fresh();
      update(md, st, {f * lim * p.dir[0], f * lim * p.dir[1], 0.0});
      EXPECT_EQ(st.failed[0], f > 1 ? 1 : 0) << "erods " << p.erods << " factor " << f;
    }
  }
  Fabric58 c;
  c.erods = -0.05; // the full-tensor form needs the effective-strain criterion
  EXPECT_THROW(si::shell::prepare_fabric58(c), si::InputError);
}

// Crack band: the energy density after the peak scales with h_ref / h, so h x (post-peak work)
// is the card's fracture energy at every element size; at h = h_ref the curve is the card's,
// bit for bit. The same number is what prepare_fabric58 reports as G_f.
TEST(Fabric58, CrackBandKeepsFractureEnergy) {
  Fabric58 card;
  card.erods = 0.05; // maximum strain
  card.slimt2 = 0.3;
  const auto pure = si::shell::prepare_fabric58(card);
  card.regularization = si::Fabric58Regularization::crack_band;
  const auto md = si::shell::prepare_fabric58(card);
  const int n = 60000;
  const Curve ref = b_tension_curve(pure, card.h_ref_m, 0.06, n);
  const Curve same = b_tension_curve(md, card.h_ref_m, 0.06, n);
  EXPECT_EQ(ref.sig, same.sig);
  const double g_ref = card.h_ref_m * post_peak_work(ref, md.e22t);
  const double gf = md.fracture_energy[si::shell::kMatrixTension];
  std::printf("  G_f (b tension) %.1f kJ/m^2 reported, %.1f integrated; snap-back size %.2f mm\n",
              gf / 1e3, g_ref / 1e3, 1e3 * md.snap_back_size[si::shell::kMatrixTension]);
  EXPECT_NEAR(g_ref / gf, 1.0, 2e-3);
  EXPECT_NEAR(md.snap_back_size[si::shell::kMatrixTension], 2 * card.eb * gf / (card.yt * card.yt),
              1e-12);
  for (double f : {0.5, 2.0, 3.0}) {
    const Curve c = b_tension_curve(md, f * card.h_ref_m, 0.1, 100000);
    const double g = f * card.h_ref_m * post_peak_work(c, md.e22t);
    std::printf("  h = %.1f h_ref: G = %.2f kJ/m^2, fails at eps %.5f\n", f, g / 1e3,
                c.eps[c.failed_at]);
    EXPECT_NEAR(g / g_ref, 1.0, 5e-3) << "h = " << f << " h_ref";
    ASSERT_GT(c.failed_at, 0);
    // The erosion strain moves with the band: e22t + (0.05 - e22t) / f.
    EXPECT_NEAR(c.eps[c.failed_at], md.e22t + (0.05 - md.e22t) / f, 2e-6);
  }
}

// Nonlocal erosion: the effective-strain criterion compares the averaged strain the owner puts
// in eps_nl, not the point's own.
TEST(Fabric58, NonlocalErosionComparesTheAveragedStrain) {
  Fabric58 c;
  c.erods = 0.05;
  c.erosion = si::Fabric58Erosion::effective_strain;
  auto md = si::shell::prepare_fabric58(c);
  md.nonlocal = true;
  const double lim = 0.05 * std::sqrt(3.0) / 2; // uniaxial strain at which eps_eff = ERODS
  Fabric58State st = fresh();
  st.eps_nl.assign(st.wa.size(), 0.0); // the owner sizes it under nonlocal erosion
  st.eps_nl[0] = 0.9 * 0.05;           // the neighbourhood is below ERODS ...
  update(md, st, {1.2 * lim, 0.0, 0.0});
  EXPECT_EQ(st.failed[0], 0); // ... so the point, above it alone, holds
  EXPECT_GT(st.eps_eff[0], 0.05);
  st.eps_nl[0] = 1.0001 * 0.05;
  update(md, st, {0.5 * lim, 0.0, 0.0});
  EXPECT_EQ(st.failed[0], 1); // the neighbourhood fails it, whatever its own strain
}

// The card key: regularization = "nonlocal" needs the effective-strain criterion and a radius.
TEST(Fabric58, NonlocalCardNeedsEffectiveStrainAndARadius) {
  Fabric58 c;
  c.erods = 0.05;
  c.regularization = si::Fabric58Regularization::nonlocal;
  c.erosion = si::Fabric58Erosion::maximum_strain;
  EXPECT_THROW(si::shell::prepare_fabric58(c), si::InputError);
  c.erosion = si::Fabric58Erosion::effective_strain;
  c.nonlocal_radius_m = 0.0;
  EXPECT_THROW(si::shell::prepare_fabric58(c), si::InputError);
  c.nonlocal_radius_m = 0.012;
  const auto md = si::shell::prepare_fabric58(c);
  EXPECT_FALSE(md.regularized); // no crack band: the post-peak branch is the card's
}
