#include "driver/threshold.hpp"

#include "core/error.hpp"
#include "driver/coupled_run.hpp"
#include "io/file_util.hpp"

#include <cmath>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <variant>

namespace fs = std::filesystem;

namespace si::driver {

namespace {

constexpr double kMinTolerance_m_s = 0.01; // folder names carry three decimals

double summary_number(const Summary& s, const std::string& key) {
  for (const auto& [k, v] : s.entries)
    if (k == key) {
      if (const auto* d = std::get_if<double>(&v)) return *d;
      if (const auto* l = std::get_if<long long>(&v)) return static_cast<double>(*l);
      if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
    }
  return std::nan("");
}

struct SearchFiles {
  fs::path dir;
  std::string case_name;
  double v_lo, v_hi, tol;

  void write(const ThresholdResult& r, const std::string& status, const std::string& error) const {
    nlohmann::ordered_json j;
    j["case"] = case_name;
    j["status"] = status;
    if (!error.empty()) j["error"] = error;
    j["request"] = {{"from_m_s", v_lo}, {"to_m_s", v_hi}, {"tolerance_m_s", tol}};
    j["criterion"] = {{"through_hole", "at least one eroded element"},
                      {"mass_beyond_fraction_over", kPenetrationMassFraction}};
    const bool bracketed = r.penetrated_m_s > r.not_penetrated_m_s;
    if (bracketed) {
      j["bracket"] = {{"not_penetrated_m_s", r.not_penetrated_m_s},
                      {"penetrated_m_s", r.penetrated_m_s},
                      {"width_m_s", r.penetrated_m_s - r.not_penetrated_m_s}};
      j["threshold_m_s"] = r.threshold_m_s;
    }
    j["converged"] = r.converged;
    auto& P = j["probes"] = nlohmann::ordered_json::array();
    std::string csv = "velocity_m_s,penetrated,eroded_elements,mass_beyond_kg,mass_beyond_fraction,"
                      "peak_force_N,mean_force_N,impulse_N_s,run_time_s,folder\n";
    for (const auto& p : r.probes) {
      P.push_back({{"velocity_m_s", p.velocity_m_s},
                   {"penetrated", p.penetrated},
                   {"eroded_elements", p.eroded_elements},
                   {"mass_beyond_kg", p.mass_beyond_kg},
                   {"mass_beyond_fraction", p.mass_beyond_fraction},
                   {"peak_force_N", p.peak_force_N},
                   {"mean_force_N", p.mean_force_N},
                   {"impulse_N_s", p.impulse_N_s},
                   {"run_time_s", p.run_time_s},
                   {"folder", p.folder}});
      csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", p.velocity_m_s, p.penetrated ? 1 : 0,
                         p.eroded_elements, p.mass_beyond_kg, p.mass_beyond_fraction,
                         p.peak_force_N, p.mean_force_N, p.impulse_N_s, p.run_time_s, p.folder);
    }
    io::write_file_atomic(dir / "threshold.json", j.dump(2) + "\n");
    io::write_file_atomic(dir / "threshold.csv", csv);
  }
};

} // namespace

std::string probe_folder_name(double velocity_m_s) {
  return fmt::format("v_{:.3f}", velocity_m_s);
}

