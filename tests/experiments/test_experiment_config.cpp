// Experiment files: presets, strict keys, overrides and the resolved round trip.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <tuple>

#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/experiments/experiment_config.h"

namespace sacher::experiments {
namespace {

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_experiment(yaml, "exp.yaml", overrides);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

const char* kMinimal = "name: t\nalgorithms:\n  - name: sacher\n  - name: sac\n  - name: ddpg\n";

TEST(ExperimentConfig, PresetsGiveThePapersThreeAlgorithmsWithTable1Defaults) {
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml");
  ASSERT_EQ(e.algorithms.size(), 3u);
  EXPECT_EQ(e.algorithms[0].agent.algorithm, "sac");
  EXPECT_EQ(e.algorithms[0].replay.sampler, SamplerKind::kHer);
  EXPECT_EQ(e.algorithms[0].replay.her.k, 4);
  EXPECT_EQ(e.algorithms[0].replay.her.strategy, core::HerStrategy::kEpisode);
  EXPECT_EQ(e.algorithms[1].replay.sampler, SamplerKind::kUniform);
  EXPECT_EQ(e.algorithms[2].agent.algorithm, "ddpg");
  for (const auto& a : e.algorithms) {
    EXPECT_EQ(a.agent.hidden, (std::vector<int>{256, 256}));
    EXPECT_EQ(a.agent.batch_size, 256);
    EXPECT_DOUBLE_EQ(a.agent.gamma, 0.99);
    EXPECT_DOUBLE_EQ(a.agent.tau, 0.005);
    EXPECT_DOUBLE_EQ(a.agent.lr_actor, 3e-4);
    EXPECT_EQ(a.replay.capacity, 1000000);
  }
  EXPECT_EQ(e.seeds, (std::vector<uint64_t>{0, 1, 2, 3}));
  EXPECT_EQ(e.train.epochs, 1000);
  EXPECT_EQ(e.train.episodes_per_epoch, 50);
  const auto trials = e.trials();
  ASSERT_EQ(trials.size(), 12u);
  EXPECT_EQ(trials[5].dir_name(), "sac/seed_1");
  EXPECT_EQ(e.make_env()->spec().id, "uav-landing-v0");
}

TEST(ExperimentConfig, TheResolvedFileParsesToItself) {
  const ExperimentConfig e =
      parse_experiment(kMinimal, "exp.yaml", {"train.epochs=3", "env.goal_radius=0.5"});
  const ExperimentConfig again = parse_experiment(e.resolved_yaml, "config.yaml");
  EXPECT_EQ(again.resolved_yaml, e.resolved_yaml);
  EXPECT_EQ(again.train.epochs, 3);
  EXPECT_CONTAINS(again.env_yaml, "goal_radius: 0.5");
}

TEST(ExperimentConfig, HerOnAnEnvWithoutAGoalNamesTheEnv) {
  const std::string error = error_of(kMinimal, {"env.name=pendulum"});
  EXPECT_NE(error.find("algorithms[0].replay.sampler"), std::string::npos) << error;
  EXPECT_NE(error.find("env Pendulum-v1 has no goal (goal_dim 0)"), std::string::npos) << error;
  const ExperimentConfig e = parse_experiment(
      "name: t\nenv: {name: pendulum}\nalgorithms:\n  - name: sac\n  - name: td3\n"
      "train: {schedule: per_step, train_freq: 32}\n",
      "exp.yaml");
  EXPECT_EQ(e.algorithms[1].train.train_freq, 32);
  EXPECT_NE(error_of(kMinimal, {"train.train_freq=0"}).find("train.train_freq"), std::string::npos);
}

TEST(ExperimentConfig, EveryShippedExperimentParses) {
  const std::string root = std::string(SACHER_SOURCE_DIR) + "/experiments";
  int files = 0;
  for (const std::string& folder :
       {root, root + "/study", root + "/comparison", root + "/standard"})
    for (const auto& entry : std::filesystem::directory_iterator(folder))
      if (entry.path().extension() == ".yaml") {
        EXPECT_NO_THROW(load_experiment(entry.path().string())) << entry.path();
        ++files;
      }
  EXPECT_GE(files, 19);
  const auto resolved = [&](const std::string& file) {
    return YAML::Load(load_experiment(root + file).resolved_yaml);
  };
  // a_file's env, train, evaluation and seeds are b_file's.
  const auto same_setup = [&](const std::string& a_file, const std::string& b_file) {
    const YAML::Node x = resolved(a_file), y = resolved(b_file);
    for (const char* key : {"env", "train", "evaluation", "seeds"})
      EXPECT_EQ(core::to_yaml_text(x[key]), core::to_yaml_text(y[key])) << a_file << " " << key;
  };
  // Each algorithm of a_file is b_file's, in order from b_file's algorithm b_first.
  const auto same_algorithms = [&](const std::string& a_file, const std::string& b_file,
                                   std::size_t b_first) {
    const YAML::Node x = resolved(a_file)["algorithms"], y = resolved(b_file)["algorithms"];
    ASSERT_LE(b_first + x.size(), y.size()) << a_file << " against " << b_file;
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_EQ(core::to_yaml_text(x[i]), core::to_yaml_text(y[b_first + i]))
          << a_file << " against " << b_file;
  };
  // The comparison's SACHER is sacher_alpha_1.yaml's (its trials are the comparison's SACHER
  // data), and the earlier entry, sacher_alpha_0_1.yaml's, is tuned.yaml's (the study's round 4).
  for (const auto& [one, many] : {std::pair{"/comparison/sacher_alpha_1.yaml", "/comparison.yaml"},
                                  std::pair{"/comparison/sacher_alpha_0_1.yaml", "/tuned.yaml"}}) {
    same_setup(one, many);
    same_algorithms(one, many, 0);
  }
  // The baselines at SACHER's 600-epoch decay keep their comparison settings and take
  // sacher_600_lr_decay.yaml's env, schedule, evaluation and seeds.
  same_setup("/comparison/baselines_600_lr_decay.yaml", "/comparison/sacher_600_lr_decay.yaml");
  same_algorithms("/comparison/baselines_600_lr_decay.yaml", "/comparison.yaml", 1);
  EXPECT_EQ(resolved("/comparison/baselines_600_lr_decay.yaml")["algorithms"].size(), 3u);
  const ExperimentConfig paper = load_experiment(root + "/paper_fig2.yaml");
  EXPECT_EQ(paper.train.epochs, 1000);
  EXPECT_EQ(paper.train.episodes_per_epoch, 50);
  EXPECT_EQ(paper.trials().size(), 12u);
  for (const auto& a : paper.algorithms) {  // the paper's preset: raw inputs, one-step returns
    EXPECT_EQ(a.agent.input_features, "raw");
    EXPECT_EQ(a.replay.n_step, 1);
    EXPECT_EQ(a.agent.sac.initial_alpha, 1.0);
  }
  // The tuned recipe changes SACHER, SAC and DDPG alike: HER is the only difference between
  // SACHER and SAC. The reduced experiment keeps the one-obstacle, 50-update recipe, which fits
  // its hour.
  for (const auto& [name, features, updates] :
       {std::tuple{"tuned", "goal_obstacles2", 100}, std::tuple{"reduced", "goal_obstacle", 50}}) {
    const ExperimentConfig e = load_experiment(root + "/" + name + ".yaml");
    ASSERT_EQ(e.algorithms.size(), 3u) << name;
    const auto& sacher = e.algorithms[0];
    const auto& sac = e.algorithms[1];
    EXPECT_EQ(sacher.replay.sampler, SamplerKind::kHer) << name;
    EXPECT_EQ(sac.replay.sampler, SamplerKind::kUniform) << name;
    agents::AgentConfig a = sacher.agent, b = sac.agent;
    EXPECT_EQ(a.input_features, features) << name;
    EXPECT_EQ(a.input_features, b.input_features) << name;
    EXPECT_EQ(a.sac.initial_alpha, b.sac.initial_alpha) << name;
    EXPECT_EQ(e.algorithms[2].agent.input_features, a.input_features) << name;
    EXPECT_EQ(sacher.replay.n_step, sac.replay.n_step) << name;
    EXPECT_EQ(sacher.replay.capacity, sac.replay.capacity) << name;
    EXPECT_EQ(e.train.updates_per_episode, updates) << name;
  }
}

// tuned.yaml's SACHER trials are the study's round 4 (docs/learning.md): the same env, agent,
// replay, schedule, evaluation and seeds, so the study's curves are that experiment's SACHER.
TEST(ExperimentConfig, TunedSacherIsTheStudysRoundFour) {
  const std::string root = std::string(SACHER_SOURCE_DIR) + "/experiments";
  const ExperimentConfig tuned = load_experiment(root + "/tuned.yaml");
  const ExperimentConfig study = load_experiment(root + "/study/obstacles2_updates100_1m.yaml");
  const YAML::Node t = YAML::Load(tuned.resolved_yaml), s = YAML::Load(study.resolved_yaml);
  const auto text = [](const YAML::Node& n) { return YAML::Dump(n); };
  for (const char* key : {"env", "seeds", "train", "evaluation"})
    EXPECT_EQ(text(t[key]), text(s[key])) << key;
  EXPECT_EQ(text(t["algorithms"][0]["agent"]), text(s["algorithms"][0]["agent"]));
  EXPECT_EQ(text(t["algorithms"][0]["replay"]), text(s["algorithms"][0]["replay"]));
}

TEST(ExperimentConfig, BadInputNamesTheKey) {
  EXPECT_CONTAINS(error_of("algorithms:\n  - name: sac\n"),
                  "exp.yaml:1: name: this key is required");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms:\n  - name: sacc\n"),
                  "exp.yaml:3: algorithms[0].preset: expected one of {sacher, sac, ddpg, ddpg_her, "
                  "td3, td3_her}, got sacc");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms:\n  - name: sac\n    agent: {tua: 0.1}\n"),
                  "algorithms[0].agent.tua: unknown key");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms:\n  - name: sac\n  - name: sac\n"),
                  "appears twice");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms: []\n"),
                  "algorithms: expected a list of at least one algorithm");
  EXPECT_CONTAINS(error_of(kMinimal, {"train.epochs=zero"}),
                  "(--set train.epochs): train.epochs: expected an integer");
  EXPECT_CONTAINS(error_of(kMinimal, {"train.epocs=3"}), "train.epocs: unknown key");
  EXPECT_CONTAINS(
      error_of(kMinimal, {"env.name=cartpole"}),
      "env.name: expected one of {uav, point, pendulum, mountain_car, bit_flipping, parking}");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms:\n  - name: sac\nreport: {best_algorithm: x}\n"),
                  "no algorithm is named 'x'");
  EXPECT_CONTAINS(error_of("name: t\nalgorithms:\n  - {name: sac\n"), "malformed YAML");
  try {
    load_experiment("/nonexistent.yaml");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent.yaml: no such experiment file");
  }
}

