// sacher eval: a TorchScript policy flown on drawn tasks, the validation set or the test split.
#include <memory>

#include "commands.h"
#include "sacher/core/check.h"
#include "sacher/experiments/policy_commands.h"

namespace sacher::cli {

void add_eval(CLI::App& app, int& /*exit_code*/) {
  struct Options {
    experiments::EvalRequest request;
    bool validation = false, test_split = false;
  };
  auto o = std::make_shared<Options>();
  experiments::EvalRequest& r = o->request;
  auto* cmd = app.add_subcommand("eval", "Evaluate a TorchScript policy on fresh tasks");
  cmd->add_option("policy", r.policy, "policy.pt")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", r.config, "config with the env (default: nearest config.yaml)");
  cmd->add_option("--episodes", r.episodes, "episodes (default 1000)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", r.seed, "task seed (default 0)");
  cmd->add_option("--set", r.overrides, "override env keys: --set env.success_mode=touchdown")
      ->allow_extra_args(false);
  cmd->add_flag("--test-set,--validation-set", o->validation,
                "the validation tasks of the config (evaluation.validation_seed, "
                "validation_episodes), as the trials' heldout.csv; --episodes and --seed then "
                "come from the config");
  cmd->add_flag("--test-split", o->test_split,
                "the test split of the config (evaluation.test_split_seed, "
                "test_split_episodes), as the trials' test_split.csv");
  cmd->add_option("--first", r.first,
                  "with --test-set or --test-split: only the set's first N tasks (the first N rows "
                  "of heldout.csv or test_split.csv), a quick replay")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", r.summary_json,
                  "write the figures printed (success, collision, clean success, return, "
                  "final distance, length, forced share) as a JSON object");
  cmd->add_option(
      "--episodes-csv", r.episodes_csv,
      "write one row per episode: task, success, collision, collision_forced, length, return");
  cmd->add_option("--paths-csv", r.paths_csv,
                  "write every step of every episode (path, step, x, y, z, psi, goal, "
                  "success, collision), as the report's paths.csv");
  cmd->callback([o] {
    SACHER_CHECK(!(o->validation && o->test_split),
                 "eval: give --test-set or --test-split, not both");
    o->request.tasks = o->validation   ? experiments::EvalTasks::kValidation
                       : o->test_split ? experiments::EvalTasks::kTestSplit
                                       : experiments::EvalTasks::kDrawn;
    experiments::eval_policy(o->request);
  });
}

}  // namespace sacher::cli
