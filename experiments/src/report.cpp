#include "sacher/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/scores.h"
#include "sacher/experiments/status.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

std::string pct(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", 100.0 * v);
  return buf;
}

// obstacles.csv and arena.csv for Fig. 3, where the env has an arena. `tasks` are the paths'
// tasks: where their maps differ (a random layout) obstacles.csv names each path's obstacles
// (path,x,y,r), else it lists the one map (x,y,r).
void write_layout(const std::string& out_dir, envs::GoalEnv& env,
                  const std::vector<envs::Task>& tasks) {
  const envs::EnvLayout layout = env.layout();
  if (!layout.arena) return;
  std::vector<std::vector<envs::Circle>> maps;
  bool one_map = true;
  for (const auto& task : tasks) {
    env.reset(task);
    maps.push_back(env.layout().obstacles);
    const auto& first = maps.front();
    const auto& last = maps.back();
    one_map =
        one_map && first.size() == last.size() &&
        std::equal(first.begin(), first.end(), last.begin(), [](const auto& a, const auto& b) {
          return a.x == b.x && a.y == b.y && a.r == b.r;
        });
  }
  std::ostringstream obstacles;
  if (one_map) {
    obstacles << "x,y,r\n";
    for (const auto& o : layout.obstacles) obstacles << o.x << "," << o.y << "," << o.r << "\n";
  } else {
    obstacles << "path,x,y,r\n";
    for (size_t p = 0; p < maps.size(); ++p)
      for (const auto& o : maps[p])
        obstacles << p << "," << o.x << "," << o.y << "," << o.r << "\n";
  }
  core::write_file_atomic(run_folder::obstacles_csv(out_dir), obstacles.str());
  const auto& a = *layout.arena;
  std::ostringstream arena;
  arena << "x_min,x_max,y_min,y_max\n" << a[0] << "," << a[1] << "," << a[2] << "," << a[3] << "\n";
  core::write_file_atomic(run_folder::arena_csv(out_dir), arena.str());
}

// Where the env can tell (GoalEnv::collision_forced): how many of the fixed evaluation tasks
// force a collision, which bounds the clean success every curve of the run can show.
std::string forced_collision_note(const ExperimentConfig& e, const envs::GoalEnv& env) {
  int forced = 0;
  const auto tasks = evaluation_tasks(env, e.evaluation.seed, e.evaluation.episodes);
  for (const auto& task : tasks) {
    const auto f = env.collision_forced(task);
    if (!f) return "";
    forced += *f;
  }
  if (tasks.empty()) return "";
  std::ostringstream out;
  out << " On the fixed tasks a collision is forced in " << forced << " of " << tasks.size()
      << ", so their clean success can reach at most "
      << pct(1.0 - static_cast<double>(forced) / tasks.size()) << " %.";
  return out.str();
}

}  // namespace

void write_paths_csv(const std::string& path, const std::vector<RolloutPath>& paths,
                     const envs::EnvLayout& layout) {
  std::ostringstream out;
  out << "path,step,x,y,z,psi,goal_x,goal_y,goal_radius,success,collision\n";
  for (size_t p = 0; p < paths.size(); ++p)
    for (size_t k = 0; k < paths[p].states.size(); ++k) {
      const auto& s = paths[p].states[k];
      out << p << "," << k;
      for (double v : s) out << "," << core::format_number(v);
      // A goal-less env (goal_dim 0) writes 0, 0.
      out << "," << (paths[p].goal.empty() ? 0.0f : paths[p].goal[0]) << ","
          << (paths[p].goal.size() > 1 ? paths[p].goal[1] : 0.0f) << "," << layout.goal_radius
          << "," << paths[p].success << "," << paths[p].collision << "\n";
    }
  core::write_file_atomic(path, out.str());
}

// Evaluations of the final policies the trials lack, on task set `name` ("heldout": the
// validation set, which a trial flies when it ends, so only a trial killed after its last epoch
// or a run folder of an earlier build lacks it; "test_split": the test split, flown here only).
// A failure is recorded in the trial's status (heldout_error); the report goes on.
void complete_evaluations(const ExperimentConfig& e, const std::string& run_dir,
                          const std::string& name, uint64_t seed, int episodes) {
  std::unique_ptr<envs::GoalEnv> env;
  std::vector<envs::Task> tasks;
  for (const auto& t : e.trials()) {
    const std::string dir = run_folder::trial(run_dir, t.dir_name());
    const std::string policy = run_folder::policy(dir);
    const TrialStatus st = read_status(dir);
    if (st.state != "done" || !core::path_exists(policy)) continue;
    if (held_out_current(read_held_out(dir, name), st.epoch, seed, episodes)) continue;
    if (!env) {
      env = e.make_env();
      tasks = evaluation_tasks(*env, seed, episodes);
    }
    try {
      write_held_out(
          dir, evaluate_held_out(*env, tasks, load_policy_fn(policy, env->spec()), st.epoch, seed),
          name);
    } catch (const std::exception& ex) {
      TrialStatus failed = read_status(dir);
      failed.heldout_error = (name == "heldout" ? "" : name + ": ") + ex.what();
      write_status(dir, failed);
    }
  }
}

