#pragma once
// DDPG's and TD3's learner (learner layer): TD3's update with DDPG as its configuration, on the
// engine's flat buffers and stacked networks (flat_update.h), its loss terms from the
// operations (losses.h).
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "flat_update.h"
#include "learner.h"
#include "loss_terms.h"
#include "losses.h"
#include "networks.h"
#include "parameter_store.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

/// DDPG's and TD3's learner: TD3's update (twin critics, target smoothing, the actor and
/// targets every actor_update_interval / target_update_interval updates) with DDPG as its
/// configuration (DeterministicRule::ddpg()), on the agent's networks through the groups of its
/// parameter store. CPU only.
class DeterministicUpdate final : public Learner {
 public:
  /// `networks`: rule.critics critics and target critics, worked on through `store`'s groups
  /// (build_deterministic_parameters); both must outlive it.
  DeterministicUpdate(const AgentConfig& config, const AgentDims& dims, DeterministicRule rule,
                      DeterministicNetworks& networks, ParameterStore& store);

  /// Target smoothing draws noise [B, A] from `generator`, as the autograd learner.
  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator) override;
  /// The deterministic action tanh(mu(s)) whether `deterministic` or not (the shell adds the
  /// exploration noise); draws nothing.
  void act(const float* obs_goal, int n, bool deterministic, float* action,
           const ObsNormalizer& normalizer, at::Generator& generator) override;

 private:
  void ensure_workspace(int64_t batch);

  AgentConfig config_;
  AgentDims dims_;
  DeterministicRule rule_;
  int64_t in_dim_, action_dim_, critic_in_;
  std::vector<std::unique_ptr<CriticTerm>> critic_terms_;  // loss_terms.h
  std::vector<std::unique_ptr<ActorTerm>> actor_terms_;
  ParameterGroup *actor_group_ = nullptr, *critic_group_ = nullptr;  // the store's, stepped here
  StackedMlps actor_, target_actor_, critics_, target_critics_;

  int64_t batch_ = 0;
  StackedMlps::Workspace actor_ws_, target_actor_ws_, critic_ws_, target_ws_, act_ws_;
  torch::Tensor in_, next_in_, pi_in_;       // [B, D + A]
  torch::Tensor noise_;                      // [B, A], target smoothing
  std::vector<float> y_, min_q_, d_action_;  // [B], [B], [B, A]
  std::vector<float> act_in_;                // act(): [n, D]
};

}  // namespace sacher::agents
