#include "sacher/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include "sacher/agents/policy_file.h"
#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/failpoint.h"
#include "sacher/core/files.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/runner.h"
#include "sacher/experiments/scores.h"
#include "sacher/experiments/slurm.h"
#include "sacher/experiments/status.h"
#include "sacher/experiments/run_folder.h"

#ifndef SACHER_SOURCE_DIR
#define SACHER_SOURCE_DIR "."
#endif

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

std::string pct(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", 100.0 * v);
  return buf;
}

void run_script(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = python_command() + " '" + scripts_dir() + "/" + script + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > /dev/null";
  const int rc = std::system(cmd.c_str());
  SACHER_CHECK(rc == 0, "figure script failed (exit " << rc << "): " << cmd);
}

void write_paths_csv(const std::string& path, const std::vector<RolloutPath>& paths, const envs::EnvLayout& layout) {
  std::ostringstream out;
  out << "path,step,x,y,z,psi,goal_x,goal_y,goal_radius,success,collision\n";
  for (size_t p = 0; p < paths.size(); ++p)
    for (size_t k = 0; k < paths[p].states.size(); ++k) {
      const auto& s = paths[p].states[k];
      out << p << "," << k;
      for (double v : s) out << "," << core::format_number(v);
      out << "," << paths[p].goal[0] << "," << (paths[p].goal.size() > 1 ? paths[p].goal[1] : 0.0f) << ","
          << layout.goal_radius << "," << paths[p].success << "," << paths[p].collision << "\n";
    }
  core::write_file_atomic(path, out.str());
}

// obstacles.csv and arena.csv for Fig. 3, where the env has an arena.
void write_layout(const std::string& out_dir, const envs::EnvLayout& layout) {
  if (!layout.arena) return;
  std::ostringstream obstacles;
  obstacles << "x,y,r\n";
  for (const auto& o : layout.obstacles) obstacles << o.x << "," << o.y << "," << o.r << "\n";
  core::write_file_atomic(run_folder::obstacles_csv(out_dir), obstacles.str());
  const auto& a = *layout.arena;
  std::ostringstream arena;
  arena << "x_min,x_max,y_min,y_max\n" << a[0] << "," << a[1] << "," << a[2] << "," << a[3] << "\n";
  core::write_file_atomic(run_folder::arena_csv(out_dir), arena.str());
}

// Where the env can tell (GoalEnv::collision_forced): how many of the fixed evaluation tasks
// force a collision, which bounds the clean success every curve of the run can show.
std::string forced_collision_note(const ExperimentConfig& e) {
  const auto env = e.make_env();
  int forced = 0;
  const auto tasks = evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes);
  for (const auto& task : tasks) {
    const auto f = env->collision_forced(task);
    if (!f) return "";
    forced += *f;
  }
  if (tasks.empty()) return "";
  std::ostringstream out;
  out << " On the fixed tasks a collision is forced in " << forced << " of " << tasks.size()
      << ", so their clean success can reach at most " << pct(1.0 - static_cast<double>(forced) / tasks.size())
      << " %.";
  return out.str();
}

// The bootstrap of every report and comparison: seeded, so the numbers repeat.
core::BootstrapOptions report_bootstrap() { return {10000, 20211206, 0.95}; }

}  // namespace

