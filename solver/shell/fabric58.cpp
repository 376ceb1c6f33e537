// MAT 58-like fabric damage law: card validation, derived constants and the point kernel.
// The equations, the inconsistent-data rule and what is left out are in docs/fabric58.md.
#include "shell/fabric58.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace si::shell {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string where(const Fabric58& c) {
  return "material '" + c.name + "'";
}

[[noreturn]] void bad(const Fabric58& c, const std::string& key, const std::string& msg) {
  throw InputError(where(c), 0, key, msg);
}

void require_positive(const Fabric58& c, const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) bad(c, key, "must be a positive number, got " + num(v));
}

void require_non_negative(const Fabric58& c, const char* key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) bad(c, key, "must be >= 0, got " + num(v));
}

void require_slim(const Fabric58& c, const char* key, double v) {
  // SLIM > 1 would raise the post-peak stress above the damaged curve, i.e. heal the material.
  if (!(v >= 0.0 && v <= 1.0)) bad(c, key, "must lie in [0, 1], got " + num(v));
}

/// The exponential law needs E eps_m > X (m = 1 / ln(E eps_m / X) > 0). Where the card has
/// E eps_m <= X, MAT 58 implementations raise eps_m to 1.1 X / E; we do the same, say so, and keep
/// the card's value untouched (the raised value lives only in the model).
double strain_at_strength(const Fabric58& c, const char* strain_key, double eps_m,
                          const char* strength_key, double x, const char* modulus_key, double e,
                          std::vector<std::string>& warnings) {
  if (e * eps_m > x) return eps_m;
  const double used = 1.1 * x / e;
  warnings.push_back(where(c) + ": " + modulus_key + " x " + strain_key + " = " +
                     num(e * eps_m / 1e6) + " MPa is not above " + strength_key + " = " +
                     num(x / 1e6) + " MPa (the MAT 58 damage law needs E x strain > strength); " +
                     strain_key + " given " + num(eps_m) + ", used " + num(used) + " (1.1 " +
                     strength_key + " / " + modulus_key + "); the card is unchanged");
  return used;
}

Fabric58Mode make_mode(double e, double x, double eps_m, double slim) {
  Fabric58Mode md;
  md.e_over_x = e / x;
  md.rm = md.e_over_x * eps_m; // the kernel's r at eps_m, bit for bit
  md.ln_rm = std::log(md.rm);
  md.m = 1.0 / md.ln_rm;
  md.inv_me = 1.0 / (md.m * std::numbers::e);
  md.slim = slim;
  return md;
}

double limit_or_off(double v) {
  return v > 0.0 ? v : kInf;
}

/// Undamaged fraction 1 - w of one mode for the driver r (branch-free: both sides computed).
inline double intact(double r, double m, double inv_me, double ln_rm, double rm, double slim) {
  const double rr = std::max(r, 1e-300);
  // Clamping ln r at ln r_m keeps r^m finite on the post-peak side, which is not selected.
  const double lnr = std::min(std::log(rr), ln_rm);
  const double pre = std::exp(-inv_me * std::exp(m * lnr));
  const double post = slim / rr;
  return r <= rm ? pre : post;
}

} // namespace

