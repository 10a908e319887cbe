// The `sacher` program: declares its subcommands (one file each, commands.h) and runs the one
// named on the command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.h"
#include "sacher/core/check.h"

int main(int argc, char** argv) {
  CLI::App app{
      "sacher: goal-conditioned off-policy RL (SAC, DDPG, TD3, with or without HER) for the UAV\n"
      "landing task of Lee & Moon (SACHER), with a tilted-hexarotor tracking stage.\n\n"
      "  sacher run experiments/smoke.yaml              train every algorithm x seed, then report\n"
      "  sacher run experiments/reduced.yaml --set train.epochs=5 --out runs/try\n"
      "  sacher run ... --resume                        continue an interrupted run\n"
      "  sacher run ... --launcher slurm [--dry-run]    the same trials as a Slurm job array\n"
      "  sacher status runs/reduced                     follow a run (local or Slurm)\n"
      "  sacher report runs/reduced                     tables and figures again\n"
      "  sacher compare runs/paper runs/tuned --out runs/cmp   runs side by side\n"
      "  sacher eval runs/reduced/best_policy.pt --episodes 1000\n"
      "  sacher eval runs/reduced/sacher/seed_0/policy.pt --test-set   the validation tasks of "
      "its run\n"
      "  sacher config experiments/comparison/tuning.yaml   a file resolved, variants expanded\n"
      "  sacher track runs/reduced/best_policy.pt --seed 3\n"};
  app.require_subcommand(1);
  int exit_code = 0;
  for (auto add : {sacher::cli::add_run, sacher::cli::add_config, sacher::cli::add_run_trial,
                   sacher::cli::add_status, sacher::cli::add_report, sacher::cli::add_compare,
                   sacher::cli::add_eval, sacher::cli::add_track})
    add(app, exit_code);
  try {
    app.parse(argc, argv);  // the named subcommand's callback runs here
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {  // core::Error and the rest: one line, status 2
    std::fprintf(stderr, "sacher: error: %s\n", e.what());
    return 2;
  }
  return exit_code;
}