// The trials with their test split (test_split.csv) in place of the validation set, where they
// have one; empty when none has.
std::vector<TrialSummary> on_test_split(const std::vector<TrialSummary>& trials,
                                        const ExperimentConfig& e, const std::string& run_dir) {
  std::vector<TrialSummary> out = trials;
  bool any = false;
  for (auto& t : out) {
    const std::string dir = run_folder::trial(run_dir, run_folder::trial_name(t.group, t.seed));
    auto split = read_held_out(dir, "test_split");
    const bool current =
        held_out_current(split, read_status(dir).epoch, e.evaluation.test_split_seed,
                         e.evaluation.test_split_episodes);
    t.heldout = current ? split : std::nullopt;
    any = any || current;
  }
  return any ? out : std::vector<TrialSummary>{};
}

std::string test_set_note(const ExperimentConfig& e, const envs::GoalEnv& env,
                          const std::vector<ReferenceResult>& references) {
  const envs::EnvSpec& spec = env.spec();
  const envs::Headline headline = spec.headline;
  std::ostringstream out;
  if (headline != envs::Headline::kCleanSuccess) {
    out << "Headline: **"
        << (headline == envs::Headline::kReturn ? "mean return (undiscounted)" : "success")
        << "** of each trial's final policy on the held-out validation set, "
        << e.evaluation.validation_episodes << " episodes from seed "
        << e.evaluation.validation_seed << " (evaluation.validation_seed), apart from the "
        << e.evaluation.episodes << " fixed episodes of the curves (seed " << e.evaluation.seed
        << "), which tuning decisions read.\n";
    return out.str();
  }
  out << "Headline: **clean success** (arrival without any collision) of each trial's final policy "
         "on the "
         "held-out validation set, "
      << e.evaluation.validation_episodes << " tasks drawn from seed "
      << e.evaluation.validation_seed << " (evaluation.validation_seed), apart from the "
      << e.evaluation.episodes << " fixed tasks of the curves (seed " << e.evaluation.seed
      << "), which tuning decisions read.";
  // Only an env with obstacles has the forced-collision search; the env words its notes.
  const bool obstacles = !references.empty() && std::isfinite(references.front().test.forced());
  if (obstacles) {
    const double forced = references.front().test.forced();
    out << " A collision is forced from the start in " << pct(forced) << " % of the test tasks";
    if (!spec.forced_collision_cause.empty()) out << " (" << spec.forced_collision_cause << ")";
    out << ", so clean success can reach at most " << pct(1.0 - forced) << " % there.";
  }
  out << forced_collision_note(e, env);
  if (obstacles && !spec.success_note.empty()) out << " " << spec.success_note;
  out << "\n";
  return out.str();
}

