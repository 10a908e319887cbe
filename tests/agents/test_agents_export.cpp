// TorchScript export (C++ and Python parity), the PolicyFile reader and checkpoint load errors.
#include <torch/script.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "agent_test_util.h"
#include "algorithms.h"
#include "sacher/agents/policy_file.h"
#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/envs/uav_env.h"

namespace sacher::agents {
namespace {

using testing::AgentTest;

/// Export suites, one instance per algorithm.
class ExportTest : public testing::AlgorithmTest {};
using testing::batch_for_step;
using testing::small_config;
using testing::TempDir;
using testing::uav_dims;

/// Dims and action scale per algorithm: the UAV's yaw torque for SAC, two actions otherwise.
AgentDims export_dims(const std::string& algorithm) {
  return algorithm == "sac" ? uav_dims() : AgentDims{5, 2, 2};
}
ExportInfo export_info(const std::string& algorithm) {
  ExportInfo info;
  info.env_id = "uav-landing-v0";
  info.action_scale =
      algorithm == "sac" ? std::vector<float>{0.5f} : std::vector<float>{0.5f, 2.0f};
  return info;
}

/// A trained-a-little agent whose normaliser (on for SAC and TD3) has seen data.
std::unique_ptr<Agent> exportable_agent(const std::string& algorithm) {
  AgentConfig config = small_config(algorithm);
  config.normalize_observations = algorithm != "ddpg";
  const AgentDims dims = export_dims(algorithm);
  auto agent = make_agent(config, dims, 77);
  for (int step = 0; step < 5; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, dims);
    agent->observe(batch.obs_goal.data(), batch.size);
    agent->update(batch);
  }
  return agent;
}

/// The env actions the exported policy must give: clip(a, -1, 1) * scale of the agent's
/// deterministic actions.
std::vector<float> expected_env_actions(Agent& agent, const std::vector<float>& x, int n,
                                        const ExportInfo& info) {
  const int a_dim = agent.dims().action_dim;
  std::vector<float> a(static_cast<size_t>(n) * a_dim);
  agent.act(x.data(), n, true, a.data());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < a_dim; ++j) {
      float& v = a[static_cast<size_t>(i) * a_dim + j];
      v = std::min(1.0f, std::max(-1.0f, v)) * info.action_scale[j];
    }
  return a;
}

/// Raw inputs, including rows far outside the normaliser's data (clipping is exercised).
std::vector<float> export_inputs(int n, const AgentDims& dims) {
  core::Rng rng = core::make_rng(5, "export-inputs");
  std::vector<float> x = testing::fake_inputs(rng, n, dims);
  const int d = dims.obs_dim + dims.goal_dim;
  for (int j = 0; j < d; ++j) x[j] = 500.0f;  // first row: far outside the training data
  return x;
}

