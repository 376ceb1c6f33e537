#include "io/case/case_file.hpp"

#include "io/case/data_dir.hpp"
#include "io/case/material_file.hpp"
#include "io/case/toml_material.hpp"
#include "io/case/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <numbers>

namespace si::io {

using detail::append_kv;
using detail::format_double;
using detail::quote;
using detail::TableReader;

std::string_view to_string(TargetKind k) {
  return k == TargetKind::rigid_plate ? "rigid_plate"
         : k == TargetKind::half_ring ? "half_ring"
                                      : "plate";
}
std::string_view to_string(BoundaryKind k) {
  return k == BoundaryKind::springs ? "springs" : "fixed";
}
std::string_view to_string(ImpactLocation k) {
  return k == ImpactLocation::side ? "side" : "center";
}
std::string_view to_string(Symmetry k) {
  return k == Symmetry::half ? "half" : k == Symmetry::quarter ? "quarter" : "none";
}

std::filesystem::path material_path(const std::string& material,
                                    const std::filesystem::path& base_dir) {
  const std::filesystem::path p(material);
  if (material.find('/') == std::string::npos && p.extension() != ".toml")
    return data_dir() / "materials" / (material + ".toml");
  if (p.is_absolute()) return p.lexically_normal();
  return std::filesystem::absolute(base_dir / p).lexically_normal();
}

namespace {

constexpr double kMaxVelocity_m_s = 1000.0;

std::string shipped_materials() {
  std::vector<std::string> names;
  std::error_code ec;
  std::filesystem::path dir;
  try {
    dir = data_dir() / "materials";
  } catch (const std::exception&) {
    return "none (the data folder was not found; set SI_DATA_DIR)";
  }
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names.empty() ? std::string("none") : detail::join_alternatives(names, ", ");
}

/// Resolves `material` (read from `reader`'s table) to a file; returns the path and rewrites a
/// relative path as absolute so that the resolved case can be read from any folder.
std::filesystem::path locate_material(TableReader& reader, std::string& material,
                                      const std::filesystem::path& base_dir) {
  const std::filesystem::path p = material_path(material, base_dir);
  const toml::node* node = reader.raw().get("material");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    throw InputError(reader.file(), detail::line_of(node), reader.full_key("material"),
                     fmt::format("material file '{}' not found (value {}); accepted: a bare name "
                                 "of resources/materials ({}) or a path to a .toml file, relative "
                                 "to the case file",
                                 p.string(), quote(material), shipped_materials()));
  const bool bare = material.find('/') == std::string::npos &&
                    std::filesystem::path(material).extension() != ".toml";
  if (!bare) material = p.string();
  return p;
}

void read_run(TableReader& r, RunConfig& run, std::string& name) {
  if (r.read("name", name)) {
    const bool ok = std::all_of(name.begin(), name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    });
    if (!ok || name == "." || name == "..")
      r.fail("name", r.raw().get("name"),
             fmt::format("value {} is not a valid case name (it names the output folder); "
                         "accepted: letters, digits, '_', '-' and '.'",
                         quote(name)));
  }
  r.read("end_time_s", run.end_time_s, detail::positive());
  r.read("output_interval_s", run.output_interval_s, detail::positive());
  r.read("dt_safety", run.dt_safety, detail::range(0.0, 1.0, true, false));
  r.read("threads", run.threads, detail::non_negative());
  r.read("max_cycles", run.max_cycles, detail::non_negative());
  r.read("dt_min_fraction", run.dt_min_fraction, detail::range(0.0, 1.0, true, true));
  r.read_enum("end_rule", run.end_rule,
              {{"fixed", EndRule::fixed}, {"momentum", EndRule::momentum}});
  r.finish();
  if (run.output_interval_s > run.end_time_s)
    r.fail(r.has("output_interval_s") ? "output_interval_s" : "end_time_s",
           r.raw().get(r.has("output_interval_s") ? "output_interval_s" : "end_time_s"),
           fmt::format("output_interval_s = {} s exceeds end_time_s = {} s; accepted: "
                       "0 < output_interval_s <= end_time_s",
                       format_double(run.output_interval_s), format_double(run.end_time_s)));
}

void read_projectile(TableReader& r, ProjectileConfig& p, const std::filesystem::path& base_dir) {
  r.read("length_m", p.length_m, detail::positive());
  r.read("diameter_m", p.diameter_m, detail::positive());
  const bool density_given = r.read("density_kg_m3", p.density_kg_m3, detail::positive());
  r.read("velocity_m_s", p.velocity_m_s,
         {[](double v) { return std::isfinite(v) && v > 0 && v <= kMaxVelocity_m_s; },
          "0 < velocity_m_s <= 1000 (m/s, speed along -z)"});
  r.read("material", p.material);
  r.read("aim_point_m", p.aim_point_m);
  r.read("standoff_m", p.standoff_m, detail::non_negative());
  const toml::table* over = r.table("resolved");
  r.finish();

  const std::filesystem::path file = locate_material(r, p.material, base_dir);
  p.resolved = load_null_material(file);
  bool override_density = false;
  if (over) {
    TableReader mr(*over, r.file(), r.full_key("resolved"));
    const toml::table* eos = mr.table("eos");
    override_density = mr.has("density_kg_m3");
    if (eos) {
      TableReader er(*eos, r.file(), mr.full_key("eos"));
      detail::read_null_material(mr, &er, p.resolved, false);
    } else {
      detail::read_null_material(mr, nullptr, p.resolved, false);
    }
    if (density_given && override_density && p.density_kg_m3 != p.resolved.density_kg_m3)
      mr.fail("density_kg_m3", over->get("density_kg_m3"),
              fmt::format("{} kg/m^3 differs from projectile.density_kg_m3 = {} kg/m^3; the "
                          "initial density is the EOS reference density, so accepted: equal "
                          "values (or give only one)",
                          format_double(p.resolved.density_kg_m3), format_double(p.density_kg_m3)));
  }
  // One density: the projectile's initial density is the EOS reference density rho0 (otherwise
  // the projectile starts compressed). A value in [projectile] overrides the material's.
  if (density_given)
    p.resolved.density_kg_m3 = p.density_kg_m3;
  else
    p.density_kg_m3 = p.resolved.density_kg_m3;
}

void read_target(TableReader& r, TargetConfig& t, const std::filesystem::path& base_dir) {
  r.read_enum("kind", t.kind,
              {{"plate", TargetKind::plate},
               {"rigid_plate", TargetKind::rigid_plate},
               {"half_ring", TargetKind::half_ring}});
  r.read("side_m", t.side_m, detail::positive());
  r.read("elements_per_side", t.elements_per_side, detail::at_least(1));
  r.read("diameter_m", t.diameter_m, detail::positive());
  r.read("width_m", t.width_m, detail::positive());
  r.read("circumferential_elements", t.circumferential_elements, detail::at_least(1));
  r.read("axial_elements", t.axial_elements, detail::at_least(1));
  r.read_enum("impact", t.impact,
              {{"center", ImpactLocation::center}, {"side", ImpactLocation::side}});
  r.read("side_angle_deg", t.side_angle_deg, detail::range(0.0, 90.0, true, true));
  r.read("thickness_m", t.thickness_m, detail::positive());
  const bool layers_given = r.read("layers", t.layers, detail::at_least(1));
  const bool angles_given =
      r.read("layer_angles_deg", t.layer_angles_deg, detail::range(-180.0, 180.0, false, false));
  r.read("material", t.material);
  r.read_enum("boundary", t.boundary,
              {{"fixed", BoundaryKind::fixed}, {"springs", BoundaryKind::springs}});
  const toml::table* springs = r.table("springs");
  const toml::table* over = r.table("resolved");
  r.finish();

  if (!angles_given && layers_given)
    t.layer_angles_deg.assign(static_cast<std::size_t>(t.layers), 0.0);
  if (t.layer_angles_deg.size() != static_cast<std::size_t>(t.layers)) {
    const char* key = angles_given ? "layer_angles_deg" : "layers";
    r.fail(key, r.raw().get(key),
           fmt::format("layer_angles_deg has {} angle(s) but layers = {}; accepted: one angle "
                       "per layer",
                       t.layer_angles_deg.size(), t.layers));
  }
  if (t.impact == ImpactLocation::side && t.kind != TargetKind::half_ring)
    r.fail("impact", r.raw().get("impact"),
           fmt::format("impact = \"side\" applies to kind = \"half_ring\" only (kind is \"{}\"); "
                       "accepted here: \"center\" (move a plate impact with "
                       "projectile.aim_point_m)",
                       to_string(t.kind)));
  if (springs) {
    TableReader s(*springs, r.file(), r.full_key("springs"));
    s.read("stiffness_N_m", t.springs.stiffness_N_m, detail::positive());
    s.read("yield_force_N", t.springs.yield_force_N, detail::positive());
    s.read("directions", t.springs.directions, {"inplane", "xyz"});
    s.read("model", t.springs.model, {"per_node", "friction"});
    s.read("friction_coefficient", t.springs.friction_coefficient, detail::positive());
    s.read("clamp_line_load_N_m", t.springs.clamp_line_load_N_m, detail::positive());
    s.read("clamped_faces", t.springs.clamped_faces, detail::range(1, 2, false, false));
    s.read("slip_at_yield_m", t.springs.slip_at_yield_m, detail::positive());
    s.finish();
  }
  const std::filesystem::path file = locate_material(r, t.material, base_dir);
  t.resolved = load_fabric58(file);
  if (over) {
    TableReader mr(*over, r.file(), r.full_key("resolved"));
    detail::read_fabric58(mr, t.resolved, false);
  }
}

void read_euler(TableReader& r, EulerConfig& e) {
  r.read("cell_size_m", e.cell_size_m, detail::positive());
  if (r.read("cells", e.cells, detail::non_negative())) {
    const bool all_zero = e.cells == std::array<int, 3>{0, 0, 0};
    const bool all_set = std::all_of(e.cells.begin(), e.cells.end(), [](int n) { return n >= 1; });
    if (!all_zero && !all_set)
      r.fail("cells", r.raw().get("cells"),
             fmt::format("[{}, {}, {}] mixes zero and non-zero counts; accepted: [0, 0, 0] (sized "
                         "from cell_size_m and the margins) or three counts >= 1",
                         e.cells[0], e.cells[1], e.cells[2]));
  }
  r.read("lateral_margin_m", e.lateral_margin_m, detail::non_negative());
  r.read("front_margin_m", e.front_margin_m, detail::non_negative());
  r.read("back_margin_m", e.back_margin_m, detail::non_negative());
  r.read_enum("symmetry", e.symmetry,
              {{"none", Symmetry::none}, {"half", Symmetry::half}, {"quarter", Symmetry::quarter}});
  r.finish();
}

void read_output(TableReader& r, OutputConfig& o) {
  r.read("directory", o.directory, {}, true);
  r.read("frames", o.frames);
  r.read("images", o.images);
  r.read("fields", o.fields);
  r.finish();
}

/// Checks that need several sections: a symmetric model must be symmetric.
void check_symmetry(const Case& c, const toml::table& root, const std::string& file) {
  if (c.euler.symmetry == Symmetry::none) return;
  const toml::node* sym = root.at_path("euler.symmetry").node();
  // Line 0 and "(the default)" when the case did not write the key.
  const std::string sym_name =
      std::string(to_string(c.euler.symmetry)) + (sym ? "\"" : "\" (the default)");
  const auto fail = [&](const std::string& why) {
    throw InputError(file, detail::line_of(sym), "euler.symmetry",
                     fmt::format("symmetry = \"{} is not valid here: {}; accepted: \"none\"{}",
                                 sym_name, why,
                                 c.euler.symmetry == Symmetry::quarter ? " or \"half\" if only "
                                                                         "the x = 0 plane is a "
                                                                         "symmetry plane"
                                                                       : ""));
  };
  const auto& aim = c.projectile.aim_point_m;
  if (aim[0] != 0.0)
    fail(fmt::format("projectile.aim_point_m x = {} m is off the x = 0 plane",
                     format_double(aim[0])));
  if (c.euler.symmetry == Symmetry::quarter && aim[1] != 0.0)
    fail(fmt::format("projectile.aim_point_m y = {} m is off the y = 0 plane",
                     format_double(aim[1])));
  if (c.target.kind == TargetKind::half_ring && c.target.impact == ImpactLocation::side)
    fail("a side impact on the half-ring is not symmetric about x = 0");
  // The kept part of a shell target ends on the planes: they must be node lines of the mesh.
  const bool quarter = c.euler.symmetry == Symmetry::quarter;
  if (c.target.kind == TargetKind::plate && c.target.elements_per_side % 2 != 0)
    fail(fmt::format("target.elements_per_side = {} is odd, so x = 0 is not a node line of the "
                     "plate's mesh",
                     c.target.elements_per_side));
  if (c.target.kind == TargetKind::half_ring && c.target.circumferential_elements % 2 != 0)
    fail(fmt::format("target.circumferential_elements = {} is odd, so the crown is not a node "
                     "line of the ring's mesh",
                     c.target.circumferential_elements));
  if (quarter && c.target.kind == TargetKind::half_ring && c.target.axial_elements % 2 != 0)
    fail(fmt::format("target.axial_elements = {} is odd, so y = 0 is not a node line of the "
                     "ring's mesh (the paper's 318 x 73 ring takes symmetry = \"half\")",
                     c.target.axial_elements));
  // An orthotropic ply is mirror-symmetric about x = 0 and y = 0 only with axes along x and y.
  for (const double a : c.target.layer_angles_deg)
    if (std::fmod(std::abs(a), 90.0) != 0.0)
      fail(fmt::format("layer angle {} deg is not a multiple of 90 deg, so the plies are not "
                       "mirror-symmetric",
                       format_double(a)));
}

std::string toml_array(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i) s += ", ";
    s += format_double(v[i]);
  }
  return s + "]";
}

} // namespace

