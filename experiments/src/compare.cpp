// `sacher compare`: several run folders side by side, with the report's statistics.
#include <filesystem>
#include <set>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/run_folder.h"
#include "sacher/experiments/scores.h"

namespace sacher::experiments {

namespace fs = std::filesystem;

void compare_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                  bool plots) {
  SACHER_CHECK(!run_dirs.empty(), "compare: give at least one run folder");
  core::make_dirs(out_dir);
  std::vector<TrialSummary> trials;
  std::vector<std::string> group_runs, group_algorithms;  // per group, in order
  std::vector<std::string> curves;  // LABEL=TRIAL_DIR,... for scripts/study.py
  std::ostringstream references_md, references_csv;
  std::set<std::string> reference_sets;
  std::vector<double> return_milestones;  // the first run's env's
  for (const std::string& run_dir : run_dirs) {
    SACHER_CHECK(core::path_exists(run_folder::config(run_dir)),
                 run_dir << ": not a run folder (no config.yaml)");
    const ExperimentConfig e = load_experiment(run_folder::config(run_dir));
    const envs::EnvSpec spec = e.make_env()->spec();
    const envs::Headline headline = spec.headline;
    if (run_dir == run_dirs.front()) return_milestones = spec.return_milestones;
    // Runs are named by their folder as given (two machines' runs may share a name).
    fs::path normal = fs::path(run_dir).lexically_normal();
    if (normal.filename().empty()) normal = normal.parent_path();
    const std::string run = normal.string();
    for (const auto& a : e.algorithms) {
      std::string dirs;
      const std::string group = run + "/" + a.label;
      bool any = false;
      for (const auto& t : e.trials()) {
        if (t.algorithm != &a) continue;
        const std::string dir = run_folder::trial(run_dir, t.dir_name());
        TrialSummary s =
            read_trial_scores(dir, group, t.seed, e.evaluation.final_fraction, headline);
        if (s.epochs == 0) continue;
        any = true;
        dirs += (dirs.empty() ? "" : ",") + dir;
        trials.push_back(std::move(s));
      }
      if (!any) continue;
      group_runs.push_back(run);
      group_algorithms.push_back(a.label);
      curves.push_back(group + "=" + dirs);
    }
    // The reference controllers once per distinct environment and test set.
    const std::string key = e.env_yaml + "|" + std::to_string(e.evaluation.validation_seed) + "|" +
                            std::to_string(e.evaluation.validation_episodes) + "|" +
                            std::to_string(e.evaluation.seed) + "|" +
                            std::to_string(e.evaluation.episodes);
    if (reference_sets.insert(key).second) {
      auto env = e.make_env();
      const auto refs = evaluate_references(
          *env,
          evaluation_tasks(*env, e.evaluation.validation_seed, e.evaluation.validation_episodes),
          e.evaluation.validation_seed,
          evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes));
      references_md << "\nOn the tasks of " << run << " (" << e.evaluation.validation_episodes
                    << " test tasks, seed " << e.evaluation.validation_seed << "):\n\n"
                    << reference_table_md(refs, headline);
      std::string text = reference_csv(refs, headline);
      std::istringstream lines(text);
      std::string line;
      std::getline(lines, line);
      if (reference_sets.size() == 1) references_csv << "run," << line << "\n";
      while (std::getline(lines, line)) references_csv << run << "," << line << "\n";
    }
  }
  SACHER_CHECK(!curves.empty(), "compare: no trial of these run folders has an evaluation yet");
  const ComparisonStats stats = compare_groups(trials, report_bootstrap(), return_milestones);
  std::ostringstream csv, md;
  csv << "run,algorithm," << group_csv_header(stats) << "\n";
  for (size_t g = 0; g < stats.groups.size(); ++g)
    csv << group_runs[g] << "," << group_algorithms[g] << ","
        << group_csv_row(stats.groups[g], stats) << "\n";
  md << "# Comparison\n\nPer run and algorithm (run/algorithm): held-out "
     << (stats.headline == envs::Headline::kCleanSuccess ? "clean success"
                                                         : envs::headline_name(stats.headline))
     << " of each "
        "trial's final "
        "policy on its run's test set first, then the curves on the fixed tasks (the mean over the "
        "last "
        "final_fraction of each trial's evaluations, then mean (min-max) over seeds).\n\n"
     << headline_table_md(stats);
  if (const std::string failures = failure_table_md(stats); !failures.empty())
    md << "\n## How the held-out tasks without a forced collision end (mean over seeds)\n\n"
       << failures;
  if (!stats.improvements.empty())
    md << "\n## Probability of improvement\n\n" << improvement_table_md(stats);
  md << "\n"
     << interval_notes_md(stats) << "\n## Reference controllers (no learning)\n"
     << references_md.str();
  core::write_file_atomic(out_dir + "/comparison.csv", csv.str());
  core::write_file_atomic(out_dir + "/comparison.md", md.str());
  core::write_file_atomic(out_dir + "/reference.csv", references_csv.str());
  core::write_file_atomic(out_dir + "/improvement.csv", improvement_csv(stats));
  core::write_file_atomic(out_dir + "/profile.csv", profile_csv(stats));
  if (plots) {
    std::vector<std::string> args = {"--out", out_dir + "/success_rate", "--table",
                                     out_dir + "/milestones.md", "--svg"};
    args.insert(args.end(), curves.begin(), curves.end());
    run_figure_script("study.py", args);
    run_figure_script("plot_report.py",
                      {"--profile", out_dir + "/profile.csv", "--out-dir", out_dir, "--headline",
                       envs::headline_name(stats.headline)});
  }
}

}  // namespace sacher::experiments