TEST_P(ExportTest, ExportedPolicyMatchesTheAgentInCpp) {
  const std::string algorithm = GetParam();
  auto agent = exportable_agent(algorithm);
  const AgentDims dims = agent->dims();
  const ExportInfo info = export_info(algorithm);
  TempDir dir("export_cpp_" + algorithm);
  const std::string path = dir.file("policy.pt");
  agent->export_policy(path, info);

  const int n = 50, d = dims.obs_dim + dims.goal_dim;
  const std::vector<float> x = export_inputs(n, dims);
  const std::vector<float> expected = expected_env_actions(*agent, x, n, info);

  torch::jit::Module module = torch::jit::load(path);
  EXPECT_FALSE(module.is_training());
  module.train();
  EXPECT_TRUE(module.is_training());  // the registered `training` attribute works
  module.eval();
  EXPECT_EQ(module.attr("obs_dim").toInt(), dims.obs_dim);
  EXPECT_EQ(module.attr("goal_dim").toInt(), dims.goal_dim);
  EXPECT_EQ(module.attr("action_dim").toInt(), dims.action_dim);
  EXPECT_EQ(module.attr("env_id").toStringRef(), "uav-landing-v0");
  EXPECT_EQ(module.attr("algorithm").toStringRef(), algorithm);
  const std::vector<double> scale = module.attr("action_scale").toDoubleVector();
  ASSERT_EQ(scale.size(), info.action_scale.size());
  for (size_t j = 0; j < scale.size(); ++j) EXPECT_EQ(scale[j], info.action_scale[j]);
  for (const auto& p : module.named_parameters())
    EXPECT_EQ(p.name.find('.'), std::string::npos) << p.name;

  const torch::Tensor input =
      torch::from_blob(const_cast<float*>(x.data()), {n, d}, torch::kFloat32);
  for (int call = 0; call < 3; ++call) {  // past the profiling executor's first runs
    torch::NoGradGuard no_grad;
    const torch::Tensor out = module.forward({input}).toTensor();
    ASSERT_EQ(out.sizes(), (std::vector<int64_t>{n, dims.action_dim}));
    const torch::Tensor want = torch::from_blob(const_cast<float*>(expected.data()),
                                                {n, dims.action_dim}, torch::kFloat32);
    EXPECT_LE((out - want).abs().max().item<double>(), 1e-6) << "call " << call;
  }

  // The same through PolicyFile.
  const PolicyFile policy(path);
  EXPECT_EQ(policy.obs_dim(), dims.obs_dim);
  EXPECT_EQ(policy.goal_dim(), dims.goal_dim);
  EXPECT_EQ(policy.action_dim(), dims.action_dim);
  EXPECT_EQ(policy.action_scale(), info.action_scale);
  EXPECT_EQ(policy.env_id(), "uav-landing-v0");
  EXPECT_EQ(policy.algorithm(), algorithm);
  std::vector<float> env_action(expected.size());
  policy.act(x.data(), n, env_action.data());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(env_action[i], expected[i], 1e-6) << i;
  std::vector<float> one(dims.action_dim);
  policy.act(x.data() + d, 1, one.data());  // a single observation
  for (int j = 0; j < dims.action_dim; ++j)
    EXPECT_NEAR(one[j], expected[dims.action_dim + j], 1e-6);
}

