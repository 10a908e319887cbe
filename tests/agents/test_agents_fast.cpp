// The fast SAC update (sac_fast.h) against the reference update (autograd, torch::optim::Adam):
// same losses, gradients and Adam steps from identical weights, batch and noise; flat buffers
// aliasing the module parameters; checkpoints readable by either path; the config key.
#include <cmath>
#include <string>
#include <vector>

#include "agent_test_util.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/sac_fast.h"
#include "sacher/core/check.h"

namespace sacher::agents {
namespace {

using testing::AgentTest;
using testing::batch_for_step;
using testing::snapshot;
using testing::uav_dims;

AgentConfig with_implementation(AgentConfig config, const std::string& implementation) {
  config.implementation = implementation;
  return config;
}

/// Every trained tensor of a SAC agent in a fixed order: actor, critics, log alpha.
std::vector<torch::Tensor> trained(SacAgent& agent) {
  std::vector<torch::Tensor> out = agent.actor()->parameters();
  for (Mlp* critic : {&agent.critic1(), &agent.critic2()}) {
    const auto p = (*critic)->parameters();
    out.insert(out.end(), p.begin(), p.end());
  }
  out.push_back(agent.log_alpha());
  return out;
}

std::vector<torch::Tensor> targets(SacAgent& agent) {
  std::vector<torch::Tensor> out = agent.target_critic1()->parameters();
  const auto p = agent.target_critic2()->parameters();
  out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<torch::Tensor> gradients(SacAgent& agent) {
  std::vector<torch::Tensor> out;
  for (const auto& p : trained(agent))  // log alpha has none in the reference when not learned
    out.push_back(p.grad().defined() ? p.grad().detach().clone() : torch::zeros_like(p));
  return out;
}

/// max |a - b| / max(max |b|, floor) over each pair of tensors, the largest over the lists.
double max_relative_difference(const std::vector<torch::Tensor>& a,
                               const std::vector<torch::Tensor>& b, double floor = 1e-12) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    EXPECT_EQ(a[i].sizes(), b[i].sizes()) << "tensor " << i;
    const double scale = std::max(b[i].abs().max().item<double>(), floor);
    worst = std::max(worst, (a[i] - b[i]).abs().max().item<double>() / scale);
  }
  return worst;
}

/// Elementwise differences b - a.
std::vector<torch::Tensor> deltas(const std::vector<torch::Tensor>& before,
                                  const std::vector<torch::Tensor>& after) {
  std::vector<torch::Tensor> out;
  for (size_t i = 0; i < before.size(); ++i) out.push_back(after[i] - before[i]);
  return out;
}

void expect_close_stats(const UpdateStats& fast, const UpdateStats& ref, double rtol) {
  const auto near = [rtol](double a, double b) {
    return std::abs(a - b) <= rtol * (1 + std::abs(b));
  };
  EXPECT_TRUE(near(fast.critic_loss, ref.critic_loss))
      << fast.critic_loss << " vs " << ref.critic_loss;
  EXPECT_TRUE(near(fast.actor_loss, ref.actor_loss)) << fast.actor_loss << " vs " << ref.actor_loss;
  EXPECT_TRUE(near(fast.alpha, ref.alpha)) << fast.alpha << " vs " << ref.alpha;
  EXPECT_TRUE(near(fast.alpha_loss, ref.alpha_loss)) << fast.alpha_loss << " vs " << ref.alpha_loss;
  EXPECT_TRUE(near(fast.entropy, ref.entropy)) << fast.entropy << " vs " << ref.entropy;
  EXPECT_TRUE(near(fast.q_mean, ref.q_mean)) << fast.q_mean << " vs " << ref.q_mean;
}

/// A fast and a reference agent made alike (same seed: same weights and generator).
struct Pair {
  SacAgent fast, ref;
  Pair(const AgentConfig& config, const AgentDims& dims, uint64_t seed)
      : fast(with_implementation(config, "fast"), dims, seed),
        ref(with_implementation(config, "reference"), dims, seed) {}
};

/// One update of both agents on the same batch: losses, gradients, Adam steps and the Polyak
/// step agree to float rounding.
void expect_one_update_matches(const AgentConfig& config, const AgentDims& dims, bool normalize) {
  Pair pair(config, dims, 31);
  ASSERT_NE(pair.fast.fast_update(), nullptr);
  ASSERT_EQ(pair.ref.fast_update(), nullptr);
  const core::Batch batch = batch_for_step(3, config.batch_size, dims);
  if (normalize) {
    pair.fast.observe(batch.obs_goal.data(), batch.size);
    pair.ref.observe(batch.obs_goal.data(), batch.size);
  }
  const auto before = snapshot(trained(pair.ref));
  ASSERT_TRUE(testing::identical(snapshot(trained(pair.fast)), before));
  ASSERT_TRUE(testing::identical(snapshot(targets(pair.fast)), snapshot(targets(pair.ref))));

  const UpdateStats fast = pair.fast.update(batch);
  const UpdateStats ref = pair.ref.update(batch);
  expect_close_stats(fast, ref, 1e-5);
  // Gradients of the critic loss, the actor loss (critic weights untouched) and eq. (6).
  EXPECT_LT(max_relative_difference(gradients(pair.fast), gradients(pair.ref)), 1e-5);
  // One Adam step each: the parameter changes agree (they are about lr in size).
  const auto fast_step = deltas(before, snapshot(trained(pair.fast)));
  const auto ref_step = deltas(before, snapshot(trained(pair.ref)));
  EXPECT_LT(max_relative_difference(fast_step, ref_step), 2e-3);
  EXPECT_LT(max_relative_difference(snapshot(targets(pair.fast)), snapshot(targets(pair.ref))),
            1e-6);
  // Both drew the same amount of noise from their generators.
  EXPECT_TRUE(torch::equal(torch::randn({4}, pair.fast.generator()),
                           torch::randn({4}, pair.ref.generator())));
}

TEST_F(AgentTest, FastSacUpdateMatchesTheReferenceAtTable1Sizes) {
  expect_one_update_matches(testing::table1_config("sac"), uav_dims(), false);
}

TEST_F(AgentTest, FastSacUpdateMatchesTheReferenceWithNormaliserAndTanh) {
  AgentConfig config = testing::small_config("sac");
  config.activation = "tanh";
  config.normalize_observations = true;
  config.initial_alpha = 0.3;
  expect_one_update_matches(config, uav_dims(), true);
}

TEST_F(AgentTest, FastSacUpdateMatchesTheReferenceForOtherShapes) {
  AgentConfig config = testing::small_config("sac");
  config.hidden = {12, 20, 8};  // three hidden layers of different widths
  config.batch_size = 17;
  config.log_std_min = -1.0;  // clamps some log-stds: their gradient stops
  config.log_std_max = -0.5;
  expect_one_update_matches(config, {4, 3, 2}, false);
  config.hidden = {6};
  config.learn_alpha = false;
  expect_one_update_matches(config, {3, 0, 1}, false);
}

TEST_F(AgentTest, FastSacActMatchesTheReference) {
  for (const bool normalize : {false, true}) {
    AgentConfig config = testing::table1_config("sac");
    config.normalize_observations = normalize;
    Pair pair(config, uav_dims(), 12);
    const core::Batch batch = batch_for_step(1, 64, uav_dims());
    for (SacAgent* agent : {&pair.fast, &pair.ref}) {
      agent->observe(batch.obs_goal.data(), batch.size);
      agent->update(batch);  // trained a little: the heads are not at their initial values
    }
    for (const int n : {1, 3, 8, 9, 64}) {  // narrow products up to 8 rows, BLAS above
      for (const bool deterministic : {true, false}) {
        std::vector<float> fast(n), ref(n);
        pair.fast.act(batch.obs_goal.data(), n, deterministic, fast.data());
        pair.ref.act(batch.obs_goal.data(), n, deterministic, ref.data());
        for (int i = 0; i < n; ++i)
          EXPECT_NEAR(fast[i], ref[i], 1e-5)
              << "n " << n << " row " << i << " det " << deterministic;
      }
    }
    // Both consumed the same noise.
    EXPECT_TRUE(torch::equal(torch::randn({4}, pair.fast.generator()),
                             torch::randn({4}, pair.ref.generator())));
  }
}

TEST_F(AgentTest, FastSacTracksTheReferenceOverUpdatesWithIntervals) {
  AgentConfig config = testing::small_config("sac");
  config.actor_update_interval = 2;
  config.target_update_interval = 3;
  Pair pair(config, uav_dims(), 8);
  for (int step = 0; step < 12; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, uav_dims());
    const UpdateStats fast = pair.fast.update(batch);
    const UpdateStats ref = pair.ref.update(batch);
    expect_close_stats(fast, ref, 1e-4);
  }
  EXPECT_EQ(pair.fast.update_count(), 12);
  EXPECT_LT(max_relative_difference(snapshot(trained(pair.fast)), snapshot(trained(pair.ref))),
            1e-4);
  EXPECT_LT(max_relative_difference(snapshot(targets(pair.fast)), snapshot(targets(pair.ref))),
            1e-4);
}

