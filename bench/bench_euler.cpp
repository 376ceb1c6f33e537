// Euler solver throughput (docs/performance-euler.md): a 10^6-cell grid (100^3, 2 mm cells)
// with a gelatin cylinder filling 12 % of it, moving at 117 m/s onto the rigid wall at z = 0.
// Reports cell-cycles per second (all grid cells, and cells of the active bricks), per core, and
// bytes per cell; the cost of save_state + restore_state; and, sparse against dense, a thin
// gelatin pancake spreading on the wall (cost per cycle against the material cells).
// Run: si_bench --benchmark_filter=Euler
#include "euler/euler_solver.hpp"

#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <memory>
#include <omp.h>

using namespace si::euler;

namespace {
std::unique_ptr<EulerSolver> make_case(int n, SolverOptions opt = {}) {
  si::GridSpec g;
  const double h = 0.002, L = n * h;
  g.cells = {n, n, n};
  g.spacing = {h, h, h};
  const MaterialModel gel = hugoniot_material("gelatin", 950, 440, 3.7);
  std::array<FaceBc, 6> bc{FaceBc::outflow, FaceBc::outflow, FaceBc::outflow,
                           FaceBc::outflow, FaceBc::wall,    FaceBc::outflow};
  auto s =
      std::make_unique<EulerSolver>(g, std::vector<MaterialModel>{gel, void_material()}, bc, opt);
  const auto f = cylinder_fractions(g, 0.5 * L, 0.5 * L, 0.22 * L, 0.01 * L, 0.81 * L, 2);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s->set_material(c, 0, f[c], 950, 0.0);
  s->fill_void();
  s->set_velocity_where_mass(0, 0, -117);
  s->initialise();
  return s;
}
/// The Wilbeck pancake in miniature: a gelatin disc of `radius` cells and 4 cells thick on the
/// wall at z = 0 of a 128 x 128 x 64 grid of 2 mm cells, spreading at 60 m/s (radially, the
/// nodes' velocity proportional to the radius) and still moving down at 20 m/s.
std::unique_ptr<EulerSolver> make_pancake(int radius, SolverOptions opt) {
  si::GridSpec g;
  const double h = 0.002;
  g.cells = {128, 128, 64};
  g.spacing = {h, h, h};
  const double cx = 64 * h, cy = 64 * h, r = radius * h;
  const MaterialModel gel = hugoniot_material("gelatin", 950, 440, 3.7);
  std::array<FaceBc, 6> bc{FaceBc::outflow, FaceBc::outflow, FaceBc::outflow,
                           FaceBc::outflow, FaceBc::wall,    FaceBc::outflow};
  auto s =
      std::make_unique<EulerSolver>(g, std::vector<MaterialModel>{gel, void_material()}, bc, opt);
  const auto f = cylinder_fractions(g, cx, cy, r, 0.0, 4 * h, 2);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s->set_material(c, 0, f[c], 950, 0.0);
  s->fill_void();
  s->initialise();
  for (int k = 0; k <= g.cells[2]; ++k)
    for (int j = 0; j <= g.cells[1]; ++j)
      for (int i = 0; i <= g.cells[0]; ++i) {
        const std::size_t nd = s->node_index(i, j, k);
        if (!(s->node_mass()[nd] > 0)) continue;
        const double x = i * h - cx, y = j * h - cy;
        s->set_node_velocity(nd, 60 * x / r, 60 * y / r, -20);
      }
  s->initialise();
  return s;
}

} // namespace

