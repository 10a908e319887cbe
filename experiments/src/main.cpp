// The `sacher` command: run experiments, report them, evaluate and track policies.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/policy_commands.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/runner.h"

namespace fs = std::filesystem;
using namespace sacher;

int main(int argc, char** argv) {
  CLI::App app{
      "sacher: goal-conditioned off-policy RL (SAC, DDPG, TD3, with or without HER) for the UAV\n"
      "landing task of Lee & Moon (SACHER), with a tilted-hexarotor tracking stage.\n\n"
      "  sacher run experiments/smoke.yaml              train every algorithm x seed, then report\n"
      "  sacher run experiments/reduced.yaml --set train.epochs=5 --out runs/try\n"
      "  sacher run ... --resume                        continue an interrupted run\n"
      "  sacher run ... --launcher slurm [--dry-run]    the same trials as a Slurm job array\n"
      "  sacher status runs/reduced                     follow a run (local or Slurm)\n"
      "  sacher report runs/reduced                     tables and figures again\n"
      "  sacher compare runs/paper runs/tuned --out runs/cmp   runs side by side\n"
      "  sacher eval runs/reduced/best_policy.pt --episodes 1000\n"
      "  sacher eval runs/reduced/sacher/seed_0/policy.pt --test-set   the validation tasks of "
      "its run\n"
      "  sacher config experiments/comparison/tuning.yaml   a file resolved, variants expanded\n"
      "  sacher track runs/reduced/best_policy.pt --seed 3\n"};
  app.require_subcommand(1);

  sacher::experiments::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run an experiment file: its trials, then the report");
  run_cmd->add_option("experiment", run.experiment, "experiment YAML (see experiments/)")
      ->required();
  run_cmd
      ->add_option("--set", run.overrides,
                   "override any key: --set env.goal_radius=0.5 (repeatable)")
      ->allow_extra_args(false);
  run_cmd->add_option("--out", run.out,
                      "run folder: config.yaml, one folder per trial, then the report's tables and "
                      "figures (default runs/<name>)");
  run_cmd->add_flag("--resume", run.resume, "continue the run folder from each trial's checkpoint");
  run_cmd->add_flag("--force", run.force, "replace an existing run folder");
  run_cmd->add_option("--workers", run.workers,
                      "parallel local trials (default: runner.workers, 0 = cores)");
  run_cmd->add_option("--launcher", run.launcher, "local or slurm (default: runner.launcher)")
      ->check(CLI::IsMember({"local", "slurm"}));
  run_cmd->add_flag("--dry-run", run.dry_run, "with --launcher slurm: print the batch script only");
  run_cmd
      ->add_option("--only", run.only,
                   "run only these algorithms' trials (labels, comma-separated); the others wait")
      ->delimiter(',');

  std::string config_file;
  std::vector<std::string> config_overrides;
  auto* config_cmd =
      app.add_subcommand("config",
                         "Print an experiment file resolved: every default written out, "
                         "variants expanded (what run saves as config.yaml)");
  config_cmd
      ->add_option("experiment", config_file, "experiment YAML, or a run folder's config.yaml")
      ->required();
  config_cmd->add_option("--set", config_overrides, "override any key (repeatable)")
      ->allow_extra_args(false);

  std::string run_dir;
  int trial = -1;
  auto* trial_cmd =
      app.add_subcommand("run-trial", "Run one trial of a prepared run folder (used by run)");
  trial_cmd->group("");
  trial_cmd->add_option("run_dir", run_dir)->required();
  trial_cmd->add_option("--trial", trial, "trial index")->required();

  auto* status_cmd =
      app.add_subcommand("status", "Show the trials of a run folder (and its Slurm job)");
  status_cmd->add_option("run_dir", run_dir, "run folder")->required();

  bool no_plots = false, no_tracking = false;
  auto* report_cmd =
      app.add_subcommand("report", "Write summary, best policy and figures of a run folder");
  report_cmd->add_option("run_dir", run_dir, "run folder")->required();
  report_cmd->add_flag("--no-plots", no_plots, "tables only");
  report_cmd->add_flag("--no-tracking", no_tracking, "skip the tracking stage");
  bool report_test_split = false;
  report_cmd->add_flag("--test-split", report_test_split,
                       "fly each finished trial's final policy on the test split "
                       "(evaluation.test_split_seed, test_split_episodes) where it lacks "
                       "test_split.csv, and write the test-split tables");
  std::string report_out;
  report_cmd->add_option("--out", report_out,
                         "folder for summary.csv/.md, best_policy.pt, paths.csv, the figures and "
                         "tracking.* (default: the run folder)");

  std::vector<std::string> compare_dirs;
  std::string compare_out, paired_split = "validation", paired_algorithm = "sacher";
  bool paired = false;
  auto* compare_cmd = app.add_subcommand(
      "compare",
      "Compare run folders: one Fig. 2-style figure and one table over all of them; or, with "
      "--paired, pairs of them task by task");
  compare_cmd
      ->add_option("run_dirs", compare_dirs,
                   "run folders (with --paired: RUN[:ALGORITHM] in pairs)")
      ->required();
  compare_cmd->add_option("--out", compare_out,
                          "folder for comparison.csv/.md, milestones.md and success_rate.png/.svg "
                          "(with --paired: write paired.md there)");
  compare_cmd->add_flag("--no-plots", no_plots, "tables only");
  compare_cmd->add_flag("--paired", paired,
                        "pairs A B [C D ...]: final policies task by task on the unforced tasks, "
                        "per seed and pooled, exact sign test; several pairs Holm-adjusted");
  compare_cmd->add_option("--split", paired_split, "with --paired: validation (default) or test")
      ->check(CLI::IsMember({"validation", "test"}));
  compare_cmd->add_option(
      "--algorithm", paired_algorithm,
      "with --paired: the algorithm of a side without :ALGORITHM (default sacher)");

  std::string policy, config;
  int episodes = 1000;
  uint64_t seed = 0;
  std::vector<std::string> overrides;
  auto* eval_cmd = app.add_subcommand("eval", "Evaluate a TorchScript policy on fresh tasks");
  eval_cmd->add_option("policy", policy, "policy.pt")->required()->check(CLI::ExistingFile);
  eval_cmd->add_option("--config", config, "config with the env (default: nearest config.yaml)");
  eval_cmd->add_option("--episodes", episodes, "episodes (default 1000)")
      ->check(CLI::PositiveNumber);
  eval_cmd->add_option("--seed", seed, "task seed (default 0)");
  eval_cmd->add_option("--set", overrides, "override env keys: --set env.success_mode=touchdown")
      ->allow_extra_args(false);
  bool test_set = false, test_split = false;
  eval_cmd->add_flag("--test-set,--validation-set", test_set,
                     "the validation tasks of the config (evaluation.validation_seed, "
                     "validation_episodes), as the trials' heldout.csv; --episodes and --seed then "
                     "come from the config");
  eval_cmd->add_flag("--test-split", test_split,
                     "the test split of the config (evaluation.test_split_seed, "
                     "test_split_episodes), as the trials' test_split.csv");
  std::string episodes_csv, paths_csv, summary_json;
  eval_cmd->add_option("--json", summary_json,
                       "write the figures printed (success, collision, clean success, return, "
                       "final distance, length, forced share) as a JSON object");
  eval_cmd->add_option(
      "--episodes-csv", episodes_csv,
      "write one row per episode: task, success, collision, collision_forced, length, return");
  eval_cmd->add_option("--paths-csv", paths_csv,
                       "write every step of every episode (path, step, x, y, z, psi, goal, "
                       "success, collision), as the report's paths.csv");

  std::string start, goal, out;
  bool plots = true;
  auto* track_cmd =
      app.add_subcommand("track", "Fly a policy's path with the tilted hexarotor (Fig. 4)");
  track_cmd->add_option("policy", policy, "policy.pt")->required()->check(CLI::ExistingFile);
  track_cmd->add_option("--config", config,
                        "config with env and tracking (default: nearest config.yaml)");
  track_cmd->add_option("--start", start, "x,y,psi of the start (default: drawn from --seed)");
  track_cmd->add_option("--goal", goal, "gx,gy of the goal (with --start)");
  track_cmd->add_option("--seed", seed, "seed of the drawn start/goal (default 0)");
  track_cmd->add_option("--out", out,
                        "folder for tracking.csv, tracking.md and tracking.png/.svg (default: the "
                        "policy's folder)");
  track_cmd->add_option("--set", overrides, "override keys: --set tracking.robust=true")
      ->allow_extra_args(false);
  track_cmd->add_flag("!--no-plots", plots, "tables only");

  CLI11_PARSE(app, argc, argv);

  try {
    run.sacher_exe = fs::read_symlink("/proc/self/exe").string();
    if (*run_cmd) {
      // The stages in turn: trials, report, tracking (the last two on a local run only).
      const auto outcome = sacher::experiments::run_experiment(run);
      if (outcome.trials_ran) {
        sacher::experiments::write_report(outcome.run_dir, {});
        sacher::experiments::track_best_policy(outcome.run_dir, "", true);
      }
      return outcome.exit_code;
    }
    if (*trial_cmd) return sacher::experiments::run_trial(run_dir, trial);
    if (*config_cmd) {
      std::cout
          << sacher::experiments::load_experiment(config_file, config_overrides).resolved_yaml;
      return 0;
    }
    if (*status_cmd) return sacher::experiments::show_status(run_dir);
    if (*report_cmd) {
      sacher::experiments::write_report(run_dir, {!no_plots, report_out, report_test_split});
      if (!no_tracking) sacher::experiments::track_best_policy(run_dir, report_out, !no_plots);
      std::cout << core::read_file(
          sacher::experiments::run_folder::summary_md(report_out.empty() ? run_dir : report_out));
      return 0;
    }
    if (*compare_cmd) {
      if (paired) {
        SACHER_CHECK(compare_dirs.size() % 2 == 0,
                     "compare --paired: give the run folders in pairs (A B [C D ...]), got "
                         << compare_dirs.size());
        std::vector<std::pair<sacher::experiments::PairedSide, sacher::experiments::PairedSide>>
            pairs;
        for (size_t i = 0; i < compare_dirs.size(); i += 2)
          pairs.emplace_back(
              sacher::experiments::parse_paired_side(compare_dirs[i], paired_algorithm),
              sacher::experiments::parse_paired_side(compare_dirs[i + 1], paired_algorithm));
        const std::string md = sacher::experiments::paired_comparison(pairs, paired_split);
        std::cout << md;
        if (!compare_out.empty()) {
          core::make_dirs(compare_out);
          core::write_file_atomic(compare_out + "/paired.md", md);
          std::printf("wrote %s/paired.md\n", compare_out.c_str());
        }
        return 0;
      }
      SACHER_CHECK(!compare_out.empty(), "compare: --out is required (a folder for the tables)");
      for (const auto& dir : compare_dirs)
        SACHER_CHECK(fs::is_directory(dir), "compare: " << dir << ": no such folder");
      sacher::experiments::compare_runs(compare_dirs, compare_out, !no_plots);
      std::cout << core::read_file(compare_out + "/comparison.md");
      if (!no_plots) std::cout << "\n" << core::read_file(compare_out + "/milestones.md");
      std::printf("wrote %s/comparison.csv, comparison.md%s\n", compare_out.c_str(),
                  no_plots ? "" : ", milestones.md, success_rate.png/.svg");
      return 0;
    }
    if (*eval_cmd) {
      SACHER_CHECK(!(test_set && test_split), "eval: give --test-set or --test-split, not both");
      sacher::experiments::EvalRequest r;
      r.policy = policy;
      r.config = config;
      r.overrides = overrides;
      r.episodes = episodes;
      r.seed = seed;
      r.tasks = test_set     ? sacher::experiments::EvalTasks::kValidation
                : test_split ? sacher::experiments::EvalTasks::kTestSplit
                             : sacher::experiments::EvalTasks::kDrawn;
      r.episodes_csv = episodes_csv;
      r.paths_csv = paths_csv;
      r.summary_json = summary_json;
      sacher::experiments::eval_policy(r);
      return 0;
    }
    if (*track_cmd) {
      sacher::experiments::track_policy({policy, config, overrides, start, goal, seed, out, plots});
      return 0;
    }
  } catch (const core::Error& e) {
    std::fprintf(stderr, "sacher: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacher: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
