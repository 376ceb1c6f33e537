// BrickSet: the active bricks of the Euler grid, their runs along x and the active cell count.
#include "euler/bricks.hpp"

#include <omp.h>
#include <stdexcept>

namespace si::euler {

BrickSet::BrickSet(std::array<int, 3> cells, int edge, int halo)
    : n_(cells), edge_(edge), halo_(halo) {
  if (edge < 1 || halo < 0) throw std::invalid_argument("BrickSet: edge < 1 or halo < 0");
  for (int d = 0; d < 3; ++d) nb_[d] = (n_[d] + edge - 1) / edge;
  mask_.assign(static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2], 0);
  const std::size_t stride[3] = {1, static_cast<std::size_t>(nb_[0]),
                                 static_cast<std::size_t>(nb_[0]) * nb_[1]};
  for (int a = 0; a < 3; ++a) {
    at_[a].resize(static_cast<std::size_t>(n_[a]));
    for (int t = 0; t < n_[a]; ++t) at_[a][static_cast<std::size_t>(t)] = (t / edge) * stride[a];
  }
  rebuild();
}

void BrickSet::set_occupied(std::span<const unsigned char> occupied) {
  // Most cycles move no material into a new brick: the mask is then the same (it is derived
  // from `occupied` alone), and the serial halo marking and rebuild are skipped.
  if (from_occupied_ &&
      std::equal(occupied.begin(), occupied.end(), last_occupied_.begin(), last_occupied_.end()))
    return;
  last_occupied_.assign(occupied.begin(), occupied.end());
  from_occupied_ = true;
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
  from_occupied_ = false;
  std::fill(mask_.begin(), mask_.end(), 1);
  rebuild();
}

int BrickSet::max_threads() {
  return omp_get_max_threads();
}
int BrickSet::num_threads() {
  return omp_get_num_threads();
}
int BrickSet::thread_num() {
  return omp_get_thread_num();
}

void BrickSet::rebuild() {
  list_.clear();
  runs_.clear();
  row_start_.assign(static_cast<std::size_t>(nb_[1]) * nb_[2] + 1, 0);
  layer_work_.assign(static_cast<std::size_t>(nb_[2]), nb_[1]);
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
        ++layer_work_[static_cast<std::size_t>(bz)];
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
  // The closing runs: a brick row's runs less the runs of the next row in y or in z.
  const auto less = [&](std::size_t r, std::size_t other, bool has_other,
                        std::vector<std::pair<int, int>>& out) {
    const int q1 = row_start_[r + 1];
    int o = has_other ? row_start_[other] : 0;
    const int o1 = has_other ? row_start_[other + 1] : 0;
    for (int q = row_start_[r]; q < q1; ++q) {
      int lo = runs_[q].first;
      const int hi = runs_[q].second;
      while (o < o1 && runs_[o].second <= lo) ++o;
      for (int p = o; p < o1 && runs_[p].first < hi && lo < hi; ++p) {
        if (runs_[p].first > lo) out.emplace_back(lo, runs_[p].first);
        lo = std::max(lo, runs_[p].second);
      }
      if (lo < hi) out.emplace_back(lo, hi);
    }
  };
  const std::size_t rows = static_cast<std::size_t>(nb_[1]) * nb_[2];
  close_y_.clear(), close_z_.clear();
  close_y_start_.assign(rows + 1, 0), close_z_start_.assign(rows + 1, 0);
  for (int bz = 0; bz < nb_[2]; ++bz)
    for (int by = 0; by < nb_[1]; ++by) {
      const std::size_t r = static_cast<std::size_t>(by) + static_cast<std::size_t>(nb_[1]) * bz;
      close_y_start_[r] = static_cast<int>(close_y_.size());
      less(r, r + 1, by + 1 < nb_[1], close_y_);
      close_z_start_[r] = static_cast<int>(close_z_.size());
      less(r, r + nb_[1], bz + 1 < nb_[2], close_z_);
    }
  close_y_start_[rows] = static_cast<int>(close_y_.size());
  close_z_start_[rows] = static_cast<int>(close_z_.size());
}

} // namespace si::euler