Case parse_case(std::string_view text, const std::string& file_name_for_messages,
                const std::filesystem::path& base_dir) {
  const std::string& file = file_name_for_messages;
  const toml::table root = detail::parse_toml(text, file);
  Case c;
  c.source_file = file;
  const std::string stem = std::filesystem::path(file).stem().string();
  if (!stem.empty()) c.name = stem;

  TableReader top(root, file, "");
  const toml::table* run = top.table("run");
  const toml::table* projectile = top.table("projectile");
  const toml::table* target = top.table("target");
  const toml::table* euler = top.table("euler");
  const toml::table* output = top.table("output");
  const toml::table* coupling = top.table("coupling");
  top.finish();

  const toml::table empty;
  {
    TableReader r(run ? *run : empty, file, "run");
    read_run(r, c.run, c.name);
  }
  {
    TableReader r(projectile ? *projectile : empty, file, "projectile");
    read_projectile(r, c.projectile, base_dir);
  }
  {
    TableReader r(target ? *target : empty, file, "target");
    read_target(r, c.target, base_dir);
  }
  {
    TableReader r(euler ? *euler : empty, file, "euler");
    read_euler(r, c.euler);
  }
  {
    TableReader r(output ? *output : empty, file, "output");
    read_output(r, c.output);
  }
  if (coupling) {
    TableReader r(*coupling, file, "coupling");
    r.read("stiffness_factor", c.coupling.stiffness_factor, detail::positive());
    r.read("vf_threshold", c.coupling.vf_threshold, detail::range(0.0, 1.0, true, true));
    r.read("damping_ratio", c.coupling.damping_ratio, detail::non_negative());
    r.read("points_per_edge", c.coupling.points_per_edge, detail::non_negative());
    r.finish();
  }
  check_symmetry(c, root, file);
  return c;
}

