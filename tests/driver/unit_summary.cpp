// summary.json through its one table (driver/summary.hpp): what a run writes is what the
// threshold search and the tests read back, field by field, for both kinds of run.
#include "driver/run.hpp"
#include "driver/summary.hpp"
#include "io/results/history_io.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>

namespace si::driver {
namespace {

RunSummary coupled_example() {
  RunSummary s;
  s.case_name = "plate_154", s.status = "completed", s.target = "plate";
  s.penetrated = true, s.penetration_through_hole = true;
  s.time_end_s = 2.1e-3, s.cycles = 4321, s.threads = 2, s.run_time_s = 71.5;
  s.grid_cells = "31 x 31 x 48", s.grid_cell_size_m = 0.005;
  s.penetration_mass_through_fraction = 0.31, s.penetration_residual_velocity_m_s = 61.2;
  s.hole_area_m2 = 4.2e-3, s.hole_largest_elements = 152, s.hole_clusters = 1;
  s.end_rule = "momentum", s.end_reason = "momentum_delivered";
  s.eroded_elements = 152, s.model_symmetry = "quarter", s.model_symmetry_factor = 4;
  s.force_mean_N = 47.7e3, s.impulse_N_s = 210.5, s.energy_coupling_J = 12.5;
  s.error = "negative density";
  return s;
}

TEST(Summary, CoupledSummaryReadsBackFieldByField) {
  const RunSummary s = coupled_example();
  const RunSummary r = summary_from_json(io::summary_to_json(summary_entries(s)));
  EXPECT_EQ(r.case_name, s.case_name);
  EXPECT_TRUE(r.penetrated && r.penetration_through_hole);
  EXPECT_EQ(r.cycles, 4321);
  EXPECT_EQ(r.grid_cells, s.grid_cells);
  EXPECT_EQ(r.hole_largest_elements, 152);
  EXPECT_EQ(r.end_reason, "momentum_delivered");
  EXPECT_EQ(r.model_symmetry, "quarter");
  EXPECT_EQ(r.penetration_residual_velocity_m_s, 61.2);
  EXPECT_EQ(r.force_mean_N, 47.7e3);
  EXPECT_EQ(r.error.value_or(""), "negative density");
  // Written again, it is the same file.
  EXPECT_EQ(io::summary_to_json(summary_entries(r)).dump(),
            io::summary_to_json(summary_entries(s)).dump());
}

TEST(Summary, EachKindWritesItsOwnKeysAndEachKeyHasItsOwnField) {
  RunSummary rigid;
  rigid.target = "rigid_plate";
  rigid.momentum_balance_rel = 1e-12;
  const Summary re = summary_entries(rigid), ce = summary_entries(coupled_example());
  std::set<std::string> rk, ck;
  for (const auto& [k, v] : re.entries) rk.insert(k);
  for (const auto& [k, v] : ce.entries) ck.insert(k);
  EXPECT_EQ(rk.size(), re.entries.size()); // no key twice
  EXPECT_EQ(ck.size(), ce.entries.size());
  EXPECT_TRUE(rk.count("peak.P_N") && rk.count("momentum.balance_rel") &&
              !rk.count("hole.area_m2"));
  EXPECT_TRUE(ck.count("hole.area_m2") && ck.count("error") && !ck.count("peak.P_N"));
  EXPECT_FALSE(rk.count("error")); // an optional field without a value is not written
  // Distinct fields: changing one field changes one entry.
  RunSummary a = coupled_example(), b = a;
  b.hole_clusters = 7;
  const auto ea = summary_entries(a).entries, eb = summary_entries(b).entries;
  int differ = 0;
  for (std::size_t i = 0; i < ea.size(); ++i) differ += ea[i].second != eb[i].second;
  EXPECT_EQ(differ, 1);
}

TEST(Summary, MissingAndNullValuesKeepTheirDefaults) {
  const auto j = nlohmann::json::parse(
      R"({"target": "plate", "status": "failed", "force": {"peak_N": null}, "cycles": 12})");
  const RunSummary s = summary_from_json(j);
  EXPECT_EQ(s.status, "failed");
  EXPECT_EQ(s.cycles, 12);
  EXPECT_TRUE(std::isnan(s.force_peak_N)); // null: a non-finite number was written
  EXPECT_EQ(s.eroded_elements, 0);
  EXPECT_FALSE(s.error.has_value());
}

} // namespace
} // namespace si::driver

namespace si::driver {
namespace {

// A finished run warns when its energy balance broke: the 223 validation runs stay below 3.6e-4,
// the two that went unstable (an hourglass mode doubling every cycle on the fine half-ring) ended
// at 4.38 and 34.1; NaN warns too.
TEST(Summary, EnergyErrorBeyondOnePercentWarns) {
  EXPECT_EQ(energy_error_warning(0.0), "");
  EXPECT_EQ(energy_error_warning(3.51e-4), "");
  EXPECT_EQ(energy_error_warning(-9.9e-3), "");
  const std::string w = energy_error_warning(4.38);
  EXPECT_NE(w.find("4.38"), std::string::npos) << w;
  EXPECT_NE(w.find("do not trust"), std::string::npos) << w;
  EXPECT_NE(energy_error_warning(-0.0101), "");
  EXPECT_NE(energy_error_warning(std::nan("")), "");
}

// A runaway that keeps the energy sum (the 155 m/s half-ring: shell internal energy -0.676 of
// the initial energy, the energy error 4e-3) warns through the negative internal energy; the
// 265 other runs under runs/ never go below zero.
TEST(Summary, NegativeShellInternalEnergyWarns) {
  const auto history = [](double low) {
    return History::from_columns({{"time", "s", {0.0, 1e-3, 2e-3}},
                                  {"energy_total", "J", {11532.0, 11532.0, 11490.0}},
                                  {"energy_shell_internal", "J", {0.0, low, 361.8}}});
  };
  EXPECT_EQ(negative_energy_warning(history(400.0)), "");
  EXPECT_EQ(negative_energy_warning(history(-100.0)), ""); // -0.9 %: within round-off's reach
  const std::string w = negative_energy_warning(history(-3802.4));
  EXPECT_NE(w.find("-3802"), std::string::npos) << w;
  EXPECT_NE(w.find("t = 0.001"), std::string::npos) << w;
  EXPECT_EQ(negative_energy_warning(History{}), ""); // a rigid run has no shell columns
}

} // namespace
} // namespace si::driver