std::string python_command() {
  if (const char* p = std::getenv("SACHER_PYTHON")) return p;
  if (core::path_exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string scripts_dir() {
  if (const char* p = std::getenv("SACHER_SCRIPTS_DIR")) return p;
  return std::string(SACHER_SOURCE_DIR) + "/scripts";
}

PolicyFn load_policy_fn(const std::string& policy_path, const envs::EnvSpec& spec) {
  auto policy = std::make_shared<agents::PolicyFile>(policy_path);
  SACHER_CHECK(policy->env_id() == spec.id && policy->obs_dim() == spec.obs_dim &&
                   policy->goal_dim() == spec.goal_dim && policy->action_dim() == spec.action_dim,
               policy_path << ": the policy is for " << policy->env_id() << " (" << policy->obs_dim() << "+"
                           << policy->goal_dim() << " inputs, " << policy->action_dim()
                           << " actions), the environment is " << spec.id);
  const std::vector<float> scale = spec.action_scale;
  return [policy, scale](const float* in, float* out) {
    // The file returns environment actions; the env takes agent units and scales them.
    policy->act(in, 1, out);
    for (size_t i = 0; i < scale.size(); ++i) out[i] /= scale[i];
  };
}

std::string run_tracking(const RolloutPath& path, double dt, const std::string& tracking_yaml,
                         const std::string& out_prefix, bool plots) {
  auto node = core::Config::from_string(tracking_yaml, "tracking");
  node.get("enabled", false);
  node.get("path", 0);
  const control::TrackingConfig cfg = control::load_tracking_config(node);
  node.finish();
  std::vector<control::PathSample> samples;
  for (size_t k = 0; k < path.states.size(); ++k) {
    const auto& s = path.states[k];
    samples.push_back({k * dt, s[0], s[1], s[2], s[3]});
  }
  const control::TrackingResult result = control::track_path(samples, cfg);
  control::write_tracking_csv(out_prefix + ".csv", result);
  control::write_tracking_md(out_prefix + ".md", result);
  if (plots) run_script("plot_tracking.py", {out_prefix + ".csv", out_prefix});
  return core::read_file(out_prefix + ".md");
}

// Held-out evaluations the trials lack (a trial killed after its last epoch, a run folder from
// an earlier build): the final policy of each finished trial on the test set. A failure is
// recorded in the trial's status (heldout_error); the report goes on.
void complete_held_out(const ExperimentConfig& e, const std::string& run_dir) {
  std::unique_ptr<envs::GoalEnv> env;
  std::vector<envs::Task> tasks;
  for (const auto& t : e.trials()) {
    const std::string dir = trial_dir(run_dir, t.dir_name());
    const std::string policy = run_folder::policy(dir);
    const TrialStatus st = read_status(dir);
    if (st.state != "done" || !core::path_exists(policy)) continue;
    const auto existing = read_held_out(dir);
    if (existing && existing->epoch == st.epoch && existing->seed == e.evaluation.test_seed &&
        static_cast<int>(existing->tasks.size()) == e.evaluation.test_episodes)
      continue;
    if (!env) {
      env = e.make_env();
      tasks = evaluation_tasks(*env, e.evaluation.test_seed, e.evaluation.test_episodes);
    }
    try {
      write_held_out(dir, evaluate_held_out(*env, tasks, load_policy_fn(policy, env->spec()), st.epoch,
                                            e.evaluation.test_seed));
    } catch (const std::exception& ex) {
      TrialStatus failed = read_status(dir);
      failed.heldout_error = ex.what();
      write_status(dir, failed);
    }
  }
}

std::string test_set_note(const ExperimentConfig& e, const std::vector<ReferenceResult>& references) {
  std::ostringstream out;
  out << "Headline: **clean success** (arrival without any collision) of each trial's final policy on the "
         "held-out test set, "
      << e.evaluation.test_episodes << " tasks drawn from seed " << e.evaluation.test_seed
      << " (evaluation.test_seed), apart from the " << e.evaluation.episodes
      << " fixed tasks of the curves (seed " << e.evaluation.seed << "), which tuning decisions read.";
  if (!references.empty() && std::isfinite(references.front().test.forced())) {
    const double forced = references.front().test.forced();
    out << " A collision is forced from the start in " << pct(forced)
        << " % of the test tasks (the UAV starts too close to an obstacle, heading for it, to turn away), so "
           "clean success can reach at most "
        << pct(1.0 - forced) << " % there.";
  }
  out << forced_collision_note(e) << " Success with collisions allowed comes second: a controller that ignores "
         "the obstacles reaches most goals.\n";
  return out.str();
}

std::vector<TrialSummary> write_report(const std::string& run_dir, const ReportOptions& options) {
  const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
  const std::string out = options.out_dir.empty() ? run_dir : options.out_dir;
  core::make_dirs(out);
  complete_held_out(e, run_dir);
  std::vector<TrialSummary> trials;
  for (const auto& t : e.trials())
    trials.push_back(read_trial_scores(trial_dir(run_dir, t.dir_name()), t.algorithm->label, t.seed,
                                       e.evaluation.final_fraction));

  // A Slurm array task that was killed (time limit, memory, node failure) cannot write its
  // status: once the job has left the queue, an unfinished trial is a failed one.
  if (core::path_exists(run_folder::slurm_job_id(run_dir))) {
    auto node = core::Config::from_string(e.slurm_yaml, run_dir + "/config.yaml (runner.slurm)");
    const SlurmOptions slurm = load_slurm_options(node);
    const std::string job = read_slurm_job_id(run_dir);
    const auto queued = squeue_states(slurm, job);
    if (queued && queued->empty()) {
      for (size_t i = 0; i < trials.size(); ++i) {
        if (trials[i].state == "done" || trials[i].state == "failed") continue;
        trials[i].state = "failed";
        trials[i].error = "the Slurm array task ended before the trial finished (see " + run_folder::slurm_dir(run_dir) + "/" + job +
                          "_" + std::to_string(i) + ".out)";
      }
    }
  }

  const ComparisonStats stats = compare_groups(trials, report_bootstrap());
  auto env = e.make_env();
  const auto references =
      evaluate_references(*env, evaluation_tasks(*env, e.evaluation.test_seed, e.evaluation.test_episodes),
                          e.evaluation.test_seed, evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes));

  std::ostringstream csv, md;
  csv << "algorithm," << group_csv_header() << "\n";
  for (const auto& g : stats.groups) csv << g.group << "," << group_csv_row(g) << "\n";
  md << "# " << e.name << "\n\n" << test_set_note(e, references) << "\n" << headline_table_md(stats) << "\n"
     << "Curve figures: the mean over the last " << pct(e.evaluation.final_fraction)
     << " % of each trial's evaluations on the fixed tasks, then mean (min-max) over seeds.\n\n"
     << "## Reference controllers (no learning), on the same tasks\n\n" << reference_table_md(references);
  if (!stats.improvements.empty())
    md << "\n## Probability of improvement\n\n" << improvement_table_md(stats);
  md << "\n" << interval_notes_md(stats);
  md << "\n## Trials\n\n| trial | state | epochs | held-out clean success % [95 % CI] | held-out success % | "
        "curve clean success % | curve success % | collision % | wall time [s] |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : trials) {
    std::string held = "-", held_success = "-";
    if (t.heldout && !t.heldout->tasks.empty()) {
      const double n = static_cast<double>(t.heldout->tasks.size());
      const auto ci = core::wilson_interval(std::round(t.heldout->clean_success() * n), n);
      held = pct(t.heldout->clean_success()) + " [" + pct(ci.lo) + ", " + pct(ci.hi) + "]";
      held_success = pct(t.heldout->success());
    }
    md << "| " << t.group << "/seed_" << t.seed << " | " << t.state << " | " << t.epochs << " | " << held << " | "
       << held_success << " | " << pct(t.final_clean_success) << " | " << pct(t.final_success) << " | "
       << pct(t.final_collision) << " | " << core::format_number(std::round(t.wall_time_s)) << " |\n";
  }
  bool any_failed = false;
  for (const auto& t : trials)
    if (t.state == "failed" || !t.heldout_error.empty()) {
      if (!any_failed) md << "\n## Failed trials and evaluations\n\n";
      any_failed = true;
      md << "- " << t.group << "/seed_" << t.seed << ": "
         << (t.state == "failed" ? t.error : "held-out evaluation failed: " + t.heldout_error) << "\n";
    }

  // The best trial of the chosen algorithm hands its policy on. A choice, so it reads the
  // fixed tasks (the curve's final clean success), never the test set.
  const TrialSummary* best = nullptr;
  for (const auto& t : trials) {
    const std::string policy = run_folder::policy(trial_dir(run_dir, run_folder::trial_name(t.group, t.seed)));
    if (t.group != e.report.best_algorithm || t.epochs == 0 || !core::path_exists(policy) || !t.heldout_error.empty())
      continue;
    if (!best || t.final_clean_success > best->final_clean_success) best = &t;
  }
  const bool plots = options.plots && e.report.plots;
  if (best) {
    const std::string from = run_folder::policy(trial_dir(run_dir, run_folder::trial_name(best->group, best->seed)));
    core::write_file_atomic(run_folder::best_policy(out), core::read_file(from));
    md << "\nBest policy: " << best->group << "/seed_" << best->seed << " (final clean success on the fixed tasks "
       << pct(best->final_clean_success) << " %), copied to best_policy.pt.\n";
    const auto tasks = evaluation_tasks(*env, e.evaluation.seed, std::max(e.report.paths, 0));
    std::vector<RolloutPath> paths;
    evaluate(*env, tasks, load_policy_fn(run_folder::best_policy(out), env->spec()), &paths);
    write_paths_csv(run_folder::paths_csv(out), paths, env->layout());
    write_layout(out, env->layout());
  }
  core::write_file_atomic(run_folder::summary_csv(out), csv.str());
  core::failpoint("report_write");
  core::write_file_atomic(out + "/reference.csv", reference_csv(references));
  core::write_file_atomic(out + "/improvement.csv", improvement_csv(stats));
  core::write_file_atomic(out + "/profile.csv", profile_csv(stats));
  core::write_file_atomic(run_folder::summary_md(out), md.str());
  if (plots) run_script("plot_report.py", {run_dir, "--out-dir", out});
  return trials;
}

