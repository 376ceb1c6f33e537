// Bisection logic of the threshold search with an injected probe (no solver runs): the bracket
// halves, lo never penetrates and hi always does, the tolerance is respected, threshold.json /
// threshold.csv are rewritten after every probe, and bad brackets or input are reported.
#include "core/error.hpp"
#include "driver/threshold.hpp"
#include "io/case/file_util.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace si::driver {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SI_BINARY_DIR) / "threshold_unit" / name;
  fs::remove_all(d);
  return d;
}

/// Fake probe: penetrates at and above v_star; records the files as they were when it was called.
struct FakeProbe {
  FakeProbe(double v, fs::path d) : v_star(v), dir(std::move(d)) {}
  double v_star;
  fs::path dir;
  std::vector<double> calls;
  std::vector<std::size_t> csv_rows_seen, json_probes_seen;

  ThresholdProbe operator()(double v, const fs::path& folder) {
    calls.push_back(v);
    // What the search wrote before this probe: one row per earlier probe.
    if (fs::exists(dir / "threshold.csv")) {
      std::stringstream ss(io::read_file(dir / "threshold.csv"));
      std::string line;
      std::size_t n = 0;
      while (std::getline(ss, line)) ++n;
      csv_rows_seen.push_back(n - 1);
      const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
      json_probes_seen.push_back(j["probes"].size());
    } else {
      csv_rows_seen.push_back(0), json_probes_seen.push_back(0);
    }
    EXPECT_EQ(folder.filename().string(), probe_folder_name(v));
    ThresholdProbe p;
    p.penetrated = v >= v_star;
    p.eroded_elements = p.penetrated ? 12 : 0;
    p.mass_beyond_fraction = p.penetrated ? 0.6 : 0.0;
    p.impulse_N_s = 0.3 * v;
    return p;
  }
};

TEST(Threshold, BisectionHalvesAndKeepsTheInvariant) {
  const fs::path dir = fresh_dir("bisect");
  FakeProbe fake(151.7, dir);
  RunObserver obs;
  const double lo = 90, hi = 200, tol = 5;
  const auto r = find_threshold(
      lo, hi, tol, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); }, "fake");
  ASSERT_TRUE(r.converged);
  EXPECT_FALSE(r.cancelled);
  // Bracket holds the true threshold, within the tolerance.
  EXPECT_LT(r.not_penetrated_m_s, fake.v_star);
  EXPECT_GE(r.penetrated_m_s, fake.v_star);
  EXPECT_LE(r.penetrated_m_s - r.not_penetrated_m_s, tol);
  EXPECT_DOUBLE_EQ(r.threshold_m_s, 0.5 * (r.not_penetrated_m_s + r.penetrated_m_s));
  // First the two ends, then each probe is the midpoint of the bracket before it.
  ASSERT_GE(fake.calls.size(), 3u);
  EXPECT_EQ(fake.calls[0], lo);
  EXPECT_EQ(fake.calls[1], hi);
  double a = lo, b = hi;
  for (std::size_t i = 2; i < fake.calls.size(); ++i) {
    EXPECT_DOUBLE_EQ(fake.calls[i], 0.5 * (a + b));
    const double w = b - a;
    (fake.calls[i] >= fake.v_star ? b : a) = fake.calls[i];
    EXPECT_DOUBLE_EQ(b - a, 0.5 * w); // the interval halves
    EXPECT_LT(a, fake.v_star);        // invariant: lo not penetrated, hi penetrated
    EXPECT_GE(b, fake.v_star);
  }
  // The fewest probes that reach the tolerance: 2 + ceil(log2((hi - lo) / tol)).
  EXPECT_EQ(fake.calls.size(),
            2u + static_cast<std::size_t>(std::ceil(std::log2((hi - lo) / tol))));
  EXPECT_EQ(r.probes.size(), fake.calls.size());
  // Files were rewritten after every probe: probe i saw i rows.
  for (std::size_t i = 0; i < fake.calls.size(); ++i) {
    EXPECT_EQ(fake.csv_rows_seen[i], i);
    EXPECT_EQ(fake.json_probes_seen[i], i);
  }
  const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["probes"].size(), fake.calls.size());
  EXPECT_DOUBLE_EQ(j["bracket"]["not_penetrated_m_s"].get<double>(), r.not_penetrated_m_s);
  EXPECT_DOUBLE_EQ(j["bracket"]["penetrated_m_s"].get<double>(), r.penetrated_m_s);
}

