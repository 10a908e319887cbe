#pragma once
// The learner interface: what an agent family's shell (SacAgent; DeterministicAgent for DDPG
// and TD3, algorithms.h) hands to its update. The shell builds and initialises the networks and
// their parameter store (parameter_store.h: values, gradients and Adam moments), owns the
// normaliser, the generators and the update count, and walks the checkpoint; the learner steps
// the store's groups and runs the policy.
// The library's learners are the explicit-gradient updates (flat_update.h); the tests' autograd
// learners (tests/agents/autograd_learners.h) step the same networks with torch::optim::Adam,
// whose states are views of the store's moments, and are the oracles the library's are checked
// against.
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "networks.h"
#include "parameter_store.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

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
};

/// Makes a SAC family's learner over `networks`, whose parameters are views of `store`'s
/// groups (build_sac_parameters); the learner steps the groups and their Adams.
using SacLearnerMaker = std::unique_ptr<Learner> (*)(const AgentConfig& config,
                                                     const AgentDims& dims, SacNetworks& networks,
                                                     ParameterStore& store);
/// Makes a DDPG / TD3 family's learner following `rule` over `networks` and `store`
/// (build_deterministic_parameters).
using DeterministicLearnerMaker = std::unique_ptr<Learner> (*)(const AgentConfig& config,
                                                               const AgentDims& dims,
                                                               DeterministicRule rule,
                                                               DeterministicNetworks& networks,
                                                               ParameterStore& store);

/// The library's learners: the explicit-gradient updates of flat_update.h.
std::unique_ptr<Learner> flat_sac_learner(const AgentConfig& config, const AgentDims& dims,
                                          SacNetworks& networks, ParameterStore& store);
std::unique_ptr<Learner> flat_deterministic_learner(const AgentConfig& config,
                                                    const AgentDims& dims, DeterministicRule rule,
                                                    DeterministicNetworks& networks,
                                                    ParameterStore& store);

}  // namespace sacher::agents
