#pragma once
// The experiment runner: prepares a run folder from an experiment file, runs its trials in
// parallel local processes (or submits them as a Slurm job array) and shows progress. A trial
// is run by `sacher run-trial <run_dir> --trial <i>`; a local run with one trial to run runs it
// in its own process instead (LibTorch is loaded once). The report and tracking stages that
// follow a local run are report.h's, called by `sacher run`.
#include <string>
#include <vector>

namespace sacher::experiments {

/// What `sacher run` was asked to do.
struct RunOptions {
  std::string experiment;              ///< the experiment YAML
  std::vector<std::string> overrides;  ///< "key.path=value"
  std::string out;                     ///< run folder; default runs/<name>
  bool resume = false;                 ///< continue an existing run folder
  bool force = false;                  ///< replace an existing run folder
  int workers = -1;                    ///< parallel local trials; -1: from the file
  std::string launcher;                ///< "local" or "slurm"; empty: from the file
  bool dry_run = false;                ///< slurm: print the batch script, submit nothing
  /// Run only these algorithms' trials (labels, e.g. "sac" or "sac+alpha_0.01"); empty: all.
  /// The run folder still holds every trial; the others wait for a later run.
  std::vector<std::string> only;
  /// Run only these seeds' trials (of the file's `seeds`); empty: all. As with `only`, the
  /// others wait: a long study can run a seed at a time where trials must fit a time slot.
  std::vector<uint64_t> seeds;
  std::string sacher_exe;  ///< this program, for the trial processes
};

/// What run_experiment did.
struct RunOutcome {
  int exit_code = 0;        ///< 0 when every trial finished (or the job array was submitted)
  std::string run_dir;      ///< the run folder
  bool trials_ran = false;  ///< the trials ran here (not submitted, not a dry run): report next
};

/// Runs an experiment's trials.
RunOutcome run_experiment(const RunOptions& options);
/// Runs trial `index` of the run folder `run_dir` (resuming from its checkpoint); returns
/// the exit code and records the outcome in the trial's status.yaml.
int run_trial(const std::string& run_dir, int index);
/// Prints each trial's state from the run folder (and the Slurm job's, if any); returns 0.
int show_status(const std::string& run_dir);

/// The folder of a trial inside a run folder.
std::string trial_dir(const std::string& run_dir, const std::string& trial_dir_name);
/// Sets torch's intra-op threads (one per trial by default).
void set_torch_threads(int threads);

}  // namespace sacher::experiments
