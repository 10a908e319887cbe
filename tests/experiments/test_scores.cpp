// The report's statistics (scores.h) on small fixtures with values computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/scores.h"
#include "sacher/experiments/status.h"
#include "test_helpers.h"

namespace sacher::experiments {
namespace {

// A trial whose held-out clean success is `clean` on `n` test tasks (the first round(clean n)
// tasks clean, the rest collided), with a four-row curve.
TrialScores trial(const std::string& group, uint64_t seed, double clean, int n = 100) {
  TrialScores t;
  t.group = group;
  t.seed = seed;
  t.state = "done";
  t.epochs = 6;
  t.env_steps = {1000, 2000, 3000, 4000, 5000, 6000};
  t.eval_success = {0.2, 0.6, 0.9, 0.9, 1.0, 1.0};
  t.eval_clean_success = {0.1, 0.5, 0.5, 0.6, 0.6, 0.6};
  t.final_clean_success = 0.6;
  t.final_success = 1.0;
  t.env_steps_total = 6000;
  t.wall_time_s = 120;
  HeldOut h;
  h.epoch = 6;
  h.seed = 1;
  const int clean_tasks = static_cast<int>(std::round(clean * n));
  for (int i = 0; i < n; ++i) h.tasks.push_back({true, i >= clean_tasks, false, 100, -1.0});
  t.heldout = h;
  return t;
}

// With 4 seeds against 2, the note counts the bootstrap's resamples for the fewest seeds
// (C(3, 2) = 3) and P(X > Y)'s values for the pair compared, 4 x 2 runs: 2 * 8 + 1 = 17.
TEST(Scores, IntervalNoteNamesThePairCompared) {
  const std::vector<TrialScores> trials = {trial("a", 0, 0.90), trial("a", 1, 0.80),
                                           trial("a", 2, 0.85), trial("a", 3, 0.95),
                                           trial("b", 0, 0.50), trial("b", 1, 0.60)};
  const std::string note = interval_notes_md(compare_groups(trials, {1000, 3, 0.95}));
  EXPECT_NE(note.find("With 2 seeds a bootstrap over seeds has only 3 distinct resamples and "
                      "P(X > Y) over 4 x 2 runs takes at most 17 values (9 without ties)"),
            std::string::npos)
      << note;
}

TEST(Scores, IqmProbabilityOfImprovementAndMilestonesByHand) {
  const std::vector<TrialScores> trials = {
      trial("a", 0, 0.90), trial("a", 1, 0.80), trial("a", 2, 0.85), trial("a", 3, 0.95),
      trial("b", 0, 0.50), trial("b", 1, 0.60), trial("b", 2, 0.85), trial("b", 3, 0.70)};
  const ComparisonStats s = compare_groups(trials, {4000, 3, 0.95});
  ASSERT_EQ(s.groups.size(), 2u);
  const GroupStats& a = s.groups[0];
  // IQM of {0.80, 0.85, 0.90, 0.95}: the middle two, 0.875; of {0.5, 0.6, 0.7, 0.85}: 0.65.
  EXPECT_NEAR(a.clean_iqm.value, 0.875, 1e-12);
  EXPECT_NEAR(s.groups[1].clean_iqm.value, 0.65, 1e-12);
  EXPECT_GE(a.clean_iqm.ci.lo, 0.80);
  EXPECT_LE(a.clean_iqm.ci.hi, 0.95);
  EXPECT_DOUBLE_EQ(a.success_iqm.value, 1.0);
  EXPECT_TRUE(a.success_iqm.degenerate());
  EXPECT_NEAR(a.collision_mean, 1.0 - 0.875, 1e-12);
  // P(a > b): 0.9 beats all four, 0.8 three, 0.85 three and ties one, 0.95 all four: 14.5 / 16.
  ASSERT_EQ(s.improvements.size(), 1u);
  EXPECT_EQ(s.improvements[0].x, "a");
  EXPECT_EQ(s.improvements[0].y, "b");
  EXPECT_DOUBLE_EQ(s.improvements[0].p.value, 14.5 / 16);
  EXPECT_LE(s.improvements[0].p.ci.hi, 1.0);
  // Clean success 0.1, 0.5, 0.5, 0.6, 0.6, 0.6: the 5-evaluation mean first reaches 50 % at the
  // 6th evaluation (mean 0.56), 80 % never.
  ASSERT_EQ(a.milestones.size(), 2u);
  EXPECT_EQ(a.milestones[0], (std::vector<double>{6000, 6000, 6000, 6000}));
  EXPECT_TRUE(a.milestones[1].empty());
  // The profile at tau = 0.85: runs strictly above it, 0.90 and 0.95 of a (1/2), none of b.
  EXPECT_DOUBLE_EQ(s.profiles[0][85].share.value, 0.5);
  EXPECT_DOUBLE_EQ(s.profiles[1][85].share.value, 0.0);
  // Every seed solved the same tasks alike apart from its clean count: resampling tasks moves
  // the IQM, so the interval given the seeds is not a point.
  EXPECT_FALSE(a.clean_iqm_tasks.degenerate());
  // The tables say so.
  const std::string md = headline_table_md(s);
  EXPECT_NE(md.find("| a | 4 | 87.5 ["), std::string::npos) << md;
  EXPECT_NE(md.find("| 6k (6k-6k) | not within 6k |"), std::string::npos) << md;
  EXPECT_NE(improvement_table_md(s).find("| a | b | 0.906 ["), std::string::npos);
  EXPECT_NE(interval_notes_md(s).find("only 35 distinct resamples and P(X > Y) over 4 x 4 runs "
                                      "takes at most 33 values (17 without ties)"),
            std::string::npos)
      << interval_notes_md(s);
  // Seeded: the same numbers again.
  const ComparisonStats again = compare_groups(trials, {4000, 3, 0.95});
  EXPECT_EQ(again.groups[0].clean_iqm.ci.lo, a.clean_iqm.ci.lo);
  EXPECT_EQ(group_csv_row(again.groups[1], again), group_csv_row(s.groups[1], s));
}

// The tables round the figure summary.csv holds, as scripts/results.py reads it back: the IQM of
// 0.171 and 0.172 is 0.17149999999999999 in double arithmetic (17.1 %) but is written 0.1715,
// which reads back as 17.2 %. Both must say 17.2.
TEST(Scores, TablesRoundTheValueTheCsvHolds) {
  const std::vector<TrialScores> trials = {trial("a", 0, 0.100, 1000), trial("a", 1, 0.171, 1000),
                                           trial("a", 2, 0.172, 1000), trial("a", 3, 0.300, 1000)};
  const ComparisonStats s = compare_groups(trials, {1000, 3, 0.95});
  ASSERT_LT(s.groups[0].clean_iqm.value, 0.1715);
  EXPECT_NE(group_csv_row(s.groups[0], s).find(",0.1715,"), std::string::npos);
  const std::string md = headline_table_md(s);
  EXPECT_NE(md.find("| a | 4 | 17.2 ["), std::string::npos) << md;
}

// A trial of an env ranked by return: held-out returns `returns` (one per task), a curve of
// returns ending at `final_return`.
TrialScores return_trial(const std::string& group, uint64_t seed, std::vector<double> returns,
                         double final_return) {
  TrialScores t = trial(group, seed, 0.0, 0);
  t.headline = envs::Headline::kReturn;
  t.eval_return = {-1200, -800, -400, -300, -200, final_return};
  t.final_return = final_return;
  HeldOut h;
  h.epoch = 6;
  h.seed = 1;
  for (double r : returns) h.tasks.push_back({false, false, std::nullopt, 200, r});
  t.heldout = h;
  return t;
}

TEST(Scores, ReturnHeadlineByHand) {
  // Held-out mean returns: a -150, -160, -140, -200; b -300, -250, -400, -350.
  const std::vector<TrialScores> trials = {
      return_trial("a", 0, {-100, -200}, -150), return_trial("a", 1, {-160, -160}, -160),
      return_trial("a", 2, {-140, -140}, -140), return_trial("a", 3, {-250, -150}, -200),
      return_trial("b", 0, {-300, -300}, -300), return_trial("b", 1, {-250, -250}, -250),
      return_trial("b", 2, {-400, -400}, -400), return_trial("b", 3, {-350, -350}, -350)};
  const ComparisonStats s = compare_groups(trials, {2000, 3, 0.95}, {-400, -100});
  EXPECT_EQ(s.headline, envs::Headline::kReturn);
  ASSERT_EQ(s.groups.size(), 2u);
  // IQM of 4 runs: the middle two. a: {-200, -160, -150, -140} -> -155; b: -325.
  EXPECT_NEAR(s.groups[0].score_iqm.value, -155, 1e-9);
  EXPECT_NEAR(s.groups[1].score_iqm.value, -325, 1e-9);
  EXPECT_GE(s.groups[0].score_iqm.ci.lo, -200);
  EXPECT_LE(s.groups[0].score_iqm.ci.hi, -140);
  EXPECT_EQ(s.groups[0].scores, (std::vector<double>{-150, -160, -140, -200}));
  // The curve's last value (final_fraction applied when read): mean -162.5, min -200, max -140.
  EXPECT_NEAR(s.groups[0].final_score_mean, -162.5, 1e-9);
  EXPECT_DOUBLE_EQ(s.groups[0].final_score_min, -200);
  EXPECT_DOUBLE_EQ(s.groups[0].final_score_max, -140);
  // Every run of a beats every run of b.
  ASSERT_EQ(s.improvements.size(), 1u);
  EXPECT_DOUBLE_EQ(s.improvements[0].p.value, 1.0);
  // Return milestones on the curve -1200, -800, -400, -300, -200, f: the first 5-evaluation
  // mean is -580; the second (-1700 + f) / 5 reaches -400 where f >= -300: every seed of a, two
  // of b (-300 and -250), at the 6th evaluation (6000 steps). -100 is never reached.
  ASSERT_EQ(s.groups[0].milestones.size(), 2u);
  EXPECT_EQ(s.groups[0].milestones[0], (std::vector<double>{6000, 6000, 6000, 6000}));
  EXPECT_EQ(s.groups[1].milestones[0], (std::vector<double>{6000, 6000}));
  EXPECT_TRUE(s.groups[0].milestones[1].empty());
  EXPECT_NE(headline_table_md(s).find("env steps to -400.0 | to -100.0 |"), std::string::npos);
  // Profile thresholds from the lowest (-400) to the highest (-140) held-out return; at
  // tau = -400 + 260 * 0.5 = -270 all of a and one of b (-250) lie above.
  ASSERT_EQ(s.profile_taus.size(), 101u);
  EXPECT_DOUBLE_EQ(s.profile_taus.front(), -400);
  EXPECT_DOUBLE_EQ(s.profile_taus.back(), -140);
  EXPECT_DOUBLE_EQ(s.profiles[0][50].share.value, 1.0);
  EXPECT_DOUBLE_EQ(s.profiles[1][50].share.value, 0.25);
  const std::string table = headline_table_md(s);
  EXPECT_NE(table.find("held-out mean return IQM"), std::string::npos) << table;
  EXPECT_NE(table.find("-155.0 ["), std::string::npos) << table;
  EXPECT_EQ(table.find("clean"), std::string::npos) << table;
  EXPECT_NE(improvement_table_md(s).find("P(X > Y) on held-out mean return"), std::string::npos);
  // The CSV row has as many cells as the header, with the headline's and the milestones'.
  const std::string header = group_csv_header(s), row = group_csv_row(s.groups[0], s);
  EXPECT_NE(header.find(",test_score_iqm,"), std::string::npos);
  EXPECT_NE(header.find(",steps_to_return_-400_mean,reached_return_-400,"), std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(Scores, StatusKeepsTheEvaluationReturnForTheProgressViews) {
  const std::string dir = testing::fresh_dir("status_return");
  TrialStatus st;
  st.state = "running";
  st.eval_success = 0.25;
  st.eval_return = -146.54;
  write_status(dir, st);
  const TrialStatus back = read_status(dir);
  EXPECT_DOUBLE_EQ(back.eval_return, -146.54);
  EXPECT_EQ(eval_cell(back, envs::Headline::kReturn), "eval return   -146.5");
  EXPECT_EQ(eval_cell(back, envs::Headline::kSuccess), "eval success  25.0 %");
  EXPECT_EQ(eval_cell(TrialStatus(), envs::Headline::kReturn), "eval return        -");
}

TEST(Scores, TrialsOfDifferentHeadlinesAreNotCompared) {
  const std::vector<TrialScores> trials = {trial("a", 0, 0.9),
                                           return_trial("b", 0, {-100, -200}, -150)};
  try {
    compare_groups(trials, {100, 3, 0.95});
    FAIL() << "expected an error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("a by clean_success, b by return"), std::string::npos)
        << e.what();
  }
}

TEST(Scores, TrialsWithoutHeldOutKeepTheirCurves) {
  TrialScores t = trial("c", 0, 0.5);
  t.heldout.reset();
  const ComparisonStats s = compare_groups({t}, {100, 1, 0.95});
  EXPECT_EQ(s.groups[0].with_heldout, 0);
  EXPECT_TRUE(std::isnan(s.groups[0].clean_iqm.value));
  EXPECT_DOUBLE_EQ(s.groups[0].final_clean_mean, 0.6);
  EXPECT_TRUE(s.improvements.empty());
  EXPECT_NE(headline_table_md(s).find("| c | 0 of 1 | - |"), std::string::npos)
      << headline_table_md(s);
}

// Seed 0: 8 unforced tasks, 4 clean, 2 arrived after a collision, 1 not arrived without and 1
// after a collision; seed 1: 6 clean, 1 arrived after a collision, 1 not arrived without.
// Each seed also has 2 forced tasks, left out whatever they did.
TEST(Scores, HowTheUnforcedTasksEndByHand) {
  auto with_tasks = [](uint64_t seed, int clean, int arrived_collided, int not_arrived,
                       int not_arrived_collided) {
    TrialScores t = trial("g", seed, 1.0);
    t.heldout->tasks.clear();
    auto add = [&t](int count, bool success, bool collision, bool forced) {
      for (int i = 0; i < count; ++i)
        t.heldout->tasks.push_back({success, collision, forced, 50, 0});
    };
    add(clean, true, false, false);
    add(arrived_collided, true, true, false);
    add(not_arrived, false, false, false);
    add(not_arrived_collided, false, true, false);
    add(1, true, true, true);
    add(1, false, true, true);
    return t;
  };
  const ComparisonStats s =
      compare_groups({with_tasks(0, 4, 2, 1, 1), with_tasks(1, 6, 1, 1, 0)}, {100, 1, 0.95});
  const GroupStats& g = s.groups[0];
  EXPECT_DOUBLE_EQ(g.clean_unforced_mean, (4.0 / 8 + 6.0 / 8) / 2);
  EXPECT_DOUBLE_EQ(g.unforced_arrived_collided_mean, (2.0 / 8 + 1.0 / 8) / 2);
  EXPECT_DOUBLE_EQ(g.unforced_not_arrived_mean, (1.0 / 8 + 1.0 / 8) / 2);
  EXPECT_DOUBLE_EQ(g.unforced_not_arrived_collided_mean, (1.0 / 8 + 0.0) / 2);
  const std::string md = failure_table_md(s);
  EXPECT_NE(md.find("| g | 2 | 62.5 | 18.8 | 12.5 | 6.2 |"), std::string::npos) << md;
  // An env that cannot tell which collisions are forced: no table, NaN in the CSV row.
  TrialScores blind = trial("h", 0, 0.5);
  for (auto& task : blind.heldout->tasks) task.collision_forced.reset();
  const ComparisonStats unknown = compare_groups({blind}, {100, 1, 0.95});
  EXPECT_TRUE(std::isnan(unknown.groups[0].unforced_not_arrived_mean));
  EXPECT_EQ(failure_table_md(unknown), "");
}

// Ten tasks, margins -1 -1 | 0 2 | 3 11 | 12 12 12 12: bands of 2, 2, 2 and 4 tasks. Seed 0
// clean on tasks 2 4 5 6 7 8, seed 1 on 4-9, every other task a collision; h's evaluation has
// another number of tasks and is left out.
TEST(Scores, MarginTableByHand) {
  auto with_clean = [](uint64_t seed, const std::vector<int>& clean) {
    TrialScores t = trial("g", seed, 1.0, 10);
    for (int i = 0; i < 10; ++i) t.heldout->tasks[i] = {clean[i] == 1, clean[i] == 0, false, 50, 0};
    return t;
  };
  const std::vector<std::optional<int>> margins = {-1, -1, 0, 2, 3, 11, 12, 12, 12, 12};
  const MarginTable table =
      margin_table({with_clean(0, {0, 0, 1, 0, 1, 1, 1, 1, 1, 0}),
                    with_clean(1, {0, 0, 0, 0, 1, 1, 1, 1, 1, 1}), trial("h", 0, 0.5, 5)},
                   margins);
  EXPECT_EQ(table.tasks, (std::vector<int>{2, 2, 2, 4}));
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0].seeds, 2);
  EXPECT_EQ(table.rows[0].clean, (std::vector<double>{0.0, 0.25, 1.0, 0.875}));
  EXPECT_EQ(table.rows[0].collision, (std::vector<double>{1.0, 0.75, 0.0, 0.125}));
  const std::string md = margin_table_md(table);
  EXPECT_NE(md.find("| algorithm | seeds | forced (2 tasks) | 0-2 steps (2 tasks) | 3-11 steps (2 "
                    "tasks) | 12 steps or more (4 tasks) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| g | 2 | 0.0 / 100.0 | 25.0 / 75.0 | 100.0 / 0.0 | 87.5 / 12.5 |"),
            std::string::npos)
      << md;
  const std::string csv = margin_csv(table);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "algorithm,margin_from_steps,margin_to_steps,tasks,seeds,clean_success_mean,"
            "collision_mean");
  EXPECT_NE(csv.find("\ng,-1,-1,2,2,0,1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ng,12,,4,2,0.875,0.125\n"), std::string::npos) << csv;
  // An env that cannot tell a margin: no table.
  std::vector<std::optional<int>> blind = margins;
  blind[3].reset();
  EXPECT_TRUE(margin_table({with_clean(0, std::vector<int>(10, 1))}, blind).tasks.empty());
  EXPECT_EQ(margin_table_md(margin_table({}, blind)), "");
}

// Four tasks of lengths 10, 20, 40 and 50 for the reference, clean on tasks 0-2. Seed 0 of g is
// clean on tasks 0, 1 and 3 with lengths 12 and 30 on the shared clean tasks 0 and 1: ratios 1.2
// and 1.5, mean 1.35. Seed 1 of g is clean on task 2 alone, length 40: ratio 1.0. h has no task
// clean with the reference (no row), k another task count (left out).
TEST(Scores, PathRatioByHand) {
  HeldOut reference;
  reference.tasks = {{true, false, false, 10, 0},
                     {true, false, false, 20, 0},
                     {true, false, false, 40, 0},
                     {false, true, false, 50, 0}};
  auto flown = [](const std::string& group, uint64_t seed, std::vector<TaskOutcome> tasks) {
    TrialScores t = trial(group, seed, 0.5, static_cast<int>(tasks.size()));
    t.heldout->tasks = std::move(tasks);
    return t;
  };
  const std::vector<TrialScores> trials = {flown("g", 0,
                                                 {{true, false, false, 12, 0},
                                                  {true, false, false, 30, 0},
                                                  {true, true, false, 45, 0},
                                                  {true, false, false, 60, 0}}),
                                           flown("g", 1,
                                                 {{false, true, false, 5, 0},
                                                  {true, true, false, 25, 0},
                                                  {true, false, false, 40, 0},
                                                  {false, false, false, 80, 0}}),
                                           flown("h", 0,
                                                 {{false, false, false, 80, 0},
                                                  {false, false, false, 80, 0},
                                                  {false, false, false, 80, 0},
                                                  {true, false, false, 30, 0}}),
                                           flown("k", 0, {{true, false, false, 10, 0}})};
  const PathRatioTable table = path_ratio_table(trials, reference, "planner");
  ASSERT_EQ(table.rows.size(), 1u);
  const auto& row = table.rows[0];
  EXPECT_EQ(row.group, "g");
  EXPECT_EQ(row.seeds, 2);
  EXPECT_DOUBLE_EQ(row.tasks, 1.5);
  EXPECT_DOUBLE_EQ(row.mean, (1.35 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(row.min, 1.0);
  EXPECT_DOUBLE_EQ(row.max, 1.35);
  const std::string md = path_ratio_md(table);
  EXPECT_NE(md.find("| g | 2 | 1.5 | 1.175 (1.000-1.350) |"), std::string::npos) << md;
  EXPECT_NE(md.find("path length / the planner's"), std::string::npos) << md;
  EXPECT_EQ(path_ratio_md(path_ratio_table({}, reference, "planner")), "");
}

// Six tasks, task 0 forced. Three seeds of g clean on the unforced tasks 1-5 as below: task 1
// failed by no seed, tasks 2 and 3 by one, task 5 by two, task 4 by all three. Two seeds of k
// (no "two or more, not all" with two), one of h (no row), one of m evaluated blind.
TEST(Scores, FailureAgreementByHand) {
  auto with_clean = [](const std::string& group, uint64_t seed, const std::vector<int>& clean) {
    TrialScores t = trial(group, seed, 1.0, static_cast<int>(clean.size()));
    for (size_t i = 0; i < clean.size(); ++i)
      t.heldout->tasks[i] = {clean[i] == 1, clean[i] == 0, i == 0, 50, 0};
    return t;
  };
  TrialScores blind_1 = with_clean("m", 0, {0, 1, 1}), blind_2 = with_clean("m", 1, {0, 1, 0});
  for (auto& task : blind_1.heldout->tasks) task.collision_forced.reset();
  const FailureAgreement a = failure_agreement(
      {with_clean("g", 0, {0, 1, 1, 0, 0, 1}), with_clean("g", 1, {0, 1, 0, 1, 0, 0}),
       with_clean("g", 2, {0, 1, 1, 1, 0, 0}), with_clean("k", 0, {0, 1, 0, 1}),
       with_clean("k", 1, {0, 0, 0, 1}), with_clean("h", 0, {0, 1}), blind_1, blind_2});
  ASSERT_EQ(a.rows.size(), 2u);
  const auto& g = a.rows[0];
  EXPECT_EQ(g.group, "g");
  EXPECT_EQ(g.seeds, 3);
  EXPECT_EQ(g.tasks, 5);
  EXPECT_DOUBLE_EQ(g.none, 0.2);
  EXPECT_DOUBLE_EQ(g.one, 0.4);
  EXPECT_DOUBLE_EQ(g.several, 0.2);
  EXPECT_DOUBLE_EQ(g.all, 0.2);
  const auto& k = a.rows[1];
  EXPECT_EQ(k.tasks, 3);
  EXPECT_DOUBLE_EQ(k.one, 1.0 / 3);
  EXPECT_TRUE(std::isnan(k.several));
  EXPECT_DOUBLE_EQ(k.all, 1.0 / 3);
  const std::string md = failure_agreement_md(a);
  EXPECT_NE(md.find("| g | 3 | 5 | 20.0 | 40.0 | 20.0 | 20.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| k | 2 | 3 | 33.3 | 33.3 | - | 33.3 |"), std::string::npos) << md;
  EXPECT_EQ(failure_agreement_md(failure_agreement({with_clean("h", 0, {0, 1})})), "");
}

TEST(Scores, ReadsATrialFolder) {
  const std::string dir = testing::fresh_dir("scores_trial");
  core::write_file_atomic(
      dir + "/progress.csv",
      "epoch,env_steps,updates,wall_time_s,eval_success,eval_collision,eval_clean_success\n"
      "1,100,10,1.5,0.2,0.5,0.1\n2,200,20,3,0.4,0.3,0.3\n3,300,30,4.5,0.8,0.2,0.7\n");
  HeldOut h;
  h.epoch = 3;
  h.seed = 7;
  h.tasks = {{true, false, false, 50, -1},
             {true, true, true, 60, -2},
             {false, false, std::nullopt, 200, -3}};
  write_held_out(dir, h);
  const TrialScores t = read_trial_scores(dir, "g", 2, 0.5);
  EXPECT_EQ(t.epochs, 3);
  // The last ceil(0.5 * 3) = 2 rows: success (0.4 + 0.8) / 2, clean (0.3 + 0.7) / 2.
  EXPECT_DOUBLE_EQ(t.final_success, 0.6);
  EXPECT_DOUBLE_EQ(t.final_clean_success, 0.5);
  EXPECT_DOUBLE_EQ(t.env_steps_total, 300);
  ASSERT_TRUE(t.heldout.has_value());
  EXPECT_EQ(t.heldout->tasks.size(), 3u);
  EXPECT_DOUBLE_EQ(t.heldout->clean_success(), 1.0 / 3);
  EXPECT_FALSE(t.heldout->tasks[2].collision_forced.has_value());
  EXPECT_TRUE(std::isnan(t.heldout->forced()));  // one task the env could not tell
}

// A trial folder RUN/sacher/seed_K whose heldout.csv holds `outcomes`: (success, collision,
// forced) per task.
void write_outcomes(const std::string& run, const std::string& algorithm, uint64_t seed,
                    const std::vector<std::array<int, 3>>& outcomes) {
  HeldOut h;
  h.epoch = 1;
  h.seed = 1;
  for (const auto& [success, collision, forced] : outcomes)
    h.tasks.push_back({success == 1, collision == 1, forced == 1, 100, -1.0});
  const std::string dir = run + "/" + algorithm + "/seed_" + std::to_string(seed);
  core::make_dirs(dir);
  write_held_out(dir, h);
}

TEST(Paired, CountsAndSignTestsByHand) {
  const std::string base = testing::fresh_dir("paired");
  const std::string a = base + "/a", b = base + "/b", c = base + "/c";
  // Task 3 is forced (left out); A flies tasks 0 and 1 cleanly, B tasks 1 and 2.
  write_outcomes(a, "sacher", 0, {{1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}});
  write_outcomes(b, "sacher", 0, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 1}});
  write_outcomes(a, "sacher", 1, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  write_outcomes(b, "sacher", 1, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
  write_outcomes(b, "sacher", 2, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});  // B's alone
  const auto side = [](const std::string& text) { return parse_paired_side(text, "sacher"); };
  const std::string md = paired_comparison({{side(a), side(b)}}, "validation");
  // Seed 0: 3 tasks, 2 clean each, one change each way (p = 1); seed 1: 4 changes to B
  // (p = 2/16 = 0.125); pooled 5 against 1: 2 * (1 + 6) / 64 = 0.21875.
  EXPECT_NE(md.find("| 0 | 3 | 66.67 | 66.67 | 1 | 1 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 4 | 0.00 | 100.00 | 4 | 0 | 0.12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pooled (2 seeds) | | | | 5 | 1 | 0.22 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("Holm"), std::string::npos);
  // Two pairs are a family: pooled p 0.21875 and, for A against itself, 1; Holm: 0.4375, 1.
  const std::string family =
      paired_comparison({{side(a), side(b)}, {side(a), side(a)}}, "validation");
  EXPECT_NE(family.find("| 0.22 | 0.44 |"), std::string::npos) << family;
  EXPECT_NE(family.find("| 1.00 | 1.00 |"), std::string::npos) << family;
  // ALGORITHM after a colon picks the label; errors name the side.
  write_outcomes(c, "sacher+x", 0, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(side(c + ":sacher+x").algorithm, "sacher+x");
  try {
    paired_comparison({{side(a), side(c + ":sacher+x")}}, "validation");
    ADD_FAILURE() << "different tasks accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("were flown on different tasks"), std::string::npos);
  }
  EXPECT_THROW(paired_comparison({{side(a), side(a + ":sac")}}, "validation"), core::Error);
  EXPECT_THROW(paired_comparison({{side(a), side(b)}}, "test"), core::Error);  // no test_split
}

}  // namespace
}  // namespace sacher::experiments
