// The importer's reading of the target: plate or ring, symmetry planes, supports and springs,
// from the shell mesh, the node sets with their constraints and the discrete elements.
#include "core/error.hpp"
#include "keyword/import_model.hpp"
#include "keyword/si_block.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <set>

namespace si::keyword::detail {
namespace {

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

/// What the constraints on node sets say: fixed edge, mirror planes.
struct Supports {
  bool fixed = false, sym_x = false, sym_y = false;
  int line = 0;
};

/// Where the nodes of a constrained set lie: all on x = 0, all on y = 0, all at z = `z`, all
/// in `within` (when given). InputError for an undefined set or node.
struct SetPlace {
  bool x0 = true, y0 = true, at_z = true, within = true;
};

SetPlace place_of(const DeckModel& m, const SpcSet& spc, const std::string& file, double z,
                  const std::set<long long>* within) {
  const auto it = m.node_sets.find(spc.sid);
  if (it == m.node_sets.end())
    throw InputError(file, spc.line, "*BOUNDARY_SPC_SET NSID",
                     fmt::format("node set {} is not defined", spc.sid));
  SetPlace p;
  for (long long n : it->second) {
    const auto node = m.nodes.find(n);
    if (node == m.nodes.end())
      throw InputError(file, spc.line, "*BOUNDARY_SPC_SET NSID",
                       fmt::format("node {} of set {} is not defined", n, spc.sid));
    p.x0 = p.x0 && node->second.x == 0.0;
    p.y0 = p.y0 && node->second.y == 0.0;
    p.at_z = p.at_z && node->second.z == z;
    p.within = p.within && (!within || within->count(n));
  }
  return p;
}

Supports read_supports(DeckModel& m, const std::set<long long>& shell_nodes,
                       const std::string& file) {
  Supports s;
  for (const SpcSet& spc : m.spcs) {
    const SetPlace at = place_of(m, spc, file, 0.0, &shell_nodes);
    const bool on_shell = at.within, all_x0 = at.x0, all_y0 = at.y0;
    using D = std::array<long long, 6>;
    const bool any = std::any_of(spc.dof.begin(), spc.dof.end(), [](long long d) { return d; });
    if (!any) continue;
    if (on_shell && spc.dof == D{1, 1, 1, 1, 1, 1}) {
      s.fixed = true, s.line = spc.line;
    } else if (on_shell && all_x0 && spc.dof == D{1, 0, 0, 0, 1, 1}) {
      s.sym_x = true;
    } else if (on_shell && all_y0 && spc.dof == D{0, 1, 0, 1, 0, 1}) {
      s.sym_y = true;
    } else if (!on_shell && ((all_x0 && spc.dof == D{1, 0, 0, 0, 0, 0}) ||
                             (all_y0 && spc.dof == D{0, 1, 0, 0, 0, 0}))) {
      // The Euler grid's walls on the mirror planes: implied by the symmetry.
    } else {
      m.notes.push_back(fmt::format("line {}: *BOUNDARY_SPC_SET on set {} ignored: neither a "
                                    "clamped edge, nor a mirror plane of the target or the ALE "
                                    "mesh",
                                    spc.line, spc.sid));
    }
  }
  return s;
}

/// Springs to ground: per-node stiffness and yield force (the most common, those of nodes off
/// the mirror planes) and the directions.
void read_springs(DeckModel& m, const std::map<std::string, BlockEntry>& block,
                  const std::string& file) {
  const auto model = block.find("target.springs.model");
  if (model != block.end() && model->second.value == quoted("friction")) {
    m.notes.push_back("the springs follow the clamp friction model of the $SI cards; the "
                      "discrete elements' values are not read back");
    return;
  }
  std::map<long long, int> count; // MID -> springs
  bool along_z = false;
  for (const Spring& s : m.springs) {
    const auto mid = m.part_mid.find(s.part);
    if (mid == m.part_mid.end() || !m.spring_mat_kfy.count(mid->second))
      throw InputError(file, s.line, "*ELEMENT_DISCRETE PID",
                       fmt::format("part {} has no *MAT_SPRING_ELASTOPLASTIC", s.part));
    const auto d = m.orientations.find(s.vid);
    if (d == m.orientations.end())
      throw InputError(
          file, s.line, "*ELEMENT_DISCRETE VID",
          fmt::format("orientation {} is not defined (*DEFINE_SD_ORIENTATION)", s.vid));
    along_z = along_z || std::abs(d->second[2]) > 0.5;
    const auto n = m.nodes.find(s.node);
    if (n != m.nodes.end() && n->second.x != 0.0 && n->second.y != 0.0) ++count[mid->second];
  }
  if (count.empty()) return;
  long long best = count.begin()->first;
  for (const auto& [mid, k] : count)
    if (k > count[best]) best = mid;
  const auto [k, fy] = m.spring_mat_kfy[best];
  const std::string raw = m.spring_mat_raw[best];
  const int line = std::stoi(raw.substr(0, raw.find('|')));
  const std::string f = "*MAT_SPRING_ELASTOPLASTIC ";
  m.entries["target.springs.stiffness_N_m"] = {toml_real(k), line, f + "K", true, k, 10, 0};
  m.entries["target.springs.yield_force_N"] = {toml_real(fy), line, f + "FY", true, fy, 10, 0};
  m.entries["target.springs.directions"] = {quoted(along_z ? "xyz" : "inplane"), m.springs[0].line,
                                            "*DEFINE_SD_ORIENTATION"};
  if (count.size() > 1)
    m.notes.push_back(fmt::format("{} spring materials: SoftImpact's per-node springs take the "
                                  "most common, K = {} N/m, FY = {} N",
                                  count.size(), k, fy));
}

} // namespace

void derive_target(DeckModel& m, const std::map<std::string, BlockEntry>& block,
                   const std::string& file) {
  std::set<long long> shell_nodes;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, zabs = 0;
  for (const auto& q : m.shells)
    for (long long n : q) {
      const auto it = m.nodes.find(n);
      if (it == m.nodes.end())
        throw InputError(file, m.shell_line, "*ELEMENT_SHELL",
                         fmt::format("node {} is not defined", n));
      shell_nodes.insert(n);
      xmin = std::min(xmin, it->second.x), xmax = std::max(xmax, it->second.x);
      ymin = std::min(ymin, it->second.y), ymax = std::max(ymax, it->second.y);
      zabs = std::max(zabs, std::abs(it->second.z));
    }
  const Supports s = read_supports(m, shell_nodes, file);
  if (s.sym_y && !s.sym_x)
    throw InputError(file, m.shell_line, "*BOUNDARY_SPC_SET",
                     "a y = 0 mirror plane without x = 0: SoftImpact's half model keeps x >= 0");
  const std::string sym = s.sym_x ? (s.sym_y ? "quarter" : "half") : "none";
  m.entries["euler.symmetry"] = {quoted(sym), m.shell_line, "*BOUNDARY_SPC_SET mirror planes"};
  const bool springs = !m.springs.empty();
  if (!springs && !s.fixed)
    throw InputError(file, m.shell_line, "*BOUNDARY_SPC_SET",
                     "no support: SoftImpact's target edge is clamped (all six DOFs) or on "
                     "springs (*ELEMENT_DISCRETE)");
  m.entries["target.boundary"] = {quoted(springs ? "springs" : "fixed"),
                                  springs ? m.springs[0].line : s.line,
                                  springs ? "*ELEMENT_DISCRETE" : "*BOUNDARY_SPC_SET"};
  if (springs) read_springs(m, block, file);

  const bool flat = zabs <= 1e-12;
  m.entries["target.kind"] = {quoted(flat ? "plate" : "half_ring"), m.shell_line,
                              "*ELEMENT_SHELL shape"};
  if (!flat) {
    if (!block.count("target.diameter_m"))
      m.notes.push_back("a curved target is read as SoftImpact's half-ring: its diameter, width "
                        "and element counts come from the $SI cards or the defaults");
    return;
  }
  const double sf = (s.sym_x ? 2.0 : 1.0) * (s.sym_y ? 2.0 : 1.0);
  const double side = s.sym_x ? 2 * xmax : xmax - xmin;
  const double side_y = s.sym_y ? 2 * ymax : ymax - ymin;
  if (std::abs(side - side_y) > 1e-9 * side)
    throw InputError(file, m.shell_line, "*ELEMENT_SHELL",
                     fmt::format("a {} x {} m plate: SoftImpact's plate is square", side, side_y));
  const long long eps = std::llround(std::sqrt(static_cast<double>(m.shells.size()) * sf));
  m.entries["target.side_m"] = {
      toml_real(side), m.shell_line, "*NODE plate extent", true, side, 0, 1e-9};
  m.entries["target.elements_per_side"] = {std::to_string(eps), m.shell_line,
                                           "*ELEMENT_SHELL count"};
}

void derive_rigid_wall(DeckModel& m, double wall_z, const std::string& file) {
  bool wall = false, sym_x = false, sym_y = false;
  int line = m.solid_line;
  for (const SpcSet& spc : m.spcs) {
    const SetPlace at = place_of(m, spc, file, wall_z, nullptr);
    const bool at_wall = at.at_z, x0 = at.x0, y0 = at.y0;
    using D = std::array<long long, 6>;
    if (at_wall && spc.dof == D{0, 0, 1, 0, 0, 0}) {
      wall = true, line = spc.line;
    } else if (x0 && spc.dof == D{1, 0, 0, 0, 0, 0}) {
      sym_x = true;
    } else if (y0 && spc.dof == D{0, 1, 0, 0, 0, 0}) {
      sym_y = true;
    } else {
      m.notes.push_back(fmt::format("line {}: *BOUNDARY_SPC_SET on set {} ignored: neither the "
                                    "wall (DOFZ on the grid's bottom face) nor a mirror plane",
                                    spc.line, spc.sid));
    }
  }
  if (!wall)
    throw InputError(file, m.solid_line, "*BOUNDARY_SPC_SET",
                     "no shells and no wall: a deck without a shell target is Wilbeck's rigid "
                     "plate, DOFZ fixed on the ALE nodes of the grid's bottom face");
  if (sym_y && !sym_x)
    throw InputError(file, line, "*BOUNDARY_SPC_SET",
                     "a y = 0 mirror plane without x = 0: SoftImpact's half model keeps x >= 0");
  m.entries["target.kind"] = {quoted("rigid_plate"), line, "*BOUNDARY_SPC_SET wall"};
  m.entries["euler.symmetry"] = {quoted(sym_x ? (sym_y ? "quarter" : "half") : "none"), line,
                                 "*BOUNDARY_SPC_SET mirror planes"};
}

} // namespace si::keyword::detail
