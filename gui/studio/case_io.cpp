#include "studio/case_io.hpp"

#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "io/case/material_file.hpp"

namespace si::studio {
namespace {
std::filesystem::path base_dir(const si::Case& c) {
  return c.source_file.empty() ? std::filesystem::current_path()
                               : std::filesystem::path(c.source_file).parent_path();
}
} // namespace

si::Case load_case_file(const std::filesystem::path& path) {
  return si::io::load_case(path);
}

void save_case_file(const si::Case& c, const std::filesystem::path& path) {
  si::io::write_file_atomic(path, si::io::case_to_toml(c));
}

void check_case(const si::Case& c) {
  // Round trip through the reader: it owns the ranges and the accepted values.
  (void)si::io::parse_case(si::io::case_to_toml(c), "form", base_dir(c));
}

si::Case default_case() {
  return si::io::default_case();
}

void resolve_projectile_material(si::Case& c) {
  c.projectile.resolved =
      si::io::load_null_material(si::io::material_path(c.projectile.material, base_dir(c)));
  c.projectile.resolved.density_kg_m3 = c.projectile.density_kg_m3;
}

void resolve_target_material(si::Case& c) {
  c.target.resolved = si::io::load_fabric58(si::io::material_path(c.target.material, base_dir(c)));
}

} // namespace si::studio
