#pragma once
// The tiny coupled plate case shared by the verdict and probe-farm tests: the coarse plate case
// cut down to a 0.24 m plate of 12 x 12 shells (20 mm), a 40 x 40 mm gelatin cylinder and 10 mm
// cells, 1 thread, no frames; about a second a run.
#include "core/case.hpp"
#include "driver/summary.hpp"

#include <string>

namespace si::driver::test {

Case tiny_plate_case();

/// A numeric summary value (double, integer or bool as 0 / 1); a test failure when absent.
double summary_number(const RunSummary& s, const std::string& key);

} // namespace si::driver::test