std::string track_best_policy(const std::string& run_dir, const std::string& out_dir, bool plots) {
  const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
  const std::string out = out_dir.empty() ? run_dir : out_dir;
  const std::string policy = run_folder::best_policy(out);
  if (!e.tracking_enabled || !core::path_exists(policy)) return "";
  auto env = e.make_env();
  const envs::EnvLayout layout = env->layout();
  SACHER_CHECK(layout.flight_dt, "tracking: the tracking stage flies vehicle paths; the paths of environment "
                                     << env->spec().id << " are not flights (set tracking.enabled: false)");
  // Path p is the p-th of the fixed evaluation tasks, as in paths.csv.
  const auto tasks = evaluation_tasks(*env, e.evaluation.seed, e.tracking_path + 1);
  std::vector<RolloutPath> flown;
  evaluate(*env, {tasks[e.tracking_path]}, load_policy_fn(policy, env->spec()), &flown);
  const std::string text = run_tracking(flown.front(), *layout.flight_dt, e.tracking_yaml,
                                        run_folder::tracking_prefix(out), plots && e.report.plots);
  const std::string section = "\n## Tracking (path " + std::to_string(e.tracking_path) + " of the best policy)\n\n" + text;
  const std::string summary = run_folder::summary_md(out);
  if (core::path_exists(summary)) core::write_file_atomic(summary, core::read_file(summary) + section);
  return section;
}