TEST_F(AgentTest, FastSacParametersAliasTheFlatBuffers) {
  SacAgent agent(testing::small_config("sac"), uav_dims(), 2);
  const SacFastUpdate& fast = *agent.fast_update();
  // Module parameters are views of the buffers: a write through either shows in the other.
  {
    torch::NoGradGuard no_grad;
    agent.critic2()->layers()[0]->bias.fill_(0.25f);
  }
  const FlatParameters& critics = fast.critic_parameters();
  EXPECT_TRUE(critics.bound());
  // Stacked layout: layer 0 is [W(Q1), W(Q2), b(Q1), b(Q2)].
  const int64_t w = agent.critic1()->layers()[0]->weight.numel(), b = 16;
  EXPECT_TRUE(torch::equal(critics.values().narrow(0, 2 * w + b, b), torch::full({b}, 0.25f)));
  EXPECT_EQ(critics.size(), 2 * (8 * 16 + 16 + 16 * 16 + 16 + 16 + 1));
  EXPECT_EQ(fast.actor_parameters().size(), 7 * 16 + 16 + 16 * 16 + 16 + 2 * (16 + 1));
  EXPECT_EQ(fast.target_parameters().size(), critics.size());
  // An update moves the flat buffers and so the modules.
  const auto before = snapshot(agent.critic1()->parameters());
  agent.update(batch_for_step(0, 32, uav_dims()));
  EXPECT_TRUE(testing::all_moved(before, snapshot(agent.critic1()->parameters())));
  // Replacing a parameter's storage (as Module::load does) is repaired at the next update.
  {
    torch::NoGradGuard no_grad;
    agent.actor()->mean_head()->weight.set_(agent.actor()->mean_head()->weight.clone());
  }
  EXPECT_FALSE(fast.actor_parameters().bound());
  agent.update(batch_for_step(1, 32, uav_dims()));
  EXPECT_TRUE(fast.actor_parameters().bound());
}

