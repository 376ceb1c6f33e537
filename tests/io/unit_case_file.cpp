// Case files: shipped cases validate, defaults, material resolution, overrides, round trip.
#include "core/error.hpp"
#include "io/case/case_file.hpp"
#include "io/case/material_file.hpp"
#include "support_case.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

namespace fs = std::filesystem;
using si::io::case_to_toml;
using si::io::load_case;
using si::io::parse_case;

namespace {
const fs::path kResources = SI_RESOURCE_DIR;

si::Case parse(const std::string& text, const fs::path& base = kResources / "cases") {
  return parse_case(text, "test.toml", base);
}

std::vector<fs::path> shipped_cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kResources / "cases"))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}
} // namespace

TEST(CaseFile, EveryShippedCaseValidatesAndRoundTrips) {
  const auto files = shipped_cases();
  // The four paper cases and their coarse variants at least (others, e.g. wilbeck_*, may join).
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    si::Case c;
    ASSERT_NO_THROW(c = load_case(f));
    EXPECT_EQ(c.name, f.stem().string());
    EXPECT_EQ(c.source_file, f.string());
    EXPECT_GT(c.projectile.resolved.density_kg_m3, 0.0);
    EXPECT_EQ(c.projectile.density_kg_m3, c.projectile.resolved.density_kg_m3);
    const si::Case back = parse_case(case_to_toml(c), c.source_file, f.parent_path());
    EXPECT_TRUE(back == c);
    // Every shipped case says what it shows in a header comment.
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "no header comment";
  }
}

TEST(CaseFile, Plate154HasThePaperValues) {
  const si::Case c = load_case(kResources / "cases" / "plate_154.toml");
  EXPECT_EQ(c.name, "plate_154");
  EXPECT_EQ(c.projectile.velocity_m_s, 154.0);
  EXPECT_EQ(c.projectile.density_kg_m3, 960.0);
  EXPECT_EQ(c.projectile.resolved.density_kg_m3, 960.0); // one density: initial = rho0
  const si::NullMaterial gelatin =
      si::io::load_null_material(kResources / "materials" / "gelatin_wilbeck.toml");
  EXPECT_EQ(c.projectile.resolved.eos.polynomial.c, gelatin.eos.polynomial.c);
  EXPECT_EQ(c.target.kind, si::TargetKind::plate);
  EXPECT_EQ(c.target.elements_per_side, 100);
  EXPECT_EQ(c.target.resolved.ea, 45.02e9);
  EXPECT_EQ(c.target.resolved.xt, 799.8e6);
  // The paper plate is run as a quarter (coupled runs honour the key since 2026-12-17).
  EXPECT_EQ(c.euler.symmetry, si::Symmetry::quarter);
  const auto s = si::io::summarize(c);
  EXPECT_NEAR(s.projectile_mass_kg, 960.0 * std::numbers::pi * 0.035 * 0.035 * 0.127, 1e-12);
  EXPECT_NEAR(s.kinetic_energy_J, 0.5 * s.projectile_mass_kg * 154.0 * 154.0, 1e-9);
  EXPECT_EQ(s.target_elements, 10000);
}

TEST(CaseFile, EmptyCaseIsTheDefaultCase) {
  const si::Case c = parse("");
  EXPECT_EQ(c.name, "test");
  si::Case expected;
  expected.name = "test";
  expected.source_file = "test.toml";
  expected.projectile.resolved =
      si::io::load_null_material(kResources / "materials" / "gelatin_wilbeck.toml");
  expected.target.resolved = si::io::load_fabric58(kResources / "materials" / "triax_table1.toml");
  EXPECT_TRUE(c == expected);
  EXPECT_TRUE(si::io::default_case().run == si::RunConfig{});
}

TEST(CaseFile, RunNameOverridesTheFileStem) {
  EXPECT_EQ(parse("[run]\nname = \"my-run_1\"\n").name, "my-run_1");
}

