// sacher report: a run folder's tables, best policy, figures and tracking stage again.
#include "sacher/experiments/report.h"

#include <iostream>
#include <memory>

#include "commands.h"
#include "sacher/core/files.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::cli {

void add_report(CLI::App& app, int& /*exit_code*/) {
  struct Options {
    std::string run_dir, out;
    bool no_plots = false, no_tracking = false, test_split = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("report", "Write summary, best policy and figures of a run folder");
  cmd->add_option("run_dir", o->run_dir, "run folder")->required();
  cmd->add_flag("--no-plots", o->no_plots, "tables only");
  cmd->add_flag("--no-tracking", o->no_tracking, "skip the tracking stage");
  cmd->add_flag("--test-split", o->test_split,
                "fly each finished trial's final policy on the test split "
                "(evaluation.test_split_seed, test_split_episodes) where it lacks "
                "test_split.csv, and write the test-split tables");
  cmd->add_option("--out", o->out,
                  "folder for summary.csv/.md, best_policy.pt, paths.csv, the figures and "
                  "tracking.* (default: the run folder)");
  cmd->callback([o] {
    experiments::write_report(o->run_dir, {!o->no_plots, o->out, o->test_split});
    if (!o->no_tracking) experiments::track_best_policy(o->run_dir, o->out, !o->no_plots);
    std::cout << core::read_file(
        experiments::run_folder::summary_md(o->out.empty() ? o->run_dir : o->out));
  });
}

}  // namespace sacher::cli
