#pragma once
// SAC's learner (learner layer): the update of eq. (1)-(6) on the engine's flat buffers and
// stacked networks (flat_update.h), its loss terms from the operations (losses.h).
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

/// SAC's learner: the update and the policy on the agent's networks, through the groups of its
/// parameter store. CPU only.
class SacUpdate final : public Learner {
 public:
  /// Works on `store`'s groups (build_sac_parameters over `networks`); both must outlive it.
  SacUpdate(const AgentConfig& config, const AgentDims& dims, SacNetworks& networks,
            ParameterStore& store);

  /// The same random draws as the autograd learner: next-action noise [B, A], then policy
  /// noise [B, A] (actor step); with gSDE the exploration matrix's z [H, A] instead.
  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator) override;
  /// Without torch dispatch; the stochastic action draws noise [n, A] from `generator`.
  void act(const float* obs_goal, int n, bool deterministic, float* action,
           const ObsNormalizer& normalizer, at::Generator& generator) override;
  PolicyStats policy_stats(const float* obs_goal, int n, const ObsNormalizer& normalizer) override;

 private:
  void ensure_workspace(int64_t batch);
  // Samples the squashed Gaussian from the actor's outputs [B, 2A] in actor_ws_.
  void sample_policy(at::Generator& generator, float* action_out, int64_t action_stride,
                     float* log_prob);
  // gSDE's sample from the actor's outputs [B, A] and last hidden layer [B, H] in actor_ws_,
  // with this update's exploration matrix.
  void sample_sde_policy(float* action_out, int64_t action_stride, float* log_prob);

  AgentConfig config_;
  AgentDims dims_;
  int64_t in_dim_, action_dim_, critic_in_;
  // The store's groups this learner steps (sde_group_: gSDE's log-std matrix, or null).
  ParameterGroup *actor_group_ = nullptr, *critic_group_ = nullptr, *alpha_group_ = nullptr,
                 *sde_group_ = nullptr;
  StackedMlps actor_, critics_, targets_;  // actor: one net, outputs [mean, raw log std]

  // Workspace for batch size batch_ (see ensure_workspace).
  int64_t batch_ = 0;
  StackedMlps::Workspace actor_ws_, critic_ws_, target_ws_, act_ws_;
  torch::Tensor in_, next_in_, pi_in_;  // [B, D + A]: [normalised s (or s'), a]
  torch::Tensor noise_, std_;           // [B, A]
  std::vector<float> log_prob_, next_log_prob_, min_q_, y_;  // [B]
  std::vector<float> d_critic_action_;                       // [critics, B, A]: per critic
  std::vector<float> d_action_;                              // [B, A]: their sum
  std::vector<std::unique_ptr<CriticTerm>> critic_terms_;    // loss_terms.h
  std::vector<std::unique_ptr<ActorTerm>> actor_terms_;
  // The actor's head rows [n, 2A] (mean, log-std) for raw inputs: act() and policy_stats().
  const float* actor_head(const float* obs_goal, int n, const ObsNormalizer& normalizer);
  std::vector<float> act_in_;  // act(): [n, D]
  torch::Tensor act_noise_;    // act(): [n, A]
  // gSDE (config.sac.use_sde): the actor's outputs are the means [B, A] alone; the log-std
  // matrix [H, A] is its own group (sde_group_). Each update draws z [H, A] and forms
  // std = exp(log_std) and E = std z; sde_matrix_ is the shell's acting matrix.
  bool sde_ = false;
  int64_t latent_dim_ = 0;  // H
  losses::StateDependentNoise sde_noise_;
  torch::Tensor sde_matrix_, sde_z_;            // [H, A]
  std::vector<float> sde_std_, sde_e_;          // [H, A]
  losses::StateDependentNoise::Kept sde_kept_;  // [B, A] each
  std::vector<float> d_latent_;                 // [B, H]
};

}  // namespace sacher::agents