TEST(Threshold, ReportsEachProbeAndEachNarrowedBracketToTheOptionsHooks) {
  // The app's study panel fills its live table and bracket plot from these two hooks.
  const fs::path dir = fresh_dir("hooks");
  FakeProbe fake(151.7, dir);
  RunObserver obs;
  ThresholdOptions o;
  std::vector<double> seen;
  std::vector<std::pair<double, double>> brackets;
  std::vector<std::size_t> json_rows_when_told;
  o.on_probe = [&](const ThresholdProbe& p) {
    seen.push_back(p.velocity_m_s);
    EXPECT_EQ(p.penetrated, p.velocity_m_s >= fake.v_star);
    // Told after the files have the probe: a table filled from the hook matches threshold.json.
    json_rows_when_told.push_back(
        nlohmann::json::parse(io::read_file(dir / "threshold.json"))["probes"].size());
  };
  o.on_bracket = [&](double lo, double hi) { brackets.emplace_back(lo, hi); };
  const auto r = find_threshold(
      90, 200, 5, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); }, "fake", o);
  ASSERT_EQ(seen, fake.calls);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(json_rows_when_told[i], i + 1);
  // One bracket after the ends, then one per probe, each inside the one before.
  ASSERT_EQ(brackets.size(), fake.calls.size() - 1);
  EXPECT_EQ(brackets.front(), std::make_pair(90.0, 200.0));
  for (std::size_t i = 1; i < brackets.size(); ++i) {
    EXPECT_GE(brackets[i].first, brackets[i - 1].first);
    EXPECT_LE(brackets[i].second, brackets[i - 1].second);
    EXPECT_LT(brackets[i].second - brackets[i].first,
              brackets[i - 1].second - brackets[i - 1].first);
  }
  EXPECT_EQ(brackets.back(), std::make_pair(r.not_penetrated_m_s, r.penetrated_m_s));
  // A resumed search reports the reused probes too.
  seen.clear();
  o.resume = true;
  FakeProbe again(151.7, dir);
  (void)find_threshold(
      90, 200, 5, dir, obs, [&](double v, const fs::path& f) { return again(v, f); }, "fake", o);
  EXPECT_TRUE(again.calls.empty());
  EXPECT_EQ(seen, fake.calls);
}

TEST(Threshold, ToleranceWiderThanTheBracketNeedsOnlyTheEnds) {
  const fs::path dir = fresh_dir("wide");
  FakeProbe fake(120, dir);
  RunObserver obs;
  const auto r = find_threshold(100, 130, 40, dir, obs,
                                [&](double v, const fs::path& f) { return fake(v, f); });
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(fake.calls.size(), 2u);
  EXPECT_EQ(r.not_penetrated_m_s, 100);
  EXPECT_EQ(r.penetrated_m_s, 130);
}

TEST(Threshold, BadBracketIsAnInputErrorAndKeepsTheProbe) {
  RunObserver obs;
  {
    const fs::path dir = fresh_dir("lo_penetrates");
    FakeProbe fake(80, dir);
    try {
      find_threshold(90, 200, 5, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); });
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--from"), std::string::npos) << e.what();
    }
    EXPECT_EQ(fake.calls.size(), 1u); // v_hi not run
    const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
    EXPECT_EQ(j["status"], "bad_bracket");
    EXPECT_EQ(j["probes"].size(), 1u);
  }
  {
    const fs::path dir = fresh_dir("hi_holds");
    FakeProbe fake(250, dir);
    try {
      find_threshold(90, 200, 5, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); });
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--to"), std::string::npos) << e.what();
    }
    EXPECT_EQ(fake.calls.size(), 2u);
  }
}

TEST(Threshold, BadInputIsRejectedBeforeAnyProbe) {
  RunObserver obs;
  const fs::path dir = fresh_dir("bad_input");
  int calls = 0;
  auto probe = [&](double, const fs::path&) {
    ++calls;
    return ThresholdProbe{};
  };
  EXPECT_THROW(find_threshold(0, 200, 5, dir, obs, probe), InputError);
  EXPECT_THROW(find_threshold(150, 100, 5, dir, obs, probe), InputError);
  EXPECT_THROW(find_threshold(100, 150, 0, dir, obs, probe), InputError);
  EXPECT_THROW(find_threshold(100, 150, std::nan(""), dir, obs, probe), InputError);
  EXPECT_EQ(calls, 0);
}

