#include "sacher/experiments/scores.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/status.h"

namespace sacher::experiments {

namespace {

// The value as summary.csv writes it (ten significant digits), so that a table rounds the same
// figure that scripts/results.py reads back: 0.39349999999999996 and 0.3935 round apart.
double as_written(double v) { return std::strtod(core::format_number(v).c_str(), nullptr); }

std::string pct(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100.0 * as_written(v));
  return buf;
}

std::string pct_ci(const core::Estimate& e) {
  if (!std::isfinite(e.value)) return "-";
  return pct(e.value) + " [" + pct(e.ci.lo) + ", " + pct(e.ci.hi) + "]" +
         (e.degenerate() ? " (point)" : "");
}

std::string kilo(double steps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0fk", steps / 1000.0);
  return buf;
}

std::string number(double v) { return std::isfinite(v) ? core::format_number(v) : ""; }

// "131k (120-152k)" when every trial reached the level, "2 of 4: 131k, 150k; not within 550k" else.
std::string milestone_cell(const std::vector<double>& reached, int trials, double max_steps) {
  if (trials == 0) return "-";
  if (reached.empty()) return "not within " + kilo(max_steps);
  const auto [lo, hi] = std::minmax_element(reached.begin(), reached.end());
  const std::string range = kilo(core::mean(reached)) + " (" + kilo(*lo) + "-" + kilo(*hi) + ")";
  if (static_cast<int>(reached.size()) == trials) return range;
  return std::to_string(reached.size()) + " of " + std::to_string(trials) + ": " + range +
         ", the others not within " + kilo(max_steps);
}

// The held-out tasks without a forced collision that arrived after a collision, did not
// arrive without one and did not arrive after one, as shares of those tasks; NaN where the
// env cannot tell which collisions are forced.
std::array<double, 3> unforced_failures(const HeldOut& h) {
  return {h.share_unforced([](const TaskOutcome& t) { return t.success && t.collision; }),
          h.share_unforced([](const TaskOutcome& t) { return !t.success && !t.collision; }),
          h.share_unforced([](const TaskOutcome& t) { return !t.success && t.collision; })};
}

// The trials' group labels, each once, in order of first appearance.
std::vector<std::string> group_names(const std::vector<TrialScores>& trials) {
  std::vector<std::string> names;
  for (const auto& t : trials)
    if (std::find(names.begin(), names.end(), t.group) == names.end()) names.push_back(t.group);
  return names;
}

}  // namespace

const std::vector<double>& TrialScores::score_curve() const {
  return envs::by_headline(headline, eval_clean_success, eval_success, eval_return);
}

double TrialScores::final_score() const {
  return envs::by_headline(headline, final_clean_success, final_success, final_return);
}

TrialScores read_trial_scores(const std::string& dir, const std::string& group, uint64_t seed,
                              double final_fraction, envs::Headline headline) {
  TrialScores s;
  s.group = group;
  s.seed = seed;
  s.headline = headline;
  const TrialStatus st = read_status(dir);
  s.state = st.state;
  s.error = st.error;
  s.heldout_error = st.heldout_error;
  s.heldout = read_held_out(dir);
  const std::string csv = run_folder::progress(dir);
  if (!core::path_exists(csv)) return s;
  const core::CsvTable table = core::read_csv(csv);
  s.epochs = static_cast<int>(table.rows.size());
  if (table.rows.empty()) return s;
  const size_t steps = table.column("env_steps"), succ = table.column("eval_success"),
               coll = table.column("eval_collision"), clean = table.column("eval_clean_success");
  const bool has_return =
      std::find(table.columns.begin(), table.columns.end(), "eval_return") != table.columns.end();
  const size_t ret = has_return ? table.column("eval_return") : 0;
  for (const auto& row : table.rows) {
    s.env_steps.push_back(row[steps]);
    s.eval_success.push_back(row[succ]);
    s.eval_clean_success.push_back(row[clean]);
    s.eval_return.push_back(has_return ? row[ret] : NAN);
  }
  // "Final" figures: the mean over the last final_fraction of the epochs run.
  const int tail = std::max(1, static_cast<int>(std::ceil(final_fraction * s.epochs)));
  for (int i = s.epochs - tail; i < s.epochs; ++i) {
    s.final_success += table.rows[i][succ] / tail;
    s.final_collision += table.rows[i][coll] / tail;
    s.final_clean_success += table.rows[i][clean] / tail;
    s.final_return += s.eval_return[i] / tail;
  }
  const auto& last = table.rows.back();
  s.wall_time_s = last[table.column("wall_time_s")];
  s.env_steps_total = last[steps];
  s.updates = last[table.column("updates")];
  return s;
}

