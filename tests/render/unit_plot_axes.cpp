// Readable axes: SI prefixes chosen from the data, round 1-2-5 ticks, and the energy-balance
// charts the history's energy_* columns go into (both drivers' column names).
#include "render/plot_axes.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace si::render;

TEST(PlotAxes, ReactionInNewtonsBecomesKilonewtonsOnRoundTicks) {
  const NiceAxis a = nice_axis(0.0, 351976.1, "N");
  EXPECT_EQ(a.scale.unit, "kN");
  EXPECT_DOUBLE_EQ(a.scale.factor, 1e-3);
  EXPECT_EQ(a.ticks, (std::vector<double>{0, 100, 200, 300, 400}));
  EXPECT_EQ(a.label(a.ticks[1]), "100");
  EXPECT_EQ(a.lo(), 0);
  EXPECT_EQ(a.hi(), 400) << "the data reach within half a step of 400";
  // The range: -25440.2 .. 351976.1 N: -100 is too far below to show.
  const NiceAxis b = nice_axis(-25440.2, 351976.1, "N");
  EXPECT_EQ(b.scale.unit, "kN");
  EXPECT_EQ(b.ticks, (std::vector<double>{0, 100, 200, 300, 400}));
  EXPECT_NEAR(b.lo(), -25.4402 - 0.02 * 377.4163, 1e-9);
  EXPECT_EQ(b.hi(), 400);
}

TEST(PlotAxes, TimePressureLengthAndEnergyPrefixes) {
  const NiceAxis t = nice_axis(0.0, 2.1e-3, "s");
  EXPECT_EQ(t.scale.unit, "ms");
  ASSERT_EQ(t.ticks.size(), 5u);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_DOUBLE_EQ(t.ticks.back(), 2.0);
  EXPECT_NEAR(t.hi(), 2.1 * 1.02, 1e-12)
      << "2.5 is 0.4 steps past the data: the view stops at 2.14";
  // A rigid-plate run starts before contact: the view starts just before, the ticks at 0.
  const NiceAxis r = nice_axis(-2.56e-5, 2.171e-3, "s");
  EXPECT_EQ(r.ticks.front(), 0.0);
  EXPECT_GT(r.lo(), -0.1);
  EXPECT_LT(r.lo(), -0.0256);
  EXPECT_EQ(t.decimals, 1);
  EXPECT_EQ(t.label(1.5), "1.5");
  EXPECT_EQ(nice_axis(-2e8, 1.5e7, "Pa").scale.unit, "MPa");
  EXPECT_EQ(nice_axis(0, 0.015, "m").scale.unit, "mm");
  EXPECT_EQ(nice_axis(0, 40e-6, "s").scale.unit, "\u00b5s");
  EXPECT_EQ(nice_axis(0, 3178, "J").scale.unit, "kJ");
  EXPECT_EQ(nice_axis(0, 317, "J").scale.unit, "J");
  EXPECT_EQ(nice_axis(0, 5000, "m").scale.unit, "m") << "no km";
  EXPECT_EQ(nice_axis(0, 20, "s").scale.unit, "s") << "no ks";
  EXPECT_EQ(nice_axis(0, 0.4, "1").scale.unit, "1");
  EXPECT_DOUBLE_EQ(nice_axis(0, 0.4, "1").scale.factor, 1.0);
  EXPECT_EQ(nice_axis(0, 250, "m/s").scale.unit, "m/s");
  // No prefix for a ratio or %: a power of ten instead when tiny (an energy error of 1e-15).
  const NiceAxis e = nice_axis(-1.4e-13, 3.1e-13, "%");
  EXPECT_EQ(e.scale.unit, "1e-15 %");
  EXPECT_DOUBLE_EQ(e.scale.factor, 1e15);
  EXPECT_EQ(e.label(e.ticks.back()), "300");
  EXPECT_EQ(nice_axis(0, 3e-5, "1").scale.unit, "1e-6");
  EXPECT_EQ(nice_axis(0, 2e6, "1").scale.unit, "1e6");
}

