#pragma once
// The `eval` and `track` commands on a policy file: the same code for the command line and the
// Python package's sacher.eval. Each reads the env (and tracking) mapping of the config the
// policy came from (the nearest config.yaml above it, or the one given), strictly, prints what
// the command prints and writes the files asked for.
#include <cstdint>
#include <string>
#include <vector>

namespace sacher::experiments {

/// Which tasks `eval` flies.
enum class EvalTasks {
  kDrawn,       ///< `episodes` tasks drawn from `seed`
  kValidation,  ///< the config's validation set (evaluation.validation_seed, _episodes)
  kTestSplit,   ///< the config's test split (evaluation.test_split_seed, _episodes)
};

/// What `sacher eval` was asked.
struct EvalRequest {
  std::string policy;                  ///< policy.pt
  std::string config;                  ///< config with the env; "": the nearest config.yaml
  std::vector<std::string> overrides;  ///< "env.key=value"
  int episodes = 1000;
  uint64_t seed = 0;
  EvalTasks tasks = EvalTasks::kDrawn;
  int first = 0;  ///< > 0: only the first `first` tasks of the validation set or test split
  std::string episodes_csv, paths_csv, summary_json;  ///< files to write ("": none)
};

/// Flies the policy once on each task and prints the figures (success, collision, clean
/// success, return, the forced collisions, the held-out line); writes the files asked for.
void eval_policy(EvalRequest r);

/// What `sacher track` was asked.
struct TrackRequest {
  std::string policy, config;
  std::vector<std::string> overrides;
  std::string start, goal;  ///< "x,y,psi" and "gx,gy"; both empty: a task drawn from `seed`
  uint64_t seed = 0;
  std::string out;  ///< folder of tracking.*; "": the policy's
  bool plots = true;
};

/// Flies the policy's path and the hexarotor along it (Fig. 4); prints the tracking table and
/// writes tracking.csv, .md (and the figure).
void track_policy(TrackRequest r);

}  // namespace sacher::experiments