static void BM_EulerCycle(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  // A fresh state per thread count, so both time the same cycles.
  std::unique_ptr<EulerSolver> s = make_case(100);
  for (int i = 0; i < 5; ++i) s->step(); // past the start-up (impact under way)
  double active = 0;
  for (auto _ : state) {
    s->step();
    active += static_cast<double>(s->active_cells());
  }
  const double cells = static_cast<double>(s->grid().num_cells());
  double gel = 0;
  for (std::size_t c = 0; c < s->grid().num_cells(); ++c) gel += s->volume(0)[c];
  state.counters["cells"] = cells;
  state.counters["gelatin_fraction"] = gel / (cells * s->cell_volume());
  state.counters["active_fraction"] = active / (cells * state.iterations());
  state.counters["cell_cycles_per_s"] =
      benchmark::Counter(cells * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["cell_cycles_per_s_per_core"] =
      benchmark::Counter(cells * state.iterations() / threads, benchmark::Counter::kIsRate);
  state.counters["active_cell_cycles_per_s_per_core"] =
      benchmark::Counter(active / threads, benchmark::Counter::kIsRate);
  state.counters["bytes_per_cell"] = static_cast<double>(s->memory_bytes()) / cells;
}
BENCHMARK(BM_EulerCycle)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Cost of the retry guard of the time loop: save_state before a step (one copy of the state
// block and the scalars into a reused snapshot), and restore_state after a failed one.
static void BM_EulerSaveRestore(benchmark::State& state) {
  omp_set_num_threads(1);
  std::unique_ptr<EulerSolver> s = make_case(100);
  s->step();
  EulerSnapshot snap;
  s->save_state(snap); // sizes the snapshot once
  for (auto _ : state) {
    s->save_state(snap);
    s->restore_state(snap);
  }
  state.counters["snapshot_bytes_per_cell"] =
      static_cast<double>(snap.fields.size() * sizeof(double)) /
      static_cast<double>(s->grid().num_cells());
  state.counters["state_bytes_per_s"] = benchmark::Counter(
      2.0 * snap.fields.size() * sizeof(double) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EulerSaveRestore)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

// Sparse activity against the dense reference on the spreading pancake (Args: threads, sparse,
// brick edge, disc radius in cells): the cost per cycle against the material cells. The dense
// solver computes all 10^6 cells whatever the disc.
static void BM_EulerSparsePancake(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  SolverOptions opt;
  opt.sparse = state.range(1) != 0;
  opt.brick_edge = static_cast<int>(state.range(2));
  opt.parallel_min_cells = 1; // the thread count asked for, whatever the size
  std::unique_ptr<EulerSolver> s = make_pancake(static_cast<int>(state.range(3)), opt);
  for (int i = 0; i < 3; ++i) s->step();
  double active = 0, material = 0;
  for (auto _ : state) {
    s->step();
    state.PauseTiming();
    active += static_cast<double>(s->active_cells());
    for (std::size_t c = 0; c < s->grid().num_cells(); ++c) material += s->mass(0)[c] > 0 ? 1 : 0;
    state.ResumeTiming();
  }
  const double cells = static_cast<double>(s->grid().num_cells());
  const double n = static_cast<double>(state.iterations());
  state.counters["material_cells"] = material / n;
  state.counters["active_cells"] = active / n;
  state.counters["grid_cell_cycles_per_s"] =
      benchmark::Counter(cells * n, benchmark::Counter::kIsRate);
  state.counters["material_cell_cycles_per_s_per_core"] =
      benchmark::Counter(material / threads, benchmark::Counter::kIsRate);
  state.counters["active_cell_cycles_per_s_per_core"] =
      benchmark::Counter(active / threads, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EulerSparsePancake)
    ->ArgNames({"threads", "sparse", "edge", "radius"})
    ->Args({1, 0, 2, 30})
    ->Args({1, 1, 8, 30})
    ->Args({1, 1, 4, 30})
    ->Args({1, 1, 2, 10})
    ->Args({1, 1, 2, 20})
    ->Args({1, 1, 2, 30})
    ->Args({1, 1, 2, 45})
    ->Args({1, 1, 2, 60})
    ->Args({2, 1, 2, 30})
    ->Args({2, 1, 2, 60})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The Wilbeck impact of wilbeck_117 (quarter model, 5 mm cells, 47 x 47 x 49, a 70 x 127 mm
// gelatin cylinder at 117 m/s onto the wall) run to 2.17 ms: per block of 30 cycles, the cost per
// cycle against the cells holding gelatin and the active cells (printed as a table; the
// counters are the totals). One thread.
static void BM_EulerWilbeckTrace(benchmark::State& state) {
  omp_set_num_threads(1);
  for (auto _ : state) {
    si::GridSpec g;
    const double h = 0.005;
    g.cells = {47, 47, 49};
    g.spacing = {h, h, h};
    const MaterialModel gel = hugoniot_material("gelatin", 950, 1483, 2.0);
    std::array<FaceBc, 6> bc{FaceBc::wall,    FaceBc::outflow, FaceBc::wall,
                             FaceBc::outflow, FaceBc::wall,    FaceBc::outflow};
    EulerSolver s(g, {gel, void_material()}, bc);
    const auto f = cylinder_fractions(g, 0, 0, 0.035, h, h + 0.127, 3);
    for (std::size_t c = 0; c < g.num_cells(); ++c)
      if (f[c] > 0) s.set_material(c, 0, f[c], 950, 0.0);
    s.fill_void();
    s.set_velocity_where_mass(0, 0, -117);
    s.initialise();
    std::printf("cycle  material_cells  active_cells  ms_per_cycle  material_Mcc_per_s\n");
    double material = 0, active = 0;
    while (s.time() < 2.171e-3) {
      long long mat = 0, act = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < 30; ++i) {
        s.step();
        act += s.active_cells();
      }
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (std::size_t c = 0; c < g.num_cells(); ++c) mat += s.mass(0)[c] > 0 ? 1 : 0;
      material += 30.0 * mat, active += act;
      std::printf("%5lld  %14lld  %12lld  %12.3f  %18.2f\n", s.cycle(), mat, act / 30,
                  1e3 * dt / 30, 30.0 * mat / dt * 1e-6);
    }
    state.counters["material_cell_cycles"] = material;
    state.counters["active_cell_cycles"] = active;
  }
}
BENCHMARK(BM_EulerWilbeckTrace)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