ComparisonStats compare_groups(const std::vector<TrialScores>& trials,
                               const core::BootstrapOptions& bootstrap,
                               const std::vector<double>& return_milestones) {
  ComparisonStats out;
  out.bootstrap = bootstrap;
  const std::vector<std::string> names = group_names(trials);
  if (!trials.empty()) out.headline = trials.front().headline;
  for (const auto& t : trials)
    SACHER_CHECK(t.headline == out.headline,
                 "the trials rank by different figures: "
                     << trials.front().group << " by " << envs::headline_name(out.headline) << ", "
                     << t.group << " by " << envs::headline_name(t.headline)
                     << "; compare runs of one kind of env");
  const bool by_return = out.headline == envs::Headline::kReturn;
  out.milestone_levels = by_return ? return_milestones : kMilestoneLevels;
  if (by_return) {
    // Thresholds over the range the held-out returns span.
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& t : trials)
      if (t.heldout && !t.heldout->tasks.empty()) {
        lo = std::min(lo, t.heldout->mean_return());
        hi = std::max(hi, t.heldout->mean_return());
      }
    if (std::isfinite(lo))
      for (int k = 0; k <= 100; ++k) out.profile_taus.push_back(lo + (hi - lo) * k / 100.0);
  } else {
    for (int k = 0; k <= 100; ++k) out.profile_taus.push_back(k / 100.0);
  }
  std::vector<std::vector<double>> score_by_group;
  for (size_t gi = 0; gi < names.size(); ++gi) {
    GroupStats g;
    g.group = names[gi];
    g.milestones.resize(out.milestone_levels.size());
    std::vector<double> success, collision, unforced, final_clean, final_success, final_collision,
        final_score, returns;
    std::array<std::vector<double>, 3> unforced_failed;  // per seed, as unforced_failures
    std::vector<std::vector<double>> per_task;           // held-out clean per seed and task
    std::vector<std::vector<double>> per_task_score;     // held-out headline per seed and task
    for (const auto& t : trials) {
      if (t.group != g.group) continue;
      ++g.trials;
      g.failed += t.state == "failed";
      if (t.epochs > 0) {
        ++g.with_curve;
        g.epochs = std::max(g.epochs, t.epochs);
        final_clean.push_back(t.final_clean_success);
        final_success.push_back(t.final_success);
        final_collision.push_back(t.final_collision);
        final_score.push_back(t.final_score());
        g.max_env_steps = std::max(g.max_env_steps, t.env_steps_total);
        for (size_t m = 0; m < g.milestones.size(); ++m)
          if (auto at = core::sustained_milestone(t.env_steps, t.score_curve(),
                                                  out.milestone_levels[m], kMilestoneWindow))
            g.milestones[m].push_back(*at);
        g.wall_mean += t.wall_time_s;
        g.steps_mean += t.env_steps_total;
        g.updates_mean += t.updates;
      }
      if (t.heldout && !t.heldout->tasks.empty()) {
        ++g.with_heldout;
        g.clean_scores.push_back(t.heldout->clean_success());
        success.push_back(t.heldout->success());
        returns.push_back(t.heldout->mean_return());
        collision.push_back(t.heldout->collision());
        unforced.push_back(t.heldout->clean_success_unforced());
        const auto failed = unforced_failures(*t.heldout);
        for (size_t k = 0; k < failed.size(); ++k) unforced_failed[k].push_back(failed[k]);
        g.scores.push_back(t.heldout->score(out.headline));
        std::vector<double> row, score_row;
        for (const auto& task : t.heldout->tasks) {
          row.push_back(task.clean());
          score_row.push_back(task.score(out.headline));
        }
        per_task.push_back(std::move(row));
        per_task_score.push_back(std::move(score_row));
      }
    }
    if (g.with_curve > 0) {
      g.wall_mean /= g.with_curve, g.steps_mean /= g.with_curve, g.updates_mean /= g.with_curve;
    }
    g.final_clean_mean = core::mean(final_clean);
    g.final_success_mean = core::mean(final_success);
    g.final_collision_mean = core::mean(final_collision);
    auto lo = [](const std::vector<double>& v) {
      return v.empty() ? NAN : *std::min_element(v.begin(), v.end());
    };
    auto hi = [](const std::vector<double>& v) {
      return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
    };
    g.final_clean_min = lo(final_clean), g.final_clean_max = hi(final_clean);
    g.final_success_min = lo(final_success), g.final_success_max = hi(final_success);
    g.final_score_mean = core::mean(final_score);
    g.final_score_min = lo(final_score), g.final_score_max = hi(final_score);
    // Each statistic its own stream of the one seed: adding one never shifts another.
    core::BootstrapOptions b = bootstrap;
    b.seed = bootstrap.seed + 1000 * gi;
    g.clean_iqm = core::stratified_bootstrap({g.clean_scores}, core::iqm, b);
    b.seed += 1;
    g.success_iqm = core::stratified_bootstrap({success}, core::iqm, b);
    b.seed += 1;
    // Tasks differ per seed only where test sets differ; then the task bootstrap is not defined.
    bool same_tasks = !per_task.empty();
    for (const auto& row : per_task)
      same_tasks = same_tasks && row.size() == per_task.front().size();
    if (same_tasks)
      g.clean_iqm_tasks = core::task_bootstrap(per_task, core::iqm, b);
    else
      g.clean_iqm_tasks = {NAN, {NAN, NAN}};
    g.collision_mean = core::mean(collision);
    g.return_mean = core::mean(returns);
    g.clean_unforced_mean = core::mean(unforced);
    g.unforced_arrived_collided_mean = core::mean(unforced_failed[0]);
    g.unforced_not_arrived_mean = core::mean(unforced_failed[1]);
    g.unforced_not_arrived_collided_mean = core::mean(unforced_failed[2]);
    if (out.headline == envs::Headline::kCleanSuccess) {
      g.score_iqm = g.clean_iqm;
      g.score_iqm_tasks = g.clean_iqm_tasks;
    } else {
      // Streams of their own, after the ones clean success has always used.
      core::BootstrapOptions sb = bootstrap;
      sb.seed = bootstrap.seed + 1000 * gi + 500;
      g.score_iqm = core::stratified_bootstrap({g.scores}, core::iqm, sb);
      sb.seed += 1;
      g.score_iqm_tasks = same_tasks ? core::task_bootstrap(per_task_score, core::iqm, sb)
                                     : core::Estimate{NAN, {NAN, NAN}};
    }
    b.seed += 1;
    out.profiles.push_back(core::performance_profile(g.scores, out.profile_taus, b));
    score_by_group.push_back(g.scores);
    out.groups.push_back(std::move(g));
  }
  for (size_t i = 0; i < out.groups.size(); ++i)
    for (size_t j = i + 1; j < out.groups.size(); ++j) {
      if (score_by_group[i].empty() || score_by_group[j].empty()) continue;
      core::BootstrapOptions b = bootstrap;
      b.seed = bootstrap.seed + 500000 + 1000 * i + j;
      out.improvements.push_back(
          {out.groups[i].group, out.groups[j].group,
           core::probability_of_improvement_ci(score_by_group[i], score_by_group[j], b)});
    }
  return out;
}

