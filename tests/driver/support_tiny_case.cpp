#include "support_tiny_case.hpp"

#include "io/case/case_file.hpp"

#include <gtest/gtest.h>
#include <string>
#include <variant>

namespace si::driver::test {

Case tiny_plate_case() {
  Case c = io::load_case(std::string(SI_SOURCE_DIR) + "/resources/cases/plate_154_coarse.toml");
  c.run.threads = 1;
  c.output.frames = false;
  c.projectile.length_m = 0.04;
  c.projectile.diameter_m = 0.04;
  c.target.side_m = 0.24;
  c.target.elements_per_side = 12;
  c.euler.symmetry = Symmetry::none;
  c.euler.cell_size_m = 0.01;
  c.euler.lateral_margin_m = 0.06;
  c.euler.back_margin_m = 0.04;
  c.euler.front_margin_m = 0.01;
  return c;
}

double summary_number(const RunSummary& summary, const std::string& key) {
  for (const auto& [k, v] : summary_entries(summary).entries)
    if (k == key) {
      if (const auto* d = std::get_if<double>(&v)) return *d;
      if (const auto* l = std::get_if<long long>(&v)) return static_cast<double>(*l);
      if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
    }
  ADD_FAILURE() << "no summary key " << key;
  return 0;
}

} // namespace si::driver::test
