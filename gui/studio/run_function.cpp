// Picks the run function: the real driver when it is part of the build, else the synthetic run.
#include "studio/run_controller.hpp"
#include "studio/synthetic_run.hpp"

#if __has_include("driver/run_case.hpp")
#include "driver/run_case.hpp"
#define SI_STUDIO_HAS_DRIVER 1
#elif __has_include("driver/driver.hpp")
#include "driver/driver.hpp"
#define SI_STUDIO_HAS_DRIVER 1
#endif

namespace si::studio {

RunFunction default_run_function() {
#ifdef SI_STUDIO_HAS_DRIVER
  return [](const si::Case& c, const std::filesystem::path& out, si::RunObserver& o) {
    si::driver::run_case(c, out, o);
  };
#else
  return make_synthetic_run({});
#endif
}

} // namespace si::studio