namespace {

// A figure of the headline: a percentage for success, the return with one decimal.
std::string score_text(double v, envs::Headline headline) {
  if (headline != envs::Headline::kReturn) return pct(v);
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", as_written(v));
  return buf;
}

std::string score_ci(const core::Estimate& e, envs::Headline headline) {
  if (!std::isfinite(e.value)) return "-";
  return score_text(e.value, headline) + " [" + score_text(e.ci.lo, headline) + ", " +
         score_text(e.ci.hi, headline) + "]" + (e.degenerate() ? " (point)" : "");
}

// The headline's words in table headers.
std::string score_words(envs::Headline headline) {
  switch (headline) {
    case envs::Headline::kSuccess:
      return "success %";
    case envs::Headline::kReturn:
      return "mean return";
    case envs::Headline::kCleanSuccess:
      break;
  }
  return "clean success %";
}

std::string seeds_cell(const GroupStats& g) {
  std::string seeds = std::to_string(g.with_heldout) +
                      (g.with_heldout != g.trials ? " of " + std::to_string(g.trials) : "");
  if (g.failed) seeds += " (" + std::to_string(g.failed) + " failed)";
  return seeds;
}

// The table of an env ranked by success or return (no obstacles: no collision columns).
std::string score_table_md(const ComparisonStats& s) {
  const envs::Headline h = s.headline;
  const std::string words = score_words(h);
  std::ostringstream md;
  md << "| algorithm | seeds | held-out " << words << " IQM [95 % CI over seeds] | [CI given the "
     << "seeds] | ";
  const bool with_return = h == envs::Headline::kSuccess;  // as the field's tables give it
  if (with_return) md << "held-out mean return, mean over seeds | ";
  md << "curve " << words << " mean (min-max) | ";
  for (size_t m = 0; m < s.milestone_levels.size(); ++m)
    md << (m == 0 ? "env steps to " : "to ")
       << (h == envs::Headline::kReturn ? score_text(s.milestone_levels[m], h)
                                        : core::format_number(100 * s.milestone_levels[m]) + " %")
       << " | ";
  md << "wall time per trial [min] | env steps per trial |\n|---|---|---|---|---|"
     << (with_return ? "---|" : "");
  for (size_t m = 0; m < s.milestone_levels.size(); ++m) md << "---|";
  md << "---|---|\n";
  for (const auto& g : s.groups) {
    md << "| " << g.group << " | " << seeds_cell(g) << " | " << score_ci(g.score_iqm, h) << " | "
       << (std::isfinite(g.score_iqm_tasks.value)
               ? "[" + score_text(g.score_iqm_tasks.ci.lo, h) + ", " +
                     score_text(g.score_iqm_tasks.ci.hi, h) + "]"
               : "-")
       << " | ";
    if (with_return) md << score_text(g.return_mean, envs::Headline::kReturn) << " | ";
    md << score_text(g.final_score_mean, h) << " (" << score_text(g.final_score_min, h) << " to "
       << score_text(g.final_score_max, h) << ") | ";
    for (size_t m = 0; m < g.milestones.size(); ++m)
      md << milestone_cell(g.milestones[m], g.with_curve, g.max_env_steps) << " | ";
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", g.wall_mean / 60.0);
    md << (g.with_curve ? wall : "-") << " | " << (g.with_curve ? kilo(g.steps_mean) : "-")
       << " |\n";
  }
  return md.str();
}

}  // namespace