TEST_F(AgentTest, FlatAdamFollowsTorchAdam) {
  torch::manual_seed(5);
  const torch::Tensor a0 = torch::randn({37}), b0 = torch::randn({5, 3});
  torch::Tensor a = a0.clone().requires_grad_(true), b = b0.clone().requires_grad_(true);
  auto torch_adam = make_adam({a, b}, 1e-2);
  torch::Tensor fa = a0.clone(), fb = b0.clone();
  FlatParameters flat({fa, fb}, /*with_grads=*/true);
  FlatAdam adam(flat.size(), 1e-2, torch::kCPU);
  for (int step = 0; step < 20; ++step) {
    const torch::Tensor ga = torch::randn({37}) * (step + 1), gb = torch::randn({5, 3}) * 1e-3;
    a.mutable_grad() = ga.clone();
    b.mutable_grad() = gb.clone();
    torch_adam->step();
    fa.grad().copy_(ga);
    fb.grad().copy_(gb);
    adam.step(flat.values(), flat.grads());
  }
  EXPECT_EQ(adam.steps(), 20);
  EXPECT_LT((fa - a.detach()).abs().max().item<double>(), 1e-6);
  EXPECT_LT((fb - b.detach()).abs().max().item<double>(), 1e-6);
  // The exported state is the one torch keeps; importing it back restores it exactly.
  auto copy = make_adam({fa, fb}, 1e-2);
  adam.export_state(flat, *copy);
  const auto& state = static_cast<const torch::optim::AdamParamState&>(
      *copy->state().at(c10::guts::to_string(fb.unsafeGetTensorImpl())));
  EXPECT_EQ(state.step(), 20);
  const auto& torch_state = static_cast<const torch::optim::AdamParamState&>(
      *torch_adam->state().at(c10::guts::to_string(b.unsafeGetTensorImpl())));
  EXPECT_LT((state.exp_avg_sq() - torch_state.exp_avg_sq()).abs().max().item<double>(), 1e-10);
  FlatAdam restored(flat.size(), 1e-2, torch::kCPU);
  restored.import_state(flat, *copy, "test");
  EXPECT_EQ(restored.steps(), 20);
  EXPECT_TRUE(torch::equal(restored.exp_avg(), adam.exp_avg()));
  EXPECT_TRUE(torch::equal(restored.exp_avg_sq(), adam.exp_avg_sq()));
}

