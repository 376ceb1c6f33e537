#include "driver/run.hpp"

namespace si::driver {

RunResult run_any(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs) {
  if (c.target.kind == TargetKind::rigid_plate) return run_case(c, out_dir, obs);
  return run_coupled_case(c, out_dir, obs);
}

} // namespace si::driver
