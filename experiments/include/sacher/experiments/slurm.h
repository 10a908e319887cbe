#pragma once
// Slurm launcher: the trials of a prepared run folder as one Slurm job array, one array task
// per trial, each task running `sacher run-trial <run_dir> --trial $SLURM_ARRAY_TASK_ID`.
// Files: <run_dir>/slurm/job.sh (the batch script), <run_dir>/slurm/job_id (sbatch's job id),
// <run_dir>/slurm/<job>_<task>.out (each task's stdout and stderr).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sacher/core/config.h"

namespace sacher::experiments {

/// Slurm settings of an experiment (the `launcher.slurm` mapping of the experiment file).
struct SlurmOptions {
  int cpus_per_task = 1;                 ///< --cpus-per-task of each array task
  std::string mem = "2G";                ///< --mem of each task: digits and an optional K/M/G/T
  std::string time = "24:00:00";         ///< --time of each task: minutes, [D-]HH:MM:SS, D-HH, ...
  std::string partition;                 ///< --partition; the line is left out when empty
  std::string account;                   ///< --account; the line is left out when empty
  std::vector<std::string> extra_lines;  ///< lines copied verbatim after the #SBATCH lines
  std::string sbatch = "sbatch";         ///< sbatch command: a name looked up on PATH, or a path
  std::string job_name;                  ///< --job-name; "sacher-<run folder name>" when empty
  /// Seconds before the time limit at which Slurm sends SIGUSR1 (--signal=B:USR1@<s>): the
  /// trial finishes its epoch, writes a checkpoint and stops (exit 75), and the task requeues
  /// itself to continue; 0 = no warning signal (a task cut by the limit is resubmitted by hand).
  int signal_lead = 120;
  /// Requeues one array task may do (SLURM_RESTART_COUNT below it): a cap for a trial that
  /// never gets further.
  int max_requeues = 20;
};

/// The seconds of a Slurm time limit ("30", "1:00:00", "2-12", ...); nullopt for INFINITE.
std::optional<long> slurm_time_seconds(const std::string& time);

/// Reads SlurmOptions from `node`, the `launcher.slurm` mapping (the caller calls finish()).
SlurmOptions load_slurm_options(core::Config& node);

/// Slurm --array text for trial indices, ranges merged: {0, 1, 2, 5, 7, 8} -> "0-2,5,7-8".
std::string array_spec(const std::vector<int>& trials);

/// Quotes `text` for bash with single quotes: a b's -> 'a b'\''s'.
std::string shell_quote(const std::string& text);

/// The bash batch script of a job array over trials 0..n_trials-1 of `run_dir`.
std::string make_batch_script(const SlurmOptions& options, const std::string& sacher_exe,
                              const std::string& run_dir, int n_trials, int threads_per_trial);
/// Same over the given trial indices only (e.g. the unfinished ones of a resumed run).
std::string make_batch_script(const SlurmOptions& options, const std::string& sacher_exe,
                              const std::string& run_dir, const std::vector<int>& trials,
                              int threads_per_trial);

/// Runs `<options.sbatch> --parsable <script_path>` and returns the job id; throws Error when
/// sbatch is missing or refuses the job (with sbatch's stderr and exit status).
std::string submit_batch_script(const SlurmOptions& options, const std::string& script_path);

/// Writes <run_dir>/slurm/job.sh, submits it and writes <run_dir>/slurm/job_id; returns the job
/// id. With `dry_run`, prints the script to `out` and writes and submits nothing (returns "").
std::string launch_slurm(const SlurmOptions& options, const std::string& sacher_exe,
                         const std::string& run_dir, int n_trials, int threads_per_trial,
                         bool dry_run, std::ostream& out);
/// Same over the given trial indices only.
std::string launch_slurm(const SlurmOptions& options, const std::string& sacher_exe,
                         const std::string& run_dir, const std::vector<int>& trials,
                         int threads_per_trial, bool dry_run, std::ostream& out);

/// The job id written by launch_slurm into <run_dir>/slurm/job_id; throws Error when absent.
std::string read_slurm_job_id(const std::string& run_dir);

/// One array task as squeue shows it: task "1234_5", state "RUNNING".
struct SlurmTaskState {
  std::string task;
  std::string state;
};

/// Pending and running tasks of `job_id` from `squeue -h -r --jobs=<id> -o '%i %T'` (squeue
/// taken from beside options.sbatch when that is a path); empty when the job has finished;
/// nullopt when squeue is missing or fails.
std::optional<std::vector<SlurmTaskState>> squeue_states(const SlurmOptions& options,
                                                         const std::string& job_id);

/// Task counts per state in order of first appearance: "2 RUNNING, 10 PENDING".
std::string summarize_states(const std::vector<SlurmTaskState>& tasks);

}  // namespace sacher::experiments
