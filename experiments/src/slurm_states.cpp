// Trial states as Slurm knows them: a task killed by Slurm cannot write its own status.
#include "sacher/core/files.h"
#include "sacher/experiments/experiment_config.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/scores.h"
#include "sacher/experiments/slurm.h"

namespace sacher::experiments {

void reconcile_with_slurm(const std::string& run_dir, const ExperimentConfig& e,
                          std::vector<TrialScores>& trials) {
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
        trials[i].error = "the Slurm array task ended before the trial finished (see " +
                          run_folder::slurm_dir(run_dir) + "/" + job + "_" + std::to_string(i) +
                          ".out)";
      }
    }
  }
}

}  // namespace sacher::experiments
