// BrickSet: the active bricks of the Euler grid, their runs along x and the active cell count.
#include "euler/bricks.hpp"

#include <stdexcept>

namespace si::euler {

BrickSet::BrickSet(std::array<int, 3> cells, int edge, int halo)
    : n_(cells), edge_(edge), halo_(halo) {
  if (edge < 1 || halo < 0) throw std::invalid_argument("BrickSet: edge < 1 or halo < 0");
  for (int d = 0; d < 3; ++d) nb_[d] = (n_[d] + edge - 1) / edge;
  mask_.assign(static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2], 0);
  rebuild();
}

void BrickSet::set_occupied(std::span<const unsigned char> occupied) {
  std::fill(mask_.begin(), mask_.end(), 0);
  const int h = halo_;
  for (int bz = 0; bz < nb_[2]; ++bz)
    for (int by = 0; by < nb_[1]; ++by)
      for (int bx = 0; bx < nb_[0]; ++bx) {
        if (!occupied[brick_index(bx, by, bz)]) continue;
        for (int z = std::max(bz - h, 0); z <= std::min(bz + h, nb_[2] - 1); ++z)
          for (int y = std::max(by - h, 0); y <= std::min(by + h, nb_[1] - 1); ++y)
            for (int x = std::max(bx - h, 0); x <= std::min(bx + h, nb_[0] - 1); ++x)
              mask_[brick_index(x, y, z)] = 1;
      }
  rebuild();
}

void BrickSet::set_all() {
  std::fill(mask_.begin(), mask_.end(), 1);
  rebuild();
}

void BrickSet::rebuild() {
  list_.clear();
  runs_.clear();
  row_start_.assign(static_cast<std::size_t>(nb_[1]) * nb_[2] + 1, 0);
  zlo_ = nb_[2], zhi_ = 0;
  active_cells_ = 0;
  for (int bz = 0; bz < nb_[2]; ++bz)
    for (int by = 0; by < nb_[1]; ++by) {
      const std::size_t r = static_cast<std::size_t>(by) + static_cast<std::size_t>(nb_[1]) * bz;
      row_start_[r] = static_cast<int>(runs_.size());
      for (int bx = 0; bx < nb_[0]; ++bx) {
        const std::size_t b = brick_index(bx, by, bz);
        if (!mask_[b]) continue;
        list_.push_back(b);
        zlo_ = std::min(zlo_, bz), zhi_ = std::max(zhi_, bz + 1);
        long long cells = 1;
        for (int a = 0; a < 3; ++a) {
          const int ba = a == 0 ? bx : (a == 1 ? by : bz);
          const auto [lo, hi] = cells_of(a, ba);
          cells *= hi - lo;
        }
        active_cells_ += cells;
        if (!runs_.empty() && static_cast<int>(runs_.size()) > row_start_[r] &&
            runs_.back().second == bx)
          runs_.back().second = bx + 1;
        else
          runs_.emplace_back(bx, bx + 1);
      }
    }
  row_start_.back() = static_cast<int>(runs_.size());
  if (list_.empty()) zlo_ = zhi_ = 0;
}

} // namespace si::euler
