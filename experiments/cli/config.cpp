// sacher config: an experiment file resolved, as run saves it.
#include <iostream>
#include <memory>

#include "commands.h"
#include "sacher/experiments/experiment_config.h"

namespace sacher::cli {

void add_config(CLI::App& app, int& /*exit_code*/) {
  struct Options {
    std::string file;
    std::vector<std::string> overrides;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("config",
                                 "Print an experiment file resolved: every default written out, "
                                 "variants expanded (what run saves as config.yaml)");
  cmd->add_option("experiment", o->file, "experiment YAML, or a run folder's config.yaml")
      ->required();
  cmd->add_option("--set", o->overrides, "override any key (repeatable)")->allow_extra_args(false);
  cmd->callback(
      [o] { std::cout << experiments::load_experiment(o->file, o->overrides).resolved_yaml; });
}

}  // namespace sacher::cli
