#pragma once
// A structured grid of cubic or box cells: cell (i,j,k) spans origin + [i,i+1]*spacing, etc.
#include <array>
#include <cstddef>

namespace si {

struct GridSpec {
  std::array<int, 3> cells{0, 0, 0};
  std::array<double, 3> origin{0, 0, 0};  ///< m, lower corner
  std::array<double, 3> spacing{0, 0, 0}; ///< m
  std::size_t num_cells() const {
    return static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]) *
           static_cast<std::size_t>(cells[2]);
  }
  /// Linear cell index, x fastest.
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(cells[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(cells[1]) * k);
  }
};

} // namespace si
