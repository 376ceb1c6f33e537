#pragma once
// Values of an Euler grid field along a straight line (ParaView's "Plot Over Line"): a cell field
// takes the value of the cell holding the sample point, a point (node) field is interpolated
// trilinearly. Samples outside the grid are marked invalid (ParaView's vtkValidPointMask).
#include "core/frame.hpp"
#include "core/history.hpp"

#include <array>
#include <string>
#include <vector>

namespace si::io {

struct LineProfile {
  std::string field, unit, column; ///< column: field, field_x ... or field_mag
  int component = -1;              ///< -1 = the scalar itself or the vector's magnitude
  bool point_field = false;        ///< true: node field, interpolated
  std::vector<double> arc_m, x_m, y_m, z_m, value;
  std::vector<int> valid; ///< 1 inside the grid, 0 outside (value 0 there)

  /// Columns: arc [m], x [m], y [m], z [m], <column> [<unit>], valid [1].
  History to_history() const;
};

/// `samples` (>= 2) evenly spaced points from p0 to p1 (both included). Unknown field -> InputError
/// listing the grid's fields; a component beyond the field's -> InputError.
LineProfile sample_line(const GridFrame& grid, const std::array<double, 3>& p0,
                        const std::array<double, 3>& p1, int samples, const std::string& field,
                        int component = -1, const std::string& source = "");

} // namespace si::io