TEST(PlotAxes, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(70.4), 100);
  EXPECT_DOUBLE_EQ(nice_step(0.42), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(1.3), 2);
  EXPECT_DOUBLE_EQ(nice_step(2.0), 2);
  EXPECT_DOUBLE_EQ(nice_step(0.0031), 0.005);
  for (double lo : {-3.7, 0.0, 12.5})
    for (double span : {0.013, 1.0, 7.7, 420.0, 9.9e4}) {
      const NiceAxis a = nice_axis(lo, lo + span, "");
      const double m = a.step / std::pow(10.0, std::floor(std::log10(a.step) + 1e-9));
      EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9)
          << a.step;
      const double f = a.scale.factor; // 99000 with no unit is shown as 99 [1e3]
      EXPECT_LE(a.lo(), lo * f + 1e-12);
      EXPECT_GE(a.hi(), (lo + span) * f - 1e-12);
      EXPECT_LE(a.lo(), a.ticks.front());
      EXPECT_GE(a.hi(), a.ticks.back());
      EXPECT_LE(a.ticks.front() - a.lo(), a.step);
      EXPECT_LE(a.hi() - a.ticks.back(), a.step);
      EXPECT_LE(a.ticks.size(), 7u);
      EXPECT_GE(a.ticks.size(), 2u) << lo << " + " << span;
      for (double v : a.ticks) EXPECT_NEAR(std::remainder(v, a.step), 0.0, 1e-9 * a.step);
    }
}

TEST(PlotAxes, FlatAndZeroDataStillGetAnAxis) {
  const NiceAxis z = nice_axis(0, 0, "N");
  EXPECT_EQ(z.ticks.front(), 0);
  EXPECT_GE(z.ticks.back(), 1);
  const NiceAxis c = nice_axis(3178, 3178, "J");
  EXPECT_LT(c.lo(), 3.178);
  EXPECT_GT(c.hi(), 3.178);
  EXPECT_EQ(c.label(0.0 * -1.0), "0.0");
}

TEST(PlotAxes, EnergyColumnsGoToTheirBalanceChart) {
  EXPECT_EQ(energy_chart("energy_shell_kinetic"), EnergyChart::kinetic);
  EXPECT_EQ(energy_chart("energy_euler_kinetic"), EnergyChart::kinetic);
  EXPECT_EQ(energy_chart("energy_kinetic"), EnergyChart::kinetic);
  EXPECT_EQ(energy_chart("energy_viscous"), EnergyChart::internal);
  EXPECT_EQ(energy_chart("energy_shell_internal"), EnergyChart::internal);
  EXPECT_EQ(energy_chart("energy_shell_eroded"), EnergyChart::damage);
  EXPECT_EQ(energy_chart("energy_euler_hourglass"), EnergyChart::hourglass);
  EXPECT_EQ(energy_chart("energy_coupling"), EnergyChart::coupling);
  EXPECT_EQ(energy_chart("energy_shell_spring_damping"), EnergyChart::springs);
  EXPECT_EQ(energy_chart("energy_remap_ke"), EnergyChart::boundary);
  EXPECT_EQ(energy_chart("energy_euler_boundary"), EnergyChart::boundary);
  EXPECT_EQ(energy_chart("energy_total"), EnergyChart::total);
  EXPECT_EQ(energy_chart("energy_error_rel"), EnergyChart::error);
  EXPECT_EQ(energy_chart("wall_force"), EnergyChart::none);
  EXPECT_EQ(energy_series_name("energy_shell_kinetic"), "shell");
  EXPECT_EQ(energy_series_name("energy_kinetic"), "kinetic");
  EXPECT_EQ(energy_series_name("energy_remap_ke"), "remap ke");
  EXPECT_EQ(energy_series_name("energy_shell_spring_damping"), "shell spring damping");
  EXPECT_STREQ(energy_chart_title(EnergyChart::damage), "Damage (eroded elements)");
  EXPECT_STREQ(energy_chart_key(EnergyChart::error), "error");
}
