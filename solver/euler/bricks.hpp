#pragma once
// Sparse activity of the Euler grid (docs/euler.md, "Active bricks"): the grid is cut into bricks
// of edge^3 cells; a brick is active when it, or a brick within `halo` bricks of it, holds mass.
// The solver's kernels walk only the active bricks, plane by plane and row by row in the order
// of a dense loop, so every reduction sums the same non-zero terms in the same order as over
// the whole grid (void cells contribute exact zeros). The set is derived from the masses alone,
// so a restored state rebuilds it.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace si::euler {

/// What an index along one axis counts: cells (n of them), nodes (n + 1), cell faces normal to
/// that axis (n + 1) or the node control-volume faces of the remap (n + 2). Each index belongs to
/// one brick, the last brick also owning the layers past its cells. Faces and node-CV faces are
/// walked closed: a brick's faces plus, where the next brick is inactive, the face on the far
/// side of its last cell (so both faces of every active cell or node are walked, each once).
enum class Along : unsigned char { cell, node, face, psi };

class BrickSet {
public:
  BrickSet() = default;
  /// Bricks of edge^3 cells over a grid of `cells`; none active.
  BrickSet(std::array<int, 3> cells, int edge, int halo);

  int edge() const { return edge_; }
  int halo() const { return halo_; }
  std::array<int, 3> bricks() const { return nb_; }
  std::size_t num_bricks() const { return mask_.size(); }
  std::size_t brick_index(int bx, int by, int bz) const {
    return static_cast<std::size_t>(bx) +
           static_cast<std::size_t>(nb_[0]) * (by + static_cast<std::size_t>(nb_[1]) * bz);
  }
  bool active(std::size_t b) const { return mask_[b] != 0; }
  /// Whether cell (i, j, k) lies in an active brick (table look-ups, no division: the remap asks
  /// it four times per node-CV face).
  bool cell_active(int i, int j, int k) const {
    return mask_[at_[0][static_cast<std::size_t>(i)] + at_[1][static_cast<std::size_t>(j)] +
                 at_[2][static_cast<std::size_t>(k)]] != 0;
  }
  std::span<const unsigned char> mask() const { return mask_; }
  /// Active bricks in index order.
  std::span<const std::size_t> active_list() const { return list_; }
  long long active_cells() const { return active_cells_; }
  /// Cell index range [lo, hi) of brick b along axis a.
  std::pair<int, int> cells_of(int a, int b) const {
    return {b * edge_, std::min((b + 1) * edge_, n_[a])};
  }

  /// Node index range [lo, hi) that brick b owns along axis a (the last one also the far nodes).
  std::pair<int, int> nodes_of(int a, int b) const {
    return {b * edge_, upper(a, Along::node, b + 1)};
  }

  /// Activity from the bricks that hold mass (`occupied`, one flag per brick): those and every
  /// brick within the halo (Chebyshev distance in bricks).
  void set_occupied(std::span<const unsigned char> occupied);
  /// Every brick active (the dense reference).
  void set_all();

