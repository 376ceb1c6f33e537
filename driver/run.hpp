#pragma once
// One entry point for any case: rigid plate -> Euler-only run (run_case.hpp); plate and
// half_ring -> coupled Euler + shell run (coupled_run.hpp). Used by `softimpact run` and the app.
#include "core/case.hpp"
#include "core/run.hpp"
#include "driver/run_case.hpp"

#include <filesystem>

namespace si::driver {

RunResult run_any(const Case& c, const std::filesystem::path& out_dir, RunObserver& obs);

} // namespace si::driver