/// The first interpreter among python3 and /usr/bin/python3 that imports torch ("" if none).
std::string python_with_torch() {
  for (const std::string python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = python + " -c 'import torch' > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

void write_rows(const std::string& path, const std::vector<float>& values, int columns) {
  std::vector<std::string> names;
  for (int j = 0; j < columns; ++j) names.push_back("c" + std::to_string(j));
  core::CsvWriter csv(path, names);
  for (size_t i = 0; i < values.size(); i += columns)
    csv.append(std::vector<double>(values.begin() + i, values.begin() + i + columns));
}

TEST_P(ExportTest, ExportedPolicyMatchesTheAgentInPython) {
  const std::string algorithm = GetParam();
  const std::string python = python_with_torch();
  ASSERT_FALSE(python.empty()) << "no python3 with torch (Debian: python3-torch)";
  auto agent = exportable_agent(algorithm);
  const AgentDims dims = agent->dims();
  const ExportInfo info = export_info(algorithm);
  TempDir dir("export_py_" + algorithm);
  agent->export_policy(dir.file("policy.pt"), info);

  const int n = 40;
  const std::vector<float> x = export_inputs(n, dims);
  std::vector<float> expected = expected_env_actions(*agent, x, n, info);
  write_rows(dir.file("inputs.csv"), x, dims.obs_dim + dims.goal_dim);
  write_rows(dir.file("expected.csv"), expected, dims.action_dim);
  const std::string script = std::string(SACHER_SOURCE_DIR) + "/scripts/check_export.py";
  const std::string command = python + " " + script + " " + dir.file("policy.pt") + " " +
                              dir.file("inputs.csv") + " " + dir.file("expected.csv");
  EXPECT_EQ(std::system(command.c_str()), 0) << command;

  // The check can fail: one action off by 1e-4 must be reported.
  expected[3] += 1e-4f;
  write_rows(dir.file("wrong.csv"), expected, dims.action_dim);
  const std::string wrong = python + " " + script + " " + dir.file("policy.pt") + " " +
                            dir.file("inputs.csv") + " " + dir.file("wrong.csv") + " 2> /dev/null";
  EXPECT_NE(std::system(wrong.c_str()), 0) << wrong;
}

INSTANTIATE_TEST_SUITE_P(Agents, ExportTest, ::testing::Values("sac", "ddpg", "td3"),
                         [](const auto& info) { return info.param; });

// With gSDE the exported policy is still the deterministic one, now tanh(hardtanh(mu, -2, 2)):
// means beyond the clip give tanh(2), in the file as in the agent.
TEST_F(AgentTest, GsdeExportsTheClippedMeanPolicy) {
  AgentConfig config = small_config("sac");
  config.sac.use_sde = true;
  config.normalize_observations = true;
  const AgentDims dims = uav_dims();
  auto agent = make_agent(config, dims, 77);
  for (int step = 0; step < 3; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, dims);
    agent->observe(batch.obs_goal.data(), batch.size);
    agent->update(batch);
  }
  {
    torch::NoGradGuard no_grad;  // most means above the clip
    dynamic_cast<SacAgent&>(*agent).actor()->mean_head()->bias.fill_(2.5f);
  }
  const ExportInfo info = export_info("sac");
  TempDir dir("export_sde");
  agent->export_policy(dir.file("policy.pt"), info);
  const int n = 50;
  const std::vector<float> x = export_inputs(n, dims);
  const std::vector<float> expected = expected_env_actions(*agent, x, n, info);
  const PolicyFile policy(dir.file("policy.pt"));
  std::vector<float> env_action(expected.size());
  policy.act(x.data(), n, env_action.data());
  int clipped = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(env_action[i], expected[i], 1e-6) << i;
    EXPECT_LE(env_action[i], std::tanh(2.0f) * 0.5f + 1e-6f) << i;
    clipped += env_action[i] == std::tanh(2.0f) * 0.5f;
  }
  EXPECT_GT(clipped, n / 2);
}

TEST_F(AgentTest, ExportRejectsAnActionScaleOfOtherSize) {
  auto agent = make_agent(small_config("sac"), uav_dims(), 1);
  TempDir dir("export_bad");
  ExportInfo info;
  info.env_id = "uav-landing-v0";
  info.action_scale = {0.5f, 0.5f};
  EXPECT_THROW(agent->export_policy(dir.file("policy.pt"), info), core::Error);
  EXPECT_FALSE(core::path_exists(dir.file("policy.pt")));
}