TEST(ExperimentConfig, LearningLeversAreKeysWithThePapersDefaults) {
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml");
  for (const auto& a : e.algorithms) {
    EXPECT_EQ(a.agent.input_features, "raw");
    EXPECT_EQ(a.replay.n_step, 1);
  }
  const ExperimentConfig levers = parse_experiment(
      "name: t\nalgorithms:\n  - name: sacher\n    agent: {input_features: goal_obstacle}\n"
      "    replay: {her_variant: sampled, n_step: 5}\n",
      "exp.yaml");
  EXPECT_EQ(levers.algorithms[0].agent.input_features, "goal_obstacle");
  EXPECT_EQ(levers.algorithms[0].replay.n_step, 5);
}

TEST(ExperimentConfig, BadLeversAreNamed) {
  const std::string head = "name: t\nalgorithms:\n  - name: sacher\n";
  EXPECT_CONTAINS(
      error_of(head + "    agent: {input_features: polar}\n"),
      "exp.yaml:4: algorithms[0].agent.input_features: env uav-landing-v0 offers {raw, "
      "goal_relative, goal_obstacle, goal_obstacles2, sensed_nearest, range_sensor}, got 'polar'");
  EXPECT_CONTAINS(error_of("name: t\nenv: {name: point}\nalgorithms:\n  - name: sac\n"
                           "    agent: {input_features: goal_relative}\n"),
                  "agent.input_features: env point-goal-v0 offers {raw}, got 'goal_relative'");
  EXPECT_CONTAINS(error_of(head + "    replay: {her_variant: sampled, n_step: 0}\n"),
                  "algorithms[0].replay.n_step: expected a value >= 1, got 0");
  EXPECT_CONTAINS(error_of(head + "    replay: {her_variant: sampled, n_step: 201}\n"),
                  "algorithms[0].replay.n_step: expected at most the episode length 200, got 201");
  EXPECT_CONTAINS(error_of(head + "    replay: {n_step: 3}\n"),
                  "algorithms[0].replay.n_step: n-step returns need her_variant: sampled");
  EXPECT_CONTAINS(error_of(head + "    agent: {target_min: 0, target_max: -50}\n"),
                  "algorithms[0].agent.target_max: expected a value > target_min (0), got -50");
}

