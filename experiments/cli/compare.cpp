// sacher compare: run folders side by side, or pairs of them task by task (--paired).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/report.h"

namespace sacher::cli {
namespace {

struct Options {
  std::vector<std::string> dirs;
  std::string out, split = "validation", algorithm = "sacher";
  bool paired = false, no_plots = false;
};

void paired(const Options& o) {
  SACHER_CHECK(
      o.dirs.size() % 2 == 0,
      "compare --paired: give the run folders in pairs (A B [C D ...]), got " << o.dirs.size());
  std::vector<std::pair<experiments::PairedSide, experiments::PairedSide>> pairs;
  for (size_t i = 0; i < o.dirs.size(); i += 2)
    pairs.emplace_back(experiments::parse_paired_side(o.dirs[i], o.algorithm),
                       experiments::parse_paired_side(o.dirs[i + 1], o.algorithm));
  const std::string md = experiments::paired_comparison(pairs, o.split);
  std::cout << md;
  if (o.out.empty()) return;
  core::make_dirs(o.out);
  core::write_file_atomic(o.out + "/paired.md", md);
  std::printf("wrote %s/paired.md\n", o.out.c_str());
}

void side_by_side(const Options& o) {
  SACHER_CHECK(!o.out.empty(), "compare: --out is required (a folder for the tables)");
  for (const auto& dir : o.dirs)
    SACHER_CHECK(std::filesystem::is_directory(dir), "compare: " << dir << ": no such folder");
  experiments::compare_runs(o.dirs, o.out, !o.no_plots);
  std::cout << core::read_file(o.out + "/comparison.md");
  if (!o.no_plots) std::cout << "\n" << core::read_file(o.out + "/milestones.md");
  std::printf("wrote %s/comparison.csv, comparison.md%s\n", o.out.c_str(),
              o.no_plots ? "" : ", milestones.md, success_rate.png/.svg");
}

}  // namespace

void add_compare(CLI::App& app, int& /*exit_code*/) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare run folders: one Fig. 2-style figure and one table over all of them; or, with "
      "--paired, pairs of them task by task");
  cmd->add_option("run_dirs", o->dirs, "run folders (with --paired: RUN[:ALGORITHM] in pairs)")
      ->required();
  cmd->add_option("--out", o->out,
                  "folder for comparison.csv/.md, milestones.md and success_rate.png/.svg "
                  "(with --paired: write paired.md there)");
  cmd->add_flag("--no-plots", o->no_plots, "tables only");
  cmd->add_flag("--paired", o->paired,
                "pairs A B [C D ...]: final policies task by task on the unforced tasks, "
                "per seed and pooled, exact sign test; several pairs Holm-adjusted");
  cmd->add_option("--split", o->split, "with --paired: validation (default) or test")
      ->check(CLI::IsMember({"validation", "test"}));
  cmd->add_option("--algorithm", o->algorithm,
                  "with --paired: the algorithm of a side without :ALGORITHM (default sacher)");
  cmd->callback([o] { o->paired ? paired(*o) : side_by_side(*o); });
}

}  // namespace sacher::cli