/// The message of the core::Error thrown by `f` ("" when none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(AgentTest, LoadErrorsNameTheFileAndTheMismatch) {
  TempDir dir("load_errors");
  const std::string sac_path = dir.file("sac.ckpt");
  make_agent(small_config("sac"), uav_dims(), 1)->save(sac_path);

  // Missing and malformed files.
  auto sac = make_agent(small_config("sac"), uav_dims(), 2);
  const std::string missing = dir.file("missing.ckpt");
  EXPECT_TRUE(contains(error_of([&] { sac->load(missing); }), missing));
  const std::string garbage = dir.file("garbage.ckpt");
  std::ofstream(garbage) << "not a checkpoint\n";
  const std::string garbage_error = error_of([&] { sac->load(garbage); });
  EXPECT_TRUE(contains(garbage_error, garbage)) << garbage_error;
  EXPECT_TRUE(contains(garbage_error, "not a sacher agent checkpoint")) << garbage_error;

  // Another algorithm.
  auto ddpg = make_agent(small_config("ddpg"), uav_dims(), 2);
  const std::string algo_error = error_of([&] { ddpg->load(sac_path); });
  EXPECT_TRUE(contains(algo_error, sac_path)) << algo_error;
  EXPECT_TRUE(contains(algo_error, "algorithm 'sac'")) << algo_error;
  auto td3 = make_agent(small_config("td3"), uav_dims(), 2);
  EXPECT_TRUE(contains(error_of([&] { td3->load(sac_path); }), sac_path));

  // Other dims, other network sizes, other normaliser setting.
  auto wide = make_agent(small_config("sac"), {6, 2, 1}, 2);
  const std::string dims_error = error_of([&] { wide->load(sac_path); });
  EXPECT_TRUE(contains(dims_error, sac_path) && contains(dims_error, "dims")) << dims_error;
  AgentConfig bigger = small_config("sac");
  bigger.hidden = {32, 16};
  auto big = make_agent(bigger, uav_dims(), 2);
  const std::string hidden_error = error_of([&] { big->load(sac_path); });
  EXPECT_TRUE(contains(hidden_error, sac_path) && contains(hidden_error, "hidden")) << hidden_error;
  AgentConfig normalised = small_config("sac");
  normalised.normalize_observations = true;
  auto norm = make_agent(normalised, uav_dims(), 2);
  EXPECT_TRUE(contains(error_of([&] { norm->load(sac_path); }), sac_path));

  // A policy export is not a checkpoint, and a checkpoint is not a policy file.
  ExportInfo info;
  info.env_id = "uav-landing-v0";
  info.action_scale = {0.5f};
  const std::string policy_path = dir.file("policy.pt");
  sac->export_policy(policy_path, info);
  const std::string policy_error = error_of([&] { sac->load(policy_path); });
  EXPECT_TRUE(contains(policy_error, policy_path) && contains(policy_error, "not a sacher agent"))
      << policy_error;
  EXPECT_TRUE(contains(error_of([&] { PolicyFile p(sac_path); }), sac_path));
  EXPECT_TRUE(contains(error_of([&] { PolicyFile p(garbage); }), garbage));
  EXPECT_TRUE(contains(error_of([&] { PolicyFile p(missing); }), missing));

  // The good file still loads after all that.
  EXPECT_EQ(error_of([&] { sac->load(sac_path); }), "");
}

TEST_F(AgentTest, SaveIntoAMissingFolderNamesThePath) {
  auto agent = make_agent(small_config("td3"), uav_dims(), 1);
  const std::string path = "/nonexistent-sacher-folder/agent.ckpt";
  EXPECT_TRUE(contains(error_of([&] { agent->save(path); }), path));
  ExportInfo info;
  info.env_id = "uav-landing-v0";
  info.action_scale = {0.5f};
  EXPECT_TRUE(contains(error_of([&] { agent->export_policy(path, info); }), path));
}

// ---------------------------------------------------------------------------------------------
// Input features: the agent computes them in C++, the exported policy in TorchScript from the
// raw input. Both must agree (the policy file still takes [B, 7] raw UAV rows).

/// Featured export suites, one instance per algorithm, with the UAV's richest feature set.
class FeaturedExportTest : public testing::AlgorithmTest {};

constexpr const char* kFeatureSet = "goal_obstacles2";

std::unique_ptr<Agent> featured_agent(const std::string& algorithm) {
  const core::InputFeatures features = envs::UavEnv().input_features(kFeatureSet);
  AgentConfig config = small_config(algorithm);
  config.input_features = kFeatureSet;
  config.normalize_observations = algorithm != "ddpg";
  auto agent = make_agent(config, uav_dims(), 78, features);
  for (int step = 0; step < 5; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, uav_dims());
    agent->observe(batch.obs_goal.data(), batch.size);
    agent->update(batch);
  }
  return agent;
}