ThresholdResult find_threshold(double v_lo, double v_hi, double tolerance_m_s,
                               const fs::path& out_dir, RunObserver& obs,
                               const ThresholdProbeFn& probe, const std::string& case_name) {
  if (!(v_lo > 0) || !std::isfinite(v_lo))
    throw InputError("", 0, "--from", fmt::format("must be a speed > 0 m/s, got {}", v_lo));
  if (!(v_hi > v_lo) || !std::isfinite(v_hi))
    throw InputError("", 0, "--to",
                     fmt::format("must be faster than --from ({} m/s), got {}", v_lo, v_hi));
  if (!(tolerance_m_s >= kMinTolerance_m_s) || !std::isfinite(tolerance_m_s))
    throw InputError(
        "", 0, "--tol",
        fmt::format("must be at least {} m/s, got {}", kMinTolerance_m_s, tolerance_m_s));
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    throw io::FileError("cannot create search folder " + out_dir.string() + ": " + ec.message());

  const SearchFiles files{out_dir, case_name, v_lo, v_hi, tolerance_m_s};
  ThresholdResult r;
  // Runs one probe and records it; false when the search must stop (cancelled probe).
  auto run_probe = [&](double v) {
    if (obs.cancel_requested()) return false;
    obs.on_log(LogLevel::info,
               fmt::format("threshold probe {} at {:.3f} m/s", r.probes.size() + 1, v));
    ThresholdProbe p;
    try {
      p = probe(v, out_dir / probe_folder_name(v));
    } catch (const std::exception& e) {
      files.write(r, "failed", fmt::format("probe at {:.3f} m/s: {}", v, e.what()));
      throw;
    }
    if (!p.completed) return false;
    p.velocity_m_s = v;
    if (p.folder.empty()) p.folder = probe_folder_name(v);
    r.probes.push_back(p);
    obs.on_log(LogLevel::info,
               fmt::format("  {:.3f} m/s: {} ({} eroded, {:.1f} % of the gelatin beyond)", v,
                           p.penetrated ? "penetrated" : "not penetrated", p.eroded_elements,
                           100 * p.mass_beyond_fraction));
    return true;
  };
  auto finish = [&](const char* status) {
    r.cancelled = std::string(status) == "cancelled";
    files.write(r, status, {});
    return r;
  };

  // The ends must bracket the threshold; otherwise the user's interval is wrong (InputError).
  auto check_end = [&](bool want_penetrated, const char* key, const char* advice) {
    const ThresholdProbe& p = r.probes.back();
    if (p.penetrated == want_penetrated) return;
    const std::string what =
        fmt::format("{:.3f} m/s {} ({} eroded, {:.1f} % beyond): {}", p.velocity_m_s,
                    p.penetrated ? "already penetrates" : "does not penetrate", p.eroded_elements,
                    100 * p.mass_beyond_fraction, advice);
    files.write(r, "bad_bracket", std::string(key) + ": " + what);
    throw InputError("", 0, key, what);
  };
  if (!run_probe(v_lo)) return finish("cancelled");
  check_end(false, "--from", "choose a lower --from");
  r.not_penetrated_m_s = v_lo;
  files.write(r, "running", {});
  if (!run_probe(v_hi)) return finish("cancelled");
  check_end(true, "--to", "choose a higher --to");
  r.penetrated_m_s = v_hi;
  r.threshold_m_s = 0.5 * (v_lo + v_hi);
  r.converged = v_hi - v_lo <= tolerance_m_s;
  files.write(r, r.converged ? "converged" : "running", {});

  while (!r.converged) {
    const double mid = 0.5 * (r.not_penetrated_m_s + r.penetrated_m_s);
    if (!run_probe(mid)) return finish("cancelled");
    (r.probes.back().penetrated ? r.penetrated_m_s : r.not_penetrated_m_s) = mid;
    r.threshold_m_s = 0.5 * (r.not_penetrated_m_s + r.penetrated_m_s);
    r.converged = r.penetrated_m_s - r.not_penetrated_m_s <= tolerance_m_s;
    files.write(r, r.converged ? "converged" : "running", {});
  }
  return r;
}

ThresholdResult find_threshold(const Case& base, double v_lo, double v_hi, double tolerance_m_s,
                               const fs::path& out_dir, RunObserver& obs) {
  auto probe = [&](double v, const fs::path& folder) {
    Case c = base;
    c.projectile.velocity_m_s = v;
    c.name = base.name + "_" + probe_folder_name(v);
    const RunResult rr = run_coupled_case(c, folder, obs);
    const Summary& S = rr.summary;
    ThresholdProbe p;
    p.completed = rr.completed;
    p.penetrated = summary_number(S, "penetrated") > 0.5;
    p.eroded_elements = static_cast<long long>(summary_number(S, "eroded_elements"));
    p.mass_beyond_fraction = summary_number(S, "penetration.mass_beyond_fraction");
    p.mass_beyond_kg = p.mass_beyond_fraction * summary_number(S, "projectile.mass_kg");
    p.peak_force_N = summary_number(S, "force.peak_N");
    p.mean_force_N = summary_number(S, "force.mean_N");
    p.impulse_N_s = summary_number(S, "impulse.N_s");
    p.run_time_s = rr.wall_s;
    return p;
  };
  return find_threshold(v_lo, v_hi, tolerance_m_s, out_dir, obs, probe, base.name);
}

} // namespace si::driver
