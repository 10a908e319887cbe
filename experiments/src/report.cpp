#include "sacher/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sacher/agents/policy_file.h"
#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/experiments/runner.h"
#include "sacher/experiments/slurm.h"
#include "sacher/experiments/status.h"
#include "sacher/experiments/run_folder.h"

#ifndef SACHER_SOURCE_DIR
#define SACHER_SOURCE_DIR "."
#endif

namespace sacher::experiments {

namespace fs = std::filesystem;

namespace {

TrialSummary summarize_trial(const ExperimentConfig& e, const TrialSpec& t, const std::string& dir) {
  TrialSummary s;
  s.algorithm = t.algorithm->label;
  s.seed = t.seed;
  const TrialStatus st = read_status(dir);
  s.state = st.state;
  s.error = st.error;
  const std::string csv = run_folder::progress(dir);
  if (!core::path_exists(csv)) return s;
  const core::CsvTable table = core::read_csv(csv);
  s.epochs = static_cast<int>(table.rows.size());
  if (table.rows.empty()) return s;
  // "Final" figures: the mean over the last final_fraction of the epochs run.
  const int tail = std::max(1, static_cast<int>(std::ceil(e.evaluation.final_fraction * s.epochs)));
  const size_t succ = table.column("eval_success"), coll = table.column("eval_collision"),
               clean = table.column("eval_clean_success");
  for (int i = s.epochs - tail; i < s.epochs; ++i) {
    s.final_success += table.rows[i][succ] / tail;
    s.final_collision += table.rows[i][coll] / tail;
    s.final_clean_success += table.rows[i][clean] / tail;
  }
  const auto& last = table.rows.back();
  s.wall_time_s = last[table.column("wall_time_s")];
  s.env_steps = last[table.column("env_steps")];
  s.updates = last[table.column("updates")];
  return s;
}

// Per-algorithm figures over its seeds (the trials that have evaluations); NaN success when none.
struct SeedAggregate {
  size_t seeds = 0;
  int epochs = 0;
  double mean = 0, lo = 1, hi = 0, collision = 0, clean = 0, wall = 0, steps = 0, updates = 0;
};

SeedAggregate aggregate(const std::vector<const TrialSummary*>& trials) {
  SeedAggregate g;
  g.seeds = trials.size();
  for (const auto* t : trials) {
    const double n = static_cast<double>(trials.size());
    g.mean += t->final_success / n;
    g.lo = std::min(g.lo, t->final_success);
    g.hi = std::max(g.hi, t->final_success);
    g.collision += t->final_collision / n;
    g.clean += t->final_clean_success / n;
    g.wall += t->wall_time_s / n;
    g.steps += t->env_steps / n;
    g.updates += t->updates / n;
    g.epochs = std::max(g.epochs, t->epochs);
  }
  if (trials.empty()) g.lo = g.hi = g.mean = std::nan("");
  return g;
}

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
  out << " A collision is forced from the start in " << forced << " of them (the UAV starts too close to "
      << "an obstacle, heading for it, to turn away), so clean success can reach at most "
      << pct(1.0 - static_cast<double>(forced) / tasks.size()) << " %.";
  return out.str();
}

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

std::vector<TrialSummary> write_report(const std::string& run_dir, const ReportOptions& options) {
  const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
  const std::string out = options.out_dir.empty() ? run_dir : options.out_dir;
  core::make_dirs(out);
  std::vector<TrialSummary> trials;
  for (const auto& t : e.trials()) trials.push_back(summarize_trial(e, t, trial_dir(run_dir, t.dir_name())));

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

  // summary.csv / summary.md: per algorithm over its seeds.
  std::ostringstream csv, md;
  csv << "algorithm,seeds,failed,epochs,final_success_mean,final_success_min,final_success_max,"
         "collision_mean,clean_success_mean,wall_time_s_mean,env_steps_mean,updates_mean\n";
  md << "# " << e.name << "\n\nFinal evaluation success: mean over the last "
     << pct(e.evaluation.final_fraction) << " % of epochs of each trial, on " << e.evaluation.episodes
     << " fixed evaluation episodes (seed " << e.evaluation.seed << ")." << forced_collision_note(e) << "\n\n"
     << "| algorithm | seeds | success mean % | min % | max % | collision % | clean success % | wall time "
        "[s] | env steps | updates |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : e.algorithms) {
    std::vector<const TrialSummary*> ok;
    int failed = 0;
    for (const auto& t : trials)
      if (t.algorithm == a.label) {
        if (t.state == "failed") ++failed;
        if (t.epochs > 0) ok.push_back(&t);
      }
    const SeedAggregate g = aggregate(ok);
    csv << a.label << "," << ok.size() << "," << failed << "," << g.epochs << ","
        << core::format_number(g.mean) << "," << core::format_number(g.lo) << ","
        << core::format_number(g.hi) << "," << core::format_number(g.collision) << ","
        << core::format_number(g.clean) << "," << core::format_number(g.wall) << ","
        << core::format_number(g.steps) << "," << core::format_number(g.updates) << "\n";
    md << "| " << a.label << " | " << ok.size() << (failed ? " (" + std::to_string(failed) + " failed)" : "")
       << " | " << pct(g.mean) << " | " << pct(g.lo) << " | " << pct(g.hi) << " | " << pct(g.collision)
       << " | " << pct(g.clean) << " | " << core::format_number(std::round(g.wall)) << " | "
       << core::format_number(std::round(g.steps)) << " | " << core::format_number(std::round(g.updates))
       << " |\n";
  }
  md << "\n## Trials\n\n| trial | state | epochs | final success % | collision % | wall time [s] |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& t : trials)
    md << "| " << t.algorithm << "/seed_" << t.seed << " | " << t.state << " | " << t.epochs << " | "
       << pct(t.final_success) << " | " << pct(t.final_collision) << " | "
       << core::format_number(std::round(t.wall_time_s)) << " |\n";
  bool any_failed = false;
  for (const auto& t : trials)
    if (t.state == "failed") {
      if (!any_failed) md << "\n## Failed trials\n\n";
      any_failed = true;
      md << "- " << t.algorithm << "/seed_" << t.seed << ": " << t.error << "\n";
    }

