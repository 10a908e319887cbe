#pragma once
// A trial's checkpoints (torch-free): <trial>/checkpoint/epoch_N folders, each staged in
// epoch_N.tmp and committed by rewriting the `latest` pointer atomically, so a kill at any
// moment leaves the previous checkpoint standing; older folders are removed after the commit.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

namespace sacher::experiments {

/// The trainer's counters and random states as a checkpoint stores them (trainer.yaml).
struct TrialCounters {
  int epoch = 0;             ///< epochs completed
  int64_t env_steps = 0;     ///< env steps taken
  int64_t episodes = 0;      ///< training episodes run
  int64_t updates = 0;       ///< the agent's update count (for reading; the agent stores its own)
  double wall_time_s = 0;    ///< training seconds so far
  int epochs_planned = 0;    ///< train.epochs when written (0: a checkpoint from before the key)
  size_t progress_rows = 0;  ///< rows of progress.csv that belong to this checkpoint
  std::string env_rng, sampler_rng, warmup_rng;  ///< the random streams' states
};

class TrialCheckpoints {
 public:
  /// `root`: the trial's checkpoint folder (run_folder::checkpoints).
  explicit TrialCheckpoints(std::string root) : root_(std::move(root)) {}

  /// Writes the checkpoint of `counters.epoch`: `write_parts(folder)` saves the agent's and
  /// the replay storage's files into the staging folder, then trainer.yaml; then commits it.
  void save(const TrialCounters& counters,
            const std::function<void(const std::string& folder)>& write_parts) const;
  /// The committed checkpoint's folder, "" when there is none. Removes the epoch_N.tmp
  /// folders a kill left half-written first (the committed one is untouched).
  std::string latest() const;
  /// The counters of checkpoint folder `folder` (Error naming its trainer.yaml when malformed).
  static TrialCounters read_counters(const std::string& folder);

 private:
  std::string root_;
};

}  // namespace sacher::experiments
