#include "sacher/experiments/experiment_config.h"

#include <algorithm>
#include <set>
#include <thread>

#include "sacher/control/tracking.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/envs/registry.h"
#include "sacher/experiments/slurm.h"
#include "sacher/experiments/run_folder.h"

namespace sacher::experiments {

namespace {

struct Preset {
  const char* name;
  const char* algorithm;
  const char* sampler;
};
constexpr Preset kPresets[] = {
    {"sacher", "sac", "her"}, {"sac", "sac", "uniform"},   {"ddpg", "ddpg", "uniform"},
    {"ddpg_her", "ddpg", "her"}, {"td3", "td3", "uniform"}, {"td3_her", "td3", "her"},
};

ReplayConfig load_replay(core::Config& node) {
  ReplayConfig r;
  r.sampler = node.get<std::string>("sampler", r.sampler, core::one_of({"uniform", "her"}));
  const std::string strategy =
      node.get<std::string>("her_strategy", "episode", core::one_of({"episode", "future", "final"}));
  r.her.strategy = core::parse_her_strategy(strategy);
  r.her.k = node.get("her_k", r.her.k, core::at_least(0));
  r.her_variant = node.get<std::string>("her_variant", r.her_variant, core::one_of({"stored", "sampled"}));
  r.capacity = node.get<int64_t>("capacity", r.capacity, core::at_least<int64_t>(1));
  r.n_step = node.get("n_step", r.n_step, core::at_least(1));
  return r;
}

TrainConfig load_train(core::Config& node) {
  TrainConfig t;
  t.epochs = node.get("epochs", t.epochs, core::at_least(1));
  t.episodes_per_epoch = node.get("episodes_per_epoch", t.episodes_per_epoch, core::at_least(1));
  t.schedule = node.get<std::string>("schedule", t.schedule, core::one_of({"per_episode", "per_step"}));
  t.updates_per_episode = node.get("updates_per_episode", t.updates_per_episode, core::at_least(0));
  t.updates_per_step = node.get("updates_per_step", t.updates_per_step, core::at_least(0));
  t.random_steps = node.get<int64_t>("random_steps", t.random_steps, core::at_least<int64_t>(0));
  t.learning_starts = node.get<int64_t>("learning_starts", t.learning_starts, core::at_least<int64_t>(0));
  t.checkpoint_every = node.get("checkpoint_every", t.checkpoint_every, core::at_least(1));
  t.threads = node.get("threads", t.threads, core::at_least(1));
  t.tensorboard = node.get("tensorboard", t.tensorboard);
  return t;
}

}  // namespace

std::string TrialSpec::dir_name() const { return run_folder::trial_name(algorithm->label, seed); }

std::vector<std::string> algorithm_presets() {
  std::vector<std::string> names;
  for (const auto& p : kPresets) names.push_back(p.name);
  return names;
}

std::unique_ptr<envs::GoalEnv> ExperimentConfig::make_env() const {
  auto node = core::Config::from_string(env_yaml, source + " (env)");
  auto env = envs::make_env(node);
  node.finish();
  return env;
}

std::vector<TrialSpec> ExperimentConfig::trials() const {
  std::vector<TrialSpec> out;
  for (const auto& a : algorithms)
    for (uint64_t s : seeds) {
      TrialSpec t;
      t.index = static_cast<int>(out.size());
      t.algorithm = &a;
      t.seed = s;
      out.push_back(t);
    }
  return out;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  SACHER_CHECK(core::path_exists(path), path << ": no such experiment file");
  return parse_experiment(core::read_file(path), path, overrides);
}

ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source,
                                  const std::vector<std::string>& overrides) {
  auto root = core::Config::from_string(yaml_text, source, overrides);
  ExperimentConfig e;
  e.source = source;
  e.name = root.require<std::string>("name");
  SACHER_CHECK(!e.name.empty() && e.name.find('/') == std::string::npos,
               root.where("name") << ": expected a non-empty name without '/'");

  // The environment is built once here so that its keys are checked now, not in a trial.
  auto env_node = root.child("env");
  auto env = envs::make_env(env_node);
  (void)env;

  std::set<std::string> labels;
  auto algorithm_nodes = root.child_list("algorithms");
  if (algorithm_nodes.empty()) root.fail("algorithms", "expected a list of at least one algorithm");
  for (auto& node : algorithm_nodes) {
    AlgorithmSpec a;
    a.label = node.require<std::string>("name");
    a.preset = node.get<std::string>("preset", a.label, core::one_of(algorithm_presets()));
    if (!labels.insert(a.label).second) node.fail("name", "algorithm '" + a.label + "' appears twice");
    const Preset* preset = nullptr;
    for (const auto& p : kPresets)
      if (a.preset == p.name) preset = &p;
    auto agent_node = node.child("agent");
    agent_node.set_default("algorithm", YAML::Node(preset->algorithm));
    a.agent = agents::load_agent_config(agent_node);
    const auto offered = env->input_feature_sets();
    if (std::find(offered.begin(), offered.end(), a.agent.input_features) == offered.end()) {
      std::string names;
      for (const auto& n : offered) names += (names.empty() ? "" : ", ") + n;
      agent_node.fail("input_features", "env " + env->spec().id + " offers {" + names + "}, got '" +
                                            a.agent.input_features + "'");
    }
    auto replay_node = node.child("replay");
    replay_node.set_default("sampler", YAML::Node(preset->sampler));
    a.replay = load_replay(replay_node);
    if (a.replay.n_step > env->spec().max_steps)
      replay_node.fail("n_step", "expected at most the episode length " +
                                     std::to_string(env->spec().max_steps) + ", got " +
                                     std::to_string(a.replay.n_step));
    if (a.replay.n_step > 1 && a.replay.sampler == "her" && a.replay.her_variant == "stored")
      replay_node.fail("n_step", "n-step returns need her_variant: sampled (stored HER copies "
                                 "are single steps), got n_step " + std::to_string(a.replay.n_step) +
                                 " with her_variant stored");
    e.algorithms.push_back(std::move(a));
  }
  e.seeds = root.get("seeds", std::vector<uint64_t>{0, 1, 2, 3});
  if (e.seeds.empty()) root.fail("seeds", "expected at least one seed");
  if (std::set<uint64_t>(e.seeds.begin(), e.seeds.end()).size() != e.seeds.size())
    root.fail("seeds", "a seed appears twice");

  auto train = root.child("train");
  e.train = load_train(train);
  auto evaluation = root.child("evaluation");
  e.evaluation.episodes = evaluation.get("episodes", e.evaluation.episodes, core::at_least(1));
  e.evaluation.seed = evaluation.get("seed", e.evaluation.seed);
  e.evaluation.final_fraction =
      evaluation.get("final_fraction", e.evaluation.final_fraction, core::in_open_closed(0.0, 1.0));

  auto runner = root.child("runner");
  e.runner.workers = runner.get("workers", e.runner.workers, core::at_least(0));
  e.runner.launcher = runner.get<std::string>("launcher", e.runner.launcher, core::one_of({"local", "slurm"}));
  auto slurm = runner.child("slurm");
  (void)load_slurm_options(slurm);

  auto report = root.child("report");
  e.report.best_algorithm = report.get<std::string>("best_algorithm", e.algorithms.front().label);
  if (!labels.count(e.report.best_algorithm))
    report.fail("best_algorithm", "no algorithm is named '" + e.report.best_algorithm + "'");
  e.report.paths = report.get("paths", e.report.paths, core::at_least(0));
  e.report.plots = report.get("plots", e.report.plots);

  auto tracking = root.child("tracking");
  e.tracking_enabled = tracking.get("enabled", false);
  e.tracking_path = tracking.get("path", 0, core::at_least(0));
  (void)control::load_tracking_config(tracking);

  root.finish();
  const YAML::Node resolved = root.resolved();
  e.env_yaml = core::to_yaml_text(resolved["env"]);
  e.tracking_yaml = core::to_yaml_text(resolved["tracking"]);
  e.slurm_yaml = core::to_yaml_text(resolved["runner"]["slurm"]);
  e.resolved_yaml = root.resolved_yaml();
  return e;
}

}  // namespace sacher::experiments
