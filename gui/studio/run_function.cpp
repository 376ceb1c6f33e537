// The run function of the app: the real drivers (which write the run folder themselves), rigid
// plates through run_case, plates and half-rings through run_coupled_case.
#include "driver/coupled_run.hpp"
#include "driver/run_case.hpp"
#include "studio/run_controller.hpp"

namespace si::studio {

RunFunction default_run_function() {
  return [](const si::Case& c, const std::filesystem::path& out, si::RunObserver& o) {
    if (c.target.kind == si::TargetKind::rigid_plate)
      (void)si::driver::run_case(c, out, o);
    else
      (void)si::driver::run_coupled_case(c, out, o);
  };
}

} // namespace si::studio