std::string headline_table_md(const ComparisonStats& s) {
  if (s.headline != envs::Headline::kCleanSuccess) return score_table_md(s);
  std::ostringstream md;
  md << "| algorithm | seeds | held-out clean success IQM % [95 % CI over seeds] | [CI given the "
        "seeds] | "
        "held-out success IQM % [CI] | collision % | clean on unforced tasks % | curve clean "
        "success % "
        "mean (min-max) | curve success % mean (min-max) | env steps to 50 % clean | to 80 % clean "
        "| "
        "wall time per trial [min] | env steps per trial |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& g : s.groups) {
    std::string seeds = std::to_string(g.with_heldout) +
                        (g.with_heldout != g.trials ? " of " + std::to_string(g.trials) : "");
    if (g.failed) seeds += " (" + std::to_string(g.failed) + " failed)";
    md << "| " << g.group << " | " << seeds << " | " << pct_ci(g.clean_iqm) << " | "
       << (std::isfinite(g.clean_iqm_tasks.value)
               ? "[" + pct(g.clean_iqm_tasks.ci.lo) + ", " + pct(g.clean_iqm_tasks.ci.hi) + "]"
               : "-")
       << " | " << pct_ci(g.success_iqm) << " | " << pct(g.collision_mean) << " | "
       << pct(g.clean_unforced_mean) << " | " << pct(g.final_clean_mean) << " ("
       << pct(g.final_clean_min) << "-" << pct(g.final_clean_max) << ") | "
       << pct(g.final_success_mean) << " (" << pct(g.final_success_min) << "-"
       << pct(g.final_success_max) << ") | ";
    for (size_t m = 0; m < g.milestones.size(); ++m)
      md << milestone_cell(g.milestones[m], g.with_curve, g.max_env_steps) << " | ";
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", g.wall_mean / 60.0);
    md << (g.with_curve ? wall : "-") << " | " << (g.with_curve ? kilo(g.steps_mean) : "-")
       << " |\n";
  }
  return md.str();
}