struct CancelAfter : RunObserver {
  int polls_left;
  explicit CancelAfter(int n) : polls_left(n) {}
  bool cancel_requested() override { return polls_left-- <= 0; }
};

TEST(Threshold, CancelKeepsTheBracketSoFar) {
  const fs::path dir = fresh_dir("cancel");
  FakeProbe fake(151.7, dir);
  CancelAfter obs(3); // three probes, then cancelled
  const auto r =
      find_threshold(90, 200, 1, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); });
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.probes.size(), 3u);
  EXPECT_EQ(r.not_penetrated_m_s, 145);
  EXPECT_EQ(r.penetrated_m_s, 200);
  const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
  EXPECT_EQ(j["status"], "cancelled");
}

/// Runs the search with `jobs` and the fake; the calls grouped as the search made them.
ThresholdResult search(const fs::path& dir, FakeProbe& fake, int jobs, bool resume = false,
                       double lo = 90, double hi = 200, double tol = 5) {
  RunObserver obs;
  ThresholdOptions o;
  o.jobs = jobs;
  o.resume = resume;
  return find_threshold(
      lo, hi, tol, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); }, "fake", o);
}

TEST(Threshold, EachRoundSplitsTheBracketIntoJobsPlusOneParts) {
  int rounds_before = 1000;
  for (int jobs : {1, 2, 3}) {
    SCOPED_TRACE(jobs);
    const fs::path dir = fresh_dir("jobs" + std::to_string(jobs));
    FakeProbe fake(151.7, dir);
    const double lo = 90, hi = 200, tol = 5;
    const auto r = search(dir, fake, jobs);
    ASSERT_TRUE(r.converged);
    EXPECT_LT(r.not_penetrated_m_s, fake.v_star);
    EXPECT_GE(r.penetrated_m_s, fake.v_star);
    EXPECT_LE(r.penetrated_m_s - r.not_penetrated_m_s, tol);
    // Round 0: the ends (and jobs - 2 points between them), then round_velocities each round.
    std::vector<double> expect{lo, hi};
    for (int k = 1; k <= jobs - 2; ++k) expect.push_back(lo + (hi - lo) * k / (jobs - 1));
    if (jobs > 1) std::sort(expect.begin(), expect.end());
    double a = lo, b = hi;
    for (double v : expect)
      if (v > a && v < b) (v >= fake.v_star ? b : a) = v;
    while (b - a > tol) {
      const auto vs = round_velocities(a, b, tol, jobs);
      ASSERT_LE(vs.size(), static_cast<std::size_t>(jobs));
      for (std::size_t k = 0; k < vs.size(); ++k) {
        // Equal parts: (b - a) / (n + 1) apart.
        EXPECT_NEAR(vs[k] - a, (b - a) * (k + 1) / (vs.size() + 1), 1e-9);
        expect.push_back(vs[k]);
      }
      double na = a, nb = b;
      for (double v : vs)
        if (v >= fake.v_star) nb = std::min(nb, v);
      for (double v : vs)
        if (v < fake.v_star && v < nb) na = std::max(na, v);
      a = na, b = nb;
    }
    EXPECT_EQ(fake.calls, expect);
    EXPECT_EQ(r.not_penetrated_m_s, a);
    EXPECT_EQ(r.penetrated_m_s, b);
    // More jobs, fewer rounds (bisection: 7 probes one after the other for 90..200 by 5).
    if (jobs == 1) {
      EXPECT_EQ(r.rounds, 7);
    }
    EXPECT_LT(r.rounds, rounds_before);
    rounds_before = r.rounds;
    const auto j = nlohmann::json::parse(io::read_file(dir / "threshold.json"));
    EXPECT_EQ(j["rounds"], r.rounds);
    EXPECT_EQ(j["request"]["jobs"], jobs);
  }
}