TEST(InputFeatures, TorchScriptTwinMatchesTheCppFeatures) {
  for (const std::string name : {"goal_relative", "goal_obstacle", "goal_obstacles2"}) {
    const core::InputFeatures f = envs::UavEnv().input_features(name);
    torch::jit::Module module("Features");
    module.define(f.torchscript);
    const int n = 500;
    core::Rng rng = core::make_rng(9, "features");
    std::vector<float> x = testing::fake_inputs(rng, n, uav_dims());
    std::vector<float> want(static_cast<size_t>(n) * f.output_dim);
    f.compute(x.data(), n, want.data());
    const torch::Tensor input = torch::from_blob(x.data(), {n, 7}, torch::kFloat32);
    const torch::Tensor got = module.run_method("features", input).toTensor();
    ASSERT_EQ(got.sizes(), (std::vector<int64_t>{n, f.output_dim})) << name;
    const torch::Tensor ref = torch::from_blob(want.data(), {n, f.output_dim}, torch::kFloat32);
    EXPECT_LE((got - ref).abs().max().item<double>(), 1e-5) << name;
  }
}

// Raw rows [observation, desired_goal] flown by random actions in `env`.
std::vector<float> flown_rows(envs::GoalEnv& env, int n) {
  std::vector<float> rows;
  core::Rng rng(5);
  env.seed(6);
  const envs::GoalObs* obs = &env.reset();
  for (int i = 0; i < n; ++i) {
    rows.insert(rows.end(), obs->observation.begin(), obs->observation.end());
    rows.insert(rows.end(), obs->desired_goal.begin(), obs->desired_goal.end());
    const float action = static_cast<float>(core::uniform(rng, -1.0, 1.0));
    const envs::StepResult& r = env.step(&action);
    obs = (r.terminated || r.truncated) ? &env.reset() : &r.obs;
  }
  return rows;
}

TEST(InputFeatures, TorchScriptTwinMatchesOnRandomLayoutsAndSensedSets) {
  envs::UavConfig random;
  random.layout = "random";
  random.walls = true;
  envs::UavConfig fixed_walls;
  fixed_walls.walls = true;
  for (const envs::UavConfig& config : {random, fixed_walls, envs::UavConfig()}) {
    envs::UavEnv env(config);
    const int n = 600;
    std::vector<float> x = flown_rows(env, n);
    const int width = env.spec().obs_dim + env.spec().goal_dim;
    for (const std::string& name : env.input_feature_sets()) {
      if (name == "raw") continue;
      const core::InputFeatures f = env.input_features(name);
      torch::jit::Module module("Features");
      module.define(f.torchscript);
      std::vector<float> want(static_cast<size_t>(n) * f.output_dim);
      f.compute(x.data(), n, want.data());
      const torch::Tensor input = torch::from_blob(x.data(), {n, width}, torch::kFloat32);
      const torch::Tensor got = module.run_method("features", input).toTensor();
      ASSERT_EQ(got.sizes(), (std::vector<int64_t>{n, f.output_dim})) << name;
      const torch::Tensor ref = torch::from_blob(want.data(), {n, f.output_dim}, torch::kFloat32);
      EXPECT_LE((got - ref).abs().max().item<double>(), 1e-5)
          << name << " (layout " << config.layout << ", walls " << config.walls << ")";
    }
  }
}

TEST(InputFeatures, MismatchedFeatureSetsAreRefused) {
  const core::InputFeatures features = envs::UavEnv().input_features("goal_relative");
  AgentConfig config = small_config("sac");
  EXPECT_THROW(make_agent(config, uav_dims(), 1, features), core::Error);  // config says raw
  config.input_features = "goal_relative";
  EXPECT_THROW(make_agent(config, AgentDims{4, 2, 1}, 1, features), core::Error);  // sizes
  auto agent = make_agent(config, uav_dims(), 1, features);
  EXPECT_EQ(agent->dims().obs_dim, 5);
  EXPECT_EQ(agent->dims().goal_dim, 2);
}