std::string failure_table_md(const ComparisonStats& s) {
  bool any = false;
  for (const auto& g : s.groups) any = any || std::isfinite(g.clean_unforced_mean);
  if (!any) return "";
  std::ostringstream md;
  md << "| algorithm | seeds | clean % | arrived after a collision % | not arrived, no collision % "
        "| not arrived, after a collision % |\n|---|---|---|---|---|---|\n";
  for (const auto& g : s.groups) {
    if (!std::isfinite(g.clean_unforced_mean)) continue;
    md << "| " << g.group << " | " << g.with_heldout << " | " << pct(g.clean_unforced_mean) << " | "
       << pct(g.unforced_arrived_collided_mean) << " | " << pct(g.unforced_not_arrived_mean)
       << " | " << pct(g.unforced_not_arrived_collided_mean) << " |\n";
  }
  return md.str();
}

MarginTable margin_table(const std::vector<TrialScores>& trials,
                         const std::vector<std::optional<int>>& margins) {
  MarginTable table;
  std::vector<int> band(margins.size());  // each task's band
  for (size_t i = 0; i < margins.size(); ++i) {
    if (!margins[i]) return {};
    size_t b = 0;
    while (b + 1 < kMarginBands.size() && *margins[i] > kMarginBands[b].to_steps) ++b;
    band[i] = static_cast<int>(b);
  }
  table.tasks.assign(kMarginBands.size(), 0);
  for (int b : band) ++table.tasks[b];
  for (const auto& t : trials) {
    if (!t.heldout || t.heldout->tasks.size() != margins.size() || margins.empty()) continue;
    auto row = std::find_if(table.rows.begin(), table.rows.end(),
                            [&t](const MarginTable::Row& r) { return r.group == t.group; });
    if (row == table.rows.end()) {
      table.rows.push_back({t.group, 0, std::vector<double>(kMarginBands.size(), 0.0),
                            std::vector<double>(kMarginBands.size(), 0.0)});
      row = table.rows.end() - 1;
    }
    ++row->seeds;
    std::vector<int> clean(kMarginBands.size(), 0), collision(kMarginBands.size(), 0);
    for (size_t i = 0; i < margins.size(); ++i) {
      clean[band[i]] += t.heldout->tasks[i].clean();
      collision[band[i]] += t.heldout->tasks[i].collision;
    }
    for (size_t b = 0; b < kMarginBands.size(); ++b) {
      row->clean[b] += static_cast<double>(clean[b]) / table.tasks[b];  // NaN without tasks
      row->collision[b] += static_cast<double>(collision[b]) / table.tasks[b];
    }
  }
  for (auto& row : table.rows)
    for (size_t b = 0; b < kMarginBands.size(); ++b) {
      row.clean[b] /= row.seeds;
      row.collision[b] /= row.seeds;
    }
  return table;
}

std::string margin_table_md(const MarginTable& table) {
  if (table.tasks.empty() || table.rows.empty()) return "";
  std::ostringstream md;
  md << "| algorithm | seeds |";
  for (size_t b = 0; b < kMarginBands.size(); ++b) {
    const MarginBand& band = kMarginBands[b];
    if (band.from_steps < 0)
      md << " forced";
    else if (b + 1 == kMarginBands.size())
      md << " " << band.from_steps << " steps or more";
    else
      md << " " << band.from_steps << "-" << band.to_steps << " steps";
    md << " (" << table.tasks[b] << " tasks) |";
  }
  md << "\n|---|---|";
  for (size_t b = 0; b < kMarginBands.size(); ++b) md << "---|";
  md << "\n";
  for (const auto& row : table.rows) {
    md << "| " << row.group << " | " << row.seeds << " |";
    for (size_t b = 0; b < kMarginBands.size(); ++b)
      md << " " << pct(row.clean[b]) << " / " << pct(row.collision[b]) << " |";
    md << "\n";
  }
  return md.str();
}

