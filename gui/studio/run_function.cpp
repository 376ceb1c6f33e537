// The run function of the app: the driver's one dispatch (run_any), which writes the run folder
// itself, as the CLI uses it.
#include "driver/run.hpp"
#include "studio/run_controller.hpp"

namespace si::studio {

RunFunction default_run_function() {
  return [](const si::Case& c, const std::filesystem::path& out, si::RunObserver& o) {
    (void)si::driver::run_any(c, out, o);
  };
}

} // namespace si::studio
