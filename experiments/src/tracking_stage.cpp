// The tracking stage (Fig. 4): the best policy's path flown with the tilted hexarotor.
#include <cstdio>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::experiments {

std::string run_tracking(const RolloutPath& path, double dt, const std::string& tracking_yaml,
                         const std::string& out_prefix, bool plots) {
  auto node = core::Config::from_string(tracking_yaml, "tracking");
  node.get("enabled", false);
  node.get("path", 0);
  const control::TrackingConfig cfg = control::load_tracking_config(node);
  node.finish();
  std::vector<control::PathSample> samples;
  for (size_t k = 0; k < path.states.size(); ++k) {
    const auto& s = path.states[k];
    samples.push_back({k * dt, s[0], s[1], s[2], s[3]});
  }
  const control::TrackingResult result = control::track_path(samples, cfg);
  control::write_tracking_csv(out_prefix + ".csv", result);
  control::write_tracking_md(out_prefix + ".md", result);
  std::printf("tracking: %.3f s flown in %.2f ms of simulation wall time\n",
              result.metrics.flown_time, result.metrics.wall_time_s * 1e3);
  if (plots) run_figure_script("plot_tracking.py", {out_prefix + ".csv", out_prefix});
  return core::read_file(out_prefix + ".md");
}

std::string track_best_policy(const std::string& run_dir, const std::string& out_dir, bool plots) {
  const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
  const std::string out = out_dir.empty() ? run_dir : out_dir;
  const std::string policy = run_folder::best_policy(out);
  if (!e.tracking_enabled || !core::path_exists(policy)) return "";
  auto env = e.make_env();
  const envs::EnvLayout layout = env->layout();
  SACHER_CHECK(layout.flight_dt,
               "tracking: the tracking stage flies vehicle paths; the paths of environment "
                   << env->spec().id << " are not flights (set tracking.enabled: false)");
  // Path p is the p-th of the fixed evaluation tasks, as in paths.csv.
  const auto tasks = evaluation_tasks(*env, e.evaluation.seed, e.tracking_path + 1);
  std::vector<RolloutPath> flown;
  evaluate(*env, {tasks[e.tracking_path]}, load_policy_fn(policy, env->spec()), &flown);
  const std::string text = run_tracking(flown.front(), *layout.flight_dt, e.tracking_yaml,
                                        run_folder::tracking_prefix(out), plots && e.report.plots);
  // tracking.md's own title gives way to the section's.
  const std::string body = text.rfind("# ", 0) == 0 && text.find('\n') != std::string::npos
                               ? text.substr(text.find('\n') + 1)
                               : text;
  const std::string section = "\n## Tracking (Fig. 4: path " + std::to_string(e.tracking_path) +
                              " of the best policy)\n" + body;
  const std::string summary = run_folder::summary_md(out);
  if (core::path_exists(summary))
    core::write_file_atomic(summary, core::read_file(summary) + section);
  return section;
}

}  // namespace sacher::experiments
