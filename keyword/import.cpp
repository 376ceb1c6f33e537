#include "keyword/import.hpp"

#include "core/error.hpp"
#include "driver/model.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "keyword/cards.hpp"
#include "keyword/import_model.hpp"
#include "keyword/si_block.hpp"
#include "meshing/targets.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <set>

namespace si::keyword {

using detail::DeckModel;
using detail::Entry;
using detail::toml_real;

namespace {

std::optional<double> parse_real(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

/// Whether the $SI value `block` is the card's value `e` before the card rounded it.
bool block_matches(const Entry& e, const std::string& block) {
  const auto v = parse_real(block);
  if (!v) return false;
  // As CardWriter::r printed it: one column less than the field.
  if (e.width > 0) {
    const auto printed = parse_real(real_field(e.sign * *v, e.width - 1));
    return printed && e.sign * *printed == e.number;
  }
  return std::abs(*v - e.number) <= e.tol;
}

/// The Euler grid of the deck's hexahedra: a uniform lattice of cubes, or InputError.
GridSpec deck_grid(const DeckModel& m, const std::string& file) {
  std::array<std::vector<double>, 3> c;
  for (const auto& s : m.solids)
    for (long long n : s) {
      const auto it = m.nodes.find(n);
      if (it == m.nodes.end())
        throw InputError(file, m.solid_line, "*ELEMENT_SOLID",
                         fmt::format("node {} is not "
                                     "defined",
                                     n));
      c[0].push_back(it->second.x), c[1].push_back(it->second.y), c[2].push_back(it->second.z);
    }
  GridSpec g;
  for (int d = 0; d < 3; ++d) {
    auto& v = c[static_cast<std::size_t>(d)];
    std::sort(v.begin(), v.end());
    const double span = v.back() - v.front(), tol = 1e-9 * std::max(span, 1e-3);
    std::vector<double> u{v.front()};
    for (double a : v)
      if (a - u.back() > tol) u.push_back(a);
    const int n = static_cast<int>(u.size()) - 1;
    const double h = n > 0 ? span / n : 0;
    for (int i = 0; i <= n; ++i)
      if (std::abs(u[static_cast<std::size_t>(i)] - (u.front() + i * h)) > 1e-6 * h)
        throw InputError(file, m.solid_line, "*ELEMENT_SOLID",
                         "the ALE mesh is not a uniform lattice; SoftImpact's Euler grid is "
                         "one of equal cubes");
    g.cells[static_cast<std::size_t>(d)] = n;
    g.origin[static_cast<std::size_t>(d)] = u.front();
    g.spacing[static_cast<std::size_t>(d)] = h;
  }
  if (std::abs(g.spacing[1] - g.spacing[0]) > 1e-6 * g.spacing[0] ||
      std::abs(g.spacing[2] - g.spacing[0]) > 1e-6 * g.spacing[0])
    throw InputError(file, m.solid_line, "*ELEMENT_SOLID",
                     fmt::format("ALE cells of {} x {} x {} m: SoftImpact's are cubes",
                                 g.spacing[0], g.spacing[1], g.spacing[2]));
  if (g.num_cells() != m.solids.size())
    throw InputError(file, m.solid_line, "*ELEMENT_SOLID",
                     fmt::format("{} hexahedra fill a lattice of {} cells: SoftImpact's Euler "
                                 "grid is a full block",
                                 m.solids.size(), g.num_cells()));
  return g;
}

} // namespace

namespace detail {
void derive_target(DeckModel& m, const std::map<std::string, BlockEntry>& block,
                   const std::string& file);
void derive_rigid_wall(DeckModel& m, double wall_z, const std::string& file);
} // namespace detail

namespace {

void put_derived(DeckModel& m, const std::string& key, double v, double tol, int line,
                 std::string field) {
  m.entries[key] = {toml_real(v), line, std::move(field), true, v, 0, tol};
}

/// Projectile length and diameter, the Euler cell and margins: values the deck gives only as
/// geometry.
void derive_euler(DeckModel& m, const GridSpec& g, const std::string& file, bool rigid) {
  if (!m.geometry)
    throw InputError(file, m.solid_line, "*INITIAL_VOLUME_FRACTION_GEOMETRY",
                     "missing: the gelatin cylinder that fills the ALE mesh");
  const auto& p = *m.geometry;
  const std::string geo = "*INITIAL_VOLUME_FRACTION_GEOMETRY";
  put_derived(m, "projectile.length_m", p.z1 - p.z0, 1e-9, p.line, geo + " Z1 - Z0");
  put_derived(m, "projectile.diameter_m", 2 * p.r1, 1e-9, p.line, geo + " 2 R1");
  const double h = g.spacing[0];
  put_derived(m, "euler.cell_size_m", h, 1e-9 * h, m.solid_line, "*ELEMENT_SOLID cell edge");
  // Margins: any value within a cell gives the same grid; the grid check decides (import_deck).
  const bool sx = g.origin[0] >= -1e-9 * h, sy = g.origin[1] >= -1e-9 * h;
  const int nlat = sx ? g.cells[0] : g.cells[0] / 2;
  (void)sy;
  put_derived(m, "euler.lateral_margin_m", nlat * h - p.r1, h, m.solid_line,
              "*ELEMENT_SOLID lateral extent");
  // The rigid-plate grid starts on the wall, with the nose raised to one cell at least
  // (driver::clear_standoff_m); the coupled grid reaches back_margin_m below the target.
  const double nose = rigid ? std::max(p.z0, h) : p.z0;
  if (!rigid)
    put_derived(m, "euler.back_margin_m", -g.origin[2], h, m.solid_line, "*ELEMENT_SOLID z min");
  put_derived(m, "euler.front_margin_m", g.origin[2] + g.cells[2] * h - (nose + p.z1 - p.z0), h,
              m.solid_line, "*ELEMENT_SOLID z max");
}

/// The TOML text of the merged entries (dotted keys at the root) and the entry of each line.
struct Assembled {
  std::string toml;
  std::vector<const Entry*> line_entry; ///< [toml line - 1]
};

Assembled assemble(const std::map<std::string, Entry>& entries) {
  Assembled a;
  for (const auto& [key, e] : entries) {
    a.toml += key + " = " + e.value + "\n";
    a.line_entry.push_back(&e);
  }
  return a;
}

/// The message of an InputError without its "file:line: 'key': " prefix.
std::string bare_message(const InputError& e) {
  const std::string w = e.what();
  if (!e.key().empty()) {
    const std::string tag = "'" + e.key() + "': ";
    if (const auto p = w.find(tag); p != std::string::npos) return w.substr(p + tag.size());
  }
  const auto p = w.find(": ");
  return p == std::string::npos ? w : w.substr(p + 2);
}

Case parse_assembled(const DeckModel& m, const std::string& file,
                     const std::filesystem::path& base_dir) {
  const Assembled a = assemble(m.entries);
  try {
    return io::parse_case(a.toml, file, base_dir);
  } catch (const InputError& e) {
    const Entry* src = nullptr;
    if (const auto it = m.entries.find(e.key()); it != m.entries.end())
      src = &it->second;
    else if (e.line() > 0 && static_cast<std::size_t>(e.line()) <= a.line_entry.size())
      src = a.line_entry[static_cast<std::size_t>(e.line()) - 1];
    if (!src) throw;
    const std::string field = src->field.empty() ? e.key() : src->field + " (" + e.key() + ")";
    throw InputError(file, src->line, field, bare_message(e));
  }
}

} // namespace

ImportResult import_deck(std::string_view text, const std::string& file,
                         const std::filesystem::path& base_dir) {
  const Deck deck = split_deck(text, file);
  DeckModel m = detail::read_model(deck);
  const auto block = read_block(deck);
  // No shells: Wilbeck's rigid plate, a wall of the Euler grid.
  const bool rigid = m.shells.empty();
  if (m.solids.empty())
    throw InputError(file, 0, "*ELEMENT_SOLID", "no hexahedra: SoftImpact needs the ALE mesh");
  const GridSpec grid = deck_grid(m, file);
  derive_euler(m, grid, file, rigid);
  if (rigid)
    detail::derive_rigid_wall(m, grid.origin[2], file);
  else
    detail::derive_target(m, block, file);

  // The $SI values: as they are where no card holds the key, the exact value where the card
  // holds it rounded; a card edited since the export wins (and says so).
  std::map<std::string, Entry> merged;
  for (const auto& [key, b] : block) merged[key] = {b.value, b.line, "$SI " + key};
  for (const auto& [key, e] : m.entries) {
    const auto it = block.find(key);
    if (it == block.end()) {
      merged[key] = e;
    } else if (!(e.real && block_matches(e, it->second.value)) && e.value != it->second.value) {
      m.notes.push_back(fmt::format("line {}: {} = {} differs from the $SI card on line {} ({}); "
                                    "the card's value is used",
                                    e.line, e.field, e.value, it->second.line, it->second.value));
      merged[key] = e;
    }
  }
  m.entries = std::move(merged);
  ImportResult r;
  r.c = parse_assembled(m, file, base_dir);
  r.c.source_file.clear();

  // The case rebuilds its own meshes: say where they differ from the deck's.
  const auto model_grid = [&] {
    return rigid ? driver::make_rigid_plate_model(r.c).grid : driver::coupled_grid(r.c);
  };
  const GridSpec g = model_grid();
  if (g.cells != grid.cells) {
    r.notes.push_back(fmt::format("the margins give an Euler grid of {} x {} x {} cells, the "
                                  "deck's is {} x {} x {}: euler.cells set to the deck's",
                                  g.cells[0], g.cells[1], g.cells[2], grid.cells[0], grid.cells[1],
                                  grid.cells[2]));
    r.c.euler.cells = grid.cells;
  }
  const GridSpec g2 = model_grid();
  for (int d = 0; d < 3; ++d)
    if (std::abs(g2.origin[d] - grid.origin[d]) > 1e-6 * grid.spacing[0])
      r.notes.push_back(fmt::format("the deck's ALE mesh starts at {} m along {}, SoftImpact's "
                                    "grid at {} m (it is placed around the aim point)",
                                    grid.origin[d], "xyz"[d], g2.origin[d]));
  r.ignored = std::move(m.ignored);
  r.notes.insert(r.notes.begin(), m.notes.begin(), m.notes.end());
  if (rigid) return r;
  const ShellMesh mesh = meshing::make_target(r.c.target, r.c.euler.symmetry);
  double dmax = 0;
  if (mesh.num_nodes() == m.nodes.size() - (grid.cells[0] + 1ull) * (grid.cells[1] + 1ull) *
                                               (grid.cells[2] + 1ull) &&
      mesh.num_elements() == m.shells.size()) {
    for (std::size_t e = 0; e < mesh.quads.size(); ++e)
      for (int k = 0; k < 4; ++k) {
        const auto& n = m.nodes.at(m.shells[e][static_cast<std::size_t>(k)]);
        const int q = mesh.quads[e][static_cast<std::size_t>(k)];
        dmax = std::max({dmax, std::abs(n.x - mesh.x[q]), std::abs(n.y - mesh.y[q]),
                         std::abs(n.z - mesh.z[q])});
      }
  } else {
    dmax = std::numeric_limits<double>::infinity();
  }
  if (!(dmax <= 1e-9))
    r.notes.push_back(fmt::format("the case's target mesh ({} nodes, {} shells) is not the "
                                  "deck's ({} shells): SoftImpact meshes the target itself",
                                  mesh.num_nodes(), mesh.num_elements(), m.shells.size()));
  return r;
}

ImportResult import_deck_file(const std::filesystem::path& file) {
  const std::string text = io::read_file(file);
  std::filesystem::path base = file.parent_path();
  if (base.empty()) base = ".";
  return import_deck(text, file.string(), base);
}

} // namespace si::keyword
