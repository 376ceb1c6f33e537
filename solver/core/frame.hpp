#pragma once
// Immutable snapshots of the state at an output time. Solvers fill them; writers, the renderer and
// the GUI read them. Plain arrays only (no VTK here): the VTK adaptor lives in si_io.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace si {

struct FieldArray {
  std::string name;           ///< e.g. "damage_mean", "displacement", "vf_gelatin"
  std::string unit;           ///< "1" for nondimensional
  int components = 1;         ///< 1 scalar, 3 vector, 6 symmetric tensor (xx yy zz xy yz zx)
  std::vector<double> values; ///< size = components * count, tuple-major
};

/// The array of that name in `fields`, or nullptr.
inline const FieldArray* find_field(const std::vector<FieldArray>& fields,
                                    const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

struct ShellFrame {
  std::vector<double> x, y, z;           ///< current node positions, m
  std::vector<std::array<int, 4>> quads; ///< element connectivity
  std::vector<std::uint8_t> eroded;      ///< 1 = deleted element (writers flag it, renderer hides)
  std::vector<FieldArray> point_fields;  ///< displacement, velocity, ...
  std::vector<FieldArray> cell_fields;   ///< damage_*, failed_layers, resultants, ...
};

/// Structured Euler grid: cells[i] cells along axis i, cell (i,j,k) at origin + (i,j,k)*spacing.
struct GridFrame {
  std::array<int, 3> cells{0, 0, 0};
  std::array<double, 3> origin{0, 0, 0};  ///< m, lower corner
  std::array<double, 3> spacing{0, 0, 0}; ///< m
  std::vector<FieldArray> cell_fields;    ///< vf_<material>, density, pressure, ...
  std::vector<FieldArray> point_fields;   ///< velocity (node-centred)
};

struct Frame {
  double time = 0.0; ///< s
  long long cycle = 0;
  std::optional<ShellFrame> shell;
  std::optional<GridFrame> grid;
};

} // namespace si
