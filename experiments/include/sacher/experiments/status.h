#pragma once
// status.yaml of a trial: what a progress view (local or Slurm) reads without touching the
// trial's process. Written atomically by the trial.
#include <cmath>
#include <string>

#include "sacher/envs/goal_env.h"

namespace sacher::experiments {

/// The state of one trial as its status.yaml records it.
struct TrialStatus {
  std::string state = "pending";  ///< pending | running | interrupted | done | failed
  int epoch = 0;                  ///< epochs completed
  int epochs = 0;                 ///< epochs planned
  double eval_success = 0;        ///< the latest evaluation
  double eval_return = NAN;       ///< its mean return (NaN in files of earlier builds)
  double wall_time_s = 0;         ///< training time so far
  double eta_s = 0;               ///< estimated time left
  std::string error;              ///< why it failed
  std::string heldout_error;      ///< why the held-out evaluation failed (the curve stands)
  long pid = 0;                   ///< the trial process, while running
  std::string host;               ///< where it runs
  double heartbeat = 0;           ///< when the running trial last wrote this file (Unix time [s])
};

/// Exit status of a trial (and of `sacher run`) stopped by SIGTERM, SIGINT or SIGUSR1 after
/// keeping its checkpoint: EX_TEMPFAIL, "try again" (`--resume` continues it).
inline constexpr int kInterruptedExit = 75;

/// The state to show for `s`: "running" only while the trial's process lives; a running trial
/// whose process is gone (same host) or whose heartbeat is older than its stale limit (another
/// host: 3 epochs' time, at least 10 minutes) is "dead".
std::string shown_state(const TrialStatus& s);
/// This machine's host name.
std::string host_name();
/// The current Unix time [s].
double unix_time();

/// The latest evaluation as the progress views show it: "eval success  83.0 %", or for an env
/// ranked by return "eval return  -145.6".
std::string eval_cell(const TrialStatus& s, envs::Headline headline);

/// Writes `<trial_dir>/status.yaml` atomically.
void write_status(const std::string& trial_dir, const TrialStatus& status);
/// Reads `<trial_dir>/status.yaml`; a missing file reads as "pending".
TrialStatus read_status(const std::string& trial_dir);

}  // namespace sacher::experiments
