// sacher run: an experiment file's trials, then its report and tracking stage; and
// sacher run-trial, one trial of a prepared run folder (what run starts for each).
#include <filesystem>
#include <memory>

#include "commands.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/runner.h"

namespace sacher::cli {

void add_run(CLI::App& app, int& exit_code) {
  auto run = std::make_shared<experiments::RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run an experiment file: its trials, then the report");
  cmd->add_option("experiment", run->experiment, "experiment YAML (see experiments/)")->required();
  cmd->add_option("--set", run->overrides,
                  "override any key: --set env.goal_radius=0.5 (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--out", run->out,
                  "run folder: config.yaml, one folder per trial, then the report's tables and "
                  "figures (default runs/<name>)");
  cmd->add_flag("--resume", run->resume, "continue the run folder from each trial's checkpoint");
  cmd->add_flag("--force", run->force, "replace an existing run folder");
  cmd->add_option("--workers", run->workers,
                  "parallel local trials (default: runner.workers, 0 = cores)");
  cmd->add_option("--launcher", run->launcher, "local or slurm (default: runner.launcher)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_flag("--dry-run", run->dry_run, "with --launcher slurm: print the batch script only");
  cmd->add_option("--only", run->only,
                  "run only these algorithms' trials (labels, comma-separated); the others wait")
      ->delimiter(',');
  cmd->add_option("--seeds", run->seeds,
                  "run only these seeds' trials (comma-separated, of the file's seeds); the "
                  "others wait")
      ->delimiter(',');
  cmd->callback([run, &exit_code] {
    run->sacher_exe = std::filesystem::read_symlink("/proc/self/exe").string();
    // The stages in turn: trials, report, tracking (the last two on a local run only).
    const auto outcome = experiments::run_experiment(*run);
    if (outcome.trials_ran) {
      experiments::write_report(outcome.run_dir, {});
      experiments::track_best_policy(outcome.run_dir, "", true);
    }
    exit_code = outcome.exit_code;
  });
}

void add_run_trial(CLI::App& app, int& exit_code) {
  auto run_dir = std::make_shared<std::string>();
  auto trial = std::make_shared<int>(-1);
  auto* cmd =
      app.add_subcommand("run-trial", "Run one trial of a prepared run folder (used by run)");
  cmd->group("");
  cmd->add_option("run_dir", *run_dir)->required();
  cmd->add_option("--trial", *trial, "trial index")->required();
  cmd->callback(
      [run_dir, trial, &exit_code] { exit_code = experiments::run_trial(*run_dir, *trial); });
}

}  // namespace sacher::cli