  // The best trial of the chosen algorithm hands its policy on.
  const TrialSummary* best = nullptr;
  for (const auto& t : trials) {
    const std::string policy = run_folder::policy(run_folder::trial(run_dir, run_folder::trial_name(t.algorithm, t.seed)));
    if (t.algorithm != e.report.best_algorithm || t.epochs == 0 || !core::path_exists(policy)) continue;
    if (!best || t.final_success > best->final_success) best = &t;
  }
  const bool plots = options.plots && e.report.plots;
  if (best) {
    const std::string from = run_folder::policy(trial_dir(run_dir, run_folder::trial_name(best->algorithm, best->seed)));
    core::write_file_atomic(run_folder::best_policy(out), core::read_file(from));
    md << "\nBest policy: " << best->algorithm << "/seed_" << best->seed << " (final success "
       << pct(best->final_success) << " %), copied to best_policy.pt.\n";
    auto env = e.make_env();
    const auto tasks = evaluation_tasks(*env, e.evaluation.seed, std::max(e.report.paths, 0));
    std::vector<RolloutPath> paths;
    evaluate(*env, tasks, load_policy_fn(run_folder::best_policy(out), env->spec()), &paths);
    write_paths_csv(run_folder::paths_csv(out), paths, env->layout());
    write_layout(out, env->layout());
  }
  core::write_file_atomic(run_folder::summary_csv(out), csv.str());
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
  std::ostringstream csv, md;
  csv << "run,algorithm,seeds,epochs,final_success_mean,final_success_min,final_success_max,"
         "collision_mean,clean_success_mean,wall_time_s_mean,env_steps_mean\n";
  md << "# Comparison\n\nFinal evaluation success: per run, the mean over the last final_fraction "
        "of each trial's epochs, then over its seeds.\n\n"
        "| run | algorithm | seeds | success mean % | min % | max % | collision % | clean success % "
        "| wall time per trial [s] | env steps per trial |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> curves;  // LABEL=TRIAL_DIR,... for scripts/study.py
  for (const std::string& run_dir : run_dirs) {
    SACHER_CHECK(core::path_exists(run_folder::config(run_dir)),
                 run_dir << ": not a run folder (no config.yaml)");
    const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
    // Runs are named by their folder as given (two machines' runs may share a name).
    fs::path normal = fs::path(run_dir).lexically_normal();
    if (normal.filename().empty()) normal = normal.parent_path();
    const std::string run = normal.string();
    std::vector<TrialSummary> summaries;
    for (const auto& t : e.trials()) summaries.push_back(summarize_trial(e, t, trial_dir(run_dir, t.dir_name())));
    for (const auto& a : e.algorithms) {
      std::vector<const TrialSummary*> done;
      std::string dirs;
      for (const auto& t : e.trials()) {
        const TrialSummary& s = summaries[t.index];
        if (t.algorithm != &a || s.epochs == 0) continue;
        done.push_back(&s);
        dirs += (dirs.empty() ? "" : ",") + trial_dir(run_dir, t.dir_name());
      }
      if (done.empty()) continue;
      const SeedAggregate g = aggregate(done);
      csv << run << "," << a.label << "," << g.seeds << "," << g.epochs << ","
          << core::format_number(g.mean) << "," << core::format_number(g.lo) << ","
          << core::format_number(g.hi) << "," << core::format_number(g.collision) << ","
          << core::format_number(g.clean) << "," << core::format_number(g.wall) << ","
          << core::format_number(g.steps) << "\n";
      md << "| " << run << " | " << a.label << " | " << g.seeds << " | " << pct(g.mean) << " | "
         << pct(g.lo) << " | " << pct(g.hi) << " | " << pct(g.collision) << " | " << pct(g.clean)
         << " | " << core::format_number(std::round(g.wall)) << " | "
         << core::format_number(std::round(g.steps)) << " |\n";
      curves.push_back(run + "/" + a.label + "=" + dirs);
    }
  }
  SACHER_CHECK(!curves.empty(), "compare: no trial of these run folders has an evaluation yet");
  core::write_file_atomic(out_dir + "/comparison.csv", csv.str());
  core::write_file_atomic(out_dir + "/comparison.md", md.str());
  if (plots) {
    std::vector<std::string> args = {"--out", out_dir + "/success_rate", "--table",
                                     out_dir + "/milestones.md", "--svg"};
    args.insert(args.end(), curves.begin(), curves.end());
    run_script("study.py", args);
  }
}

}  // namespace sacher::experiments