Fabric58Model prepare_fabric58(const Fabric58& card) {
  const Fabric58& c = card;
  require_positive(c, "density", c.density_kg_m3);
  require_positive(c, "EA", c.ea);
  require_positive(c, "EB", c.eb);
  require_positive(c, "GAB", c.gab);
  require_positive(c, "GBC", c.gbc);
  require_positive(c, "GCA", c.gca);
  require_non_negative(c, "PRBA", c.prba);
  require_positive(c, "E11T", c.e11t);
  require_positive(c, "E11C", c.e11c);
  require_positive(c, "E22T", c.e22t);
  require_positive(c, "E22C", c.e22c);
  require_positive(c, "GMS", c.gms);
  require_positive(c, "XT", c.xt);
  require_positive(c, "XC", c.xc);
  require_positive(c, "YT", c.yt);
  require_positive(c, "YC", c.yc);
  require_positive(c, "SC", c.sc);
  require_slim(c, "SLIMT1", c.slimt1);
  require_slim(c, "SLIMC1", c.slimc1);
  require_slim(c, "SLIMT2", c.slimt2);
  require_slim(c, "SLIMC2", c.slimc2);
  require_slim(c, "SLIMS", c.slims);
  require_non_negative(c, "TAU1", c.tau1);
  require_non_negative(c, "GAMMA1", c.gamma1);
  require_non_negative(c, "ERODS", c.erods);
  require_non_negative(c, "TSIZE", c.tsize);
  require_non_negative(c, "EFAIL11T", c.efail11t);
  require_non_negative(c, "EFAIL11C", c.efail11c);
  require_non_negative(c, "EFAIL22T", c.efail22t);
  require_non_negative(c, "EFAIL22C", c.efail22c);
  require_non_negative(c, "EFAIL12", c.efail12);
  if (c.fs != -1 && c.fs != 0 && c.fs != 1) bad(c, "FS", "must be -1, 0 or 1, got " + num(c.fs));

  Fabric58Model md;
  md.card = card;
  md.nu_ba = c.prba;
  md.nu_ab = c.prba * c.ea / c.eb;
  if (!(md.nu_ab * md.nu_ba < 1.0))
    bad(c, "PRBA",
        "PRBA^2 EA / EB must be below 1 (positive-definite stiffness), got " +
            num(md.nu_ab * md.nu_ba));
  if (c.fs == 0)
    md.warnings.push_back(where(c) +
                          ": FS = 0 (unidirectional) is treated as FS = -1 (faceted fabric)");

  auto& w = md.warnings;
  md.e11t = strain_at_strength(c, "E11T", c.e11t, "XT", c.xt, "EA", c.ea, w);
  md.e11c = strain_at_strength(c, "E11C", c.e11c, "XC", c.xc, "EA", c.ea, w);
  md.e22t = strain_at_strength(c, "E22T", c.e22t, "YT", c.yt, "EB", c.eb, w);
  md.e22c = strain_at_strength(c, "E22C", c.e22c, "YC", c.yc, "EB", c.eb, w);
  md.at = make_mode(c.ea, c.xt, md.e11t, c.slimt1);
  md.ac = make_mode(c.ea, c.xc, md.e11c, c.slimc1);
  md.bt = make_mode(c.eb, c.yt, md.e22t, c.slimt2);
  md.bc = make_mode(c.eb, c.yc, md.e22c, c.slimc2);

  // Shear (FS = -1): damage curve up to (GAMMA1, TAU1), then linear to (GMS, SC), then SLIMS SC.
  // Without TAU1/GAMMA1 (and always for FS = +1) the damage curve runs to the peak (GMS, SC).
  const bool two_part = c.tau1 > 0.0 || c.gamma1 > 0.0;
  if (two_part && c.fs == 1) {
    w.push_back(where(c) + ": TAU1/GAMMA1 are used only with FS = -1; ignored for FS = +1");
  }
  if (two_part && c.fs != 1) {
    if (!(c.tau1 > 0.0 && c.gamma1 > 0.0))
      bad(c, c.tau1 > 0.0 ? "GAMMA1" : "TAU1", "TAU1 and GAMMA1 must be given together");
    if (c.tau1 > c.sc) bad(c, "TAU1", "must not exceed SC = " + num(c.sc));
    md.gms = c.gms;
    md.tau1 = c.tau1;
    md.gamma1 = strain_at_strength(c, "GAMMA1", c.gamma1, "TAU1", c.tau1, "GAB", c.gab, w);
    if (!(md.gamma1 < md.gms))
      bad(c, "GAMMA1",
          "the (effective) GAMMA1 = " + num(md.gamma1) + " must be below GMS = " + num(md.gms));
    md.shear_slope = (c.sc - md.tau1) / (md.gms - md.gamma1);
    if (c.sc / md.gms > md.tau1 / md.gamma1)
      w.push_back(where(c) + ": the shear line from (GAMMA1, TAU1) to (GMS, SC) stiffens " +
                  "(SC / GMS > TAU1 / GAMMA1); damage cannot decrease, so the stress follows " +
                  "the secant frozen at GAMMA1 until the line falls below it");
  } else {
    md.gms = strain_at_strength(c, "GMS", c.gms, "SC", c.sc, "GAB", c.gab, w);
    md.tau1 = c.sc;
    md.gamma1 = md.gms;
    md.shear_slope = 0.0;
  }
  md.s = make_mode(c.gab, md.tau1, md.gamma1, 1.0);
  md.shear_floor = c.slims * c.sc;

  md.m11t = md.at.m;
  md.m11c = md.ac.m;
  md.m22t = md.bt.m;
  md.m22c = md.bc.m;
  md.m12 = md.s.m;
  md.interaction = c.fs == 1 ? 1.0 : 0.0;
  md.g_over_sc = c.gab / c.sc;

  md.erode_eff = kInf;
  md.fail11t = md.fail11c = md.fail22t = md.fail22c = md.fail12 = kInf;
  if (c.erosion == Fabric58Erosion::effective_strain) {
    md.erode_eff = limit_or_off(c.erods);
  } else {
    const double base = limit_or_off(c.erods);
    md.fail11t = c.efail11t > 0.0 ? c.efail11t : base;
    md.fail11c = c.efail11c > 0.0 ? c.efail11c : base;
    md.fail22t = c.efail22t > 0.0 ? c.efail22t : base;
    md.fail22c = c.efail22c > 0.0 ? c.efail22c : base;
    md.fail12 = c.efail12 > 0.0 ? c.efail12 : base;
  }
  return md;
}

