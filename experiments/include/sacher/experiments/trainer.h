#pragma once
// The trainer of one trial (paper Algorithm 1 structure): epochs x episodes x steps, the
// replay storage and sampler, gradient steps per episode or per env step after a warm-up,
// evaluation after every epoch on a fixed task set, progress.csv, atomic checkpoints of the
// whole training state every N epochs, and the TorchScript policy. A trial stopped at any
// point and run again continues from its last checkpoint and writes the same rows.
#include <spdlog/logger.h>

#include <csignal>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sacher/envs/goal_env.h"
#include "sacher/experiments/evaluation.h"
#include "sacher/experiments/experiment_config.h"

namespace sacher::experiments {

/// A trial stopped by a signal at a safe point; its checkpoint stands.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Trains one trial in `trial_dir` (created if needed), resuming from its checkpoint.
class Trainer {
 public:
  Trainer(const ExperimentConfig& experiment, const TrialSpec& trial, std::string trial_dir,
          std::shared_ptr<spdlog::logger> logger);
  ~Trainer();
  /// Runs the remaining epochs; throws Error (e.g. a non-finite loss) on failure, and
  /// Interrupted when `stop` (if set) reads a signal number: SIGUSR1 finishes the epoch and
  /// writes a checkpoint, SIGTERM and SIGINT abandon the epoch at the next episode's end and
  /// keep the last checkpoint. Either way --resume then writes the rows of a straight run.
  void run(const volatile std::sig_atomic_t* stop = nullptr);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace sacher::experiments