// Learning-rate decay by hand: constant to lr_decay_start of the epochs, then linear to
// lr_final_scale at the end; each epoch takes the scale at its start.
TEST(ExperimentConfig, LearningRateDecayByHand) {
  const ExperimentConfig plain = parse_experiment(kMinimal, "exp.yaml");
  for (int epoch : {0, 500, 999}) EXPECT_EQ(lr_scale_at_epoch(plain.train, epoch), 1.0);
  TrainConfig t;
  t.epochs = 400;
  t.lr_decay_start = 0.5;
  t.lr_final_scale = 0.0;
  EXPECT_EQ(lr_scale_at_epoch(t, 0), 1.0);
  EXPECT_EQ(lr_scale_at_epoch(t, 200), 1.0);
  EXPECT_DOUBLE_EQ(lr_scale_at_epoch(t, 300), 0.5);
  EXPECT_NEAR(lr_scale_at_epoch(t, 399), 0.005, 1e-12);
  t.lr_final_scale = 0.1;
  EXPECT_DOUBLE_EQ(lr_scale_at_epoch(t, 300), 0.55);  // 1 - 0.9 * 0.5
  t.epochs = 4;
  t.lr_decay_start = 0.0;
  EXPECT_EQ(lr_scale_at_epoch(t, 0), 1.0);
  EXPECT_DOUBLE_EQ(lr_scale_at_epoch(t, 1), 1.0 - 0.9 * 0.25);
  // The keys, also per algorithm, and bad values named.
  const ExperimentConfig e = parse_experiment(
      "name: t\nalgorithms:\n  - name: sacher\n    train: {lr_final_scale: 0.25}\n"
      "  - name: sac\ntrain: {lr_decay_start: 0.75}\n",
      "exp.yaml");
  EXPECT_EQ(e.algorithms[0].train.lr_decay_start, 0.75);
  EXPECT_EQ(e.algorithms[0].train.lr_final_scale, 0.25);
  EXPECT_EQ(e.algorithms[1].train.lr_final_scale, 0.0);
  EXPECT_CONTAINS(error_of(kMinimal, {"train.lr_decay_start=1.5"}),
                  "train.lr_decay_start: expected a value in [0, 1], got 1.5");
  EXPECT_CONTAINS(error_of(kMinimal, {"train.lr_final_scale=-1"}),
                  "train.lr_final_scale: expected a value in [0, 1], got -1");
}

}  // namespace
}  // namespace sacher::experiments