std::vector<TrialSummary> write_report(const std::string& run_dir, const ReportOptions& options) {
  const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
  const std::string out = options.out_dir.empty() ? run_dir : options.out_dir;
  core::make_dirs(out);
  complete_evaluations(e, run_dir, "heldout", e.evaluation.validation_seed,
                       e.evaluation.validation_episodes);
  if (options.test_split)
    complete_evaluations(e, run_dir, "test_split", e.evaluation.test_split_seed,
                         e.evaluation.test_split_episodes);
  auto env = e.make_env();
  const envs::Headline headline = env->spec().headline;
  const bool by_clean = headline == envs::Headline::kCleanSuccess;
  std::vector<TrialSummary> trials;
  for (const auto& t : e.trials())
    trials.push_back(read_trial_scores(run_folder::trial(run_dir, t.dir_name()), t.algorithm->label,
                                       t.seed, e.evaluation.final_fraction, headline));

  reconcile_with_slurm(run_dir, e, trials);

  const ComparisonStats stats =
      compare_groups(trials, report_bootstrap(), env->spec().return_milestones);
  const auto test_tasks = validation_tasks(*env, e.evaluation);
  const auto references =
      evaluate_references(*env, test_tasks, e.evaluation.validation_seed,
                          evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes));
  std::vector<std::optional<int>> margins;
  for (const auto& task : test_tasks) margins.push_back(env->start_margin(task, kMarginMaxSteps));
  const MarginTable by_margin = margin_table(trials, margins);

  std::ostringstream csv, md;
  csv << "algorithm," << group_csv_header(stats) << "\n";
  for (const auto& g : stats.groups) csv << g.group << "," << group_csv_row(g, stats) << "\n";
  md << "# " << e.name << "\n\n"
     << test_set_note(e, *env, references) << "\n"
     << headline_table_md(stats) << "\n"
     << "Curve figures: the mean over the last " << pct(e.evaluation.final_fraction)
     << " % of each trial's evaluations on the fixed tasks, then mean (min-max) over seeds.\n\n";
  const std::vector<TrialSummary> split_trials = on_test_split(trials, e, run_dir);
  std::optional<ComparisonStats> split_stats;
  if (!split_trials.empty()) {
    split_stats = compare_groups(split_trials, report_bootstrap(), env->spec().return_milestones);
    md << "## Test split\n\n"
       << "The same final policies on the test split: " << e.evaluation.test_split_episodes
       << " tasks drawn from seed " << e.evaluation.test_split_seed
       << " (evaluation.test_split_seed), fixed before any policy was flown on them and read by "
          "no choice; each policy flown once (`sacher report --test-split`). The curve columns "
          "repeat the fixed tasks'.";
    // The cap of clean success on these tasks, where the env can tell which force a collision.
    for (const auto& t : split_trials)
      if (t.heldout && std::isfinite(t.heldout->forced())) {
        md << " A collision is forced from the start in " << pct(t.heldout->forced())
           << " % of them, so clean success can reach at most " << pct(1.0 - t.heldout->forced())
           << " % there.";
        break;
      }
    md << "\n\n" << headline_table_md(*split_stats) << "\n";
    if (!split_stats->improvements.empty())
      md << "Probability of improvement on the test split:\n\n"
         << improvement_table_md(*split_stats) << "\n";
  }
  if (const std::string failures = failure_table_md(stats); !failures.empty())
    md << "## How the held-out tasks without a forced collision end (mean over seeds)\n\n"
       << failures << "\n";
  if (const std::string table = margin_table_md(by_margin); !table.empty())
    md << "## Held-out tasks by start margin (clean % / collision %, mean over seeds)\n\n"
       << "A task's start margin is how many steps its start heading can be held (the env's "
          "zero action) with a collision still avoidable afterwards; a forced task has none.\n\n"
       << table << "\n";
  if (const std::string table = failure_agreement_md(failure_agreement(trials)); !table.empty())
    md << "## How many seeds fail each unforced held-out task\n\n"
       << "A task without a forced collision that only one seed fails is a miss of that policy; "
          "one that every seed fails is hard for the setting itself.\n\n"
       << table << "\n";
  md << "## Reference controllers (no learning), on the same tasks\n\n"
     << reference_table_md(references, headline);
  for (const auto& r : references)
    if (r.name == "planner")
      if (const std::string table = path_ratio_md(path_ratio_table(trials, r.test, r.name));
          !table.empty())
        md << "\n## Path length against the planner's\n\n"
           << "On the held-out tasks that a trial and the map-aware planner both fly cleanly: the "
              "trial's path length over the planner's (episode lengths at the constant speed), "
              "mean over those tasks, then over seeds.\n\n"
           << table;
  if (!stats.improvements.empty())
    md << "\n## Probability of improvement\n\n" << improvement_table_md(stats);
  md << "\n" << interval_notes_md(stats);
  if (by_clean)
    md << "\n## Trials\n\n| trial | state | epochs | held-out clean success % [95 % CI] | held-out "
          "success % | held-out clean on unforced tasks % | "
          "curve clean success % | curve success % | collision % | wall time [s] |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n";
  else
    md << "\n## Trials\n\n| trial | state | epochs | held-out | curve | wall time [s] |\n"
          "|---|---|---|---|---|---|\n";
  for (const auto& t : trials) {
    if (!by_clean) {
      const bool held = t.heldout && !t.heldout->tasks.empty();
      md << "| " << t.group << "/seed_" << t.seed << " | " << t.state << " | " << t.epochs << " | "
         << (held ? held_out_line(*t.heldout, headline) : "-") << " | "
         << (t.epochs == 0 ? std::string("-") : core::format_number(t.final_score())) << " | "
         << (t.epochs == 0 ? std::string("-") : core::format_number(std::round(t.wall_time_s)))
         << " |\n";
      continue;
    }
    std::string held = "-", held_success = "-", held_unforced = "-";
    if (t.heldout && !t.heldout->tasks.empty()) {
      const double n = static_cast<double>(t.heldout->tasks.size());
      const auto ci = core::wilson_interval(std::round(t.heldout->clean_success() * n), n);
      held = pct(t.heldout->clean_success()) + " [" + pct(ci.lo) + ", " + pct(ci.hi) + "]";
      held_success = pct(t.heldout->success());
      held_unforced = pct(t.heldout->clean_success_unforced());
    }
    // A trial without an evaluation yet (pending) has no curve figures.
    const auto curve = [&t](double value) { return t.epochs == 0 ? std::string("-") : pct(value); };
    md << "| " << t.group << "/seed_" << t.seed << " | " << t.state << " | " << t.epochs << " | "
       << held << " | " << held_success << " | " << held_unforced << " | "
       << curve(t.final_clean_success) << " | " << curve(t.final_success) << " | "
       << curve(t.final_collision) << " | "
       << (t.epochs == 0 ? std::string("-") : core::format_number(std::round(t.wall_time_s)))
       << " |\n";
  }
  bool any_failed = false;
  for (const auto& t : trials)
    if (t.state == "failed" || !t.heldout_error.empty()) {
      if (!any_failed) md << "\n## Failed trials and evaluations\n\n";
      any_failed = true;
      md << "- " << t.group << "/seed_" << t.seed << ": "
         << (t.state == "failed" ? t.error : "held-out evaluation failed: " + t.heldout_error)
         << "\n";
    }

  // The best trial of the chosen algorithm hands its policy on. A choice, so it reads the
  // fixed tasks (the curve's final clean success), never the test set.
  const TrialSummary* best = nullptr;
  for (const auto& t : trials) {
    const std::string policy =
        run_folder::policy(run_folder::trial(run_dir, run_folder::trial_name(t.group, t.seed)));
    if (t.group != e.report.best_algorithm || t.epochs == 0 || !core::path_exists(policy) ||
        !t.heldout_error.empty())
      continue;
    if (!best || t.final_score() > best->final_score()) best = &t;
  }
  const bool plots = options.plots && e.report.plots;
  if (best) {
    const std::string from = run_folder::policy(
        run_folder::trial(run_dir, run_folder::trial_name(best->group, best->seed)));
    core::write_file_atomic(run_folder::best_policy(out), core::read_file(from));
    md << "\nBest policy: " << best->group << "/seed_" << best->seed << " (final "
       << (by_clean                               ? "clean success"
           : headline == envs::Headline::kSuccess ? "success"
                                                  : "return")
       << " on the fixed tasks "
       << (by_clean
               ? pct(best->final_clean_success) + " %"
               : (headline == envs::Headline::kSuccess ? pct(best->final_success) + " %"
                                                       : core::format_number(best->final_return)))
       << "), copied to best_policy.pt.\n";
    if (e.report.paths > 0) {  // report.paths: 0 draws no Fig. 3
      const auto tasks = evaluation_tasks(*env, e.evaluation.seed, e.report.paths);
      std::vector<RolloutPath> paths;
      evaluate(*env, tasks, load_policy_fn(run_folder::best_policy(out), env->spec()), &paths);
      write_paths_csv(run_folder::paths_csv(out), paths, env->layout());
      write_layout(out, *env, tasks);
    }
  }
  core::write_file_atomic(run_folder::summary_csv(out), csv.str());
  if (split_stats) {
    std::ostringstream split_csv;
    split_csv << "algorithm," << group_csv_header(*split_stats) << "\n";
    for (const auto& g : split_stats->groups)
      split_csv << g.group << "," << group_csv_row(g, *split_stats) << "\n";
    core::write_file_atomic(out + "/test_split.csv", split_csv.str());
  }
  core::failpoint("report_write");
  core::write_file_atomic(out + "/reference.csv", reference_csv(references, headline));
  core::write_file_atomic(out + "/improvement.csv", improvement_csv(stats));
  core::write_file_atomic(out + "/profile.csv", profile_csv(stats));
  if (!by_margin.rows.empty()) core::write_file_atomic(out + "/margin.csv", margin_csv(by_margin));
  core::write_file_atomic(run_folder::summary_md(out), md.str());
  if (plots)
    run_figure_script("plot_report.py",
                      {run_dir, "--out-dir", out, "--headline", envs::headline_name(headline)});
  return trials;
}

}  // namespace sacher::experiments
