// Agents on fake batches: configuration, update mechanics (losses, parameter moves, Polyak,
// temperature), an independent SAC critic-loss computation, determinism and checkpoints.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "agent_parts.h"
#include "agent_test_util.h"
#include "algorithms.h"
#include "sacher/core/check.h"

namespace sacher::agents {
namespace {

using testing::AgentParts;
using testing::AgentTest;
using testing::AlgorithmTest;
using testing::batch_for_step;
using testing::identical;
using testing::parts_of;
using testing::small_config;
using testing::snapshot;
using testing::uav_dims;

bool same_stats(const UpdateStats& a, const UpdateStats& b) {
  return a.critic_loss == b.critic_loss && a.actor_loss == b.actor_loss && a.alpha == b.alpha &&
         a.alpha_loss == b.alpha_loss && a.entropy == b.entropy && a.q_mean == b.q_mean;
}

// ---------------------------------------------------------------------------------------------
// Configuration

TEST(AgentConfig, DefaultsFollowTable1) {
  core::Config root = core::Config::from_string("agent: {}\n", "test.yaml");
  core::Config node = root.child("agent");
  const AgentConfig c = load_agent_config(node);
  root.finish();
  EXPECT_EQ(c.algorithm, "sac");
  EXPECT_EQ(c.hidden, (std::vector<int>{256, 256}));  // 2 hidden layers of 256 units
  EXPECT_EQ(c.activation, Activation::kRelu);
  EXPECT_DOUBLE_EQ(c.lr_actor, 3e-4);
  EXPECT_DOUBLE_EQ(c.lr_critic, 3e-4);
  EXPECT_DOUBLE_EQ(c.sac.lr_alpha, 3e-4);
  EXPECT_DOUBLE_EQ(c.gamma, 0.99);
  EXPECT_DOUBLE_EQ(c.tau, 0.005);
  EXPECT_EQ(c.batch_size, 256);
  EXPECT_DOUBLE_EQ(c.sac.target_entropy, -1.0);
  EXPECT_DOUBLE_EQ(c.sac.log_std_min, -20.0);
  EXPECT_DOUBLE_EQ(c.sac.log_std_max, 2.0);
  EXPECT_DOUBLE_EQ(c.exploration_noise, 0.1);
  EXPECT_FALSE(c.normalize_observations);
  EXPECT_DOUBLE_EQ(c.normalizer_clip, 5.0);
  // Every value read, defaults included, lands in the resolved config.
  const YAML::Node resolved = root.resolved()["agent"];
  for (const char* key : {"algorithm", "hidden", "tau", "target_entropy", "initial_alpha",
                          "normalize_observations", "normalizer_eps", "device"})
    EXPECT_TRUE(resolved[key].IsDefined()) << key;
  // Only SAC's own keys: none of DDPG's or TD3's.
  for (const char* key : {"exploration_noise", "policy_noise", "noise_clip"})
    EXPECT_FALSE(resolved[key].IsDefined()) << key;
  EXPECT_EQ(agent_keys("sac").size(), resolved.size());
}

TEST(AgentConfig, ReadsEveryKey) {
  // Each algorithm's keys: TD3's first (with DDPG's exploration noise), then SAC's own.
  const std::string yaml =
      "agent:\n  algorithm: td3\n  hidden: [64, 32, 16]\n  activation: tanh\n  lr_actor: 1e-3\n"
      "  lr_critic: 2e-3\n  gamma: 0.95\n  tau: 0.01\n  batch_size: 128\n"
      "  exploration_noise: 0.3\n  policy_noise: 0.1\n  noise_clip: 0.4\n  actor_update_interval: "
      "4\n"
      "  target_update_interval: 3\n"
      "  normalize_observations: true\n  normalizer_clip: 3\n  normalizer_eps: 0.05\n"
      "  device: cpu\n";
  core::Config sac_root = core::Config::from_string(
      "agent:\n  lr_alpha: 5e-4\n  critics: 1\n  target_entropy: -2\n  initial_alpha: 0.2\n  "
      "learn_alpha: false\n"
      "  log_std_min: -5\n  log_std_max: 1\n  actor_update_interval: 2\n  target_update_interval: "
      "3\n",
      "sac.yaml");
  core::Config sac_node = sac_root.child("agent");
  const AgentConfig sac = load_agent_config(sac_node);
  EXPECT_NO_THROW(sac_root.finish());
  EXPECT_DOUBLE_EQ(sac.sac.lr_alpha, 5e-4);
  EXPECT_EQ(sac.sac.critics, 1);
  EXPECT_DOUBLE_EQ(sac.sac.target_entropy, -2.0);
  EXPECT_DOUBLE_EQ(sac.sac.initial_alpha, 0.2);
  EXPECT_FALSE(sac.sac.learn_alpha);
  EXPECT_DOUBLE_EQ(sac.sac.log_std_min, -5.0);
  EXPECT_DOUBLE_EQ(sac.sac.log_std_max, 1.0);
  EXPECT_EQ(sac.actor_update_interval, 2);
  EXPECT_EQ(sac.target_update_interval, 3);
  core::Config root = core::Config::from_string(yaml, "test.yaml");
  core::Config node = root.child("agent");
  const AgentConfig c = load_agent_config(node);
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(c.algorithm, "td3");
  EXPECT_EQ(c.hidden, (std::vector<int>{64, 32, 16}));
  EXPECT_EQ(c.activation, Activation::kTanh);
  EXPECT_DOUBLE_EQ(c.lr_actor, 1e-3);
  EXPECT_DOUBLE_EQ(c.lr_critic, 2e-3);
  EXPECT_DOUBLE_EQ(c.gamma, 0.95);
  EXPECT_DOUBLE_EQ(c.tau, 0.01);
  EXPECT_EQ(c.batch_size, 128);
  EXPECT_DOUBLE_EQ(c.exploration_noise, 0.3);
  EXPECT_DOUBLE_EQ(c.td3.policy_noise, 0.1);
  EXPECT_DOUBLE_EQ(c.td3.noise_clip, 0.4);
  EXPECT_EQ(c.actor_update_interval, 4);
  EXPECT_EQ(c.target_update_interval, 3);
  EXPECT_TRUE(c.normalize_observations);
  EXPECT_DOUBLE_EQ(c.normalizer_clip, 3.0);
  EXPECT_DOUBLE_EQ(c.normalizer_eps, 0.05);
}

std::string config_error(const std::string& yaml) {
  try {
    core::Config root = core::Config::from_string(yaml, "test.yaml");
    core::Config node = root.child("agent");
    load_agent_config(node);
    root.finish();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

// TD3's delay is actor_update_interval (and target_update_interval), defaults 2; its old key
// policy_delay reads as both and is not listed in the resolved config.
TEST(AgentConfig, TheActorDelayIsOneKeyAndTd3sOldNameStillReads) {
  const auto load = [](const std::string& yaml) {
    core::Config root = core::Config::from_string(yaml, "delay.yaml");
    core::Config node = root.child("agent");
    const AgentConfig c = load_agent_config(node);
    root.finish();
    return std::make_pair(c, root.resolved()["agent"]);
  };
  const auto [td3, td3_resolved] = load("agent:\n  algorithm: td3\n");
  EXPECT_EQ(td3.actor_update_interval, 2);
  EXPECT_EQ(td3.target_update_interval, 2);
  EXPECT_EQ(td3_resolved["actor_update_interval"].as<int>(), 2);
  const auto [ddpg, ddpg_resolved] = load("agent:\n  algorithm: ddpg\n");
  EXPECT_EQ(ddpg.actor_update_interval, 1);
  EXPECT_EQ(ddpg.target_update_interval, 1);
  const auto [old, old_resolved] = load("agent:\n  algorithm: td3\n  policy_delay: 3\n");
  EXPECT_EQ(old.actor_update_interval, 3);
  EXPECT_EQ(old.target_update_interval, 3);
  EXPECT_FALSE(old_resolved["policy_delay"].IsDefined());
  EXPECT_EQ(old_resolved["target_update_interval"].as<int>(), 3);
  // Run folders from before the key sets list policy_delay: 2 for every algorithm.
  EXPECT_EQ(load("agent:\n  algorithm: sac\n  policy_delay: 2\n").first.actor_update_interval, 1);
  EXPECT_NE(config_error("agent:\n  algorithm: sac\n  policy_delay: 3\n")
                .find("agent.policy_delay: algorithm sac has no key policy_delay (TD3's old name "
                      "of actor_update_interval)"),
            std::string::npos);
  EXPECT_NE(
      config_error("agent:\n  algorithm: td3\n  policy_delay: 3\n  actor_update_interval: 2\n")
          .find("agent.policy_delay: the old name of"),
      std::string::npos);
  EXPECT_NE(config_error("agent:\n  algorithm: td3\n  policy_delay: 0\n")
                .find("agent.policy_delay: expected an integer >= 1, got '0'"),
            std::string::npos);
}

TEST(AgentConfig, RejectsBadValuesNamingTheKey) {
  EXPECT_NE(config_error("agent:\n  tau: 1.5\n").find("agent.tau"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  tau: 0\n").find("agent.tau"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  algorithm: ppo\n").find("agent.algorithm"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  gamma: 1.2\n").find("agent.gamma"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  lr_critic: 0\n").find("agent.lr_critic"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  hidden: []\n").find("agent.hidden"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  hidden: [256, 0]\n").find("agent.hidden"), std::string::npos);
  EXPECT_NE(config_error("agent:\n  activation: gelu\n").find("agent.activation"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  log_std_min: 2\n  log_std_max: 2\n").find("agent.log_std_max"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  policy_delay: 0\n").find("agent.policy_delay"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  critics: 3\n").find("agent.critics"), std::string::npos);
  // SAC's critic count is SAC's key; DDPG's and TD3's follow from the algorithm.
  const std::string ddpg_critics = config_error("agent:\n  algorithm: ddpg\n  critics: 1\n");
  EXPECT_NE(ddpg_critics.find("algorithm ddpg has no key critics"), std::string::npos)
      << ddpg_critics;
  const std::string device_error = config_error("agent:\n  device: gpu\n");
  EXPECT_NE(device_error.find("agent.device"), std::string::npos) << device_error;
  EXPECT_NE(device_error.find("cpu"), std::string::npos) << device_error;  // the accepted value
  EXPECT_NE(config_error("agent:\n  taux: 0.1\n").find("agent.taux: unknown key"),
            std::string::npos);
  EXPECT_EQ(config_error("agent:\n  tau: 1\n"), "");
}

// A value given in YAML and the same value set in code fail with the same words (one rule each).
TEST(AgentConfig, LoaderAndCodeCheckSayTheSameForEachRule) {
  struct Case {
    std::string yaml;
    std::function<void(AgentConfig&)> set;
  };
  const std::vector<Case> cases = {
      {"tau: 1.5", [](AgentConfig& c) { c.tau = 1.5; }},
      {"gamma: -0.1", [](AgentConfig& c) { c.gamma = -0.1; }},
      {"lr_actor: 0", [](AgentConfig& c) { c.lr_actor = 0; }},
      {"batch_size: 0", [](AgentConfig& c) { c.batch_size = 0; }},
      {"algorithm: td3\n  actor_update_interval: 0",
       [](AgentConfig& c) { c.actor_update_interval = 0; }},
      {"algorithm: td3\n  noise_clip: -1", [](AgentConfig& c) { c.td3.noise_clip = -1; }},
      {"algorithm: ppo", [](AgentConfig& c) { c.algorithm = "ppo"; }},
      {"hidden: [256, 0]",
       [](AgentConfig& c) {
         c.hidden = {256, 0};
       }},
      {"log_std_min: 2", [](AgentConfig& c) { c.sac.log_std_min = 2; }},
  };
  for (const Case& k : cases) {
    const std::string from_yaml = config_error("agent:\n  " + k.yaml + "\n");
    ASSERT_FALSE(from_yaml.empty()) << k.yaml;
    AgentConfig c;
    k.set(c);
    std::string from_code;
    try {
      check_agent_config(c);
    } catch (const core::Error& e) {
      from_code = e.what();
    }
    ASSERT_FALSE(from_code.empty()) << k.yaml;
    // "test.yaml:2: agent.tau: expected ..., got 1.5" and "agent.tau: expected ..., got 1.5 [at
    // ...]"
    const std::string words = from_code.substr(0, from_code.find(" [at "));
    EXPECT_NE(from_yaml.find(words.substr(0, words.find(", got"))), std::string::npos)
        << k.yaml << "\n  yaml: " << from_yaml << "\n  code: " << from_code;
  }
  check_agent_config(AgentConfig());  // the defaults pass
}

TEST(MakeAgent, EveryRegisteredAlgorithmIsBuiltByNameAndOthersAreRefused) {
  at::set_num_threads(1);
  std::vector<std::string> names;
  for (const AlgorithmEntry& entry : algorithm_registry()) {
    names.push_back(entry.name);
    EXPECT_FALSE(entry.description.empty()) << entry.name;
    auto agent = make_agent(small_config(entry.name), {5, 2, 1}, 3);
    EXPECT_EQ(agent->algorithm(), entry.name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"sac", "ddpg", "td3"}));
  EXPECT_EQ(algorithm_names(), names);
  AgentConfig other = small_config("sac");
  other.algorithm = "ppo";
  EXPECT_THROW(make_agent(other, {5, 2, 1}, 3), core::Error);
}

TEST(MakeAgent, RejectsBadDimsAndConfig) {
  AgentConfig c = small_config("sac");
  EXPECT_THROW(make_agent(c, {0, 2, 1}, 1), core::Error);
  EXPECT_THROW(make_agent(c, {5, 2, 0}, 1), core::Error);
  c.tau = 0.0;
  EXPECT_THROW(make_agent(c, uav_dims(), 1), core::Error);
  c = small_config("a2c");
  EXPECT_THROW(make_agent(c, uav_dims(), 1), core::Error);
}

TEST_F(AgentTest, UpdateRejectsBatchOfOtherDims) {
  auto agent = make_agent(small_config("sac"), uav_dims(), 1);
  const core::Batch wrong = batch_for_step(0, 8, {4, 2, 1});
  EXPECT_THROW(agent->update(wrong), core::Error);
  core::Batch empty;
  empty.resize(0, 5, 2, 1);
  EXPECT_THROW(agent->update(empty), core::Error);
}

TEST_F(AgentTest, FactoryMakesTheNamedAlgorithm) {
  for (const std::string algorithm : {"sac", "ddpg", "td3"}) {
    auto agent = make_agent(small_config(algorithm), uav_dims(), 1);
    EXPECT_EQ(agent->algorithm(), algorithm);
    EXPECT_EQ(agent->update_count(), 0);
    EXPECT_EQ(agent->dims().obs_dim, 5);
    EXPECT_EQ(agent->config().hidden, (std::vector<int>{16, 16}));
  }
}

// ---------------------------------------------------------------------------------------------
// Update mechanics, every algorithm

TEST_P(AlgorithmTest, UpdateGivesFiniteLossesAndMovesEveryNetwork) {
  AgentConfig config = small_config(GetParam());
  auto agent = make_agent(config, uav_dims(), 11);
  const AgentParts nets = parts_of(*agent);
  const auto before = snapshot(nets.all());
  // Two updates: TD3's delayed actor and targets move on the second.
  for (int step = 0; step < 2; ++step) {
    const UpdateStats s = agent->update(batch_for_step(step, config.batch_size, uav_dims()));
    for (double v : {s.critic_loss, s.actor_loss, s.alpha, s.alpha_loss, s.entropy, s.q_mean})
      EXPECT_TRUE(std::isfinite(v));
    EXPECT_GT(s.critic_loss, 0.0);
  }
  EXPECT_EQ(agent->update_count(), 2);
  const auto after = snapshot(nets.all());
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_FALSE(torch::equal(before[i], after[i])) << "tensor " << i << " did not move";
  // The actions the agent takes change with its actor.
  std::vector<float> a(1);
  const std::vector<float> x = {5, 5, 10, 0.5f, 0, 15, 15};
  agent->act(x.data(), 1, true, a.data());
  EXPECT_GE(a[0], -1.0f);
  EXPECT_LE(a[0], 1.0f);
}

TEST_P(AlgorithmTest, TargetsMoveByThePolyakRuleExactly) {
  AgentConfig config = small_config(GetParam());
  config.tau = 0.2;
  auto agent = make_agent(config, uav_dims(), 5);
  const AgentParts nets = parts_of(*agent);
  // Targets start as exact copies of their online networks (separate tensors, not aliases).
  EXPECT_TRUE(identical(snapshot(nets.targets), snapshot(nets.target_sources)));
  for (size_t i = 0; i < nets.targets.size(); ++i)
    EXPECT_NE(nets.targets[i].data_ptr(), nets.target_sources[i].data_ptr());

  for (int step = 0; step < 4; ++step) {
    const auto targets_before = snapshot(nets.targets);
    agent->update(batch_for_step(step, config.batch_size, uav_dims()));
    const auto sources_after = snapshot(nets.target_sources);
    const auto targets_after = snapshot(nets.targets);
    const bool target_step = agent->update_count() % config.target_update_interval == 0;
    if (!target_step) {
      EXPECT_TRUE(identical(targets_after, targets_before)) << "targets moved off their interval";
      continue;
    }
    for (size_t i = 0; i < targets_after.size(); ++i) {
      // Bit for bit against the rule applied to copies taken before the update (two float
      // products and a float sum) ...
      const torch::Tensor expected =
          targets_before[i].mul(1.0 - config.tau).add(sources_after[i].mul(config.tau));
      EXPECT_TRUE(torch::equal(targets_after[i], expected)) << "step " << step << " tensor " << i;
      // ... and within float rounding of the same rule evaluated in double precision.
      const torch::Tensor exact = (1.0 - config.tau) * targets_before[i].to(torch::kFloat64) +
                                  config.tau * sources_after[i].to(torch::kFloat64);
      EXPECT_LT((targets_after[i].to(torch::kFloat64) - exact).abs().max().item<double>(), 1e-6);
    }
  }
}

TEST_P(AlgorithmTest, SameSeedGivesIdenticalLossesAndActions) {
  AgentConfig config = small_config(GetParam());
  config.normalize_observations = true;
  auto a = make_agent(config, uav_dims(), 42);
  auto b = make_agent(config, uav_dims(), 42);
  auto other = make_agent(config, uav_dims(), 43);
  core::Rng rng(7);
  bool other_differs = false;
  for (int step = 0; step < 300; ++step) {
    const core::Batch batch = batch_for_step(step % 50, config.batch_size, uav_dims());
    for (Agent* agent : {a.get(), b.get(), other.get()}) agent->observe(batch.obs_goal.data(), 4);
    const std::vector<float> x = testing::fake_inputs(rng, 3, uav_dims());
    std::vector<float> act_a(3), act_b(3), act_other(3);
    const bool deterministic = step % 2 == 0;
    a->act(x.data(), 3, deterministic, act_a.data());
    b->act(x.data(), 3, deterministic, act_b.data());
    other->act(x.data(), 3, deterministic, act_other.data());
    ASSERT_EQ(act_a, act_b) << "step " << step;
    other_differs = other_differs || act_a != act_other;
    const UpdateStats sa = a->update(batch), sb = b->update(batch);
    ASSERT_TRUE(same_stats(sa, sb)) << "step " << step;
    other->update(batch);
  }
  EXPECT_TRUE(identical(snapshot(parts_of(*a).all()), snapshot(parts_of(*b).all())));
  EXPECT_TRUE(other_differs) << "another seed should give other actions";
}

TEST_P(AlgorithmTest, SameSeedIsDeterministicAtTable1Sizes) {
  const AgentConfig config = testing::table1_config(GetParam());
  auto a = make_agent(config, uav_dims(), 2022);
  auto b = make_agent(config, uav_dims(), 2022);
  for (int step = 0; step < 3; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, uav_dims());
    ASSERT_TRUE(same_stats(a->update(batch), b->update(batch))) << "step " << step;
  }
  std::vector<float> act_a(256), act_b(256);
  const core::Batch batch = batch_for_step(9, 256, uav_dims());
  a->act(batch.obs_goal.data(), 256, false, act_a.data());
  b->act(batch.obs_goal.data(), 256, false, act_b.data());
  EXPECT_EQ(act_a, act_b);
  EXPECT_TRUE(identical(snapshot(parts_of(*a).all()), snapshot(parts_of(*b).all())));
}

/// Runs `steps` training steps starting at `first`: observe, act (stochastic and deterministic),
/// update; appends every stat and action to `trace`.
void run_steps(Agent& agent, int first, int steps, int batch_size, std::vector<double>& trace) {
  const AgentDims dims = agent.dims();
  for (int step = first; step < first + steps; ++step) {
    const core::Batch batch = batch_for_step(step, batch_size, dims);
    agent.observe(batch.obs_goal.data(), 8);
    core::Rng rng = core::make_rng(99, "inputs-" + std::to_string(step));
    const std::vector<float> x = testing::fake_inputs(rng, 4, dims);
    std::vector<float> act(4 * dims.action_dim);
    for (bool deterministic : {false, true}) {
      agent.act(x.data(), 4, deterministic, act.data());
      trace.insert(trace.end(), act.begin(), act.end());
    }
    const UpdateStats s = agent.update(batch);
    trace.insert(trace.end(),
                 {s.critic_loss, s.actor_loss, s.alpha, s.alpha_loss, s.entropy, s.q_mean});
  }
}

TEST_P(AlgorithmTest, SaveLoadContinueEqualsRunningStraightThrough) {
  AgentConfig config = small_config(GetParam());
  config.normalize_observations = GetParam() != "ddpg";  // both normaliser states are covered
  const AgentDims dims = uav_dims();
  testing::TempDir dir("save_load_" + GetParam());
  const std::string path = dir.file("agent.ckpt");

  std::vector<double> straight_trace;
  auto straight = make_agent(config, dims, 7);
  run_steps(*straight, 0, 21, config.batch_size, straight_trace);  // odd: TD3 mid-delay
  straight_trace.clear();
  run_steps(*straight, 21, 30, config.batch_size, straight_trace);

  auto first = make_agent(config, dims, 7);
  std::vector<double> ignored;
  run_steps(*first, 0, 21, config.batch_size, ignored);
  first->save(path);
  EXPECT_TRUE(core::path_exists(path));

  auto resumed = make_agent(config, dims, 12345);  // another seed: all state comes from the file
  resumed->load(path);
  EXPECT_EQ(resumed->update_count(), 21);
  std::vector<double> resumed_trace;
  run_steps(*resumed, 21, 30, config.batch_size, resumed_trace);

  ASSERT_EQ(straight_trace.size(), resumed_trace.size());
  for (size_t i = 0; i < straight_trace.size(); ++i)
    ASSERT_EQ(straight_trace[i], resumed_trace[i]) << "trace entry " << i;
  EXPECT_TRUE(identical(snapshot(parts_of(*straight).all()), snapshot(parts_of(*resumed).all())));
  // Nothing but the checkpoint is left in the folder (the write went through a renamed temp).
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

INSTANTIATE_TEST_SUITE_P(Agents, AlgorithmTest, ::testing::Values("sac", "ddpg", "td3"),
                         [](const auto& info) { return info.param; });

// SAC with one critic: one critic and one target, which move; a checkpoint names them "critic"
// and "target_critic", continues bit for bit, and does not load into a twin-critic agent.
TEST_F(AgentTest, SacSingleCriticTrainsAndRoundTrips) {
  AgentConfig config = small_config("sac");
  config.sac.critics = 1;
  const AgentDims dims = uav_dims();
  auto straight = make_agent(config, dims, 7);
  auto& sac = dynamic_cast<SacAgent&>(*straight);
  ASSERT_EQ(sac.critic_count(), 1u);
  EXPECT_THROW(sac.critic(1), std::out_of_range);
  const auto before = snapshot(parts_of(*straight).all());
  std::vector<double> trace, ignored;
  run_steps(*straight, 0, 5, config.batch_size, ignored);
  EXPECT_TRUE(testing::all_moved(before, snapshot(parts_of(*straight).all())));

  testing::TempDir dir("sac_single_critic");
  const std::string path = dir.file("agent.ckpt");
  straight->save(path);
  run_steps(*straight, 5, 6, config.batch_size, trace);
  auto resumed = make_agent(config, dims, 12345);
  resumed->load(path);
  std::vector<double> resumed_trace;
  run_steps(*resumed, 5, 6, config.batch_size, resumed_trace);
  EXPECT_EQ(trace, resumed_trace);
  EXPECT_TRUE(identical(snapshot(parts_of(*straight).all()), snapshot(parts_of(*resumed).all())));

  auto twin = make_agent(small_config("sac"), dims, 7);
  try {
    twin->load(path);
    ADD_FAILURE() << "a single-critic checkpoint loaded into a twin-critic agent";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// SAC specifics

TEST_F(AgentTest, SacTemperatureMovesTowardTheTargetEntropy) {
  for (const double target : {-1.0, 5.0}) {
    AgentConfig config = small_config("sac");
    config.sac.target_entropy = target;
    SacAgent agent(config, uav_dims(), 3);
    const double alpha_before = agent.alpha();
    const UpdateStats s = agent.update(batch_for_step(0, config.batch_size, uav_dims()));
    EXPECT_DOUBLE_EQ(s.alpha, alpha_before);
    // J(alpha) = E[-alpha (log pi + H_target)] = alpha (entropy - H_target), eq. (6), so
    // dJ / dlog_alpha = alpha (entropy - H_target): positive while the entropy is above target.
    EXPECT_NEAR(s.alpha_loss, s.alpha * (s.entropy - target), 1e-5 * (1 + std::abs(s.alpha_loss)));
    const double gradient_sign = s.entropy > target ? 1.0 : -1.0;
    // The entropy of a tanh-squashed Gaussian on (-1, 1) is at most log 2.
    EXPECT_EQ(gradient_sign, target < 0 ? 1.0 : -1.0) << "entropy " << s.entropy;
    // Adam's first step moves log alpha by lr against the gradient's sign.
    EXPECT_NEAR(std::log(agent.alpha()) - std::log(alpha_before),
                -gradient_sign * config.sac.lr_alpha, 1e-7);
    if (target < 0) {
      EXPECT_LT(agent.alpha(), alpha_before);
    } else {
      EXPECT_GT(agent.alpha(), alpha_before);
    }
  }
}

TEST_F(AgentTest, SacFixedTemperatureStaysPut) {
  AgentConfig config = small_config("sac");
  config.sac.learn_alpha = false;
  config.sac.initial_alpha = 0.2;
  SacAgent agent(config, uav_dims(), 3);
  for (int step = 0; step < 3; ++step) {
    const UpdateStats s = agent.update(batch_for_step(step, config.batch_size, uav_dims()));
    EXPECT_NEAR(s.alpha, 0.2, 1e-7);
    EXPECT_EQ(s.alpha_loss, 0.0);
  }
  EXPECT_NEAR(agent.alpha(), 0.2, 1e-7);
}

TEST_F(AgentTest, SacActorAndTargetIntervals) {
  AgentConfig config = small_config("sac");
  config.actor_update_interval = 2;
  config.target_update_interval = 3;
  SacAgent agent(config, uav_dims(), 4);
  const auto actor0 = snapshot(agent.actor()->parameters());
  const auto target0 = snapshot(agent.target_critic(0)->parameters());
  const double alpha0 = agent.alpha();
  agent.update(batch_for_step(0, config.batch_size, uav_dims()));
  EXPECT_TRUE(identical(snapshot(agent.actor()->parameters()), actor0));
  EXPECT_EQ(agent.alpha(), alpha0);
  agent.update(batch_for_step(1, config.batch_size, uav_dims()));
  EXPECT_TRUE(testing::all_moved(actor0, snapshot(agent.actor()->parameters())));
  EXPECT_NE(agent.alpha(), alpha0);
  EXPECT_TRUE(identical(snapshot(agent.target_critic(0)->parameters()), target0));
  agent.update(batch_for_step(2, config.batch_size, uav_dims()));
  EXPECT_TRUE(testing::all_moved(target0, snapshot(agent.target_critic(0)->parameters())));
}

/// Sets every parameter of `module` to a fixed pattern 0.5 sin(0.7 k + offset), k the index.
void set_known_weights(torch::nn::Module& module, double offset) {
  torch::NoGradGuard no_grad;
  for (auto& p : module.parameters()) {
    const torch::Tensor k = torch::arange(p.numel(), torch::kFloat64);
    p.copy_((0.5 * torch::sin(0.7 * k + offset)).reshape(p.sizes()));
    offset += 1.3;
  }
}

/// Linear layer in double precision from a module's weights.
torch::Tensor linear64(const torch::Tensor& x, const Dense& layer) {
  return x.matmul(layer->weight.detach().to(torch::kFloat64).t()) +
         layer->bias.detach().to(torch::kFloat64);
}

/// An MLP forward pass in double precision, ReLU between layers.
torch::Tensor mlp64(torch::Tensor x, const Mlp& mlp) {
  const auto& layers = mlp->layers();
  for (size_t i = 0; i < layers.size(); ++i) {
    x = linear64(x, layers[i]);
    if (i + 1 < layers.size()) x = x.clamp_min(0.0);
  }
  return x;
}

TEST_F(AgentTest, SacCriticLossMatchesAnIndependentComputation) {
  AgentConfig config = small_config("sac");
  config.hidden = {4};
  config.sac.initial_alpha = 0.5;
  config.gamma = 0.9;
  const AgentDims dims{2, 1, 1};
  SacAgent agent(config, dims, 8);
  set_known_weights(*agent.actor(), 0.0);
  set_known_weights(*agent.critic(0), 1.0);
  set_known_weights(*agent.critic(1), 2.0);
  set_known_weights(*agent.target_critic(0), 3.0);
  set_known_weights(*agent.target_critic(1), 4.0);

  core::Batch batch;
  batch.resize(3, 2, 1, 1);
  batch.obs_goal = {0.5f, -1.0f, 2.0f, 1.5f, 0.25f, -0.5f, -2.0f, 1.0f, 0.0f};
  batch.next_obs_goal = {0.6f, -0.8f, 2.0f, 1.2f, 0.5f, -0.5f, -1.5f, 0.7f, 0.0f};
  batch.action = {0.3f, -0.7f, 0.9f};
  batch.reward = {-0.5f, -1.0f, 0.25f};
  batch.done = {0.0f, 1.0f, 0.0f};

  // The update's first draw is the next-action noise [B, A] from the agent's generator.
  at::Generator replay = agent.generator().clone();
  const torch::Tensor noise = torch::randn({3, 1}, replay, torch::kFloat32).to(torch::kFloat64);

  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  const torch::Tensor s =
      torch::tensor(std::vector<double>(batch.obs_goal.begin(), batch.obs_goal.end()), f64)
          .view({3, 3});
  const torch::Tensor s2 =
      torch::tensor(std::vector<double>(batch.next_obs_goal.begin(), batch.next_obs_goal.end()),
                    f64)
          .view({3, 3});
  const torch::Tensor a =
      torch::tensor(std::vector<double>(batch.action.begin(), batch.action.end()), f64)
          .view({3, 1});
  const torch::Tensor r =
      torch::tensor(std::vector<double>(batch.reward.begin(), batch.reward.end()), f64)
          .view({3, 1});
  const torch::Tensor d =
      torch::tensor(std::vector<double>(batch.done.begin(), batch.done.end()), f64).view({3, 1});

  // Policy at s': u = mean + std * noise, a' = tanh(u), log pi = log N(u; mean, std) - log(1 -
  // a'^2).
  const torch::Tensor h = linear64(s2, agent.actor()->trunk()->layers()[0]).clamp_min(0.0);
  const torch::Tensor mean = linear64(h, agent.actor()->mean_head());
  const torch::Tensor log_std = linear64(h, agent.actor()->log_std_head()).clamp(-20.0, 2.0);
  const torch::Tensor std = log_std.exp();
  const torch::Tensor u = mean + std * noise;
  const torch::Tensor next_action = u.tanh();
  const torch::Tensor log_pi = -0.5 * ((u - mean) / std).square() - log_std -
                               0.5 * std::log(2.0 * M_PI) - (1.0 - next_action.square()).log();
  const torch::Tensor next_in = torch::cat({s2, next_action}, 1);
  const torch::Tensor v_next =
      torch::min(mlp64(next_in, agent.target_critic(0)), mlp64(next_in, agent.target_critic(1))) -
      0.5 * log_pi;
  const torch::Tensor y = r + 0.9 * (1.0 - d) * v_next;
  const torch::Tensor in = torch::cat({s, a}, 1);
  const torch::Tensor q1 = mlp64(in, agent.critic(0)), q2 = mlp64(in, agent.critic(1));
  const double expected_loss =
      0.5 * ((q1 - y).square().mean() + (q2 - y).square().mean()).item<double>();

  const UpdateStats stats = agent.update(batch);
  EXPECT_NEAR(stats.critic_loss, expected_loss, 1e-5 * std::abs(expected_loss));
  EXPECT_NEAR(stats.q_mean, q1.mean().item<double>(), 1e-6);
  EXPECT_NEAR(stats.alpha, 0.5, 1e-7);
  EXPECT_GT(expected_loss, 0.01);  // the example is not degenerate
}

TEST_F(AgentTest, SquashedGaussianLogProbMatchesTheDirectFormula) {
  at::Generator gen = make_torch_generator(1);
  const torch::Tensor mean = torch::tensor({{0.3f, -1.2f}, {2.0f, 0.0f}});
  const torch::Tensor log_std = torch::tensor({{-0.5f, 0.2f}, {-1.0f, 0.7f}});
  at::Generator replay = gen.clone();
  const SquashedSample sample = sample_squashed_gaussian(mean, log_std, gen);
  const torch::Tensor noise = torch::randn({2, 2}, replay, torch::kFloat32).to(torch::kFloat64);
  const torch::Tensor m = mean.to(torch::kFloat64), ls = log_std.to(torch::kFloat64);
  const torch::Tensor u = m + ls.exp() * noise;
  const torch::Tensor log_pi =
      (-0.5 * noise.square() - ls - 0.5 * std::log(2 * M_PI) - (1 - u.tanh().square()).log())
          .sum(1, true);
  EXPECT_TRUE(torch::allclose(sample.action.to(torch::kFloat64), u.tanh(), 1e-6, 1e-6));
  EXPECT_TRUE(torch::allclose(sample.log_prob.to(torch::kFloat64), log_pi, 1e-5, 1e-5));
}

// ---------------------------------------------------------------------------------------------
// Observation normaliser

TEST_F(AgentTest, NormaliserFollowsRunningMeanAndStdWithClipping) {
  ObsNormalizer normalizer(2, true, 5.0, 0.01, torch::kCPU);
  // Before any data: identity statistics.
  EXPECT_TRUE(torch::equal(normalizer.mean(), torch::zeros({2})));
  EXPECT_TRUE(torch::equal(normalizer.std(), torch::ones({2})));
  const std::vector<float> rows = {1.0f, 10.0f, 3.0f, 10.0f, 5.0f, 10.0f, 7.0f, 10.0f};
  normalizer.update(rows.data(), 4);
  EXPECT_EQ(normalizer.count(), 4);
  // Column 0: mean 4, var 5; column 1: constant, std floored at eps.
  EXPECT_NEAR(normalizer.mean()[0].item<double>(), 4.0, 1e-6);
  EXPECT_NEAR(normalizer.std()[0].item<double>(), std::sqrt(5.0), 1e-6);
  EXPECT_NEAR(normalizer.std()[1].item<double>(), 0.01, 1e-8);
  const torch::Tensor x = torch::tensor({{4.0f + 2.0f * std::sqrt(5.0f), 10.5f}});
  const torch::Tensor z = normalizer.normalize(x);
  EXPECT_NEAR(z[0][0].item<double>(), 2.0, 1e-5);
  EXPECT_NEAR(z[0][1].item<double>(), 5.0, 1e-6);  // (0.5 / 0.01) clipped to 5
  ObsNormalizer off(2, false, 5.0, 0.01, torch::kCPU);
  off.update(rows.data(), 4);
  EXPECT_EQ(off.count(), 0);
  EXPECT_TRUE(torch::equal(off.normalize(x), x));
}

TEST_F(AgentTest, ObserveFeedsTheAgentNormaliserOnlyWhenEnabled) {
  AgentConfig config = small_config("ddpg");
  config.normalize_observations = true;
  DeterministicAgent on(DeterministicRule::ddpg(), config, uav_dims(), 1);
  const core::Batch batch = batch_for_step(0, 16, uav_dims());
  on.observe(batch.obs_goal.data(), 16);
  EXPECT_EQ(on.normalizer().count(), 16);
  config.normalize_observations = false;
  DeterministicAgent off(DeterministicRule::ddpg(), config, uav_dims(), 1);
  off.observe(batch.obs_goal.data(), 16);
  EXPECT_EQ(off.normalizer().count(), 0);
}

TEST_F(AgentTest, ExplorationNoiseIsSeededAndClipped) {
  AgentConfig config = small_config("td3");
  config.exploration_noise = 5.0;  // large: most actions clip
  auto a = make_agent(config, uav_dims(), 21);
  core::Rng rng(3);
  const std::vector<float> x = testing::fake_inputs(rng, 64, uav_dims());
  std::vector<float> mu(64), noisy(64);
  a->act(x.data(), 64, true, mu.data());
  a->start_episode();  // normal noise keeps no state: the draws below are unchanged by it
  a->act(x.data(), 64, false, noisy.data());
  int at_bound = 0;
  for (int i = 0; i < 64; ++i) {
    EXPECT_LE(std::abs(noisy[i]), 1.0f);
    at_bound += std::abs(noisy[i]) == 1.0f;
  }
  EXPECT_GT(at_bound, 32);
  EXPECT_NE(mu, noisy);
  // The noise comes from the "exploration" stream, in row-major order.
  core::Rng exploration = core::make_rng(21, "exploration");
  for (int i = 0; i < 64; ++i) {
    const float expected = std::min(
        1.0f, std::max(-1.0f, mu[i] + static_cast<float>(5.0 * core::normal01(exploration))));
    EXPECT_EQ(noisy[i], expected) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Ornstein-Uhlenbeck exploration (DDPG, TD3; SB3 OrnsteinUhlenbeckActionNoise)

TEST(AgentConfig, OrnsteinUhlenbeckKeysAreDdpgsAndTd3s) {
  for (const std::string algorithm : {"ddpg", "td3"}) {
    core::Config root = core::Config::from_string(
        "agent:\n  algorithm: " + algorithm +
            "\n  noise_type: ornstein_uhlenbeck\n  ou_theta: 0.3\n  ou_dt: 0.05\n",
        "ou.yaml");
    core::Config node = root.child("agent");
    const AgentConfig c = load_agent_config(node);
    EXPECT_NO_THROW(root.finish());
    EXPECT_EQ(c.noise_type, "ornstein_uhlenbeck");
    EXPECT_DOUBLE_EQ(c.ou_theta, 0.3);
    EXPECT_DOUBLE_EQ(c.ou_dt, 0.05);
    const std::vector<std::string> keys = agent_keys(algorithm);  // what `sacher config` lists
    for (const char* key : {"noise_type", "ou_theta", "ou_dt"})
      EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << algorithm << " " << key;
    // The defaults: today's Gaussian noise, SB3's theta and dt, in the resolved config.
    core::Config plain_root =
        core::Config::from_string("agent:\n  algorithm: " + algorithm + "\n", "plain.yaml");
    core::Config plain_node = plain_root.child("agent");
    const AgentConfig plain = load_agent_config(plain_node);
    plain_root.finish();
    EXPECT_EQ(plain.noise_type, "normal");
    EXPECT_DOUBLE_EQ(plain.ou_theta, 0.15);
    EXPECT_DOUBLE_EQ(plain.ou_dt, 0.01);
    EXPECT_EQ(plain_root.resolved()["agent"]["noise_type"].as<std::string>(), "normal");
  }
  EXPECT_NE(config_error("agent:\n  noise_type: ornstein_uhlenbeck\n")
                .find("algorithm sac has no key noise_type"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  algorithm: td3\n  noise_type: pink\n").find("agent.noise_type"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  algorithm: ddpg\n  ou_dt: 0\n").find("agent.ou_dt"),
            std::string::npos);
  EXPECT_NE(config_error("agent:\n  algorithm: ddpg\n  ou_theta: -1\n").find("agent.ou_theta"),
            std::string::npos);
}

AgentConfig ou_config(const std::string& algorithm) {
  AgentConfig config = small_config(algorithm);
  config.noise_type = "ornstein_uhlenbeck";
  config.exploration_noise = 0.3;
  config.ou_theta = 0.5;  // not SB3's defaults: the test sees that both are used
  config.ou_dt = 0.2;
  return config;
}

// The noisy actions are clip(mu + x, -1, 1) with x the recursion x <- x + theta (0 - x) dt +
// sigma sqrt(dt) z on the exploration stream's normal draws (row-major, one process per row and
// action), computed here by hand; start_episode() returns x to 0; deterministic acts draw nothing.
TEST_F(AgentTest, OrnsteinUhlenbeckNoiseFollowsItsRecursionAndRestartsEachEpisode) {
  for (const std::string algorithm : {"ddpg", "td3"}) {
    SCOPED_TRACE(algorithm);
    const AgentConfig config = ou_config(algorithm);
    const AgentDims dims{5, 2, 2};
    const int rows = 3, count = rows * dims.action_dim;
    auto agent = make_agent(config, dims, 21);
    core::Rng input_rng(4);
    const std::vector<float> x = testing::fake_inputs(input_rng, rows, dims);
    std::vector<float> mu(count), noisy(count), again(count);
    agent->act(x.data(), rows, true, mu.data());

    core::Rng draws = core::make_rng(21, "exploration");
    std::vector<double> state(count, 0.0);
    const double sigma = config.exploration_noise, theta = config.ou_theta, dt = config.ou_dt;
    double largest_noise = 0.0;
    for (int step = 0; step < 12; ++step) {
      if (step == 7) {
        agent->start_episode();
        state.assign(count, 0.0);
      }
      agent->act(x.data(), rows, false, noisy.data());
      for (int i = 0; i < count; ++i) {
        state[i] = state[i] + theta * (0.0 - state[i]) * dt +
                   sigma * std::sqrt(dt) * core::normal01(draws);
        const float expected =
            std::min(1.0f, std::max(-1.0f, mu[i] + static_cast<float>(state[i])));
        EXPECT_FLOAT_EQ(noisy[i], expected) << "step " << step << " value " << i;
        largest_noise = std::max(largest_noise, std::abs(state[i]));
      }
      agent->act(x.data(), rows, true, again.data());  // draws nothing, moves no process
      EXPECT_EQ(again, mu);
    }
    EXPECT_GT(largest_noise, 0.05);  // the noise is there and not clipped away
    // Right after a reset the process starts from 0: its first value is sigma sqrt(dt) z.
    agent->start_episode();
    core::Rng next = draws;
    agent->act(x.data(), rows, false, noisy.data());
    EXPECT_FLOAT_EQ(
        noisy[0],
        std::min(1.0f, std::max(-1.0f, mu[0] + static_cast<float>(sigma * std::sqrt(dt) *
                                                                  core::normal01(next)))));
    // Within an episode the row count stays; a new episode may choose another one.
    EXPECT_THROW(agent->act(x.data(), 1, false, noisy.data()), core::Error);
    agent->start_episode();
    EXPECT_NO_THROW(agent->act(x.data(), 1, false, noisy.data()));
  }
}

// The processes' state is part of the checkpoint: saved mid-episode, a loaded agent continues
// the same noise bit for bit; a checkpoint written before the state existed reads it as 0.
TEST_F(AgentTest, OrnsteinUhlenbeckStateIsPartOfTheCheckpoint) {
  const AgentConfig config = ou_config("td3");
  const AgentDims dims = uav_dims();
  core::Rng input_rng(6);
  const std::vector<float> x = testing::fake_inputs(input_rng, 2, dims);
  const auto noisy_acts = [&](Agent& agent, int steps) {
    std::vector<float> trace, a(2);
    for (int t = 0; t < steps; ++t) {
      agent.act(x.data(), 2, false, a.data());
      trace.insert(trace.end(), a.begin(), a.end());
    }
    return trace;
  };
  testing::TempDir dir("ou_checkpoint");
  auto straight = make_agent(config, dims, 5);
  noisy_acts(*straight, 6);
  straight->save(dir.file("agent.ckpt"));
  const std::vector<float> expected = noisy_acts(*straight, 6);
  auto resumed = make_agent(config, dims, 999);
  resumed->load(dir.file("agent.ckpt"));
  EXPECT_EQ(noisy_acts(*resumed, 6), expected);
  // Without its state the same draws give other actions (the state carried something).
  auto restarted = make_agent(config, dims, 999);
  restarted->load(dir.file("agent.ckpt"));
  restarted->start_episode();
  EXPECT_NE(noisy_acts(*restarted, 6), expected);

  // The format-1 DDPG file of the checkpoint suite has no such entry: as after a reset.
  AgentConfig old_config = testing::table1_config("ddpg");
  old_config.hidden = {8, 8};
  old_config.noise_type = "ornstein_uhlenbeck";
  const std::string v1 =
      std::string(SACHER_SOURCE_DIR) + "/tests/agents/data/checkpoint_v1_ddpg.pt";
  auto old = make_agent(old_config, dims, 0), reset = make_agent(old_config, dims, 0);
  old->load(v1);
  reset->load(v1);
  reset->start_episode();
  EXPECT_EQ(noisy_acts(*old, 3), noisy_acts(*reset, 3));
}

}  // namespace
}  // namespace sacher::agents