namespace sacher::experiments {
namespace {

const char* kSweep = R"(name: sweep
algorithms:
  - name: sac
  - name: ddpg
  - name: sacher
variants:
  - {label: alpha_0.01, algorithms: [sac], set: {agent.learn_alpha: false, agent.initial_alpha: 0.01}}
  - {label: entropy_-3, algorithms: [sac], set: {agent.target_entropy: -3}}
  - grid: {agent.exploration_noise: [0.1, 0.3], train.updates_per_episode: [50, 100]}
    algorithms: [ddpg]
seeds: [0, 1]
)";

TEST(Variants, TrialsAreAlgorithmsTimesVariantsTimesSeeds) {
  const ExperimentConfig e = parse_experiment(kSweep, "sweep.yaml");
  std::vector<std::string> labels;
  for (const auto& a : e.algorithms) labels.push_back(a.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"sac+alpha_0.01", "sac+entropy_-3",
                                              "ddpg+exploration_noise=0.1,updates_per_episode=50",
                                              "ddpg+exploration_noise=0.1,updates_per_episode=100",
                                              "ddpg+exploration_noise=0.3,updates_per_episode=50",
                                              "ddpg+exploration_noise=0.3,updates_per_episode=100",
                                              "sacher"}));
  EXPECT_EQ(e.trials().size(), 14u);
  EXPECT_EQ(e.trials()[2].dir_name(), "sac+entropy_-3/seed_0");
  EXPECT_FALSE(e.algorithms[0].agent.sac.learn_alpha);
  EXPECT_DOUBLE_EQ(e.algorithms[0].agent.sac.initial_alpha, 0.01);
  EXPECT_TRUE(e.algorithms[1].agent.sac.learn_alpha);
  EXPECT_DOUBLE_EQ(e.algorithms[1].agent.sac.target_entropy, -3);
  EXPECT_EQ(e.algorithms[1].preset, "sac");
  EXPECT_DOUBLE_EQ(e.algorithms[4].agent.exploration_noise, 0.3);
  EXPECT_EQ(e.algorithms[4].train.updates_per_episode, 50);
  EXPECT_EQ(e.algorithms[5].train.updates_per_episode, 100);
  EXPECT_EQ(e.algorithms[5].preset, "ddpg");
  // The untouched entry keeps its name, the experiment's train keys and its preset's sampler.
  EXPECT_EQ(e.algorithms[6].replay.sampler, SamplerKind::kHer);
  EXPECT_EQ(e.algorithms[6].train.updates_per_episode, e.train.updates_per_episode);
  // The resolved file lists the expanded entries and reads back to itself.
  EXPECT_EQ(e.resolved_yaml.find("variants"), std::string::npos);
  const ExperimentConfig again = parse_experiment(e.resolved_yaml, "config.yaml");
  EXPECT_EQ(again.resolved_yaml, e.resolved_yaml);
  EXPECT_EQ(again.trials().size(), 14u);
}

