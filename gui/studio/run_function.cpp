// The run function of the app: the real driver (which writes the run folder itself).
#include "driver/run_case.hpp"
#include "studio/run_controller.hpp"

namespace si::studio {

RunFunction default_run_function() {
  return [](const si::Case& c, const std::filesystem::path& out, si::RunObserver& o) {
    (void)si::driver::run_case(c, out, o);
  };
}

} // namespace si::studio
