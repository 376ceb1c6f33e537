#include "studio/synthetic_run.hpp"

#include "driver/progress.hpp"
#include "io/case/case_file.hpp"
#include "io/results/history_io.hpp"
#include "io/results/results_writer.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

namespace si::studio {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

si::ShellFrame synthetic_shell(int n, double side_m, double s) {
  si::ShellFrame f;
  const int np = n + 1;
  const double h = side_m / n, half = 0.5 * side_m;
  const double depth = 0.02 * side_m * std::sin(kPi * std::min(s, 1.0) * 0.5);
  si::FieldArray disp{"displacement", "m", 3, {}};
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) {
      const double x = -half + i * h, y = -half + j * h;
      const double r2 = (x * x + y * y) / (half * half);
      const double w = -depth * std::max(0.0, 1.0 - r2) * std::max(0.0, 1.0 - r2);
      f.x.push_back(x);
      f.y.push_back(y);
      f.z.push_back(w);
      disp.values.insert(disp.values.end(), {0.0, 0.0, w});
    }
  f.point_fields.push_back(std::move(disp));
  si::FieldArray d11{"damage_a", "1", 1, {}}, d22{"damage_b", "1", 1, {}},
      d12{"damage_s", "1", 1, {}}, dm{"damage_mean", "1", 1, {}}, fl{"failed_layers", "1", 1, {}},
      vm{"N_xx", "N/m", 1, {}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      f.quads.push_back({j * np + i, j * np + i + 1, (j + 1) * np + i + 1, (j + 1) * np + i});
      const double x = -half + (i + 0.5) * h, y = -half + (j + 0.5) * h;
      const double r = std::sqrt(x * x + y * y) / half;
      // Damage front spreading from the centre, stronger along the 0-degree fibres (x).
      const double a = std::clamp(1.6 * s - r * (1.0 + 0.5 * std::abs(y) / half), 0.0, 1.0);
      const double b = std::clamp(1.4 * s - r, 0.0, 1.0);
      d11.values.push_back(a);
      d22.values.push_back(b);
      d12.values.push_back(0.5 * (a + b));
      const double mean = (a + b + 0.5 * (a + b)) / 3.0;
      dm.values.push_back(mean);
      fl.values.push_back(std::floor(6.0 * mean));
      vm.values.push_back(1.2e6 * s * std::exp(-4.0 * r * r));
      f.eroded.push_back(mean >= 0.999 ? 1 : 0);
    }
  for (auto* a : {&d11, &d22, &d12, &dm, &fl, &vm}) f.cell_fields.push_back(std::move(*a));
  return f;
}

si::GridFrame synthetic_grid(const si::Case& c, double s) {
  si::GridFrame g;
  const int nx = 12, nz = 24;
  const double r = 0.5 * c.projectile.diameter_m, len = c.projectile.length_m;
  const double h = 2.5 * r / nx;
  g.cells = {nx, nx, nz};
  g.spacing = {h, h, h};
  g.origin = {0.0, 0.0, -0.1 * nz * h};
  // Quarter symmetry: x, y >= 0. The cylinder shortens and widens at constant volume.
  const double shortened = std::max(0.25 * len, len * (1.0 - 0.75 * s));
  const double radius = r * std::sqrt(len / shortened);
  si::FieldArray vf{"vf_gelatin", "1", 1, {}};
  vf.values.reserve(static_cast<std::size_t>(nx) * nx * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = (i + 0.5) * h, y = (j + 0.5) * h, z = g.origin[2] + (k + 0.5) * h;
        const bool in = std::hypot(x, y) < radius && z > 0.0 && z < shortened;
        vf.values.push_back(in ? 1.0 : 0.0);
      }
  g.cell_fields.push_back(std::move(vf));
  return g;
}

void synthetic_run(const si::Case& c, const std::filesystem::path& out_dir,
                   si::RunObserver& observer, const SyntheticRunOptions& options) {
  std::filesystem::create_directories(out_dir);
  const int n = std::clamp(c.target.elements_per_side, 2, options.max_elements_per_side);
  const double end = c.run.end_time_s, interval = c.run.output_interval_s;
  const double dt = interval / options.cycles_per_output;
  // Every cycle reports (period 0): the synthetic cycles are slow on purpose.
  si::driver::ProgressThrottle progress(std::chrono::steady_clock::now(),
                                        std::chrono::milliseconds(0));

  si::History history;
  using Column = std::pair<const char*, const char*>;
  for (auto [name, unit] : std::initializer_list<Column>{{"time_s", "s"},
                                                         {"contact_force_N", "N"},
                                                         {"boundary_reaction_N", "N"},
                                                         {"kinetic_energy_J", "J"},
                                                         {"internal_energy_J", "J"},
                                                         {"total_energy_J", "J"}})
    history.add_column(name, unit);
  const double mass = c.projectile.density_kg_m3 * kPi * 0.25 * c.projectile.diameter_m *
                      c.projectile.diameter_m * c.projectile.length_m;
  const double ke0 = 0.5 * mass * c.projectile.velocity_m_s * c.projectile.velocity_m_s;

  si::io::ResultWriter writer(out_dir);
  si::io::write_file_atomic(out_dir / "case.toml", si::io::case_to_toml(c));
  const auto csv = out_dir / "histories.csv";
  auto emit_frame = [&](double t, long long cycle) {
    auto f = std::make_shared<si::Frame>();
    f->time = t;
    f->cycle = cycle;
    const double s = end > 0 ? t / end : 1.0;
    f->shell = synthetic_shell(n, c.target.side_m, s);
    f->grid = synthetic_grid(c, s);
    writer.write_frame(*f);
    observer.on_frame(std::move(f));
    si::io::write_history_csv(csv, history); // partial results stay readable
  };

  observer.on_log(si::LogLevel::info, "synthetic run (no solver): " + c.name);
  double t = 0.0;
  long long cycle = 0;
  double next_output = interval;
  auto record = [&] {
    const double s = end > 0 ? t / end : 1.0;
    const double force =
        2.0 * ke0 / std::max(c.projectile.length_m, 1e-9) * std::sin(kPi * s) * std::exp(-2.0 * s);
    const double ke = ke0 * (1.0 - 0.9 * s * s);
    const double ie = ke0 * 0.85 * s * s;
    history.append({t, force, 0.8 * force, ke, ie, ke + ie});
  };
  record();
  emit_frame(0.0, 0);
  bool warned = false;
  while (t < end * (1.0 - 1e-12)) {
    if (observer.cancel_requested()) {
      observer.on_log(si::LogLevel::warning, "cancelled at t = " + std::to_string(t) + " s");
      si::io::write_history_csv(csv, history);
      return;
    }
    std::this_thread::sleep_for(options.cycle_wall);
    t = std::min(end, t + dt);
    ++cycle;
    record();
    progress.maybe_report(observer, t, end, cycle, dt);
    if (!warned && t >= 0.5 * end) {
      observer.on_log(si::LogLevel::warning, "synthetic warning: first eroded elements");
      warned = true;
    }
    if (t >= next_output * (1.0 - 1e-9) || t >= end * (1.0 - 1e-12)) {
      emit_frame(t, cycle);
      next_output += interval;
    }
  }
  observer.on_log(si::LogLevel::info, "synthetic run finished");
}

RunFunction make_synthetic_run(SyntheticRunOptions options) {
  return [options](const si::Case& c, const std::filesystem::path& out, si::RunObserver& o) {
    synthetic_run(c, out, o, options);
  };
}

} // namespace si::studio
