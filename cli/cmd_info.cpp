// softimpact info: the fully resolved case (or every default) as TOML, with unit comments and a
// short summary. The output is itself a valid case file. --keys: the case-key table itself.
#include "commands.hpp"
#include "core/error.hpp"
#include "driver/resources.hpp"
#include "io/case/case_file.hpp"
#include "io/case/case_keys.hpp"
#include "shell/fabric58.hpp"

#include <cstdio>
#include <fmt/core.h>
#include <memory>
#include <string>

namespace si::cli {

namespace {

struct InfoOptions {
  std::string case_file;
  bool defaults = false;
  bool keys = false;
};

/// The run's resource estimate (docs/performance.md, "Memory"), or why there is none.
std::string resources_comment(const si::Case& c) {
  try {
    const auto e = si::driver::estimate_resources(c);
    return fmt::format(
               "#   resources: {} Euler cells, {} shells, {} coupling points; memory "
               "about {:.3g} GB (available {:.3g} GB); {} frames, about {:.3g} GB of disk\n",
               e.cells, e.shells, e.coupling_points, e.memory_bytes / 1e9,
               si::driver::available_memory_bytes() / 1e9, e.frames, e.disk_bytes / 1e9) +
           fmt::format("#   time: about {:.0f} cycles (stable steps at the start: Euler {:.3g} us"
                       "{}), about {:.0f} s on one thread (measured throughput, "
                       "docs/performance.md)\n",
                       e.cycles, e.dt_euler_s * 1e6,
                       e.dt_shell_s > 0 ? fmt::format(", shell {:.3g} us", e.dt_shell_s * 1e6)
                                        : std::string(),
                       e.seconds_1thread);
  } catch (const si::InputError& err) {
    return fmt::format("#   resources: not estimated: {}\n", err.what());
  }
}

std::string summary_comment(const si::Case& c) {
  const si::io::CaseSummary s = si::io::summarize(c);
  const auto& t = c.target;
  std::string out = "# Summary (estimates; the mesher and the Euler set-up decide the details)\n";
  out += resources_comment(c);
  out += fmt::format("#   projectile: {:.4g} kg, {:.4g} m/s, kinetic energy {:.4g} J, momentum "
                     "{:.4g} N s\n",
                     s.projectile_mass_kg, c.projectile.velocity_m_s, s.kinetic_energy_J,
                     s.momentum_N_s);
  if (t.kind == si::TargetKind::half_ring)
    out += fmt::format(
        "#   target: half_ring D = {} m, w = {} m, {} x {} = {} shell elements of about "
        "{:.3g} mm, impact {}\n",
        t.diameter_m, t.width_m, t.circumferential_elements, t.axial_elements, s.target_elements,
        1e3 * s.target_element_size_m, si::io::to_string(t.impact));
  else
    out += fmt::format("#   target: {} {} m, {} x {} = {} shell elements of {:.3g} mm\n",
                       si::io::to_string(t.kind), t.side_m, t.elements_per_side,
                       t.elements_per_side, s.target_elements, 1e3 * s.target_element_size_m);
  out +=
      fmt::format("#   laminate: {} layer(s), {} mm, material {} ({}), boundary {}\n", t.layers,
                  1e3 * t.thickness_m, t.resolved.name, t.material, si::io::to_string(t.boundary));
  {
    // The fabric's fracture energy per mode (docs/fabric58.md, crack band) at this mesh.
    const auto& f = t.resolved;
    const auto md = si::shell::prepare_fabric58(f);
    const char* names[] = {"fibre tension", "fibre compression", "matrix tension",
                           "matrix compression", "shear"};
    if (f.regularization == si::Fabric58Regularization::nonlocal)
      out += fmt::format("#   fabric58: regularization nonlocal, disk radius {:.4g} mm, element "
                         "{:.3g} mm\n",
                         1e3 * f.nonlocal_radius_m, 1e3 * s.target_element_size_m);
    else
      out += fmt::format("#   fabric58: regularization {}, h_ref {:.4g} mm, element/h_ref {:.3f}\n",
                         md.regularized ? "crack_band" : "none", 1e3 * f.h_ref_m,
                         md.regularized ? s.target_element_size_m / f.h_ref_m : 1.0);
    for (int i = 0; i < si::shell::kNumFabric58Modes; ++i)
      out += fmt::format("#     {:<18} post-peak {:.4g} MJ/m^3, G_f {:.4g} kJ/m^2, "
                         "snap-back above h = {:.3g} mm\n",
                         names[i], md.post_peak_energy[i] / 1e6, md.fracture_energy[i] / 1e3,
                         1e3 * md.snap_back_size[i]);
  }
  out += fmt::format("#   euler: about {} x {} x {} = {} cells of {} mm, symmetry {}\n",
                     s.euler_cell_counts[0], s.euler_cell_counts[1], s.euler_cell_counts[2],
                     s.euler_cells, 1e3 * c.euler.cell_size_m, si::io::to_string(c.euler.symmetry));
  return out;
}

} // namespace

void add_info_command(CLI::App& app) {
  auto opts = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand(
      "info", "Print a case fully resolved (defaults filled in, materials inline) with a summary");
  cmd->add_option("case", opts->case_file, "case file (TOML), see docs/case-format.md");
  cmd->add_flag("--defaults", opts->defaults,
                "print every case key with its default value and unit (a valid case file)");
  cmd->add_flag("--keys", opts->keys,
                "print the case-key table: every key with its type, unit, default, accepted "
                "values and meaning");
  cmd->callback([opts] {
    const int given = int(opts->defaults) + int(opts->keys) + int(!opts->case_file.empty());
    if (given != 1)
      throw si::InputError("softimpact info", 0, "",
                           given > 1 ? "give one of a case file, --defaults or --keys"
                                     : "give a case file, --defaults or --keys (softimpact info "
                                       "--help)");
    if (opts->keys) {
      fmt::print("{}", si::io::case_keys_text());
      return;
    }
    if (opts->defaults) {
      fmt::print("{}", si::io::case_to_toml(si::io::default_case()));
      return;
    }
    const si::Case c = si::io::load_case(opts->case_file);
    fmt::print("{}\n{}", summary_comment(c), si::io::case_to_toml(c));
    std::fflush(stdout);
  });
}

} // namespace si::cli
