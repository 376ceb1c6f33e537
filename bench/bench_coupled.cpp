// The coupled paper-resolution cycle (issue 11, deliverable 5): the shipped fixed-plate probe
// (resources/cases/plate_154.toml: quarter model, 100 x 100 shells, 5 mm cells) at 154 m/s,
// measured over the pancake phase (from 0.15 ms, 300 cycles), single rate and multi-rate, 1 and 2
// threads, with the solvers' parallel size limits on or off (force_parallel). Reports ms per cycle,
// grid and active cell-cycles per second and shell element-steps per second (multi-rate: every
// shell sub-step counts).
#include "driver/model.hpp"
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <omp.h>

namespace {

struct Quiet : si::RunObserver {};

void BM_CoupledPaperPlate(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const bool multi = state.range(1) != 0;
  si::driver::CoupledRunOptions opt;
  opt.force_parallel = state.range(2) != 0; // the solvers' parallel size limits off
  si::Case c =
      si::io::load_case(std::filesystem::path(SI_RESOURCE_DIR) / "cases" / "plate_154.toml");
  c.run.threads = threads;
  c.run.multi_rate = multi;
  omp_set_num_threads(threads);
  Quiet obs;
  si::driver::CoupledModel m = si::driver::make_coupled_model(c, opt, obs);
  omp_set_num_threads(threads); // Gmsh, run while the model is built, sets its own count
  while (m.stepper->time() < 1.5e-4) m.stepper->step(); // contact and the first spike behind
  const long long e0 = m.euler->cycle(), s0 = m.shell->cycle();
  double active = 0;
  for (auto _ : state) {
    m.stepper->step();
    active += static_cast<double>(m.euler->active_cells());
  }
  const double cells = static_cast<double>(m.grid.cells[0]) * m.grid.cells[1] * m.grid.cells[2];
  const double euler_steps = static_cast<double>(m.euler->cycle() - e0);
  const double shell_steps = static_cast<double>(m.shell->cycle() - s0);
  const double ne = static_cast<double>(m.shell->num_elements());
  using benchmark::Counter;
  state.counters["grid_cell_cycles_per_s"] = Counter(cells * euler_steps, Counter::kIsRate);
  state.counters["active_cell_cycles_per_s"] = Counter(active, Counter::kIsRate);
  state.counters["shell_element_steps_per_s"] = Counter(ne * shell_steps, Counter::kIsRate);
  state.counters["shell_steps_per_cycle"] = shell_steps / static_cast<double>(state.iterations());
  state.counters["sim_time_us"] = m.stepper->time() * 1e6;
}
BENCHMARK(BM_CoupledPaperPlate)
    ->ArgsProduct({{1, 2}, {0, 1}, {0, 1}})
    ->ArgNames({"threads", "multi_rate", "force_parallel"})
    ->Iterations(300)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