TEST(Threshold, RoundVelocitiesUseNoMoreProbesThanTheToleranceNeeds) {
  EXPECT_EQ(round_velocities(100, 110, 5, 3).size(), 1u); // one midpoint reaches 5
  EXPECT_EQ(round_velocities(100, 113.75, 5, 3).size(), 2u);
  EXPECT_EQ(round_velocities(100, 200, 5, 3).size(), 3u);
  EXPECT_EQ(round_velocities(100, 200, 5, 1), std::vector<double>{150});
}

/// A probe that "is killed" (throws) after `left` successful calls.
struct KilledAfter {
  FakeProbe& fake;
  int left;
  ThresholdProbe operator()(double v, const fs::path& f) {
    if (left-- <= 0) throw std::runtime_error("killed");
    return fake(v, f);
  }
};

TEST(Threshold, ResumeAfterKProbesGivesTheUninterruptedResult) {
  for (int jobs : {1, 2, 3})
    for (int k : {1, 2, 4}) {
      SCOPED_TRACE("jobs " + std::to_string(jobs) + ", killed after " + std::to_string(k));
      const fs::path ref_dir = fresh_dir("ref" + std::to_string(jobs));
      FakeProbe ref_fake(151.7, ref_dir);
      const auto ref = search(ref_dir, ref_fake, jobs);

      const fs::path dir = fresh_dir("resume" + std::to_string(jobs) + "_" + std::to_string(k));
      FakeProbe first(151.7, dir);
      KilledAfter killed{first, k};
      RunObserver obs;
      ThresholdOptions o;
      o.jobs = jobs;
      EXPECT_THROW(find_threshold(
                       90, 200, 5, dir, obs,
                       [&](double v, const fs::path& f) { return killed(v, f); }, "fake", o),
                   std::runtime_error);
      FakeProbe second(151.7, dir);
      const auto r = search(dir, second, jobs, true);
      EXPECT_EQ(r.not_penetrated_m_s, ref.not_penetrated_m_s);
      EXPECT_EQ(r.penetrated_m_s, ref.penetrated_m_s);
      EXPECT_EQ(r.rounds, ref.rounds);
      ASSERT_EQ(r.probes.size(), ref.probes.size());
      for (std::size_t i = 0; i < r.probes.size(); ++i) {
        EXPECT_EQ(r.probes[i].velocity_m_s, ref.probes[i].velocity_m_s);
        EXPECT_EQ(r.probes[i].penetrated, ref.probes[i].penetrated);
        EXPECT_EQ(r.probes[i].reused, i < static_cast<std::size_t>(k) ? true : r.probes[i].reused);
      }
      // Only the probes the killed search had not finished ran again.
      EXPECT_EQ(first.calls.size() + second.calls.size(), ref_fake.calls.size());
      for (double v : second.calls)
        for (double w : first.calls) EXPECT_NE(v, w);
    }
}

TEST(Threshold, ResumeReusesAFolderWithACompletedSummary) {
  const fs::path dir = fresh_dir("resume_summary");
  fs::create_directories(dir / "v_90.000");
  io::write_file_atomic(dir / "v_90.000" / "summary.json",
                        R"({"status": "completed", "penetrated": false, "eroded_elements": 0,
                            "projectile": {"velocity_m_s": 90.0},
                            "penetration": {"mass_beyond_fraction": 0.001}})");
  fs::create_directories(dir / "v_200.000"); // a probe that was killed: no summary, runs again
  FakeProbe fake(151.7, dir);
  const auto r = search(dir, fake, 1, true);
  ASSERT_TRUE(r.converged);
  ASSERT_FALSE(fake.calls.empty());
  EXPECT_EQ(fake.calls.front(), 200); // 90 m/s was not run again
  EXPECT_TRUE(r.probes.front().reused);
  EXPECT_DOUBLE_EQ(r.probes.front().mass_beyond_fraction, 0.001);
  // Another case's folder is not resumed.
  RunObserver obs;
  ThresholdOptions o;
  o.resume = true;
  EXPECT_THROW(find_threshold(
                   90, 200, 5, dir, obs, [&](double v, const fs::path& f) { return fake(v, f); },
                   "other_case", o),
               InputError);
}

TEST(Threshold, ProbeFolderNames) {
  EXPECT_EQ(probe_folder_name(154), "v_154.000");
  EXPECT_EQ(probe_folder_name(128.125), "v_128.125");
}

} // namespace
} // namespace si::driver