Case load_case(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string text = detail::read_text_file(name, "case file");
  std::filesystem::path base = file.parent_path();
  if (base.empty()) base = ".";
  return parse_case(text, name, base);
}

Case default_case() {
  Case c = parse_case("", "case.toml", data_dir() / "cases");
  c.source_file.clear(); // built in code, not read from a file
  return c;
}

namespace {
/// The [coupling] table of case_to_toml.
std::string coupling_toml(const CouplingConfig& cp) {
  std::string s = "\n[coupling]\n";
  append_kv(s, "stiffness_factor", format_double(cp.stiffness_factor),
            "1, penalty k = factor x K A_p / h, > 0");
  append_kv(s, "vf_threshold", format_double(cp.vf_threshold),
            "1, gelatin volume fraction that couples, in (0, 1)");
  append_kv(s, "damping_ratio", format_double(cp.damping_ratio),
            "1, penalty damping, fraction of critical, >= 0");
  append_kv(s, "points_per_edge", std::to_string(cp.points_per_edge),
            "coupling points per element edge, 0 = auto");
  return s;
}
} // namespace

std::string case_to_toml(const Case& c) {
  std::string s;
  s += "# SoftImpact case (fully resolved: every key, materials inline). Format: "
       "docs/case-format.md\n";
  if (!c.source_file.empty()) s += fmt::format("# resolved from {}\n", c.source_file);
  const auto num = [&](const char* k, double v, const char* comment) {
    append_kv(s, k, format_double(v), comment);
  };
  const auto integer = [&](const char* k, long long v, const char* comment) {
    append_kv(s, k, std::to_string(v), comment);
  };
  const auto str = [&](const char* k, std::string_view v, const char* comment) {
    append_kv(s, k, quote(v), comment);
  };
  const auto boolean = [&](const char* k, bool v, const char* comment) {
    append_kv(s, k, v ? "true" : "false", comment);
  };

  s += "\n[run]\n";
  str("name", c.name, "output folder name; default: the case file's stem");
  num("end_time_s", c.run.end_time_s, "s, simulated time");
  num("output_interval_s", c.run.output_interval_s, "s, between frames, in (0, end_time_s]");
  num("dt_safety", c.run.dt_safety, "1, stable step factor, in (0, 1]");
  integer("threads", c.run.threads, "OpenMP threads, 0 = default");
  integer("max_cycles", c.run.max_cycles, "0 = unlimited");
  num("dt_min_fraction", c.run.dt_min_fraction, "1, abort when dt < this x initial dt, in (0, 1)");
  str("end_rule", c.run.end_rule == EndRule::momentum ? "momentum" : "fixed",
      "\"fixed\" (end_time_s) | \"momentum\" (coupled: 2.5-6 l/V0, docs/threshold.md)");

  const auto& p = c.projectile;
  s += "\n[projectile]\n";
  num("length_m", p.length_m, "m, cylinder length");
  num("diameter_m", p.diameter_m, "m, cylinder diameter");
  num("density_kg_m3", p.density_kg_m3, "kg/m^3, initial = EOS reference density");
  num("velocity_m_s", p.velocity_m_s, "m/s, speed along -z, in (0, 1000]");
  str("material", p.material, "resources/materials/<name>.toml or a path");
  append_kv(s, "aim_point_m", toml_array(p.aim_point_m.data(), 2), "m, x y offset of the axis");
  num("standoff_m", p.standoff_m, "m, nose-to-target gap at t = 0, >= 0");
  s += '\n';
  s += detail::null_material_toml(p.resolved, "projectile.resolved", false);

  const auto& t = c.target;
  s += "\n[target]\n";
  str("kind", to_string(t.kind), "\"plate\" | \"rigid_plate\" | \"half_ring\"");
  num("side_m", t.side_m, "m, plate side (plate, rigid_plate)");
  integer("elements_per_side", t.elements_per_side, "plate quads per side, >= 1");
  num("diameter_m", t.diameter_m, "m, half-ring diameter");
  num("width_m", t.width_m, "m, half-ring axial width (not in the paper)");
  integer("circumferential_elements", t.circumferential_elements, "half-ring quads around, >= 1");
  integer("axial_elements", t.axial_elements, "half-ring quads along the axis, >= 1");
  str("impact", to_string(t.impact), "\"center\" | \"side\" (half_ring only)");
  num("side_angle_deg", t.side_angle_deg, "deg from the crown for a side impact, in (0, 90)");
  num("thickness_m", t.thickness_m, "m, laminate thickness");
  integer("layers", t.layers, "through-thickness layers, >= 1");
  append_kv(s, "layer_angles_deg", toml_array(t.layer_angles_deg.data(), t.layer_angles_deg.size()),
            "deg, one per layer, in [-180, 180]");
  str("material", t.material, "resources/materials/<name>.toml or a path");
  str("boundary", to_string(t.boundary), "\"fixed\" | \"springs\"");
  s += "\n[target.springs]\n";
  num("stiffness_N_m", t.springs.stiffness_N_m, "N/m per node, > 0");
  num("yield_force_N", t.springs.yield_force_N, "N per node, > 0 (elastic-perfectly-plastic)");
  str("directions", t.springs.directions, "\"inplane\" | \"xyz\"");
  str("model", t.springs.model, "\"per_node\" | \"friction\" (clamp friction, see below)");
  num("friction_coefficient", t.springs.friction_coefficient, "1, friction model: clamp mu, > 0");
  num("clamp_line_load_N_m", t.springs.clamp_line_load_N_m,
      "N/m, friction model: bolt preload per metre of edge, > 0");
  integer("clamped_faces", t.springs.clamped_faces, "1 or 2, friction model: faces in contact");
  num("slip_at_yield_m", t.springs.slip_at_yield_m, "m, friction model: stick slip, > 0");
  s += '\n';
  s += detail::fabric58_toml(t.resolved, "target.resolved");

  const auto& e = c.euler;
  s += "\n[euler]\n";
  num("cell_size_m", e.cell_size_m, "m, cubic cell edge");
  append_kv(s, "cells", fmt::format("[{}, {}, {}]", e.cells[0], e.cells[1], e.cells[2]),
            "explicit counts x y z; [0, 0, 0] = sized from the margins");
  num("lateral_margin_m", e.lateral_margin_m, "m, beyond the projectile radius");
  num("front_margin_m", e.front_margin_m, "m, behind the projectile tail");
  num("back_margin_m", e.back_margin_m, "m, below the target");
  str("symmetry", to_string(e.symmetry), "\"none\" | \"half\" (x >= 0) | \"quarter\" (x, y >= 0)");

  s += coupling_toml(c.coupling);

  const auto& o = c.output;
  s += "\n[output]\n";
  str("directory", o.directory, "\"\" = runs/<name>");
  boolean("frames", o.frames, "write results.pvd frames");
  boolean("images", o.images, "render damage images at the end");
  std::string fields = "[";
  for (std::size_t i = 0; i < o.fields.size(); ++i) {
    if (i) fields += ", ";
    fields += quote(o.fields[i]);
  }
  fields += ']';
  append_kv(s, "fields", fields, "frame fields; [] = all");
  return s;
}