TEST_P(FeaturedExportTest, ExportedPolicyComputesTheFeaturesInside) {
  const std::string algorithm = GetParam();
  auto agent = featured_agent(algorithm);
  ExportInfo info;
  info.env_id = "uav-landing-v0";
  info.action_scale = {0.5f};
  TempDir dir("export_features_" + algorithm);
  const std::string path = dir.file("policy.pt");
  agent->export_policy(path, info);

  const int n = 60;
  const std::vector<float> x = export_inputs(n, uav_dims());
  const std::vector<float> expected = expected_env_actions(*agent, x, n, info);
  const PolicyFile policy(path);
  EXPECT_EQ(policy.obs_dim(), 5);  // the raw input, not the 13 features
  EXPECT_EQ(policy.goal_dim(), 2);
  torch::jit::Module module = torch::jit::load(path);
  EXPECT_EQ(module.attr("input_features").toStringRef(), kFeatureSet);
  std::vector<float> env_action(expected.size());
  policy.act(x.data(), n, env_action.data());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(env_action[i], expected[i], 1e-5) << i;

  // And in Python, through the same check script as the plain policies.
  const std::string python = python_with_torch();
  ASSERT_FALSE(python.empty()) << "no python3 with torch (Debian: python3-torch)";
  write_rows(dir.file("inputs.csv"), x, 7);
  write_rows(dir.file("expected.csv"), expected, 1);
  const std::string command = python + " " + std::string(SACHER_SOURCE_DIR) +
                              "/scripts/check_export.py " + path + " " + dir.file("inputs.csv") +
                              " " + dir.file("expected.csv") + " --tol 1e-5";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

TEST_P(FeaturedExportTest, CheckpointRoundTripContinuesBitForBit) {
  const std::string algorithm = GetParam();
  auto agent = featured_agent(algorithm);
  TempDir dir("features_ckpt_" + algorithm);
  agent->save(dir.file("agent.pt"));
  auto restored =
      make_agent(agent->config(), uav_dims(), 999, envs::UavEnv().input_features(kFeatureSet));
  restored->load(dir.file("agent.pt"));
  const int batch_size = agent->config().batch_size;
  for (int step = 5; step < 8; ++step) {
    const core::Batch batch = batch_for_step(step, batch_size, uav_dims());
    const UpdateStats a = agent->update(batch), b = restored->update(batch);
    EXPECT_EQ(a.critic_loss, b.critic_loss) << "step " << step;
    EXPECT_EQ(a.actor_loss, b.actor_loss) << "step " << step;
  }
  const std::vector<float> x = export_inputs(10, uav_dims());
  std::vector<float> ya(10), yb(10);
  agent->act(x.data(), 10, true, ya.data());
  restored->act(x.data(), 10, true, yb.data());
  EXPECT_EQ(ya, yb);
}

// A featured agent passes an episode's start on: the inner agent's exploration restarts (TD3's
// Ornstein-Uhlenbeck noise, SAC's gSDE matrix), so the next noisy actions change.
TEST(InputFeatures, StartEpisodeReachesTheInnerAgent) {
  const core::InputFeatures features = envs::UavEnv().input_features(kFeatureSet);
  for (const std::string algorithm : {"sac", "td3"}) {
    AgentConfig config = small_config(algorithm);
    config.input_features = kFeatureSet;
    config.noise_type = "ornstein_uhlenbeck";  // TD3's; SAC reads use_sde
    config.sac.use_sde = true;
    auto restarted = make_agent(config, uav_dims(), 5, features);
    auto continued = make_agent(config, uav_dims(), 5, features);
    const std::vector<float> x = export_inputs(2, uav_dims());
    std::vector<float> a(2), b(2);
    for (int t = 0; t < 2; ++t) {
      restarted->act(x.data(), 2, false, a.data());
      continued->act(x.data(), 2, false, b.data());
    }
    EXPECT_EQ(a, b) << algorithm;
    restarted->start_episode();
    restarted->act(x.data(), 2, false, a.data());
    continued->act(x.data(), 2, false, b.data());
    EXPECT_NE(a, b) << algorithm;
  }
}

INSTANTIATE_TEST_SUITE_P(Agents, FeaturedExportTest, ::testing::Values("sac", "ddpg", "td3"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace sacher::agents
