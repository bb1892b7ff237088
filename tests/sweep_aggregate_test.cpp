// The sweep's statistics and tables (view/sweep_aggregate.hpp) against values computed by hand.

#include "autotelic/view/sweep_aggregate.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "autotelic/io/run_folder.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace autotelic;
namespace fs = std::filesystem;
using testing_support::slurp;

namespace {

constexpr double kExact = 1e-12;

}  // namespace

TEST(SweepStats, InterquartileMeanDropsAQuarterAtEachEnd) {
  EXPECT_NEAR(view::interquartile_mean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5, kExact);         // mean of 3, 4, 5, 6
  EXPECT_NEAR(view::interquartile_mean({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), 5.5, kExact);  // of 3..8
  EXPECT_NEAR(view::interquartile_mean({100, 1, 10, 2}), 6.0, kExact);                  // of 2 and 10
  EXPECT_NEAR(view::interquartile_mean({0.3, 0.9, 0.5}), (0.3 + 0.9 + 0.5) / 3, kExact);  // floor(3/4) = 0
}

TEST(SweepStats, QuartilesMeanAndIqmOfFourSeeds) {
  const view::SeedStats s = view::seed_stats({0.1, 0.4, 0.2, 0.9});
  EXPECT_EQ(s.n, 4);
  EXPECT_NEAR(s.median, 0.3, kExact);
  EXPECT_NEAR(s.q1, 0.175, kExact);  // 0.1 + 0.75 * (0.2 - 0.1)
  EXPECT_NEAR(s.q3, 0.525, kExact);  // 0.4 + 0.25 * (0.9 - 0.4)
  EXPECT_NEAR(s.mean, 0.4, kExact);
  EXPECT_NEAR(s.iqm, 0.3, kExact);  // mean of 0.2 and 0.4
  EXPECT_LE(s.ci_low, s.mean);
  EXPECT_GE(s.ci_high, s.mean);
}

TEST(SweepStats, TheBootstrapOfAConstantIsThatConstant) {
  double lo = 0, hi = 0;
  view::bootstrap_mean_interval({0.7, 0.7, 0.7}, 0.95, 2000, 1, lo, hi);
  EXPECT_DOUBLE_EQ(lo, 0.7);
  EXPECT_DOUBLE_EQ(hi, 0.7);
}

TEST(SweepStats, TheBootstrapOfTwoValuesSpansThemBoth) {
  // Means of two draws of {0, 1} are 0, 1/2 or 1 with chances 1/4, 1/2, 1/4: the 2.5% and 97.5% quantiles of
  // 10,000 of them are 0 and 1.
  double lo = -1, hi = -1;
  view::bootstrap_mean_interval({0.0, 1.0}, 0.95, 10000, 5, lo, hi);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 1.0);
}

TEST(SweepStats, TheBootstrapIsTheSameForTheSameSeed) {
  const std::vector<double> v = {0.61, 0.72, 0.55, 0.93, 0.80, 0.41, 0.66};
  double a_lo, a_hi, b_lo, b_hi, c_lo, c_hi;
  view::bootstrap_mean_interval(v, 0.95, 5000, 9, a_lo, a_hi);
  view::bootstrap_mean_interval(v, 0.95, 5000, 9, b_lo, b_hi);
  view::bootstrap_mean_interval(v, 0.95, 5000, 10, c_lo, c_hi);
  EXPECT_EQ(a_lo, b_lo);
  EXPECT_EQ(a_hi, b_hi);
  EXPECT_TRUE(a_lo != c_lo || a_hi != c_hi);
  EXPECT_LT(a_lo, a_hi);
}

TEST(SweepAggregate, PointsCsvHoldsTheHandComputedFiguresOfHandMadeFolders) {
  const fs::path d = fs::path(testing::TempDir()) / ("aggregate-" + std::to_string(getpid()));
  fs::remove_all(d);
  io::SweepSpec spec;
  spec.base_toml = experiment::to_toml(scenes::tiny());
  spec.grid = {{"world.wall_radius_m", {"2.0"}}};
  spec.seeds = "1-4";
  spec.trials = 2;
  io::SweepPlan plan;
  ASSERT_TRUE(io::plan_sweep(spec, "s.toml", plan).empty());
  bool already = false, bad = false;
  ASSERT_EQ(io::write_sweep_folder(d.string(), plan, already, bad), "");
  ASSERT_EQ(io::run_sweep(d.string(), plan, {}).session.exit_code, 0);
  // Hand-made figures: each run's summary.json gets mean_score 0.1, 0.4, 0.2, 0.9 (seeds 1..4).
  const double made[] = {0.1, 0.4, 0.2, 0.9};
  for (const io::SweepTask& t : plan.tasks) {
    const fs::path p = fs::path(io::task_dir(d.string(), plan, t)) / io::kSummaryFile;
    std::string text = slurp(p);
    const auto at = text.find("\"mean_score\"");
    ASSERT_NE(at, std::string::npos);
    const auto colon = text.find(':', at), end = text.find_first_of(",}", colon);
    char value[32];
    std::snprintf(value, sizeof value, " %.1f", made[t.seed - 1]);
    text.replace(colon + 1, end - colon - 1, value);
    std::ofstream(p) << text;
  }
  const view::AggregateStatus s = view::aggregate_sweep(d.string());
  ASSERT_EQ(s.error, "");
  EXPECT_EQ(s.runs, 4);
  std::istringstream points(slurp(d / "points.csv"));
  std::string header, row;
  std::getline(points, header);
  EXPECT_EQ(header,
            "point,world.wall_radius_m,figure,seeds,median,q1,q3,iqr,mean,mean_ci95_low,mean_ci95_high,iqm,"
            "ci_note");
  std::getline(points, row);
  const view::SeedStats st = view::seed_stats({0.1, 0.4, 0.2, 0.9});
  char ci[64];
  std::snprintf(ci, sizeof ci, "%.6f,%.6f", st.ci_low, st.ci_high);
  EXPECT_EQ(row, "p000,2.0,mean_score,4,0.300000,0.175000,0.525000,0.350000,0.400000," + std::string(ci) +
                     ",0.300000,rests on 4 seeds: rough");
  EXPECT_EQ(s.few_seed_points, 1);
  EXPECT_NE(slurp(d / "results.csv").find("\n3,p000,2.0,4,0.9,"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "report.html"));
}
