// Euler solver throughput (docs/performance-euler.md): a 10^6-cell grid (100^3, 2 mm cells)
// with a gelatin cylinder filling 12 % of it, moving at 117 m/s onto the rigid wall at z = 0.
// Reports cell-cycles per second (all grid cells, and cells of the active box), per core, and
// bytes per cell; and the cost of save_state + restore_state.
// Run: si_bench --benchmark_filter=Euler
#include "euler/euler_solver.hpp"

#include <benchmark/benchmark.h>
#include <memory>
#include <omp.h>

using namespace si::euler;

namespace {
std::unique_ptr<EulerSolver> make_case(int n) {
  si::GridSpec g;
  const double h = 0.002, L = n * h;
  g.cells = {n, n, n};
  g.spacing = {h, h, h};
  const MaterialModel gel = hugoniot_material("gelatin", 950, 440, 3.7);
  std::array<FaceBc, 6> bc{FaceBc::outflow, FaceBc::outflow, FaceBc::outflow,
                           FaceBc::outflow, FaceBc::wall,    FaceBc::outflow};
  auto s = std::make_unique<EulerSolver>(g, std::vector<MaterialModel>{gel, void_material()}, bc);
  const auto f = cylinder_fractions(g, 0.5 * L, 0.5 * L, 0.22 * L, 0.01 * L, 0.81 * L, 2);
  for (std::size_t c = 0; c < g.num_cells(); ++c)
    if (f[c] > 0) s->set_material(c, 0, f[c], 950, 0.0);
  s->fill_void();
  s->set_velocity_where_mass(0, 0, -117);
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
    const auto lo = s->box_lo(), hi = s->box_hi();
    active += static_cast<double>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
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
