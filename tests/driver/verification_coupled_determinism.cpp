// Determinism of the coupled run: two identical short runs of the coarse plate, and 1 versus 2
// threads, give bitwise identical histories (every column, every cycle). The first difference
// is reported by column and cycle, which is what localises a race or uninitialised memory.
#include "driver/run.hpp"
#include "io/case/case_file.hpp"

#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <string>

namespace si::driver {
namespace {

Case short_plate(int threads) {
  Case c = io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/plate_154_coarse.toml");
  c.euler.symmetry = Symmetry::none;
  c.run.threads = threads;
  c.output.frames = false;
  return c;
}

History run(const Case& c, double end_s, bool force_parallel = false) {
  RunObserver obs;
  CoupledRunOptions o;
  o.force_parallel = force_parallel; // the coarse model is below the solvers' parallel limits
  o.end_time_s = end_s;
  o.write_files = false;
  return run_coupled_case(c, {}, obs, o).history;
}

/// Empty when bitwise equal, else the first difference.
std::string first_difference(const History& a, const History& b) {
  if (a.rows() != b.rows())
    return "rows " + std::to_string(a.rows()) + " vs " + std::to_string(b.rows());
  for (std::size_t r = 0; r < a.rows(); ++r)
    for (std::size_t k = 0; k < a.columns().size(); ++k) {
      const double x = a.columns()[k].values[r], y = b.columns()[k].values[r];
      if (std::memcmp(&x, &y, sizeof x) != 0)
        return a.columns()[k].name + " at row " + std::to_string(r) + ": " + std::to_string(x) +
               " vs " + std::to_string(y);
    }
  return {};
}

// Past the start of erosion at 154 m/s (the first element erodes at about 0.3 ms on this grid),
// so the erosion path is covered too.
// SI_DETERMINISM_END_S shortens the runs (e.g. for a valgrind memcheck of the coupled loop).
double end_time() {
  const char* env = std::getenv("SI_DETERMINISM_END_S");
  return env ? std::stod(env) : 4.0e-4;
}

TEST(CoupledDeterminism, ProjectileFractionsRepeat) {
  const Case c = short_plate(1);
  GridSpec g;
  g.spacing = {0.01, 0.01, 0.01};
  g.cells = {32, 32, 24};
  g.origin = {-0.16, -0.16, -0.1};
  const auto a = projectile_fractions(c, g, true);
  const auto b = projectile_fractions(c, g, true);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

TEST(CoupledDeterminism, RepeatedRunsAreBitwiseIdentical) {
  const History a = run(short_plate(1), end_time());
  const History b = run(short_plate(1), end_time());
  ASSERT_GT(a.rows(), 5u);
  EXPECT_EQ("", first_difference(a, b));
}

TEST(CoupledDeterminism, OneAndTwoThreadsAreBitwiseIdentical) {
  const History a = run(short_plate(1), end_time(), true);
  const History b = run(short_plate(2), end_time(), true);
  EXPECT_EQ("", first_difference(a, b));
}

} // namespace
} // namespace si::driver