CaseSummary summarize(const Case& c) {
  CaseSummary r;
  const auto& p = c.projectile;
  const double radius = 0.5 * p.diameter_m;
  r.projectile_mass_kg = p.density_kg_m3 * std::numbers::pi * radius * radius * p.length_m;
  r.kinetic_energy_J = 0.5 * r.projectile_mass_kg * p.velocity_m_s * p.velocity_m_s;
  r.momentum_N_s = r.projectile_mass_kg * p.velocity_m_s;
  const auto& t = c.target;
  if (t.kind == TargetKind::half_ring) {
    r.target_elements = static_cast<long long>(t.circumferential_elements) * t.axial_elements;
    const double arc = std::numbers::pi * 0.5 * t.diameter_m;
    r.target_element_size_m =
        std::sqrt(arc / t.circumferential_elements * t.width_m / t.axial_elements);
  } else {
    r.target_elements = static_cast<long long>(t.elements_per_side) * t.elements_per_side;
    r.target_element_size_m = t.side_m / t.elements_per_side;
  }
  const auto& e = c.euler;
  if (e.cells[0] > 0) {
    for (int i = 0; i < 3; ++i)
      r.euler_cell_counts[static_cast<std::size_t>(i)] = e.cells[static_cast<std::size_t>(i)];
  } else {
    const double half = radius + e.lateral_margin_m;
    const double ex = e.symmetry == Symmetry::none ? 2 * half : half;
    const double ey = e.symmetry == Symmetry::quarter ? half : 2 * half;
    const double ez =
        e.back_margin_m + t.thickness_m + p.standoff_m + p.length_m + e.front_margin_m;
    const auto n = [&](double len) {
      return static_cast<long long>(std::ceil(len / e.cell_size_m - 1e-9));
    };
    r.euler_cell_counts = {n(ex), n(ey), n(ez)};
  }
  r.euler_cells = r.euler_cell_counts[0] * r.euler_cell_counts[1] * r.euler_cell_counts[2];
  return r;
}

} // namespace si::io