  /// Planes [k0, k1) along z of kind `az` that hold anything active.
  std::pair<int, int> planes(Along az) const {
    if (list_.empty()) return {0, 0};
    return {zlo_ * edge_, upper(2, az, zhi_) + (closed(az) ? 1 : 0)};
  }
  /// fn(j, i0, i1) for every row j of plane k with its active index runs [i0, i1) along x, in
  /// dense order (j ascending, then i) for cells and nodes. At most one of az and ay may be a
  /// closed kind (face, psi); the closing rows of a brick row come after its own rows.
  template <class Fn>
  void rows(int k, Along az, Along ay, Along ax, Fn&& fn) const {
    const int bz = owner(2, k);
    // The plane on the far side of the layer below, where the brick above is inactive.
    if (closed(az) && k % edge_ == 0 && k > 0 && k / edge_ == bz)
      for (int by = 0; by < nb_[1]; ++by) {
        const std::size_t r = row(by, bz - 1);
        for (int j = by * edge_, je = row_end(1, ay, by + 1); j < je; ++j)
          walk(j, ax, close_z_start_[r], close_z_start_[r + 1], close_z_, fn);
      }
    for (int by = 0; by < nb_[1]; ++by) {
      const std::size_t r = row(by, bz);
      const int q0 = row_start_[r], q1 = row_start_[r + 1];
      if (q0 == q1) continue;
      for (int j = by * edge_, je = row_end(1, ay, by + 1); j < je; ++j)
        walk(j, ax, q0, q1, runs_, fn);
      if (closed(ay) && by + 1 < nb_[1])
        walk((by + 1) * edge_, ax, close_y_start_[r], close_y_start_[r + 1], close_y_, fn);
    }
  }
  /// rows(k, ...) for brick row `by` of plane k only (its closing rows in z first): the rows of
  /// one (k, by) in dense order, the brick rows in any order. For loops without reductions,
  /// which can then split a plane between threads (a thin pancake has few planes).
  template <class Fn>
  void rows_of(int k, int by, Along az, Along ay, Along ax, Fn&& fn) const {
    const int bz = owner(2, k);
    if (closed(az) && k % edge_ == 0 && k > 0 && k / edge_ == bz) {
      const std::size_t r = row(by, bz - 1);
      if (close_z_start_[r] != close_z_start_[r + 1])
        for (int j = by * edge_, je = row_end(1, ay, by + 1); j < je; ++j)
          walk(j, ax, close_z_start_[r], close_z_start_[r + 1], close_z_, fn);
    }
    const std::size_t r = row(by, bz);
    const int q0 = row_start_[r], q1 = row_start_[r + 1];
    if (q0 == q1) return;
    for (int j = by * edge_, je = row_end(1, ay, by + 1); j < je; ++j)
      walk(j, ax, q0, q1, runs_, fn);
    if (closed(ay) && by + 1 < nb_[1])
      walk((by + 1) * edge_, ax, close_y_start_[r], close_y_start_[r + 1], close_y_, fn);
  }
  /// fn(k, j, i0, i1) for every active run of the planes of kind az, OpenMP over the (plane,
  /// brick row) pairs (`parallel`): each index is written by one iteration, so any split gives
  /// the same result. Only for loops without reductions (a sum's order would change).
  template <class Fn>
  void for_rows(Along az, Along ay, Along ax, bool parallel, Fn&& fn) const {
    const auto [k0, k1] = planes(az);
    for_pairs(k0, k1, parallel, [&](int k, int by) {
      rows_of(k, by, az, ay, ax, [&](int j, int i0, int i1) { fn(k, j, i0, i1); });
    });
  }
  /// fn(k, by) for the (plane, brick row) pairs of planes [k0, k1), in order on one thread;
  /// `parallel`: whole planes per thread, cut as for_planes cuts them (each thread then touches
  /// the same planes in every loop of the cycle, and they stay in its core's cache). Only for
  /// loops where each pair writes its own indices: any split gives the same result.
  template <class Fn>
  void for_pairs(int k0, int k1, bool parallel, Fn&& fn) const {
    for_planes(k0, k1, parallel, [&](int k) {
      for (int by = 0; by < nb_[1]; ++by) fn(k, by);
    });
  }
  /// fn(k) for planes [k0, k1), in order on one thread; `parallel`: OpenMP over contiguous
  /// ranges of planes holding equal numbers of active bricks. A pancake's wide planes lie at one
  /// end of the active box and its narrow cylinder at the other, so equal counts of planes
  /// (schedule static) left one thread twice the other's work. For loops whose sums go per plane
  /// (plane_sums): each plane is one thread's whole, so the result is the same for any split.
  template <class Fn>
  void for_planes(int k0, int k1, bool parallel, Fn&& fn) const {
    split_parallel(
        std::max(k1 - k0, 0), parallel,
        [&](long long q) {
          return layer_work_[static_cast<std::size_t>(owner(2, k0 + static_cast<int>(q)))];
        },
        [&](long long q) { fn(k0 + static_cast<int>(q)); });
  }
  /// fn(t1, t2) over the indices on domain face f (x-, x+, y-, ...: normal d = f / 2) that belong
  /// to active bricks, t1 along (d + 1) % 3 and t2 along (d + 2) % 3, both of kind `kind` (node or
  /// cell); t2 outer, t1 inner: the dense order, so tallies sum the same terms the same way.
  template <class Fn>
  void on_face(int f, Along kind, Fn&& fn) const {
    const int d = f / 2, d1 = (d + 1) % 3, d2 = (d + 2) % 3;
    if (list_.empty()) return;
    const int bd = f % 2 == 0 ? 0 : nb_[d] - 1;
    for (int t2 = 0; t2 < n_[d2] + (kind == Along::node); ++t2)
      for (int b1 = 0; b1 < nb_[d1]; ++b1) {
        int b[3];
        b[d] = bd, b[d1] = b1, b[d2] = owner(d2, t2);
        if (!mask_[brick_index(b[0], b[1], b[2])]) continue;
        for (int t1 = b1 * edge_, t1e = upper(d1, kind, b1 + 1); t1 < t1e; ++t1) fn(t1, t2);
      }
  }

private:
  static bool closed(Along a) { return a == Along::face || a == Along::psi; }
  /// Brick along axis a that owns index t (the last brick also owns the layers past the cells).
  int owner(int a, int t) const { return std::min(t / edge_, nb_[a] - 1); }
  /// End of the index range that bricks [., b1) own along a for kind `kind`.
  int upper(int a, Along kind, int b1) const {
    if (b1 < nb_[a]) return b1 * edge_;
    return n_[a] + (kind == Along::node || kind == Along::psi ? 1 : 0);
  }
  /// End of the rows a brick row walks: its own, and for a closed kind the far face of the last.
  int row_end(int a, Along kind, int b1) const {
    return upper(a, kind, b1) + (closed(kind) && b1 == nb_[a] ? 1 : 0);
  }
  std::size_t row(int by, int bz) const {
    return static_cast<std::size_t>(by) + static_cast<std::size_t>(nb_[1]) * bz;
  }
  /// fn(j, i0, i1) for the runs [q0, q1) of `runs` (in bricks) along x; a closed kind takes the
  /// face past each run's end too (runs are maximal, so that face is no other run's).
  template <class Fn>
  void walk(int j, Along ax, int q0, int q1, const std::vector<std::pair<int, int>>& runs,
            Fn& fn) const {
    for (int q = q0; q < q1; ++q)
      fn(j, runs[q].first * edge_, upper(0, ax, runs[q].second) + (closed(ax) ? 1 : 0));
  }
  void rebuild();
  /// body(q) for q in [0, n): serially in order, or (`parallel`) each thread a contiguous range
  /// of near-equal total work(q). Thread t takes parts t, t + T, ... of omp_get_max_threads()
  /// parts, so a region given fewer threads still covers every part.
  template <class Work, class Body>
  static void split_parallel(long long n, bool parallel, Work&& work, Body&& body) {
    if (!parallel || n < 2) {
      for (long long q = 0; q < n; ++q) body(q);
      return;
    }
    const int parts = max_threads();
    std::vector<long long> cut = balanced_cuts(n, parts, work);
#pragma omp parallel
    {
      const int nt = num_threads(), t0 = thread_num();
      for (int p = t0; p < parts; p += nt)
        for (long long q = cut[static_cast<std::size_t>(p)];
             q < cut[static_cast<std::size_t>(p) + 1]; ++q)
          body(q);
    }
  }
  /// Cut points 0 = c_0 <= ... <= c_parts = n with each [c_p, c_p+1) near 1 / parts of the work.
  template <class Work>
  static std::vector<long long> balanced_cuts(long long n, int parts, Work& work) {
    std::vector<long long> prefix(static_cast<std::size_t>(n) + 1, 0);
    for (long long q = 0; q < n; ++q)
      prefix[static_cast<std::size_t>(q) + 1] = prefix[static_cast<std::size_t>(q)] + work(q);
    std::vector<long long> cut(static_cast<std::size_t>(parts) + 1, n);
    cut[0] = 0;
    const long long total = prefix.back();
    for (int p = 1; p < parts; ++p) {
      const long long target = (total * p + parts - 1) / parts;
      cut[static_cast<std::size_t>(p)] =
          std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin();
      cut[static_cast<std::size_t>(p)] =
          std::max(cut[static_cast<std::size_t>(p)], cut[static_cast<std::size_t>(p) - 1]);
    }
    return cut;
  }
  static int max_threads();
  static int num_threads();
  static int thread_num();

  std::array<int, 3> n_{0, 0, 0}, nb_{0, 0, 0};
  int edge_ = 8, halo_ = 1;
  std::vector<unsigned char> mask_;
  std::vector<unsigned char> last_occupied_; ///< the set_occupied input the mask was made from
  bool from_occupied_ = false;
  std::array<std::vector<std::size_t>, 3> at_; ///< per axis: cell index -> brick index offset
  std::vector<std::size_t> list_;
  std::vector<int> row_start_; ///< per brick row (by, bz): its runs in runs_
  /// Per brick layer bz: the work of one of its planes, its active bricks plus one per brick
  /// row (the row's own cost), for the split of the threaded plane loops.
  std::vector<long long> layer_work_;
  std::vector<std::pair<int, int>> runs_; ///< maximal runs [bx0, bx1) of active bricks
  /// Per brick row, its runs less those of the next row in y (close_y_) or in z (close_z_):
  /// where a closed walk takes the face on the far side.
  std::vector<int> close_y_start_, close_z_start_;
  std::vector<std::pair<int, int>> close_y_, close_z_;
  int zlo_ = 0, zhi_ = 0; ///< active brick layers [zlo_, zhi_)
  long long active_cells_ = 0;
};

} // namespace si::euler