FailureAgreement failure_agreement(const std::vector<TrialScores>& trials) {
  FailureAgreement out;
  for (const auto& group : group_names(trials)) {
    std::vector<const HeldOut*> evaluated;
    for (const auto& t : trials)
      if (t.group == group && t.heldout && !t.heldout->tasks.empty())
        evaluated.push_back(&*t.heldout);
    if (evaluated.size() < 2) continue;
    const size_t n = evaluated.front()->tasks.size();
    const bool comparable = std::all_of(evaluated.begin(), evaluated.end(), [n](const HeldOut* h) {
      return h->tasks.size() == n &&
             std::all_of(h->tasks.begin(), h->tasks.end(),
                         [](const TaskOutcome& t) { return t.collision_forced.has_value(); });
    });
    if (!comparable) continue;
    const int seeds = static_cast<int>(evaluated.size());
    FailureAgreement::Row row{group, seeds};
    int none = 0, one = 0, several = 0, all = 0;
    for (size_t i = 0; i < n; ++i) {
      // The forced search depends on the task only, so the first evaluation says it for all.
      if (*evaluated.front()->tasks[i].collision_forced) continue;
      ++row.tasks;
      int failed = 0;
      for (const HeldOut* h : evaluated) failed += !h->tasks[i].clean();
      if (failed == 0)
        ++none;
      else if (failed == seeds)
        ++all;
      else if (failed == 1)
        ++one;
      else
        ++several;
    }
    if (row.tasks == 0) continue;
    const double tasks = row.tasks;
    row.none = none / tasks;
    row.one = one / tasks;
    row.several = seeds > 2 ? several / tasks : std::nan("");
    row.all = all / tasks;
    out.rows.push_back(row);
  }
  return out;
}

std::string failure_agreement_md(const FailureAgreement& agreement) {
  if (agreement.rows.empty()) return "";
  std::ostringstream md;
  md << "| algorithm | seeds | unforced tasks | failed by no seed % | by one seed % | "
        "by two or more, not all % | by every seed % |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : agreement.rows)
    md << "| " << r.group << " | " << r.seeds << " | " << r.tasks << " | " << pct(r.none) << " | "
       << pct(r.one) << " | " << (std::isfinite(r.several) ? pct(r.several) : "-") << " | "
       << pct(r.all) << " |\n";
  return md.str();
}

PathRatioTable path_ratio_table(const std::vector<TrialScores>& trials, const HeldOut& reference,
                                const std::string& reference_name) {
  PathRatioTable out{reference_name, {}};
  for (const auto& group : group_names(trials)) {
    PathRatioTable::Row row{group};
    std::vector<double> ratios;  // per trial
    double tasks = 0;
    for (const auto& t : trials) {
      if (t.group != group || !t.heldout || t.heldout->tasks.size() != reference.tasks.size())
        continue;
      double sum = 0;
      int both = 0;
      for (size_t i = 0; i < reference.tasks.size(); ++i) {
        const TaskOutcome &mine = t.heldout->tasks[i], &theirs = reference.tasks[i];
        if (!mine.clean() || !theirs.clean() || theirs.length <= 0) continue;
        sum += static_cast<double>(mine.length) / theirs.length;
        ++both;
      }
      if (both == 0) continue;
      ratios.push_back(sum / both);
      tasks += both;
    }
    if (ratios.empty()) continue;
    row.seeds = static_cast<int>(ratios.size());
    row.tasks = tasks / row.seeds;
    row.mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / row.seeds;
    row.min = *std::min_element(ratios.begin(), ratios.end());
    row.max = *std::max_element(ratios.begin(), ratios.end());
    out.rows.push_back(row);
  }
  return out;
}

std::string path_ratio_md(const PathRatioTable& table) {
  if (table.rows.empty()) return "";
  std::ostringstream md;
  char buf[160];
  md << "| algorithm | seeds | tasks both fly cleanly (mean over seeds) | path length / the "
     << table.reference << "'s, mean (min-max) over seeds |\n|---|---|---|---|\n";
  for (const auto& r : table.rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %.1f | %.3f (%.3f-%.3f) |\n", r.group.c_str(),
                  r.seeds, r.tasks, r.mean, r.min, r.max);
    md << buf;
  }
  return md.str();
}

std::string margin_csv(const MarginTable& table) {
  std::ostringstream csv;
  csv << "algorithm,margin_from_steps,margin_to_steps,tasks,seeds,clean_success_mean,"
         "collision_mean\n";
  for (const auto& row : table.rows)
    for (size_t b = 0; b < kMarginBands.size(); ++b) {
      const MarginBand& band = kMarginBands[b];
      csv << row.group << "," << band.from_steps << ","
          << (b + 1 == kMarginBands.size() ? std::string() : std::to_string(band.to_steps)) << ","
          << table.tasks[b] << "," << row.seeds << "," << number(row.clean[b]) << ","
          << number(row.collision[b]) << "\n";
    }
  return csv.str();
}

namespace {
// The runs with held-out clean success of `group` (0 for a group not in `s`).
size_t group_clean_runs(const ComparisonStats& s, const std::string& group) {
  for (const auto& g : s.groups)
    if (g.group == group) return g.scores.size();
  return 0;
}
}  // namespace