void Fabric58State::resize(std::size_t n) {
  for (auto* v : {&wa, &wb, &ws, &eps_eff, &wa_t, &wa_c, &wb_t, &wb_c}) v->assign(n, 0.0);
  failed.assign(n, 0);
}

void fabric58_update(const Fabric58Model& model, Fabric58State& state, std::size_t first,
                     std::size_t count, const double* e11, const double* e22, const double* g12,
                     double* s11, double* s22, double* s12) {
  const Fabric58Model& md = model;
  const Fabric58Mode at = md.at, ac = md.ac, bt = md.bt, bc = md.bc, sm = md.s;
  const double ea = md.card.ea, eb = md.card.eb, gab = md.card.gab;
  const double nu_ab = md.nu_ab, nu_ba = md.nu_ba, nn = md.nu_ab * md.nu_ba;
  const double inter = md.interaction, gsc = md.g_over_sc;
  const double gamma1 = md.gamma1, tau1 = md.tau1, gms = md.gms, slope = md.shear_slope;
  const double floor_s = md.shear_floor;
  const double erode_eff = md.erode_eff, f11t = md.fail11t, f11c = md.fail11c;
  const double f22t = md.fail22t, f22c = md.fail22c, f12 = md.fail12;
  const double k_eff = 2.0 / std::sqrt(3.0);

  double* wa = state.wa.data() + first;
  double* wb = state.wb.data() + first;
  double* ws = state.ws.data() + first;
  double* wat = state.wa_t.data() + first;
  double* wac = state.wa_c.data() + first;
  double* wbt = state.wb_t.data() + first;
  double* wbc = state.wb_c.data() + first;
  double* eeff = state.eps_eff.data() + first;
  std::uint8_t* failed = state.failed.data() + first;

  for (std::size_t i = 0; i < count; ++i) {
    const double e1 = e11[i], e2 = e22[i], g = g12[i];
    const double gabs = std::abs(g);
    const double shear_term = inter * (gsc * g) * (gsc * g); // FS = +1 only

    // Fibre (a): mode by the sign of e11; driver r = E|e| / X (+ shear term for FS = +1).
    const bool ta = e1 >= 0.0;
    const double ra_lin = (ta ? at.e_over_x : ac.e_over_x) * e1;
    const double ra = std::sqrt(ra_lin * ra_lin + shear_term);
    const double fa = intact(ra, ta ? at.m : ac.m, ta ? at.inv_me : ac.inv_me,
                             ta ? at.ln_rm : ac.ln_rm, ta ? at.rm : ac.rm, ta ? at.slim : ac.slim);
    const double wa_t = ta ? std::max(wat[i], 1.0 - fa) : wat[i];
    const double wa_c = ta ? wac[i] : std::max(wac[i], 1.0 - fa);

    // Matrix (b), same form.
    const bool tb = e2 >= 0.0;
    const double rb_lin = (tb ? bt.e_over_x : bc.e_over_x) * e2;
    const double rb = std::sqrt(rb_lin * rb_lin + shear_term);
    const double fb = intact(rb, tb ? bt.m : bc.m, tb ? bt.inv_me : bc.inv_me,
                             tb ? bt.ln_rm : bc.ln_rm, tb ? bt.rm : bc.rm, tb ? bt.slim : bc.slim);
    const double wb_t = tb ? std::max(wbt[i], 1.0 - fb) : wbt[i];
    const double wb_c = tb ? wbc[i] : std::max(wbc[i], 1.0 - fb);

    // Shear: damage curve to (gamma1, tau1), linear to (GMS, SC), then SLIMS x SC.
    const double gg = std::max(gabs * gab, 1e-300); // undamaged shear stress magnitude
    const double fs_curve = intact(gabs * sm.e_over_x, sm.m, sm.inv_me, sm.ln_rm, kInf, 1.0);
    const double fs_line = (tau1 + slope * (gabs - gamma1)) / gg;
    const double fs_post = floor_s / gg;
    const double fsh = gabs <= gamma1 ? fs_curve : (gabs <= gms ? fs_line : fs_post);
    const double w_s = std::max(ws[i], 1.0 - fsh);

    // Damaged plane-stress stiffness (active sign per direction).
    const double da = 1.0 - (ta ? wa_t : wa_c);
    const double db = 1.0 - (tb ? wb_t : wb_c);
    const double dab = da * db;
    const double inv_d = 1.0 / (1.0 - dab * nn);

    // Erosion: the selected criterion's limits; the other's are +infinity.
    const double e12 = 0.5 * g;
    const double eps_e = k_eff * std::sqrt(e1 * e1 + e2 * e2 + e1 * e2 + e12 * e12);
    const bool fail_now = (eps_e > erode_eff) | (e1 > f11t) | (-e1 > f11c) | (e2 > f22t) |
                          (-e2 > f22c) | (gabs > f12);
    const std::uint8_t f = failed[i] | static_cast<std::uint8_t>(fail_now);
    const double alive = f ? 0.0 : 1.0;

    s11[i] = alive * da * ea * (e1 + db * nu_ba * e2) * inv_d;
    s22[i] = alive * db * eb * (da * nu_ab * e1 + e2) * inv_d;
    s12[i] = alive * (1.0 - w_s) * gab * g;

    wat[i] = wa_t;
    wac[i] = wa_c;
    wbt[i] = wb_t;
    wbc[i] = wb_c;
    wa[i] = std::max(wa_t, wa_c);
    wb[i] = std::max(wb_t, wb_c);
    ws[i] = w_s;
    eeff[i] = eps_e;
    failed[i] = f;
  }
}

double fabric58_wave_speed(const Fabric58Model& model) {
  const Fabric58& c = model.card;
  return std::sqrt(std::max(c.ea, c.eb) / (c.density_kg_m3 * (1.0 - model.nu_ab * model.nu_ba)));
}

void fabric58_secant_stiffness(const Fabric58Model& model, double da, double db, double ds,
                               double c[9]) {
  const double ea = model.card.ea, eb = model.card.eb;
  const double inv_d = 1.0 / (1.0 - da * db * model.nu_ab * model.nu_ba);
  c[0] = da * ea * inv_d;
  c[1] = da * db * model.nu_ba * ea * inv_d;
  c[2] = 0.0;
  c[3] = da * db * model.nu_ab * eb * inv_d;
  c[4] = db * eb * inv_d;
  c[5] = 0.0;
  c[6] = 0.0;
  c[7] = 0.0;
  c[8] = ds * model.card.gab;
}

} // namespace si::shell
