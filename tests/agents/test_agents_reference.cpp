// The library's learners (flat_update.h) against the autograd learners (autograd_learners.h:
// torch autograd, torch::optim::Adam) in the same agent shells, for SAC, DDPG and TD3: same
// losses, gradients and Adam steps from identical weights, batch and noise; the same actions;
// flat buffers aliasing the module parameters; checkpoints readable by either; Adam on flat
// buffers; the retired config key.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "agent_io.h"
#include "agent_parts.h"
#include "agent_test_util.h"
#include "algorithms.h"
#include "autograd_learners.h"
#include "checkpoint.h"
#include "deterministic_update.h"
#include "flat_update.h"
#include "sac_update.h"
#include "sacher/core/check.h"

namespace sacher::agents {
namespace {

using testing::AgentTest;
using testing::batch_for_step;
using testing::snapshot;
using testing::uav_dims;

/// Production-against-reference suites, one instance per algorithm.
class AgainstReference : public testing::AlgorithmTest {};

using testing::make_reference_agent;
using testing::parts_of;

std::vector<torch::Tensor> trained(Agent& agent) { return parts_of(agent).trained; }
std::vector<torch::Tensor> targets(Agent& agent) { return parts_of(agent).targets; }
at::Generator generator_of(Agent& agent) { return parts_of(agent).generator; }
/// Whether the agent's learner is the library's (explicit gradients on flat buffers).
bool is_flat(Agent& agent) {
  const Learner* learner = parts_of(agent).learner;
  return dynamic_cast<const SacUpdate*>(learner) ||
         dynamic_cast<const DeterministicUpdate*>(learner);
}

std::vector<torch::Tensor> gradients(Agent& agent) {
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

/// Elementwise differences after - before.
std::vector<torch::Tensor> deltas(const std::vector<torch::Tensor>& before,
                                  const std::vector<torch::Tensor>& after) {
  std::vector<torch::Tensor> out;
  for (size_t i = 0; i < before.size(); ++i) out.push_back(after[i] - before[i]);
  return out;
}

void expect_close_stats(const UpdateStats& fast, const UpdateStats& ref, double rtol) {
  // Every statistic by name, the loss terms' too.
  for (const UpdateStats::Field& f : UpdateStats::fields()) {
    const double a = fast.*f.value, b = ref.*f.value;
    EXPECT_LE(std::abs(a - b), rtol * (1 + std::abs(b))) << f.name << ": " << a << " vs " << b;
  }
}

/// An agent with the library's learner and one with the autograd learner, made alike (same
/// seed: same weights and generators).
struct Pair {
  std::unique_ptr<Agent> fast, ref;
  Pair(const AgentConfig& config, const AgentDims& dims, uint64_t seed)
      : fast(make_agent(config, dims, seed)), ref(make_reference_agent(config, dims, seed)) {}
};

/// Table 1 settings for `algorithm`; TD3's actor and targets step in every update so that one
/// update exercises all of it.
AgentConfig one_step_config(AgentConfig config) {
  config.actor_update_interval = config.target_update_interval = 1;
  return config;
}

/// One update of both agents on the same batch (batch_for_step(step): odd steps carry a per-row
/// discount): losses, gradients, Adam steps and the Polyak step agree to float rounding. Adam's
/// first step is g / (|g| + eps) per value, so where a gradient is of the order of eps its float
/// rounding shows in the step: `adam_step` false leaves that comparison out. `prepare`, when
/// given, changes both agents alike before the update.
void expect_one_update_matches(const AgentConfig& config, const AgentDims& dims, bool normalize,
                               int step = 2, bool adam_step = true,
                               const std::function<void(Agent&)>& prepare = nullptr) {
  Pair pair(config, dims, 31);
  if (prepare) {
    prepare(*pair.fast);
    prepare(*pair.ref);
  }
  ASSERT_TRUE(is_flat(*pair.fast));
  ASSERT_FALSE(is_flat(*pair.ref));
  const core::Batch batch = batch_for_step(step, config.batch_size, dims);
  if (normalize) {
    pair.fast->observe(batch.obs_goal.data(), batch.size);
    pair.ref->observe(batch.obs_goal.data(), batch.size);
  }
  const auto before = snapshot(trained(*pair.ref));
  const auto targets_before = snapshot(targets(*pair.ref));
  ASSERT_TRUE(testing::identical(snapshot(trained(*pair.fast)), before));
  ASSERT_TRUE(testing::identical(snapshot(targets(*pair.fast)), targets_before));

  const UpdateStats fast = pair.fast->update(batch);
  const UpdateStats ref = pair.ref->update(batch);
  expect_close_stats(fast, ref, 1e-5);
  // Gradients of the critic loss, the actor loss (critic weights untouched) and (SAC) eq. (6).
  const double gradient_difference =
      max_relative_difference(gradients(*pair.fast), gradients(*pair.ref));
  EXPECT_LT(gradient_difference, 1e-5);
  // One Adam step each: the parameter changes agree (they are about lr in size).
  const auto fast_step = deltas(before, snapshot(trained(*pair.fast)));
  const auto ref_step = deltas(before, snapshot(trained(*pair.ref)));
  const double step_difference = max_relative_difference(fast_step, ref_step);
  if (adam_step) {
    EXPECT_LT(step_difference, 2e-3);
  }
  // The figures, in the XML report (--gtest_output=xml).
  for (const auto& [name, value] :
       {std::make_pair("max_relative_gradient_difference", gradient_difference),
        std::make_pair("max_relative_step_difference", step_difference)}) {
    std::ostringstream text;
    text << std::scientific << std::setprecision(2) << value;
    ::testing::Test::RecordProperty(name, text.str());
  }
  // The Polyak step moved the targets alike.
  EXPECT_FALSE(testing::identical(snapshot(targets(*pair.ref)), targets_before));
  EXPECT_LT(max_relative_difference(snapshot(targets(*pair.fast)), snapshot(targets(*pair.ref))),
            1e-6);
  // Both drew the same amount of noise from their generators.
  EXPECT_TRUE(torch::equal(torch::randn({4}, generator_of(*pair.fast)),
                           torch::randn({4}, generator_of(*pair.ref))));
}

// Every one-update equivalence case, in one list: how its configuration differs from Table 1
// or the small networks (actor and targets in every update), the sizes, the normaliser, the
// batch (odd steps carry a per-row discount, the n-step target) and whether the Adam steps are
// compared (Adam's first step g / (|g| + eps) amplifies float rounding where a gradient is of
// the order of eps, which Table 1 sizes with a discount or the CQL penalty reach). Each case
// runs for every algorithm it names (empty: all), as its own test.
struct UpdateCase {
  const char* name;
  std::vector<std::string> algorithms;
  std::function<void(AgentConfig&)> change;
  bool table1 = false;
  AgentDims dims = uav_dims();
  bool normalize = false;
  int step = 2;
  bool adam_step = true;
};

const std::vector<UpdateCase>& update_cases() {
  static const std::vector<UpdateCase> cases = {
      {"Table1Sizes", {}, [](AgentConfig&) {}, true},
      // The n-step target r + discount_i (1 - done) V(s') with a per-row discount.
      {"PerRowDiscountAtTable1Sizes", {}, [](AgentConfig&) {}, true, uav_dims(), false, 3, false},
      {"PerRowDiscountWithNormaliser", {}, [](AgentConfig&) {}, false, uav_dims(), true, 5},
      {"NormaliserAndTanh",
       {},
       [](AgentConfig& c) {
         c.activation = Activation::kTanh;
         c.normalize_observations = true;
         c.sac.initial_alpha = 0.3;
       },
       false,
       uav_dims(),
       true},
      {"ThreeHiddenLayersAndClampedLogStds",
       {},
       [](AgentConfig& c) {
         c.hidden = {12, 20, 8};  // three hidden layers of different widths
         c.batch_size = 17;
         c.sac.log_std_min = -1.0;  // SAC: clamps some log-stds, whose gradient stops
         c.sac.log_std_max = -0.5;
       },
       false,
       {4, 3, 2}},
      {"FewerRowsThanTheNarrowThreshold",
       {},
       [](AgentConfig& c) {
         c.hidden = {6};
         c.sac.learn_alpha = false;
         c.batch_size = 5;
       },
       false,
       {3, 0, 1}},
      // The two worked extensions of docs/extending.md: the actor-side action penalty (every
      // algorithm) and the critic-side CQL penalty (SAC), alone and together.
      {"ActionPenaltyWithNormaliser",
       {},
       [](AgentConfig& c) { c.action_penalty = 0.7; },
       false,
       uav_dims(),
       true},
      {"ActionPenaltyWithPerRowDiscount",
       {},
       [](AgentConfig& c) { c.action_penalty = 0.7; },
       false,
       uav_dims(),
       false,
       3},
      {"CqlThreeActions",
       {"sac"},
       [](AgentConfig& c) {
         c.sac.cql_weight = 2.0;
         c.sac.cql_actions = 3;
       },
       false,
       uav_dims(),
       true},
      {"CqlOneActionWithActionPenalty",
       {"sac"},
       [](AgentConfig& c) {
         c.sac.cql_weight = 2.0;
         c.sac.cql_actions = 1;
         c.action_penalty = 0.3;
       },
       false,
       uav_dims(),
       false,
       3},
      {"CqlAtTable1Sizes",
       {"sac"},
       [](AgentConfig& c) { c.sac.cql_weight = 0.5; },
       true,
       uav_dims(),
       false,
       2,
       false},
      // The TD target clipped (agent.target_min, agent.target_max) to bounds inside the fake
      // batch's rewards (uniform in [-1, 0]), so that rows below, inside and above occur.
      {"TargetClipWithPerRowDiscount",
       {},
       [](AgentConfig& c) {
         c.target_min = -0.6;
         c.target_max = -0.3;
       },
       false,
       uav_dims(),
       false,
       3},
      // SAC with one critic (agent.critics: 1): the minimum over critics is the critic itself.
      {"SingleCriticWithNormaliser",
       {"sac"},
       [](AgentConfig& c) { c.sac.critics = 1; },
       false,
       uav_dims(),
       true},
      {"SingleCriticWithCqlAndActionPenalty",
       {"sac"},
       [](AgentConfig& c) {
         c.sac.critics = 1;
         c.sac.cql_weight = 2.0;
         c.sac.cql_actions = 3;
         c.action_penalty = 0.3;
       },
       false,
       uav_dims(),
       false,
       3},
      // gSDE (agent.use_sde): one exploration matrix per update, the latent features learned
      // through the noise and the variance, log_std by its own Adam.
      {"GsdeWithNormaliser",
       {"sac"},
       [](AgentConfig& c) { c.sac.use_sde = true; },
       false,
       uav_dims(),
       true},
      {"GsdeAtTable1Sizes", {"sac"}, [](AgentConfig& c) { c.sac.use_sde = true; }, true},
      {"GsdeTanhWideNoiseThreeHiddenLayers",
       {"sac"},
       [](AgentConfig& c) {
         c.sac.use_sde = true;
         c.sac.log_std_init = 0.0;
         c.activation = Activation::kTanh;
         c.hidden = {12, 20, 8};
         c.batch_size = 17;
       },
       false,
       {4, 3, 2},
       false,
       3},
      {"GsdeSingleCriticWithCqlAndActionPenaltyFewRows",
       {"sac"},
       [](AgentConfig& c) {
         c.sac.use_sde = true;
         c.sac.critics = 1;
         c.sac.cql_weight = 2.0;
         c.sac.cql_actions = 3;
         c.action_penalty = 0.3;
         c.hidden = {6};
         c.batch_size = 5;
       },
       false,
       {3, 0, 1},
       true,
       3},
  };
  return cases;
}

class OneUpdate : public ::testing::TestWithParam<std::tuple<std::string, size_t>> {};

TEST_P(OneUpdate, MatchesTheReference) {
  const std::string& algorithm = std::get<0>(GetParam());
  const UpdateCase& c = update_cases().at(std::get<1>(GetParam()));
  if (!c.algorithms.empty() &&
      std::find(c.algorithms.begin(), c.algorithms.end(), algorithm) == c.algorithms.end())
    GTEST_SKIP() << c.name << " is a case of " << c.algorithms.front() << " only";
  AgentConfig config =
      c.table1 ? testing::table1_config(algorithm) : testing::small_config(algorithm);
  c.change(config);
  expect_one_update_matches(one_step_config(config), c.dims, c.normalize, c.step, c.adam_step);
}

INSTANTIATE_TEST_SUITE_P(Agents, OneUpdate,
                         ::testing::Combine(::testing::Values("sac", "ddpg", "td3"),
                                            ::testing::Range<size_t>(0, update_cases().size())),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" +
                                  update_cases().at(std::get<1>(info.param)).name;
                         });

TEST_P(AgainstReference, TracksTheReferenceOverUpdatesWithIntervals) {
  AgentConfig config = testing::small_config(GetParam());
  config.actor_update_interval = 2;
  config.target_update_interval = 3;
  Pair pair(config, uav_dims(), 8);
  for (int step = 0; step < 12; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, uav_dims());
    const UpdateStats fast = pair.fast->update(batch);
    const UpdateStats ref = pair.ref->update(batch);
    expect_close_stats(fast, ref, 1e-4);
  }
  EXPECT_EQ(pair.fast->update_count(), 12);
  EXPECT_LT(max_relative_difference(snapshot(trained(*pair.fast)), snapshot(trained(*pair.ref))),
            1e-4);
  EXPECT_LT(max_relative_difference(snapshot(targets(*pair.fast)), snapshot(targets(*pair.ref))),
            1e-4);
}

// A learning-rate scale multiplies every Adam step as torch::optim::Adam with the scaled rate
// does (the moments carry on); at scale 0 the updates leave the trained parameters where they
// are, and a negative scale is refused.
TEST_P(AgainstReference, LearningRateScaleMatchesTheReference) {
  AgentConfig config = testing::small_config(GetParam());
  Pair pair(config, uav_dims(), 9);
  for (int step = 0; step < 9; ++step) {
    if (step == 3 || step == 6) {
      const double scale = step == 3 ? 0.25 : 0.0;
      pair.fast->set_learning_rate_scale(scale);
      pair.ref->set_learning_rate_scale(scale);
    }
    const auto before = snapshot(trained(*pair.fast));
    const core::Batch batch = batch_for_step(step, config.batch_size, uav_dims());
    expect_close_stats(pair.fast->update(batch), pair.ref->update(batch), 1e-4);
    EXPECT_LT(max_relative_difference(snapshot(trained(*pair.fast)), snapshot(trained(*pair.ref))),
              1e-4)
        << "step " << step;
    EXPECT_EQ(testing::identical(snapshot(trained(*pair.fast)), before), step >= 6)
        << "step " << step;
  }
  EXPECT_THROW(pair.fast->set_learning_rate_scale(-0.5), core::Error);
}

TEST_P(AgainstReference, ActMatchesTheReference) {
  for (const bool normalize : {false, true}) {
    AgentConfig config = testing::table1_config(GetParam());
    config.normalize_observations = normalize;
    Pair pair(config, uav_dims(), 12);
    const core::Batch batch = batch_for_step(1, 64, uav_dims());
    for (Agent* agent : {pair.fast.get(), pair.ref.get()}) {
      agent->observe(batch.obs_goal.data(), batch.size);
      agent->update(batch);  // trained a little: the outputs are not at their initial values
    }
    for (const int n : {1, 3, 8, 9, 64}) {  // narrow products up to 8 rows, BLAS above
      for (const bool deterministic : {true, false}) {
        std::vector<float> fast(n), ref(n);
        pair.fast->act(batch.obs_goal.data(), n, deterministic, fast.data());
        pair.ref->act(batch.obs_goal.data(), n, deterministic, ref.data());
        for (int i = 0; i < n; ++i)
          EXPECT_NEAR(fast[i], ref[i], 1e-5)
              << "n " << n << " row " << i << " deterministic " << deterministic;
      }
    }
    // Both consumed the same noise.
    EXPECT_TRUE(torch::equal(torch::randn({4}, generator_of(*pair.fast)),
                             torch::randn({4}, generator_of(*pair.ref))));
  }
}

/// Saves `from` after three updates, loads it into `into`, and checks that both continue alike.
void expect_checkpoint_crosses(Agent& from, Agent& into, const std::string& name) {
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

TEST_P(AgainstReference, CheckpointsCrossBetweenUpdateAndReference) {
  AgentConfig config = testing::small_config(GetParam());
  config.normalize_observations = true;
  const auto make = [&](const std::string& which, uint64_t seed) {
    return which == "reference" ? make_reference_agent(config, uav_dims(), seed)
                                : make_agent(config, uav_dims(), seed);
  };
  {
    auto ref = make("reference", 3), fast = make("fast", 99);
    expect_checkpoint_crosses(*ref, *fast, "reference_to_fast_" + GetParam());
  }
  {
    auto fast = make("fast", 3), ref = make("reference", 99);
    expect_checkpoint_crosses(*fast, *ref, "fast_to_reference_" + GetParam());
  }
  // A checkpoint saved before any update (no optimiser state) loads into the fast path.
  auto fresh = make("reference", 4), fast = make("fast", 5);
  testing::TempDir dir("fresh_to_fast_" + GetParam());
  fresh->save(dir.file("agent.ckpt"));
  fast->load(dir.file("agent.ckpt"));
  const core::Batch b = batch_for_step(0, config.batch_size, uav_dims());
  expect_close_stats(fast->update(b), fresh->update(b), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Agents, AgainstReference, ::testing::Values("sac", "ddpg", "td3"),
                         [](const auto& info) { return info.param; });

TEST_F(AgentTest, FastSacParametersAliasTheStoreBuffers) {
  SacAgent agent(testing::small_config("sac"), uav_dims(), 2);
  const ParameterStore& store = agent.parameters();
  std::vector<std::string> names;
  for (const ParameterGroup& g : store.groups()) names.push_back(g.name + ":" + g.optimizer);
  EXPECT_EQ(names, (std::vector<std::string>{"actor:actor_optimizer", "critics:critic_optimizer",
                                             "target_critics:", "log_alpha:alpha_optimizer"}));
  // Module parameters are views of the buffers: a write through either shows in the other.
  {
    torch::NoGradGuard no_grad;
    agent.critic(1)->layers()[0]->bias.fill_(0.25f);
  }
  const FlatParameters& critics = store.group("critics").flat;
  // Stacked layout: layer 0 is [W(Q1), W(Q2), b(Q1), b(Q2)].
  const int64_t w = agent.critic(0)->layers()[0]->weight.numel(), b = 16;
  EXPECT_TRUE(torch::equal(critics.values().narrow(0, 2 * w + b, b), torch::full({b}, 0.25f)));
  EXPECT_EQ(critics.size(), 2 * (8 * 16 + 16 + 16 * 16 + 16 + 16 + 1));
  EXPECT_EQ(store.group("actor").flat.size(), 7 * 16 + 16 + 16 * 16 + 16 + 2 * (16 + 1));
  EXPECT_EQ(store.group("target_critics").flat.size(), critics.size());
  EXPECT_FALSE(store.group("target_critics").flat.grads().defined());  // nothing steps targets
  // An update moves the flat buffers and so the modules, and steps each group's Adam once.
  const auto before = snapshot(agent.critic(0)->parameters());
  agent.update(batch_for_step(0, 32, uav_dims()));
  EXPECT_TRUE(testing::all_moved(before, snapshot(agent.critic(0)->parameters())));
  for (const char* name : {"actor", "critics", "log_alpha"})
    EXPECT_EQ(store.group(name).adam.steps(), 1) << name;
  // The modules' parameters are the buffers' views themselves, in the group's order (the
  // checkpoint's); log alpha too.
  const std::vector<torch::Tensor> actor_params = agent.actor()->parameters();
  const std::vector<torch::Tensor>& order = store.group("actor").order;
  ASSERT_EQ(actor_params.size(), order.size());
  for (size_t i = 0; i < order.size(); ++i) EXPECT_TRUE(actor_params[i].is_same(order[i])) << i;
  EXPECT_TRUE(agent.log_alpha().is_same(store.group("log_alpha").flat.params().front()));
  // A learning-rate scale reaches every Adam of the store.
  agent.set_learning_rate_scale(0.25);
  for (const ParameterGroup& g : store.groups()) {
    if (g.stepped()) {
      EXPECT_EQ(g.adam.lr_scale(), 0.25) << g.name;
    }
  }
}

// The reference agent's torch optimisers keep their moments in the store: after the same
// updates, each stepped group's moments and step count are those of the library's Adam, to
// float rounding.
TEST_P(AgainstReference, ReferenceMomentsLiveInTheStore) {
  const AgentConfig config = testing::small_config(GetParam());
  auto fast = make_agent(config, uav_dims(), 3), ref = make_reference_agent(config, uav_dims(), 3);
  for (int step = 0; step < 3; ++step) {
    const core::Batch b = batch_for_step(step, config.batch_size, uav_dims());
    fast->update(b);
    ref->update(b);
  }
  const ParameterStore& a = dynamic_cast<AgentShell&>(*fast).parameters();
  const ParameterStore& r = dynamic_cast<AgentShell&>(*ref).parameters();
  ASSERT_EQ(a.groups().size(), r.groups().size());
  for (size_t i = 0; i < a.groups().size(); ++i) {
    const ParameterGroup &ga = a.groups()[i], &gr = r.groups()[i];
    if (!ga.stepped()) continue;
    SCOPED_TRACE(ga.name);
    EXPECT_EQ(gr.adam.steps(), ga.adam.steps());
    EXPECT_GT(gr.adam.steps(), 0);
    EXPECT_GT(gr.adam.exp_avg_sq().abs().sum().item<double>(), 0.0);
    EXPECT_LT((gr.adam.exp_avg() - ga.adam.exp_avg()).abs().max().item<double>(), 1e-5);
    EXPECT_LT((gr.adam.exp_avg_sq() - ga.adam.exp_avg_sq()).abs().max().item<double>(), 1e-6);
  }
}

// A checkpoint loads by copying into the parameters: they keep their storage (the update's
// buffers), so nothing has to bind them again, and the next update starts from the file's values.
TEST_P(AgainstReference, LoadWritesIntoTheSameStorage) {
  const AgentConfig config = testing::small_config(GetParam());
  auto saved = make_agent(config, uav_dims(), 3);
  for (int step = 0; step < 3; ++step)
    saved->update(batch_for_step(step, config.batch_size, uav_dims()));
  testing::TempDir dir("same_storage_" + GetParam());
  saved->save(dir.file("agent.ckpt"));
  auto loaded = make_agent(config, uav_dims(), 4);  // another seed: other values
  const std::vector<torch::Tensor> before = parts_of(*loaded).actor;
  std::vector<const void*> storage;
  for (const torch::Tensor& p : before) storage.push_back(p.data_ptr());
  loaded->load(dir.file("agent.ckpt"));
  const std::vector<torch::Tensor> after = parts_of(*loaded).actor;
  const std::vector<torch::Tensor> expected = parts_of(*saved).actor;
  ASSERT_EQ(after.size(), storage.size());
  for (size_t i = 0; i < after.size(); ++i) {
    EXPECT_TRUE(after[i].is_same(before[i])) << i;
    EXPECT_EQ(after[i].data_ptr(), storage[i]) << i;
    EXPECT_TRUE(torch::equal(after[i], expected[i])) << i;
  }
  const core::Batch b = batch_for_step(3, config.batch_size, uav_dims());
  const UpdateStats s1 = saved->update(b), s2 = loaded->update(b);
  EXPECT_EQ(s1.critic_loss, s2.critic_loss);
  EXPECT_EQ(s1.actor_loss, s2.actor_loss);
}

TEST_F(AgentTest, FlatAdamFollowsTorchAdam) {
  torch::manual_seed(5);
  const torch::Tensor a0 = torch::randn({37}), b0 = torch::randn({5, 3});
  torch::Tensor a = a0.clone().requires_grad_(true), b = b0.clone().requires_grad_(true);
  auto torch_adam = testing::make_adam({a, b}, 1e-2);
  FlatParameters flat({a0.clone(), b0.clone()}, /*with_grads=*/true);
  const torch::Tensor fa = flat.params()[0], fb = flat.params()[1];  // the views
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
  // The moments as checkpoints store them (parameters in the given order) are the ones torch
  // keeps; setting them back restores the state exactly.
  const AdamMoments moments = adam.moments(flat, {fb, fa});
  EXPECT_EQ(moments.steps, 20);
  ASSERT_EQ(moments.exp_avg_sq.size(), 2u);
  const auto& torch_state = static_cast<const torch::optim::AdamParamState&>(
      *torch_adam->state().at(c10::guts::to_string(b.unsafeGetTensorImpl())));
  EXPECT_EQ(moments.exp_avg_sq[0].sizes(), b.sizes());
  EXPECT_LT((moments.exp_avg_sq[0] - torch_state.exp_avg_sq()).abs().max().item<double>(), 1e-10);
  FlatAdam restored(flat.size(), 1e-2, torch::kCPU);
  restored.set_moments(flat, {fb, fa}, moments, "test");
  EXPECT_EQ(restored.steps(), 20);
  EXPECT_TRUE(torch::equal(restored.exp_avg(), adam.exp_avg()));
  EXPECT_TRUE(torch::equal(restored.exp_avg_sq(), adam.exp_avg_sq()));
  // Before a step there are no moments; moments of the wrong count or shape are refused.
  EXPECT_TRUE(FlatAdam(flat.size(), 1e-2, torch::kCPU).moments(flat, {fa, fb}).exp_avg.empty());
  AdamMoments short_list = moments;
  short_list.exp_avg.pop_back();
  AdamMoments wrong_shape = moments;
  wrong_shape.exp_avg[0] = torch::zeros({3, 5});
  for (const AdamMoments& bad : {short_list, wrong_shape}) {
    try {
      restored.set_moments(flat, {fb, fa}, bad, "bad.ckpt");
      ADD_FAILURE() << "expected an error";
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.ckpt"), std::string::npos) << e.what();
    }
  }
}

// Checkpoints of format version 1 (optimisers as torch::optim::Adam archives; written by the
// smoke experiment with 8x8 networks before version 2) load, and their Adam moments survive a
// save in version 2 exactly.
TEST(Checkpoints, FormatVersionOneStillLoads) {
  for (const std::string algorithm : {"sac", "ddpg"}) {
    SCOPED_TRACE(algorithm);
    AgentConfig config = testing::table1_config(algorithm);
    config.hidden = {8, 8};
    config.batch_size = 64;
    const std::string v1 =
        std::string(SACHER_SOURCE_DIR) + "/tests/agents/data/checkpoint_v1_" + algorithm + ".pt";
    auto agent = make_agent(config, uav_dims(), 0);
    agent->load(v1);
    EXPECT_EQ(agent->update_count(), 375);  // 15 learning episodes x 25 updates
    testing::TempDir dir("checkpoint_v1_" + algorithm);
    agent->save(dir.file("v2.pt"));
    detail::CheckpointReader old_file(v1, algorithm, uav_dims(), config);
    detail::CheckpointReader new_file(dir.file("v2.pt"), algorithm, uav_dims(), config);
    for (const std::string key : {"actor_optimizer", "critic_optimizer"}) {
      // Only the count and device of the parameters matter to the reader.
      const std::vector<torch::Tensor> params =
          key == "actor_optimizer" ? parts_of(*agent).actor : parts_of(*agent).critics;
      const AdamMoments before = old_file.adam_moments(key, params);
      const AdamMoments after = new_file.adam_moments(key, params);
      EXPECT_EQ(before.steps, 375) << key;
      EXPECT_EQ(after.steps, before.steps) << key;
      ASSERT_EQ(after.exp_avg.size(), params.size()) << key;
      ASSERT_EQ(before.exp_avg.size(), params.size()) << key;
      for (size_t i = 0; i < params.size(); ++i) {
        EXPECT_EQ(before.exp_avg[i].sizes(), params[i].sizes());
        EXPECT_TRUE(torch::equal(after.exp_avg[i], before.exp_avg[i])) << key << " " << i;
        EXPECT_TRUE(torch::equal(after.exp_avg_sq[i], before.exp_avg_sq[i])) << key << " " << i;
        EXPECT_GT(before.exp_avg_sq[i].abs().sum().item<double>(), 0.0);
      }
    }
    // Its positional update statistics come back by name.
    const UpdateStats old_stats = old_file.stats("last_stats");
    const UpdateStats new_stats = new_file.stats("last_stats");
    EXPECT_GT(old_stats.critic_loss, 0.0);
    for (const UpdateStats::Field& f : UpdateStats::fields())
      EXPECT_EQ(new_stats.*f.value, old_stats.*f.value) << f.name;
    // And the agent trains on from it.
    const UpdateStats stats = agent->update(batch_for_step(0, config.batch_size, uav_dims()));
    EXPECT_TRUE(std::isfinite(stats.critic_loss));
  }
}

// Update statistics are stored by name: a statistic that a checkpoint lacks (one added after it
// was written) reads 0, and the others keep their values.
TEST(Checkpoints, UpdateStatisticsAreStoredByName) {
  const AgentConfig config = testing::table1_config("sac");
  testing::TempDir dir("stats_by_name");
  {
    detail::CheckpointWriter writer("sac", uav_dims(), config);
    UpdateStats s;
    s.critic_loss = 1.5;
    s.q_mean = -2.25;
    writer.stats("full", s);
    torch::serialize::OutputArchive partial;
    partial.write("entropy", c10::IValue(0.75));
    partial.write("no_longer_kept", c10::IValue(9.0));
    writer.archive().write("partial", partial);
    writer.write(dir.file("stats.pt"));
  }
  detail::CheckpointReader reader(dir.file("stats.pt"), "sac", uav_dims(), config);
  const UpdateStats full = reader.stats("full");
  EXPECT_EQ(full.critic_loss, 1.5);
  EXPECT_EQ(full.q_mean, -2.25);
  EXPECT_EQ(full.alpha, 0.0);
  const UpdateStats partial = reader.stats("partial");
  EXPECT_EQ(partial.entropy, 0.75);
  EXPECT_EQ(partial.critic_loss, 0.0);
  EXPECT_EQ(partial.q_mean, 0.0);
}

// ---------------------------------------------------------------------------------------------
// gSDE (SAC with agent.use_sde)

/// Small networks with gSDE, a new acting matrix every 3 noisy acts, delayed actor and targets.
AgentConfig sde_config() {
  AgentConfig c = testing::small_config("sac");
  c.sac.use_sde = true;
  c.sac.log_std_init = -2.0;
  c.sac.sde_sample_freq = 3;
  c.actor_update_interval = 2;
  c.target_update_interval = 3;
  c.normalize_observations = true;
  return c;
}

/// The largest difference between the two agents' actions on `x` ([rows, D]).
double act_difference(Agent& fast, Agent& ref, const std::vector<float>& x, int rows,
                      bool deterministic) {
  const size_t count = static_cast<size_t>(rows) * fast.dims().action_dim;
  std::vector<float> a(count), b(count);
  fast.act(x.data(), rows, deterministic, a.data());
  ref.act(x.data(), rows, deterministic, b.data());
  double worst = 0.0;
  for (size_t i = 0; i < count; ++i) worst = std::max(worst, std::abs(double{a[i]} - b[i]));
  return worst;
}

// Episodes of noisy acts (a new acting matrix at each start and every sde_sample_freq acts)
// between updates with delayed actor and targets: the library's learner follows the autograd
// one in actions, statistics, parameters (log_std included) and random draws.
TEST_F(AgentTest, GsdeTracksTheReferenceWhileActingAndUpdating) {
  const AgentConfig config = sde_config();
  const AgentDims dims = uav_dims();
  Pair pair(config, dims, 14);
  auto& sac = dynamic_cast<SacAgent&>(*pair.fast);
  EXPECT_FALSE(sac.actor()->log_std_head());  // the log-std matrix replaces the head
  ASSERT_TRUE(sac.sde_log_std().defined());
  EXPECT_TRUE(torch::equal(sac.sde_log_std(), torch::full({16, 1}, -2.0f)));  // [H, A]
  const torch::Tensor log_std0 = sac.sde_log_std().clone();
  core::Rng rng(3);
  double worst_action = 0.0, worst_stats = 0.0;
  std::vector<torch::Tensor> matrices;  // the acting matrix after each step's noisy act
  for (int step = 0; step < 12; ++step) {
    const core::Batch batch = batch_for_step(step, config.batch_size, dims);
    for (Agent* agent : {pair.fast.get(), pair.ref.get()}) {
      agent->observe(batch.obs_goal.data(), batch.size);
      if (step % 4 == 0) agent->start_episode();
    }
    const std::vector<float> x = testing::fake_inputs(rng, 3, dims);
    for (const bool deterministic : {false, true})
      worst_action =
          std::max(worst_action, act_difference(*pair.fast, *pair.ref, x, 3, deterministic));
    matrices.push_back(sac.sde_matrix().clone());
    const PolicyStats fast_policy = pair.fast->policy_stats(x.data(), 3);
    const PolicyStats ref_policy = pair.ref->policy_stats(x.data(), 3);
    EXPECT_NEAR(fast_policy.mean_sigma, ref_policy.mean_sigma, 1e-5 * ref_policy.mean_sigma);
    EXPECT_NEAR(fast_policy.mean_abs_mu, ref_policy.mean_abs_mu, 1e-5);
    const UpdateStats fast = pair.fast->update(batch), ref = pair.ref->update(batch);
    expect_close_stats(fast, ref, 1e-4);
    for (double d : {fast.critic_loss - ref.critic_loss, fast.actor_loss - ref.actor_loss,
                     fast.entropy - ref.entropy})
      worst_stats = std::max(worst_stats, std::abs(d));
  }
  const double trained_difference =
      max_relative_difference(snapshot(trained(*pair.fast)), snapshot(trained(*pair.ref)));
  const double target_difference =
      max_relative_difference(snapshot(targets(*pair.fast)), snapshot(targets(*pair.ref)));
  EXPECT_LT(worst_action, 1e-5);
  EXPECT_LT(trained_difference, 1e-4);
  EXPECT_LT(target_difference, 1e-4);
  // The figures, in the XML report (--gtest_output=xml).
  const auto figure = [](double v) {
    std::ostringstream out;
    out << std::scientific << std::setprecision(2) << v;
    return out.str();
  };
  RecordProperty("max_action_difference", figure(worst_action));
  RecordProperty("max_stats_difference", figure(worst_stats));
  RecordProperty("max_relative_parameter_difference", figure(trained_difference));
  RecordProperty("max_relative_target_difference", figure(target_difference));
  EXPECT_FALSE(torch::equal(sac.sde_log_std(), log_std0));  // log_std is learned
  // One noisy act per step: episodes start at steps 0, 4, 8; within one the matrix changes at
  // its 4th act (after 3 on the same matrix).
  EXPECT_TRUE(torch::equal(matrices[0], matrices[2]));
  EXPECT_FALSE(torch::equal(matrices[2], matrices[3]));
  EXPECT_FALSE(torch::equal(matrices[3], matrices[4]));
  EXPECT_TRUE(torch::equal(matrices[4], matrices[6]));
  EXPECT_FALSE(torch::equal(matrices[6], matrices[7]));
  EXPECT_TRUE(torch::equal(torch::randn({4}, generator_of(*pair.fast)),
                           torch::randn({4}, generator_of(*pair.ref))));
}

// Means beyond the clip (hardtanh passes them no gradient) and actions that saturate to +-1 in
// float (SB3's clamp before atanh stops log pi's gradient in u): still the reference's update.
TEST_F(AgentTest, GsdeClippedMeansAndSaturatedActionsMatchTheReference) {
  AgentConfig config = one_step_config(testing::small_config("sac"));
  config.sac.use_sde = true;
  config.sac.log_std_init = 1.0;  // wide noise
  const auto near_the_clip = [](Agent& agent) {
    torch::NoGradGuard no_grad;
    dynamic_cast<SacAgent&>(agent).actor()->mean_head()->bias.fill_(1.9f);
  };
  expect_one_update_matches(config, uav_dims(), false, 2, true, near_the_clip);
  // The regime is reached: some means clipped, some not; some actions saturated.
  auto agent = make_agent(config, uav_dims(), 31);
  near_the_clip(*agent);
  const core::Batch batch = batch_for_step(2, config.batch_size, uav_dims());
  std::vector<float> a(batch.size);
  agent->act(batch.obs_goal.data(), batch.size, true, a.data());
  const auto count = [&](float value) { return std::count(a.begin(), a.end(), value); };
  EXPECT_GT(count(std::tanh(2.0f)), 0);
  EXPECT_LT(count(std::tanh(2.0f)), batch.size);
  agent->act(batch.obs_goal.data(), batch.size, false, a.data());
  EXPECT_GT(count(1.0f) + count(-1.0f), 0);
}

// A gSDE checkpoint holds log_std and its Adam, the acting matrix and its act count: saved in
// the middle of an episode it continues alike in either learner. It does not load into a plain
// SAC agent, nor a plain SAC checkpoint into a gSDE agent.
TEST_F(AgentTest, GsdeCheckpointsCrossAndRefuseThePlainPolicy) {
  const AgentConfig config = sde_config();
  const AgentDims dims = uav_dims();
  core::Rng rng(8);
  const std::vector<float> x = testing::fake_inputs(rng, 2, dims);
  for (const bool from_reference : {true, false}) {
    SCOPED_TRACE(from_reference ? "reference to library" : "library to reference");
    auto from =
        from_reference ? make_reference_agent(config, dims, 3) : make_agent(config, dims, 3);
    auto into =
        from_reference ? make_agent(config, dims, 99) : make_reference_agent(config, dims, 99);
    from->start_episode();
    std::vector<float> a(2);
    for (int t = 0; t < 2; ++t) from->act(x.data(), 2, false, a.data());  // mid-way to a new matrix
    expect_checkpoint_crosses(*from, *into,
                              std::string("sde_cross_") + (from_reference ? "r" : "f"));
    EXPECT_TRUE(torch::equal(dynamic_cast<SacAgent&>(*into).sde_matrix(),
                             dynamic_cast<SacAgent&>(*from).sde_matrix()));
    for (int t = 0; t < 4; ++t)  // across the next new matrix
      EXPECT_LT(act_difference(*into, *from, x, 2, false), 1e-5) << "act " << t;
  }
  testing::TempDir dir("sde_mismatch");
  make_agent(config, dims, 1)->save(dir.file("sde.ckpt"));
  make_agent(testing::small_config("sac"), dims, 1)->save(dir.file("plain.ckpt"));
  EXPECT_THROW(make_agent(testing::small_config("sac"), dims, 2)->load(dir.file("sde.ckpt")),
               core::Error);
  EXPECT_THROW(make_agent(config, dims, 2)->load(dir.file("plain.ckpt")), core::Error);
}

TEST(AgentConfig, GsdeKeysAreSacs) {
  core::Config root = core::Config::from_string(
      "agent:\n  use_sde: true\n  log_std_init: -3.67\n  sde_sample_freq: 8\n", "sde.yaml");
  core::Config node = root.child("agent");
  const AgentConfig c = load_agent_config(node);
  EXPECT_NO_THROW(root.finish());
  EXPECT_TRUE(c.sac.use_sde);
  EXPECT_DOUBLE_EQ(c.sac.log_std_init, -3.67);
  EXPECT_EQ(c.sac.sde_sample_freq, 8);
  const AgentConfig defaults = default_agent_config("sac");
  EXPECT_FALSE(defaults.sac.use_sde);
  EXPECT_DOUBLE_EQ(defaults.sac.log_std_init, -3.0);
  EXPECT_EQ(defaults.sac.sde_sample_freq, -1);
  const std::vector<std::string> keys = agent_keys("sac");
  for (const char* key : {"use_sde", "log_std_init", "sde_sample_freq"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  const auto error = [](const std::string& yaml) -> std::string {
    try {
      core::Config r = core::Config::from_string(yaml, "bad.yaml");
      core::Config n = r.child("agent");
      load_agent_config(n);
      r.finish();
    } catch (const core::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("agent:\n  algorithm: td3\n  use_sde: true\n")
                .find("algorithm td3 has no key "
                      "use_sde"),
            std::string::npos);
  EXPECT_NE(error("agent:\n  sde_sample_freq: 0\n").find("agent.sde_sample_freq"),
            std::string::npos);
  AgentConfig zero = defaults;
  zero.sac.sde_sample_freq = 0;
  EXPECT_THROW(check_agent_config(zero), core::Error);
}

// One update per algorithm: the key that chose between two is gone, and says so.
TEST(AgentConfig, TheImplementationKeyIsRetired) {
  core::Config root =
      core::Config::from_string("agent:\n  implementation: reference\n", "test.yaml");
  core::Config node = root.child("agent");
  try {
    load_agent_config(node);
    ADD_FAILURE() << "expected an error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:2: agent.implementation: retired"),
              std::string::npos)
        << e.what();
  }
  // A run folder from before lists "fast", the update that remains: it still loads.
  core::Config old_root = core::Config::from_string("agent:\n  implementation: fast\n", "old.yaml");
  core::Config old_node = old_root.child("agent");
  EXPECT_NO_THROW(load_agent_config(old_node));
  EXPECT_NO_THROW(old_root.finish());
  // And a config without it does not gain it.
  core::Config new_root = core::Config::from_string("agent: {}\n", "new.yaml");
  core::Config new_node = new_root.child("agent");
  load_agent_config(new_node);
  EXPECT_FALSE(new_root.resolved()["agent"]["implementation"].IsDefined());
}

}  // namespace
}  // namespace sacher::agents
