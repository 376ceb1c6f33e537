#include "keyword/springs.hpp"

#include "core/error.hpp"
#include "shell/shell_solver.hpp"

namespace si::keyword {

std::vector<GroundSpring> ground_springs(const ShellMesh& m, std::array<bool, 2> planes,
                                         const SpringConfig& cfg) {
  const NodeSet* edge = m.find_set("edge_all");
  if (!edge) throw InputError("", 0, "target", "mesh has no edge_all node set");
  // The solver's own placement rule, so the deck's discrete elements are the run's springs.
  std::vector<GroundSpring> out;
  for (const auto& p :
       shell::place_springs(m.quads, m.x, m.y, m.z, planes, "target.springs", edge->nodes, cfg))
    out.push_back({p.node, {p.dx, p.dy, p.dz}, p.k, p.fy});
  return out;
}

} // namespace si::keyword
