// softimpact mesh CASE.toml -o DIR [--projectile-size M]: the target and projectile meshes of a
// case as VTK XML files, with their element counts, sizes and quality.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/case/case_file.hpp"
#include "io/results/vtk_mesh.hpp"
#include "meshing/projectile.hpp"
#include "meshing/quality.hpp"
#include "meshing/targets.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <numbers>
#include <system_error>

namespace si::cli {
namespace {

struct MeshOptions {
  std::string case_file;
  std::string out_dir;
  double projectile_size_m = 0; ///< 0: the Euler cell size of the case
};

void print_quality(const char* what, const meshing::MeshQuality& q, std::size_t nodes,
                   const char* kind, const std::filesystem::path& file) {
  fmt::print(
      "{:<11} {:>8} {} {:>8} nodes  size {:.2f}-{:.2f} mm  min scaled Jacobian {:.3f}  -> {}\n",
      what, q.elements, kind, nodes, 1e3 * q.min_size_m, 1e3 * q.max_size_m, q.min_scaled_jacobian,
      file.string());
}

void run_mesh(const MeshOptions& o) {
  // Everything that can reject the input happens before the first byte is written.
  const Case c = io::load_case(o.case_file);
  double size = o.projectile_size_m;
  if (size == 0)
    size = c.euler.cell_size_m > 0 ? c.euler.cell_size_m : c.projectile.diameter_m / 14;
  if (!(size > 0) || !std::isfinite(size))
    throw InputError("", 0, "--projectile-size", fmt::format("must be > 0 m, got {}", size));
  const ShellMesh target = meshing::make_target(c.target);
  const VolumeMesh projectile = meshing::make_projectile(c.projectile, size);

  const std::filesystem::path dir(o.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("", 0, "-o",
                     fmt::format("cannot create directory '{}': {}", o.out_dir,
                                 ec ? ec.message() : "not a directory"));

  fmt::print("case {} ({})\n", c.name, o.case_file);
  if (c.target.kind == TargetKind::rigid_plate) {
    fmt::print("{:<11} rigid plate: a wall of the Euler grid, no shell mesh written\n", "target");
  } else {
    const auto file = dir / "target.vtu";
    io::write_shell_mesh_vtu(file, target);
    const auto q = meshing::shell_quality(target);
    print_quality("target", q, target.num_nodes(), q.all_quads ? "quads" : "shells", file);
  }
  const auto file = dir / "projectile.vtu";
  io::write_volume_mesh_vtu(file, projectile);
  print_quality("projectile", meshing::volume_quality(projectile), projectile.num_nodes(), "tets ",
                file);
  const double r = 0.5 * c.projectile.diameter_m;
  const double exact = std::numbers::pi * r * r * c.projectile.length_m;
  const double v = meshing::mesh_volume(projectile);
  fmt::print("{:<11} volume {:.6e} m^3 ({:+.3f} % of pi r^2 l), tet size {:.2f} mm\n", "", v,
             100 * (v / exact - 1), 1e3 * size);
}

} // namespace

void add_mesh_command(CLI::App& app) {
  auto opts = std::make_shared<MeshOptions>();
  auto* cmd = app.add_subcommand("mesh", "Mesh the target and projectile of a case (VTK .vtu)");
  cmd->add_option("case", opts->case_file, "case file (TOML)")->required();
  cmd->add_option("-o,--output", opts->out_dir, "output directory (created)")->required();
  cmd->add_option("--projectile-size", opts->projectile_size_m,
                  "tet size of the projectile, m (default: the case's Euler cell size)")
      ->check(CLI::PositiveNumber);
  cmd->callback([opts] { run_mesh(*opts); });
}

} // namespace si::cli