std::string improvement_table_md(const ComparisonStats& s) {
  if (s.improvements.empty()) return "";
  std::ostringstream md;
  const std::string words = score_words(s.headline);
  md << "| X | Y | P(X > Y) on held-out " << words.substr(0, words.find(" %"))
     << " [95 % CI] | runs |\n|---|---|---|---|\n";
  for (const auto& imp : s.improvements) {
    const size_t nx = group_clean_runs(s, imp.x), ny = group_clean_runs(s, imp.y);
    char p[96];
    std::snprintf(p, sizeof p, "%.3f [%.3f, %.3f]%s", imp.p.value, imp.p.ci.lo, imp.p.ci.hi,
                  imp.p.degenerate() ? " (point)" : "");
    md << "| " << imp.x << " | " << imp.y << " | " << p << " | " << nx << " vs " << ny << " |\n";
  }
  return md.str();
}

std::string interval_notes_md(const ComparisonStats& s) {
  std::ostringstream md;
  md << "Intervals: percentile bootstrap, " << s.bootstrap.resamples << " resamples, seed "
     << s.bootstrap.seed
     << " (the numbers repeat). IQM as rliable (scipy trim_mean 0.25: with 4 seeds the mean of the "
        "middle two). "
        "\"CI given the seeds\" resamples the test tasks with the seeds fixed: the evaluation's "
        "own noise. "
        "Milestones: the first evaluation at which the mean of the last "
     << kMilestoneWindow << " evaluations of "
     << (s.headline == envs::Headline::kSuccess  ? "success"
         : s.headline == envs::Headline::kReturn ? "the mean return"
                                                 : "clean success")
     << " on the fixed tasks reaches the level.";
  if (s.headline == envs::Headline::kReturn)
    md << " Ranked by return: the levels are the env's; the profile's thresholds span the "
          "held-out returns.";
  size_t fewest = SIZE_MAX;
  for (const auto& g : s.groups)
    if (g.with_heldout > 0) fewest = std::min(fewest, static_cast<size_t>(g.with_heldout));
  if (fewest != SIZE_MAX && fewest <= 4) {
    // A bootstrap over n runs has C(2n - 1, n) distinct resamples: 35 with 4 seeds.
    double distinct = 1;
    for (size_t k = 1; k <= fewest; ++k) distinct = distinct * (fewest - 1 + k) / k;
    md << " With " << fewest << (fewest == 1 ? " seed" : " seeds")
       << " a bootstrap over seeds has only " << core::format_number(std::round(distinct))
       << " distinct resamples";
    // P(X > Y) over n x m runs is a multiple of 1/(2nm): the smallest pair compared says how
    // coarse the probabilities of improvement are.
    size_t pair_x = 0, pair_y = 0;
    for (const auto& imp : s.improvements) {
      const size_t nx = group_clean_runs(s, imp.x), ny = group_clean_runs(s, imp.y);
      if (nx > 0 && ny > 0 && (pair_x == 0 || nx * ny < pair_x * pair_y)) {
        pair_x = nx;
        pair_y = ny;
      }
    }
    if (pair_x > 0)
      md << " and P(X > Y) over " << pair_x << " x " << pair_y << " runs takes at most "
         << 2 * pair_x * pair_y + 1 << " values (" << pair_x * pair_y + 1 << " without ties)";
    md << ", so these intervals are coarse; \"(point)\" marks one that collapsed to a point.";
  }
  md << "\n";
  return md.str();
}

namespace {
std::string return_milestone_columns(const ComparisonStats& s) {
  if (s.headline != envs::Headline::kReturn) return "";
  std::string h;
  for (double level : s.milestone_levels) {
    const std::string l = core::format_number(level);
    h += ",steps_to_return_" + l + "_mean,reached_return_" + l;
  }
  return h;
}
}  // namespace