TEST(Variants, BadVariantsNameTheKey) {
  const std::string head = "name: s\nalgorithms:\n  - name: sac\n  - name: ddpg\nvariants:\n";
  // A key one algorithm lacks: scope it.
  EXPECT_CONTAINS(error_of(head + "  - grid: {agent.exploration_noise: [0.1, 0.2]}\n"),
                  "agent.exploration_noise: algorithm 'sac' (sac) has no such key; it is ddpg, "
                  "td3's: scope the "
                  "variant");
  EXPECT_CONTAINS(
      error_of(head + "  - grid: {agent.exploration_noise: [0.1, 0.2]}\n    algorithms: [ddpg]\n"),
      "(no error)");
  EXPECT_CONTAINS(error_of(head + "  - {label: x, set: {agent.lr_acter: 1}}\n"),
                  "exp.yaml:6: variants[0].set: "
                  "agent.lr_acter: unknown agent key");
  EXPECT_CONTAINS(error_of(head + "  - {label: x, set: {env.goal_radius: 1}}\n"),
                  "expected a key path inside an algorithm entry");
  EXPECT_CONTAINS(error_of(head + "  - {label: x, set: {train.epochs: 3}}\n"),
                  "train.epochs is the experiment's");
  EXPECT_CONTAINS(error_of(head + "  - {label: x, set: {replay.her_kk: 3}}\n"),
                  "unknown replay key");
  EXPECT_CONTAINS(error_of(head + "  - grid: {agent.gamma: []}\n"),
                  "variants[0].grid: agent.gamma: expected a non-empty list of values, got []");
  EXPECT_CONTAINS(error_of(head + "  - grid: {agent.gamma: 0.9}\n"),
                  "expected a non-empty list of values, got 0.9");
  EXPECT_CONTAINS(
      error_of(head +
               "  - {label: a, set: {agent.gamma: 0.9}}\n  - {label: a, set: {agent.tau: 0.1}}\n"),
      "two variants of 'sac' have the label 'a'");
  EXPECT_CONTAINS(error_of(head + "  - {label: a, algorithms: [td3], set: {agent.gamma: 0.9}}\n"),
                  "variants[0].algorithms: no algorithm is named 'td3'");
  EXPECT_CONTAINS(error_of(head + "  - {label: a}\n"),
                  "expected either `set` (with a `label`) or `grid`");
  EXPECT_CONTAINS(error_of(head + "  - {set: {agent.gamma: 0.9}}\n"),
                  "variants[0].label: this key is required");
  EXPECT_CONTAINS(error_of(head + "  - {label: a, sett: 1, set: {agent.gamma: 0.9}}\n"),
                  "unknown key");
  // Values are checked by the entry's own rules.
  EXPECT_CONTAINS(error_of(head + "  - {label: a, set: {agent.gamma: 2}}\n"),
                  "agent.gamma: expected a value in [0, 1]");
}

