// The comparison statistics (core/stats.h) against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "sacher/core/check.h"
#include "sacher/core/stats.h"

namespace sc = sacher::core;

TEST(Stats, IqmCutsAQuarterFromEachEndAsScipyTrimMean) {
  EXPECT_DOUBLE_EQ(sc::iqm({4, 1, 3, 2}), 2.5);                // 4 runs: the middle two
  EXPECT_DOUBLE_EQ(sc::iqm({4, 1, 3, 2, 100, 0, 5, 6}), 3.5);  // 8: mean of 2, 3, 4, 5
  EXPECT_DOUBLE_EQ(sc::iqm({10, 0, 2, 3, 1}), 2.0);            // 5: int(1.25) = 1 cut: 1, 2, 3
  EXPECT_DOUBLE_EQ(sc::iqm({0.2, 0.6}), 0.4);                  // 2: nothing cut
  EXPECT_DOUBLE_EQ(sc::iqm({0.7}), 0.7);
  EXPECT_TRUE(std::isnan(sc::iqm({})));
}

TEST(Stats, QuantileInterpolatesLinearlyAsNumpy) {
  EXPECT_DOUBLE_EQ(sc::quantile({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(sc::quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(sc::quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(sc::quantile({5}, 0.975), 5.0);
}

TEST(Stats, WilsonIntervalMatchesTheFormula) {
  // Hand values: p = 0/10 -> [0, 0.27753]; 5/10 -> [0.23659, 0.76341]; 860/1000 -> [0.83711,
  // 0.88013].
  auto a = sc::wilson_interval(0, 10);
  EXPECT_NEAR(a.lo, 0.0, 1e-12);
  EXPECT_NEAR(a.hi, 0.2775327998628892, 1e-12);
  auto b = sc::wilson_interval(5, 10);
  EXPECT_NEAR(b.lo, 0.236593090512564, 1e-12);
  EXPECT_NEAR(b.hi, 0.7634069094874361, 1e-12);
  auto c = sc::wilson_interval(860, 1000);
  EXPECT_NEAR(c.lo, 0.8371133085163773, 1e-12);
  EXPECT_NEAR(c.hi, 0.8801314253740229, 1e-12);
  EXPECT_THROW(sc::wilson_interval(3, 0), sacher::core::Error);
}

TEST(Stats, ProbabilityOfImprovementCountsTiesAsHalf) {
  EXPECT_DOUBLE_EQ(sc::probability_of_improvement({1, 2, 3}, {2, 2}), 0.5);
  // 0.9 beats all four, 0.8 three, 0.85 three and ties one, 0.95 all four: 14.5 / 16.
  EXPECT_DOUBLE_EQ(sc::probability_of_improvement({0.9, 0.8, 0.85, 0.95}, {0.5, 0.6, 0.85, 0.7}),
                   14.5 / 16);
  EXPECT_DOUBLE_EQ(sc::probability_of_improvement({1, 1}, {0, 0}), 1.0);
  // Every resample of two runs that always win still wins: the interval is the point 1.
  const auto e = sc::probability_of_improvement_ci({1, 1.5}, {0, 0.5}, {2000, 3, 0.95});
  EXPECT_DOUBLE_EQ(e.value, 1.0);
  EXPECT_TRUE(e.degenerate());
}

TEST(Stats, BootstrapOfTwoRunsGivesTheirRange) {
  // Two runs {0, 1}, mean: a resample's mean is 0 (p 1/4), 0.5 (1/2) or 1 (1/4), so the 2.5 and
  // 97.5 percentiles of many resamples are 0 and 1.
  const auto e = sc::stratified_bootstrap({{0.0, 1.0}}, sc::mean, {4000, 7, 0.95});
  EXPECT_DOUBLE_EQ(e.value, 0.5);
  EXPECT_DOUBLE_EQ(e.ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(e.ci.hi, 1.0);
  // With a 40 % interval the 30th and 70th percentiles fall inside the 0.5 mass.
  const auto narrow = sc::stratified_bootstrap({{0.0, 1.0}}, sc::mean, {4000, 7, 0.4});
  EXPECT_DOUBLE_EQ(narrow.ci.lo, 0.5);
  EXPECT_DOUBLE_EQ(narrow.ci.hi, 0.5);
}

TEST(Stats, BootstrapRepeatsWithItsSeedAndStaysInTheRange) {
  const std::vector<std::vector<double>> runs = {{0.81, 0.84, 0.86, 0.79}};
  const auto a = sc::stratified_bootstrap(runs, sc::iqm, {2000, 11, 0.95});
  const auto b = sc::stratified_bootstrap(runs, sc::iqm, {2000, 11, 0.95});
  EXPECT_EQ(a.ci.lo, b.ci.lo);
  EXPECT_EQ(a.ci.hi, b.ci.hi);
  EXPECT_DOUBLE_EQ(a.value, (0.81 + 0.84) / 2);
  EXPECT_GE(a.ci.lo, 0.79);
  EXPECT_LE(a.ci.hi, 0.86);
  EXPECT_LE(a.ci.lo, a.value);
  EXPECT_GE(a.ci.hi, a.value);
  EXPECT_FALSE(a.degenerate());
  EXPECT_TRUE(sc::stratified_bootstrap({{0.5, 0.5, 0.5}}, sc::iqm, {500, 1, 0.95}).degenerate());
  // Strata: each task's runs are resampled within the task.
  const auto two = sc::stratified_bootstrap({{0.0, 0.0}, {1.0, 1.0}}, sc::mean, {500, 2, 0.95});
  EXPECT_DOUBLE_EQ(two.value, 0.5);
  EXPECT_TRUE(two.degenerate());  // every resample keeps two 0s and two 1s
}

TEST(Stats, TaskBootstrapResamplesTasksForEveryRunAlike) {
  // Two runs on three tasks; the same task draw for both runs.
  const std::vector<std::vector<double>> scores = {{1, 0, 1}, {1, 1, 0}};
  const auto e = sc::task_bootstrap(scores, sc::mean, {3000, 5, 0.95});
  EXPECT_NEAR(e.value, 2.0 / 3.0, 1e-12);
  EXPECT_GE(e.ci.lo, 0.0);
  EXPECT_LE(e.ci.hi, 1.0);
  EXPECT_LT(e.ci.lo, e.value);
  // Tasks that every run solves alike move nothing.
  EXPECT_TRUE(
      sc::task_bootstrap({{1, 1, 1}, {0.0, 0.0, 0.0}}, sc::mean, {300, 5, 0.95}).degenerate());
  EXPECT_THROW(sc::task_bootstrap({{1, 0}, {1}}, sc::mean, {10, 1, 0.95}), sacher::core::Error);
}

TEST(Stats, PerformanceProfileCountsRunsStrictlyAbove) {
  const auto profile = sc::performance_profile({0.2, 0.5, 0.8}, {0.0, 0.5, 0.9}, {1000, 3, 0.95});
  ASSERT_EQ(profile.size(), 3u);
  EXPECT_DOUBLE_EQ(profile[0].share.value, 1.0);
  EXPECT_DOUBLE_EQ(profile[1].share.value, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(profile[2].share.value, 0.0);
  EXPECT_TRUE(profile[0].share.degenerate());
  EXPECT_DOUBLE_EQ(profile[1].share.ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(profile[1].share.ci.hi, 1.0);
}

TEST(Stats, SustainedMilestoneNeedsAFullWindowAtTheLevel) {
  const std::vector<double> steps = {10, 20, 30, 40, 50, 60};
  // Windows of three: 1/3, 2/3, 2/3, 1 -> reached at step 60; the single 1 at step 20 is not.
  EXPECT_EQ(sc::sustained_milestone(steps, {0, 1, 0, 1, 1, 1}, 0.8, 3), std::optional<double>(60));
  EXPECT_EQ(sc::sustained_milestone(steps, {0, 1, 0, 0, 0, 0}, 0.5, 3), std::nullopt);
  EXPECT_EQ(sc::sustained_milestone(steps, {0.8, 0.8, 0.8, 0, 0, 0}, 0.8, 3),
            std::optional<double>(30));
  EXPECT_EQ(sc::sustained_milestone(steps, {0, 1, 0, 0, 0, 0}, 0.5, 1), std::optional<double>(20));
  EXPECT_EQ(sc::sustained_milestone({10, 20}, {1, 1}, 0.5, 5),
            std::nullopt);  // shorter than a window
}

TEST(Stats, SignTestByHand) {
  // 0 vs 5 changes: 2 * (1/32) = 0.0625; 1 vs 5: 2 * (1 + 6) / 64 = 0.21875; 3 vs 3: 1.
  EXPECT_NEAR(sc::sign_test_two_sided(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(sc::sign_test_two_sided(5, 1), 0.21875, 1e-12);
  EXPECT_DOUBLE_EQ(sc::sign_test_two_sided(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(sc::sign_test_two_sided(0, 0), 1.0);
  // 2 vs 10: 2 * (1 + 12 + 66) / 4096 = 0.0385742...
  EXPECT_NEAR(sc::sign_test_two_sided(2, 10), 158.0 / 4096.0, 1e-12);
  // A thousand changes stay finite: 400 vs 600, whose exact value in integers (Python's
  // 2 * sum(comb(1000, i) for i in range(401)) / 2**1000) is 2.7284641560660184e-10.
  EXPECT_NEAR(sc::sign_test_two_sided(400, 600) / 2.7284641560660184e-10, 1.0, 1e-9);
  EXPECT_THROW(sc::sign_test_two_sided(-1, 2), sc::Error);
}

TEST(Stats, HolmAdjustmentByHand) {
  // p = (0.01, 0.04, 0.03, 0.20), m = 4: sorted 0.01 * 4 = 0.04, 0.03 * 3 = 0.09, 0.04 * 2 =
  // 0.08 -> 0.09 (monotone), 0.20 * 1 = 0.20; back in input order.
  const auto a = sc::holm_adjust({0.01, 0.04, 0.03, 0.20});
  ASSERT_EQ(a.size(), 4u);
  EXPECT_NEAR(a[0], 0.04, 1e-12);
  EXPECT_NEAR(a[1], 0.09, 1e-12);
  EXPECT_NEAR(a[2], 0.09, 1e-12);
  EXPECT_NEAR(a[3], 0.20, 1e-12);
  EXPECT_DOUBLE_EQ(sc::holm_adjust({0.5, 0.6})[1], 1.0);  // capped at 1
  EXPECT_TRUE(sc::holm_adjust({}).empty());
  EXPECT_THROW(sc::holm_adjust({1.5}), sc::Error);
}
