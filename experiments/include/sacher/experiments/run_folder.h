#pragma once
// The layout of a run folder, in one place. Every stage (run, trial, report, tracking,
// compare, status, Slurm) finds its files through these names:
//
//   <run>/config.yaml                 the resolved experiment (resume checks it)
//   <run>/<algorithm>/seed_<s>/       one trial: config.yaml, status.yaml, progress.csv,
//                                     policy.pt, train.log, console.log, checkpoint/, tb/
//   <out>/summary.csv, summary.md, best_policy.pt, paths.csv, obstacles.csv, arena.csv,
//   <out>/tracking.csv/.md/.png       the report and tracking stages (out = the run folder
//                                     unless --out names another)
//   <run>/slurm/job_id, <job>_<task>.out
#include <cstdint>
#include <string>

namespace sacher::experiments::run_folder {

inline std::string config(const std::string& run_dir) { return run_dir + "/config.yaml"; }
/// A trial's name inside the run folder: "<algorithm label>/seed_<seed>".
inline std::string trial_name(const std::string& algorithm, uint64_t seed) {
  return algorithm + "/seed_" + std::to_string(seed);
}
/// A trial's folder.
inline std::string trial(const std::string& run_dir, const std::string& trial_name) {
  return run_dir + "/" + trial_name;
}
inline std::string trial_config(const std::string& trial_dir) { return trial_dir + "/config.yaml"; }
inline std::string status(const std::string& trial_dir) { return trial_dir + "/status.yaml"; }
inline std::string progress(const std::string& trial_dir) { return trial_dir + "/progress.csv"; }
inline std::string policy(const std::string& trial_dir) { return trial_dir + "/policy.pt"; }
inline std::string train_log(const std::string& trial_dir) { return trial_dir + "/train.log"; }
inline std::string console_log(const std::string& trial_dir) { return trial_dir + "/console.log"; }
inline std::string checkpoints(const std::string& trial_dir) { return trial_dir + "/checkpoint"; }
inline std::string tensorboard(const std::string& trial_dir) { return trial_dir + "/tb"; }

inline std::string summary_csv(const std::string& out_dir) { return out_dir + "/summary.csv"; }
inline std::string summary_md(const std::string& out_dir) { return out_dir + "/summary.md"; }
inline std::string best_policy(const std::string& out_dir) { return out_dir + "/best_policy.pt"; }
inline std::string paths_csv(const std::string& out_dir) { return out_dir + "/paths.csv"; }
inline std::string obstacles_csv(const std::string& out_dir) { return out_dir + "/obstacles.csv"; }
inline std::string arena_csv(const std::string& out_dir) { return out_dir + "/arena.csv"; }
/// The tracking stage's files: <out>/tracking.csv, .md, .png, .svg.
inline std::string tracking_prefix(const std::string& out_dir) { return out_dir + "/tracking"; }

inline std::string slurm_dir(const std::string& run_dir) { return run_dir + "/slurm"; }
inline std::string slurm_job_id(const std::string& run_dir) {
  return slurm_dir(run_dir) + "/job_id";
}

}  // namespace sacher::experiments::run_folder
