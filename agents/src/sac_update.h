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
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

/// SAC's learner: the update and the policy on the agent's own networks, bound to flat buffers
/// by the constructor. CPU only.
class SacUpdate final : public Learner {
 public:
  /// Binds `networks` to the buffers: from then on the modules' parameters and
  /// networks.log_alpha are views of them.
  SacUpdate(const AgentConfig& config, const AgentDims& dims, SacNetworks& networks);

  /// The same random draws as the autograd learner: next-action noise [B, A], then policy
  /// noise [B, A] (actor step); with gSDE the exploration matrix's z [H, A] instead.
  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator) override;
  /// Without torch dispatch; the stochastic action draws noise [n, A] from `generator`.
  void act(const float* obs_goal, int n, bool deterministic, float* action,
           const ObsNormalizer& normalizer, at::Generator& generator) override;
  PolicyStats policy_stats(const float* obs_goal, int n, const ObsNormalizer& normalizer) override;
  void set_learning_rate_scale(double scale) override;
  /// actor_optimizer, critic_optimizer (Q1's parameters, then Q2's, if twin), alpha_optimizer,
  /// and with gSDE sde_optimizer (the log-std matrix).
  void optimizer(const std::string& key, detail::CheckpointWriter& out) override;
  void optimizer(const std::string& key, detail::CheckpointReader& in) override;

  const FlatParameters& actor_parameters() const { return actor_.parameters(); }
  const FlatParameters& critic_parameters() const { return critics_.parameters(); }
  const FlatParameters& target_parameters() const { return targets_.parameters(); }
  /// log alpha [1]: the view that replaces networks.log_alpha.
  const torch::Tensor& log_alpha() const { return log_alpha_.params().front(); }

 private:
  AdamSlot adam_slot(const std::string& key);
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
  StackedMlps actor_, critics_, targets_;  // actor: one net, outputs [mean, raw log std]
  FlatParameters log_alpha_;
  FlatAdam actor_adam_, critic_adam_, alpha_adam_;
  std::vector<torch::Tensor> actor_order_, critic_order_;  // the modules' parameter orders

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
  // matrix [H, A] has its own buffer and Adam. Each update draws z [H, A] and forms
  // std = exp(log_std) and E = std z; sde_matrix_ is the shell's acting matrix.
  bool sde_ = false;
  int64_t latent_dim_ = 0;  // H
  losses::StateDependentNoise sde_noise_;
  FlatParameters sde_log_std_;
  FlatAdam sde_adam_;
  torch::Tensor sde_matrix_, sde_z_;            // [H, A]
  std::vector<float> sde_std_, sde_e_;          // [H, A]
  losses::StateDependentNoise::Kept sde_kept_;  // [B, A] each
  std::vector<float> d_latent_;                 // [B, H]
};

}  // namespace sacher::agents