void compare_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir, bool plots) {
  SACHER_CHECK(!run_dirs.empty(), "compare: give at least one run folder");
  core::make_dirs(out_dir);
  std::vector<TrialSummary> trials;
  std::vector<std::string> group_runs, group_algorithms;  // per group, in order
  std::vector<std::string> curves;  // LABEL=TRIAL_DIR,... for scripts/study.py
  std::ostringstream references_md, references_csv;
  std::set<std::string> reference_sets;
  for (const std::string& run_dir : run_dirs) {
    SACHER_CHECK(core::path_exists(run_folder::config(run_dir)),
                 run_dir << ": not a run folder (no config.yaml)");
    const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
    // Runs are named by their folder as given (two machines' runs may share a name).
    fs::path normal = fs::path(run_dir).lexically_normal();
    if (normal.filename().empty()) normal = normal.parent_path();
    const std::string run = normal.string();
    for (const auto& a : e.algorithms) {
      std::string dirs;
      const std::string group = run + "/" + a.label;
      bool any = false;
      for (const auto& t : e.trials()) {
        if (t.algorithm != &a) continue;
        const std::string dir = trial_dir(run_dir, t.dir_name());
        TrialSummary s = read_trial_scores(dir, group, t.seed, e.evaluation.final_fraction);
        if (s.epochs == 0) continue;
        any = true;
        dirs += (dirs.empty() ? "" : ",") + dir;
        trials.push_back(std::move(s));
      }
      if (!any) continue;
      group_runs.push_back(run);
      group_algorithms.push_back(a.label);
      curves.push_back(group + "=" + dirs);
    }
    // The reference controllers once per distinct environment and test set.
    const std::string key = e.env_yaml + "|" + std::to_string(e.evaluation.test_seed) + "|" +
                            std::to_string(e.evaluation.test_episodes) + "|" + std::to_string(e.evaluation.seed) +
                            "|" + std::to_string(e.evaluation.episodes);
    if (reference_sets.insert(key).second) {
      auto env = e.make_env();
      const auto refs =
          evaluate_references(*env, evaluation_tasks(*env, e.evaluation.test_seed, e.evaluation.test_episodes),
                              e.evaluation.test_seed, evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes));
      references_md << "\nOn the tasks of " << run << " (" << e.evaluation.test_episodes << " test tasks, seed "
                    << e.evaluation.test_seed << "):\n\n" << reference_table_md(refs);
      std::string text = reference_csv(refs);
      std::istringstream lines(text);
      std::string line;
      std::getline(lines, line);
      if (reference_sets.size() == 1) references_csv << "run," << line << "\n";
      while (std::getline(lines, line)) references_csv << run << "," << line << "\n";
    }
  }
  SACHER_CHECK(!curves.empty(), "compare: no trial of these run folders has an evaluation yet");
  const ComparisonStats stats = compare_groups(trials, report_bootstrap());
  std::ostringstream csv, md;
  csv << "run,algorithm," << group_csv_header() << "\n";
  for (size_t g = 0; g < stats.groups.size(); ++g)
    csv << group_runs[g] << "," << group_algorithms[g] << "," << group_csv_row(stats.groups[g]) << "\n";
  md << "# Comparison\n\nPer run and algorithm (run/algorithm): held-out clean success of each trial's final "
        "policy on its run's test set first, then the curves on the fixed tasks (the mean over the last "
        "final_fraction of each trial's evaluations, then mean (min-max) over seeds).\n\n"
     << headline_table_md(stats);
  if (!stats.improvements.empty()) md << "\n## Probability of improvement\n\n" << improvement_table_md(stats);
  md << "\n" << interval_notes_md(stats) << "\n## Reference controllers (no learning)\n" << references_md.str();
  core::write_file_atomic(out_dir + "/comparison.csv", csv.str());
  core::write_file_atomic(out_dir + "/comparison.md", md.str());
  core::write_file_atomic(out_dir + "/reference.csv", references_csv.str());
  core::write_file_atomic(out_dir + "/improvement.csv", improvement_csv(stats));
  core::write_file_atomic(out_dir + "/profile.csv", profile_csv(stats));
  if (plots) {
    std::vector<std::string> args = {"--out", out_dir + "/success_rate", "--table",
                                     out_dir + "/milestones.md", "--svg"};
    args.insert(args.end(), curves.begin(), curves.end());
    run_script("study.py", args);
    run_script("plot_report.py", {"--profile", out_dir + "/profile.csv", "--out-dir", out_dir});
  }
}

}  // namespace sacher::experiments