TEST(CaseFile, RoundTripOfAModifiedCaseIsExact) {
  si::test::TempDir dir("roundtrip");
  si::Case c = si::io::default_case();
  c.name = "odd";
  c.run.end_time_s = 1.0 / 3.0 * 1e-3;
  c.run.output_interval_s = 1e-5;
  c.run.threads = 2;
  c.run.max_cycles = 123456789012LL;
  c.projectile.velocity_m_s = 0.1 + 0.2; // not a short decimal
  c.projectile.aim_point_m = {0.01, -0.02};
  c.projectile.resolved.eos.kind = si::EosKind::gruneisen;
  c.projectile.resolved.eos.polynomial = {};
  c.projectile.resolved.eos.gruneisen = {1647.0, 1.92, -0.1, 0.01, 0.35, 0.1};
  c.projectile.resolved.pressure_cutoff_Pa = -1e5;
  c.target.kind = si::TargetKind::half_ring;
  c.target.impact = si::ImpactLocation::side;
  c.target.layers = 3;
  c.target.layer_angles_deg = {0, 60, -60};
  c.target.boundary = si::BoundaryKind::springs;
  c.target.springs = {1.5e6, 750.0, "xyz"};
  c.target.resolved.erods = 0.123;
  c.target.resolved.fs = 1;
  c.euler.symmetry = si::Symmetry::none;
  c.euler.cells = {10, 20, 30};
  c.output.directory = "out dir/with \"quotes\" and \\ back";
  c.output.frames = false;
  c.output.images = true;
  c.output.fields = {"pressure", "damage_a"};
  c.source_file = "odd.toml";
  const std::string text = case_to_toml(c);
  const si::Case back = parse_case(text, "odd.toml", dir.path());
  EXPECT_TRUE(back == c) << text;
  EXPECT_EQ(case_to_toml(back), text);
}

TEST(CaseFile, InlineMaterialOverridesApplyKeyByKey) {
  const si::Case c = parse(R"(
[projectile.resolved]
pressure_cutoff_Pa = -2.0e5
[projectile.resolved.eos]
c1 = 2.0e8
[target.resolved]
erods = 0.08
)");
  const auto file = si::io::load_null_material(kResources / "materials" / "gelatin_wilbeck.toml");
  EXPECT_EQ(c.projectile.resolved.pressure_cutoff_Pa, -2.0e5);
  EXPECT_EQ(c.projectile.resolved.eos.polynomial.c[1], 2.0e8);
  EXPECT_EQ(c.projectile.resolved.eos.polynomial.c[2], file.eos.polynomial.c[2]); // kept
  EXPECT_EQ(c.target.resolved.erods, 0.08);
  EXPECT_EQ(c.target.resolved.ea, 45.02e9);

  // Switching the EOS type starts the new type at its defaults.
  const si::Case g = parse("[projectile.resolved.eos]\ntype = \"gruneisen\"\nc_m_s = 1500.0\n");
  EXPECT_EQ(g.projectile.resolved.eos.kind, si::EosKind::gruneisen);
  EXPECT_EQ(g.projectile.resolved.eos.gruneisen.c_m_s, 1500.0);
  EXPECT_EQ(g.projectile.resolved.eos.gruneisen.s1, si::GruneisenEos{}.s1);
  EXPECT_TRUE(g.projectile.resolved.eos.polynomial == si::LinearPolynomialEos{});
}

TEST(CaseFile, DensityGivenOnceIsTheEosReferenceDensity) {
  EXPECT_EQ(parse("[projectile]\ndensity_kg_m3 = 960\n").projectile.resolved.density_kg_m3, 960.0);
  const si::Case c = parse("[projectile.resolved]\ndensity_kg_m3 = 940.0\n");
  EXPECT_EQ(c.projectile.density_kg_m3, 940.0);
  EXPECT_EQ(c.projectile.resolved.density_kg_m3, 940.0);
}

TEST(CaseFile, MaterialPathIsRelativeToTheCaseFile) {
  si::test::TempDir dir("relmat");
  si::NullMaterial m;
  m.name = "soft";
  m.density_kg_m3 = 1000.0;
  m.eos.polynomial.c = {0, 2.2e9, 0, 0, 0, 0, 0};
  const auto file = dir.write("sub/case.toml", "[projectile]\nmaterial = \"../mats/soft.toml\"\n");
  fs::create_directories(dir.path() / "mats");
  si::io::write_null_material(dir.path() / "mats" / "soft.toml", m, "test material");
  const si::Case c = load_case(file);
  EXPECT_EQ(c.projectile.resolved.eos.polynomial.c[1], 2.2e9);
  EXPECT_EQ(c.projectile.density_kg_m3, 1000.0);
  // The stored path is absolute, so the resolved case reads back from any folder.
  EXPECT_TRUE(fs::path(c.projectile.material).is_absolute());
  EXPECT_TRUE(parse_case(case_to_toml(c), c.source_file, "/") == c);
}

TEST(CaseFile, LayersWithoutAnglesGetZeroDegreeLayers) {
  const si::Case c = parse("[target]\nlayers = 4\n");
  EXPECT_EQ(c.target.layer_angles_deg, (std::vector<double>{0, 0, 0, 0}));
}

TEST(CaseFile, IntegersAreAcceptedForFloatKeys) {
  EXPECT_EQ(parse("[projectile]\nvelocity_m_s = 150\n").projectile.velocity_m_s, 150.0);
}