/// Saves `from` after three updates, loads it into `into`, and checks that both continue alike.
void expect_checkpoint_crosses(SacAgent& from, SacAgent& into, const std::string& name) {
  const AgentDims dims = from.dims();
  const int batch = from.config().batch_size;
  for (int step = 0; step < 3; ++step) from.update(batch_for_step(step, batch, dims));
  testing::TempDir dir(name);
  from.save(dir.file("agent.ckpt"));
  into.load(dir.file("agent.ckpt"));
  EXPECT_EQ(into.update_count(), 3);
  EXPECT_TRUE(testing::identical(snapshot(trained(into)), snapshot(trained(from))));
  EXPECT_TRUE(testing::identical(snapshot(targets(into)), snapshot(targets(from))));
  for (int step = 3; step < 6; ++step) {
    const core::Batch b = batch_for_step(step, batch, dims);
    expect_close_stats(into.update(b), from.update(b), 1e-4);
  }
  EXPECT_LT(max_relative_difference(snapshot(trained(into)), snapshot(trained(from))), 1e-4);
}

TEST_F(AgentTest, CheckpointsCrossBetweenFastAndReference) {
  AgentConfig config = testing::small_config("sac");
  config.normalize_observations = true;
  {
    SacAgent ref(with_implementation(config, "reference"), uav_dims(), 3);
    SacAgent fast(with_implementation(config, "fast"), uav_dims(), 99);
    expect_checkpoint_crosses(ref, fast, "reference_to_fast");
  }
  {
    SacAgent fast(with_implementation(config, "fast"), uav_dims(), 3);
    SacAgent ref(with_implementation(config, "reference"), uav_dims(), 99);
    expect_checkpoint_crosses(fast, ref, "fast_to_reference");
  }
  // A checkpoint saved before any update (no optimiser state) loads into the fast path.
  SacAgent fresh(with_implementation(config, "reference"), uav_dims(), 4);
  SacAgent fast(with_implementation(config, "fast"), uav_dims(), 5);
  testing::TempDir dir("fresh_to_fast");
  fresh.save(dir.file("agent.ckpt"));
  fast.load(dir.file("agent.ckpt"));
  const core::Batch b = batch_for_step(0, config.batch_size, uav_dims());
  expect_close_stats(fast.update(b), fresh.update(b), 1e-5);
}

TEST(AgentConfig, ImplementationKeySelectsThePath) {
  const auto load = [](const std::string& yaml) {
    core::Config root = core::Config::from_string(yaml, "test.yaml");
    core::Config node = root.child("agent");
    const AgentConfig c = load_agent_config(node);
    root.finish();
    return c;
  };
  EXPECT_EQ(load("agent: {}\n").implementation, "fast");
  EXPECT_EQ(load("agent:\n  implementation: reference\n").implementation, "reference");
  try {
    load("agent:\n  implementation: turbo\n");
    ADD_FAILURE() << "expected an error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("agent.implementation"), std::string::npos) << e.what();
  }
  AgentConfig bad = testing::small_config("sac");
  bad.implementation = "turbo";
  EXPECT_THROW(check_agent_config(bad), core::Error);
  at::set_num_threads(1);
  SacAgent fast(testing::small_config("sac"), uav_dims(), 1);
  EXPECT_NE(fast.fast_update(), nullptr);
  SacAgent ref(with_implementation(testing::small_config("sac"), "reference"), uav_dims(), 1);
  EXPECT_EQ(ref.fast_update(), nullptr);
}

}  // namespace
}  // namespace sacher::agents