TEST(AlgorithmKeys, AKeyOfAnotherAlgorithmIsAnErrorAndTheResolvedConfigListsOnlyItsOwn) {
  const std::string sac = "name: k\nalgorithms:\n  - name: sac\n    agent: {policy_noise: 0.3}\n";
  EXPECT_CONTAINS(error_of(sac),
                  "algorithms[0].agent.policy_noise: algorithm sac has no key policy_noise (it is "
                  "td3's); the keys of sac are: algorithm, input_features");
  // TD3's old delay key names the key that replaced it.
  EXPECT_CONTAINS(error_of("name: k\nalgorithms:\n  - name: sac\n    agent: {policy_delay: 3}\n"),
                  "algorithms[0].agent.policy_delay: algorithm sac has no key policy_delay (TD3's "
                  "old name of actor_update_interval)");
  EXPECT_CONTAINS(error_of(kMinimal, {"algorithms.1.agent.exploration_noise=0.3"}),
                  "algorithm sac has no key exploration_noise");
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml");
  const YAML::Node resolved = YAML::Load(e.resolved_yaml);
  EXPECT_FALSE(resolved["algorithms"][1]["agent"]["exploration_noise"]);
  EXPECT_FALSE(resolved["algorithms"][1]["agent"]["policy_noise"]);
  EXPECT_TRUE(resolved["algorithms"][1]["agent"]["target_entropy"]);
  EXPECT_TRUE(resolved["algorithms"][2]["agent"]["exploration_noise"]);
  EXPECT_FALSE(resolved["algorithms"][2]["agent"]["target_entropy"]);
  // Run folders written before the key sets list every key with its default: still read.
  const ExperimentConfig old = parse_experiment(
      "name: k\nalgorithms:\n  - name: sac\n    agent: {policy_delay: 2, exploration_noise: 0.1, "
      "implementation: fast}\n",
      "config.yaml");
  EXPECT_EQ(old.resolved_yaml.find("policy_delay"), std::string::npos);
  EXPECT_EQ(old.resolved_yaml.find("implementation"), std::string::npos);
  // An entry's own train keys; the shared ones stay the experiment's.
  const ExperimentConfig own = parse_experiment(
      "name: k\nalgorithms:\n  - name: sac\n    train: {updates_per_episode: 7}\n  - name: ddpg\n",
      "exp.yaml");
  EXPECT_EQ(own.algorithms[0].train.updates_per_episode, 7);
  EXPECT_EQ(own.algorithms[1].train.updates_per_episode, 50);
  EXPECT_CONTAINS(error_of("name: k\nalgorithms:\n  - name: sac\n    train: {epochs: 7}\n"),
                  "train.epochs is the experiment's");
}