std::string group_csv_header(const ComparisonStats& s) {
  const envs::Headline headline = s.headline;
  std::string h =
      "trials,failed,epochs,heldout_trials,test_clean_success_iqm,test_clean_success_ci_lo,"
      "test_clean_success_ci_hi,test_clean_success_task_ci_lo,test_clean_success_task_ci_hi,"
      "test_success_iqm,test_success_ci_lo,test_success_ci_hi,test_collision_mean,"
      "test_clean_success_unforced_mean,final_success_mean,final_success_min,final_success_max,"
      "collision_mean,clean_success_mean,clean_success_min,clean_success_max";
  for (double level : kMilestoneLevels) {
    const std::string l = std::to_string(static_cast<int>(std::round(level * 100)));
    h += ",steps_to_" + l + "_clean_mean,reached_" + l + "_clean";
  }
  return h +
         ",wall_time_s_mean,env_steps_mean,updates_mean,test_unforced_arrived_collided_mean,"
         "test_unforced_not_arrived_mean,test_unforced_not_arrived_collided_mean" +
         (headline == envs::Headline::kCleanSuccess
              ? ""
              : ",test_score_iqm,test_score_ci_lo,test_score_ci_hi,test_score_task_ci_lo,"
                "test_score_task_ci_hi,final_score_mean,final_score_min,final_score_max" +
                    return_milestone_columns(s));
}

std::string group_csv_row(const GroupStats& g, const ComparisonStats& s) {
  const envs::Headline headline = s.headline;
  const bool by_return = headline == envs::Headline::kReturn;
  std::ostringstream r;
  r << g.trials << "," << g.failed << "," << g.epochs << "," << g.with_heldout << ","
    << number(g.clean_iqm.value) << "," << number(g.clean_iqm.ci.lo) << ","
    << number(g.clean_iqm.ci.hi) << "," << number(g.clean_iqm_tasks.ci.lo) << ","
    << number(g.clean_iqm_tasks.ci.hi) << "," << number(g.success_iqm.value) << ","
    << number(g.success_iqm.ci.lo) << "," << number(g.success_iqm.ci.hi) << ","
    << number(g.collision_mean) << "," << number(g.clean_unforced_mean) << ","
    << number(g.final_success_mean) << "," << number(g.final_success_min) << ","
    << number(g.final_success_max) << "," << number(g.final_collision_mean) << ","
    << number(g.final_clean_mean) << "," << number(g.final_clean_min) << ","
    << number(g.final_clean_max);
  const auto milestone_cells = [&] {
    for (const auto& reached : g.milestones)
      r << ","
        << number(reached.size() == static_cast<size_t>(g.with_curve) && !reached.empty()
                      ? core::mean(reached)
                      : NAN)
        << "," << reached.size();
  };
  if (by_return)  // no success milestones; the return's come at the end
    for (size_t m = 0; m < kMilestoneLevels.size(); ++m) r << ",,";
  else
    milestone_cells();
  r << "," << number(g.with_curve ? g.wall_mean : NAN) << ","
    << number(g.with_curve ? g.steps_mean : NAN) << ","
    << number(g.with_curve ? g.updates_mean : NAN) << ","
    << number(g.unforced_arrived_collided_mean) << "," << number(g.unforced_not_arrived_mean) << ","
    << number(g.unforced_not_arrived_collided_mean);
  if (headline != envs::Headline::kCleanSuccess)
    r << "," << number(g.score_iqm.value) << "," << number(g.score_iqm.ci.lo) << ","
      << number(g.score_iqm.ci.hi) << "," << number(g.score_iqm_tasks.ci.lo) << ","
      << number(g.score_iqm_tasks.ci.hi) << "," << number(g.final_score_mean) << ","
      << number(g.final_score_min) << "," << number(g.final_score_max);
  if (by_return) milestone_cells();
  return r.str();
}

std::string improvement_csv(const ComparisonStats& s) {
  std::ostringstream csv;
  csv << "x,y,probability_of_improvement,ci_lo,ci_hi\n";
  for (const auto& imp : s.improvements)
    csv << imp.x << "," << imp.y << "," << number(imp.p.value) << "," << number(imp.p.ci.lo) << ","
        << number(imp.p.ci.hi) << "\n";
  return csv.str();
}

std::string profile_csv(const ComparisonStats& s) {
  std::ostringstream csv;
  csv << "algorithm,tau,share,ci_lo,ci_hi\n";
  for (size_t g = 0; g < s.groups.size(); ++g) {
    if (s.groups[g].scores.empty()) continue;
    for (const auto& p : s.profiles[g])
      csv << s.groups[g].group << "," << number(p.tau) << "," << number(p.share.value) << ","
          << number(p.share.ci.lo) << "," << number(p.share.ci.hi) << "\n";
  }
  return csv.str();
}

}  // namespace sacher::experiments
