// sacher status: the trials of a run folder, local or on Slurm.
#include <memory>

#include "commands.h"
#include "sacher/experiments/runner.h"

namespace sacher::cli {

void add_status(CLI::App& app, int& exit_code) {
  auto run_dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("status", "Show the trials of a run folder (and its Slurm job)");
  cmd->add_option("run_dir", *run_dir, "run folder")->required();
  cmd->callback([run_dir, &exit_code] { exit_code = experiments::show_status(*run_dir); });
}

}  // namespace sacher::cli