TEST(Modes, ParsedWhenLoadedWithTheAcceptedNamesInTheError) {
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml",
                                              {"train.schedule=per_step", "runner.launcher=slurm",
                                               "algorithms.0.replay.her_variant=sampled"});
  EXPECT_EQ(e.train.schedule, Schedule::kPerStep);
  EXPECT_EQ(e.runner.launcher, Launcher::kSlurm);
  EXPECT_EQ(e.algorithms[0].replay.her_variant, HerVariant::kSampled);
  EXPECT_STREQ(mode_name(Schedule::kPerEpisode), "per_episode");
  EXPECT_STREQ(mode_name(SamplerKind::kHer), "her");
  EXPECT_CONTAINS(e.resolved_yaml, "schedule: per_step");
  EXPECT_CONTAINS(error_of(kMinimal, {"train.schedule=sometimes"}),
                  "train.schedule: expected one of {per_episode, per_step}, got sometimes");
  EXPECT_CONTAINS(error_of(kMinimal, {"runner.launcher=pbs"}),
                  "expected one of {local, slurm}, got pbs");
  EXPECT_CONTAINS(error_of(kMinimal, {"algorithms.0.replay.sampler=per"}),
                  "expected one of {uniform, her}, got per");
  EXPECT_THROW(parse_launcher("pbs"), core::Error);
  EXPECT_EQ(parse_launcher("slurm"), Launcher::kSlurm);
}

TEST(HeldOutConfig, TheTestSetIsItsOwnAndAtLeastOneTask) {
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml");
  EXPECT_EQ(e.evaluation.validation_episodes, 1000);
  EXPECT_NE(e.evaluation.validation_seed, e.evaluation.seed);
  EXPECT_CONTAINS(error_of(kMinimal, {"evaluation.validation_episodes=0"}),
                  "evaluation.validation_episodes: expected a value >= 1, got 0");
  EXPECT_CONTAINS(error_of(kMinimal, {"evaluation.validation_seed=20220614"}),
                  "evaluation.validation_seed: expected a seed other than evaluation.seed");
}

TEST(HeldOutConfig, TheValidationSetKeepsItsOldNamesAndTheTestSplitItsOwnSeed) {
  // The validation set was the held-out test set: test_seed and test_episodes still read.
  const ExperimentConfig old = parse_experiment(
      kMinimal, "exp.yaml", {"evaluation.test_seed=7", "evaluation.test_episodes=30"});
  EXPECT_EQ(old.evaluation.validation_seed, 7u);
  EXPECT_EQ(old.evaluation.validation_episodes, 30);
  EXPECT_NE(old.resolved_yaml.find("validation_seed: 7"), std::string::npos);
  EXPECT_EQ(old.resolved_yaml.find("test_seed"), std::string::npos);
  EXPECT_CONTAINS(error_of(kMinimal, {"evaluation.test_seed=7", "evaluation.validation_seed=8"}),
                  "evaluation.test_seed: give validation_seed or its old name test_seed, not both");
  const ExperimentConfig e = parse_experiment(kMinimal, "exp.yaml");
  EXPECT_EQ(e.evaluation.test_split_seed, 20261224u);
  EXPECT_EQ(e.evaluation.test_split_episodes, 5000);
  for (const char* seed : {"evaluation.test_split_seed=1", "evaluation.test_split_seed=20220614"})
    EXPECT_CONTAINS(error_of(kMinimal, {seed}),
                    "evaluation.test_split_seed: expected a seed other than evaluation.seed and "
                    "validation_seed");
  EXPECT_CONTAINS(error_of(kMinimal, {"evaluation.test_split_episodes=0"}),
                  "evaluation.test_split_episodes: expected a value >= 1, got 0");
}

}  // namespace
}  // namespace sacher::experiments

namespace sacher::experiments {
namespace {

TEST(ResolvedConfig, NumbersAreWrittenInTheirShortestForm) {
  const ExperimentConfig e =
      parse_experiment(kMinimal, "exp.yaml", {"algorithms.0.agent.lr_alpha=1e-6"});
  for (const char* text : {"lr_actor: 0.0003", "gamma: 0.99", "tau: 0.005", "log_std_min: -20",
                           "lr_alpha: 1e-06", "exploration_noise: 0.1"})
    EXPECT_CONTAINS(e.resolved_yaml, text);
  EXPECT_EQ(e.resolved_yaml.find("0.00029999"), std::string::npos);
  EXPECT_EQ(e.resolved_yaml.find("0.98999"), std::string::npos);
  EXPECT_EQ(core::rule_number(0.1 + 0.2),
            "0.30000000000000004");  // a number that needs them keeps them
}

}  // namespace
}  // namespace sacher::experiments
