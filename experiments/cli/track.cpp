// sacher track: a policy's path flown with the tilted hexarotor (Fig. 4).
#include <memory>

#include "commands.h"
#include "sacher/experiments/policy_commands.h"

namespace sacher::cli {

void add_track(CLI::App& app, int& /*exit_code*/) {
  auto r = std::make_shared<experiments::TrackRequest>();
  auto* cmd = app.add_subcommand("track", "Fly a policy's path with the tilted hexarotor (Fig. 4)");
  cmd->add_option("policy", r->policy, "policy.pt")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", r->config,
                  "config with env and tracking (default: nearest config.yaml)");
  cmd->add_option("--start", r->start, "x,y,psi of the start (default: drawn from --seed)");
  cmd->add_option("--goal", r->goal, "gx,gy of the goal (with --start)");
  cmd->add_option("--seed", r->seed, "seed of the drawn start/goal (default 0)");
  cmd->add_option("--out", r->out,
                  "folder for tracking.csv, tracking.md and tracking.png/.svg (default: the "
                  "policy's folder)");
  cmd->add_option("--set", r->overrides, "override keys: --set tracking.robust=true")
      ->allow_extra_args(false);
  cmd->add_flag("!--no-plots", r->plots, "tables only");
  cmd->callback([r] { experiments::track_policy(*r); });
}

}  // namespace sacher::cli
