#pragma once
// status.yaml of a trial: what a progress view (local or Slurm) reads without touching the
// trial's process. Written atomically by the trial.
#include <string>

namespace sacher::experiments {

/// The state of one trial as its status.yaml records it.
struct TrialStatus {
  std::string state = "pending";  ///< pending | running | done | failed
  int epoch = 0;                  ///< epochs completed
  int epochs = 0;                 ///< epochs planned
  double eval_success = 0;        ///< the latest evaluation
  double wall_time_s = 0;         ///< training time so far
  double eta_s = 0;               ///< estimated time left
  std::string error;              ///< why it failed
  std::string heldout_error;      ///< why the held-out evaluation failed (the curve stands)
};

/// Writes `<trial_dir>/status.yaml` atomically.
void write_status(const std::string& trial_dir, const TrialStatus& status);
/// Reads `<trial_dir>/status.yaml`; a missing file reads as "pending".
TrialStatus read_status(const std::string& trial_dir);

}  // namespace sacher::experiments
