// `sacher compare`: several run folders side by side, with the report's statistics.
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/core/stats.h"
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
          *env, validation_tasks(*env, e.evaluation), e.evaluation.validation_seed,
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

PairedSide parse_paired_side(const std::string& text, const std::string& default_algorithm) {
  PairedSide side;
  const size_t colon = text.rfind(':');
  side.run_dir = colon == std::string::npos ? text : text.substr(0, colon);
  side.algorithm = colon == std::string::npos ? default_algorithm : text.substr(colon + 1);
  SACHER_CHECK(!side.run_dir.empty() && !side.algorithm.empty(),
               "compare --paired: '" << text << "': expected RUN_DIR or RUN_DIR:ALGORITHM");
  return side;
}

namespace {

// Per seed: the tasks' clean outcomes on the tasks without a forced collision (all tasks where
// the env cannot tell).
std::map<uint64_t, std::vector<int>> clean_by_seed(const PairedSide& side,
                                                   const std::string& file) {
  const std::string folder = side.run_dir + "/" + side.algorithm;
  SACHER_CHECK(core::path_exists(folder), side.label() << ": no such algorithm folder " << folder);
  std::map<uint64_t, std::vector<int>> out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("seed_", 0) != 0) continue;
    const auto held = read_held_out(entry.path().string(), file);
    if (!held) continue;
    std::vector<int> clean;  // -1: forced, left out
    for (const auto& t : held->tasks)
      clean.push_back(t.collision_forced.value_or(false) ? -1 : (t.clean() ? 1 : 0));
    out[std::stoull(name.substr(5))] = clean;
  }
  SACHER_CHECK(!out.empty(), side.label() << ": no trial with " << file << ".csv");
  return out;
}

std::string p_text(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, p >= 0.01 ? "%.2f" : "%.1e", p);
  return buf;
}

}  // namespace

std::string paired_comparison(const std::vector<std::pair<PairedSide, PairedSide>>& pairs,
                              const std::string& split) {
  SACHER_CHECK(split == "validation" || split == "test",
               "compare --paired: --split " << split << ": expected validation or test");
  SACHER_CHECK(!pairs.empty(), "compare --paired: give the run folders in pairs (A B [C D ...])");
  const std::string file = split == "validation" ? "heldout" : "test_split";
  std::ostringstream md;
  std::vector<double> pooled_p;
  std::vector<std::string> rows;
  for (const auto& [a_side, b_side] : pairs) {
    const auto a = clean_by_seed(a_side, file), b = clean_by_seed(b_side, file);
    md << "## " << a_side.label() << " (A) against " << b_side.label() << " (B)\n\n"
       << "| seed | tasks | clean A % | clean B % | clean only in B | clean only in A | sign test "
          "p |\n|---|---|---|---|---|---|---|\n";
    int64_t total_a = 0, total_b = 0;
    std::vector<uint64_t> common;
    for (const auto& [seed, outcomes] : a) {
      const auto other = b.find(seed);
      if (other == b.end()) continue;
      common.push_back(seed);
      SACHER_CHECK(other->second.size() == outcomes.size(),
                   "seed " << seed << ": " << a_side.label() << " and " << b_side.label()
                           << " were flown on different tasks (" << outcomes.size() << " and "
                           << other->second.size() << ")");
      int64_t tasks = 0, clean_a = 0, clean_b = 0, only_a = 0, only_b = 0;
      for (size_t i = 0; i < outcomes.size(); ++i) {
        SACHER_CHECK((outcomes[i] < 0) == (other->second[i] < 0),
                     "seed " << seed << ": " << a_side.label() << " and " << b_side.label()
                             << " were flown on different tasks (task " << i << ")");
        if (outcomes[i] < 0) continue;
        ++tasks;
        clean_a += outcomes[i];
        clean_b += other->second[i];
        only_a += outcomes[i] && !other->second[i];
        only_b += other->second[i] && !outcomes[i];
      }
      total_a += only_a;
      total_b += only_b;
      char shares[64];
      std::snprintf(shares, sizeof shares, "%.2f | %.2f", 100.0 * clean_a / tasks,
                    100.0 * clean_b / tasks);
      md << "| " << seed << " | " << tasks << " | " << shares << " | " << only_b << " | " << only_a
         << " | " << p_text(core::sign_test_two_sided(only_a, only_b)) << " |\n";
    }
    SACHER_CHECK(!common.empty(), a_side.label()
                                      << " and " << b_side.label() << " have no seed in common");
    const double p = core::sign_test_two_sided(total_a, total_b);
    pooled_p.push_back(p);
    md << "| pooled (" << common.size() << " seeds) | | | | " << total_b << " | " << total_a
       << " | " << p_text(p) << " |\n\n";
    rows.push_back(a_side.label() + " | " + b_side.label() + " | " + std::to_string(total_b) +
                   " | " + std::to_string(total_a) + " | " + p_text(p));
  }
  if (pairs.size() > 1) {
    const auto adjusted = core::holm_adjust(pooled_p);
    md << "## The family (" << pairs.size()
       << " paired tests, Holm-adjusted)\n\n| A | B | clean only in B | clean only in A | p | "
          "Holm-adjusted p |\n|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < rows.size(); ++i)
      md << "| " << rows[i] << " | " << p_text(adjusted[i]) << " |\n";
  }
  md << "\nTasks of the "
     << (split == "validation" ? "validation set (heldout.csv)" : "test split (test_split.csv)")
     << " without a forced collision; exact two-sided sign test over the tasks whose outcome "
        "changed.\n";
  return md.str();
}

}  // namespace sacher::experiments
