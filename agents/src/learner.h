#pragma once
// The learner interface: what an agent family's shell (SacAgent; DeterministicAgent for DDPG
// and TD3, algorithms.h) hands to its update. The shell builds and initialises the networks,
// owns the normaliser, the generators and the update count, and walks the checkpoint; the
// learner steps the networks' parameters, runs the policy, and keeps its optimisers.
// The library's learners are the explicit-gradient updates (flat_update.h); the tests' autograd
// learners (tests/agents/autograd_learners.h) step the same networks with torch::optim::Adam and
// are the oracles the library's are checked against.
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

namespace detail {
class CheckpointWriter;
class CheckpointReader;
}  // namespace detail

/// A SAC agent's networks, as SacAgent builds them (module holders share their modules):
/// config.sac.critics critics (1 or 2) and their target copies.
struct SacNetworks {
  SquashedGaussianActor actor{nullptr};
  std::vector<Mlp> critics, target_critics;
  torch::Tensor log_alpha;  ///< [1] float32, requires grad
  /// gSDE (config.sac.use_sde; undefined otherwise), H the last hidden width: the learned log-std
  /// matrix [H, A] float32 (requires grad; trained with the actor's learning rate, by its own
  /// optimiser "sde_optimizer"), and the exploration matrix [H, A] float32 that stochastic acts
  /// use, sampled by the shell (sample_sde_matrix) and read by the learner.
  torch::Tensor sde_log_std, sde_matrix;
};

/// A DDPG or TD3 agent's networks: the actor (the policy is tanh(actor(s))), its target copy,
/// rule.critics critics and their target copies.
struct DeterministicNetworks {
  Mlp actor{nullptr}, target_actor{nullptr};
  std::vector<Mlp> critics, target_critics;
};

/// One update rule over a family's networks.
class Learner {
 public:
  virtual ~Learner() = default;

  /// Update number `update_index` (1-based, as the shell counts) on `batch`; `stats` holds the
  /// previous update's figures (kept where this update has no actor step). Random draws come
  /// from `generator`, in the order the family's shell documents.
  virtual UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                             const ObsNormalizer& normalizer, at::Generator& generator) = 0;
  /// The policy on raw inputs obs_goal [n, D] into action [n, A]: deterministic, or the
  /// family's stochastic policy drawing from `generator` (SAC; DDPG and TD3 act
  /// deterministically here and their shell adds the exploration noise).
  virtual void act(const float* obs_goal, int n, bool deterministic, float* action,
                   const ObsNormalizer& normalizer, at::Generator& generator) = 0;
  /// Mean |mu| and mean sigma of a Gaussian policy on `n` raw inputs; zeros where the family
  /// has none.
  virtual PolicyStats policy_stats(const float* /*obs_goal*/, int /*n*/,
                                   const ObsNormalizer& /*normalizer*/) {
    return {};
  }
  /// Every optimiser steps with its configured learning rate times `scale` (>= 0, checked by
  /// the shell) from the next update on.
  virtual void set_learning_rate_scale(double scale) = 0;
  /// The optimiser a checkpoint names `key` (actor_optimizer, critic_optimizer and, for SAC,
  /// alpha_optimizer and with gSDE sde_optimizer), written out, or read in (Error naming the file
  /// and the entry).
  virtual void optimizer(const std::string& key, detail::CheckpointWriter& out) = 0;
  virtual void optimizer(const std::string& key, detail::CheckpointReader& in) = 0;
};

/// Makes a SAC family's learner over `networks` (it may replace networks.log_alpha and
/// networks.sde_log_std by views of its own storage: the shell keeps what it leaves there).
using SacLearnerMaker = std::unique_ptr<Learner> (*)(const AgentConfig& config,
                                                     const AgentDims& dims, SacNetworks& networks);
/// Makes a DDPG / TD3 family's learner following `rule` over `networks`.
using DeterministicLearnerMaker = std::unique_ptr<Learner> (*)(const AgentConfig& config,
                                                               const AgentDims& dims,
                                                               DeterministicRule rule,
                                                               DeterministicNetworks& networks);

/// The library's learners: the explicit-gradient updates of flat_update.h.
std::unique_ptr<Learner> flat_sac_learner(const AgentConfig& config, const AgentDims& dims,
                                          SacNetworks& networks);
std::unique_ptr<Learner> flat_deterministic_learner(const AgentConfig& config,
                                                    const AgentDims& dims, DeterministicRule rule,
                                                    DeterministicNetworks& networks);

}  // namespace sacher::agents
