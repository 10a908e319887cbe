#pragma once
// The agents behind make_agent() (SAC; DDPG and TD3 as one class), with torch-level access to
// their networks for tests and tools. Each has one update (flat_update.h: sac_update.cpp,
// deterministic_update.cpp) that reads top to bottom: critic target, critic step, actor step,
// temperature step (SAC), Polyak averaging, each loss with its derivative written beside it.
#include <memory>
#include <string>
#include <vector>

#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/rng.h"

namespace sacher::agents {

class SacUpdate;
class DeterministicUpdate;

/// Soft actor-critic (paper Sec. 2.1, eqs. 2-6; SB3/CleanRL): twin critics with Polyak target
/// copies, a tanh-squashed Gaussian policy, a learned temperature alpha = exp(log_alpha).
class SacAgent final : public Agent {
 public:
  SacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed);
  ~SacAgent() override;

  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  PolicyStats policy_stats(const float* obs_goal, int n) override;
  void observe(const float* obs_goal, int n) override;
  /// Random draws, in order: next-action noise [B, A], then policy noise [B, A] (actor step).
  /// The update is SacUpdate's (flat_update.h).
  UpdateStats update(const core::Batch& batch) override;
  void save(const std::string& path) const override;
  void load(const std::string& path) override;
  void export_policy(const std::string& path, const ExportInfo& info) const override;
  int64_t update_count() const override { return updates_; }
  std::string algorithm() const override { return "sac"; }
  AgentDims dims() const override { return dims_; }
  const AgentConfig& config() const override { return config_; }

  SquashedGaussianActor& actor() { return actor_; }
  Mlp& critic1() { return q1_; }
  Mlp& critic2() { return q2_; }
  Mlp& target_critic1() { return q1_target_; }
  Mlp& target_critic2() { return q2_target_; }
  /// log alpha: [1] float32, a leaf that requires grad.
  const torch::Tensor& log_alpha() const { return log_alpha_; }
  /// The current temperature exp(log_alpha).
  double alpha() const;
  at::Generator& generator() { return generator_; }
  ObsNormalizer& normalizer() { return normalizer_; }
  /// The update: flat buffers, explicit gradients (flat_update.h).
  const SacUpdate& flat_update() const { return *update_; }

 private:
  AgentConfig config_;
  AgentDims dims_;
  torch::Device device_;
  at::Generator generator_;
  ObsNormalizer normalizer_;
  SquashedGaussianActor actor_{nullptr};
  Mlp q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  torch::Tensor log_alpha_;
  // The update binds the networks above to flat buffers and keeps the Adam states.
  std::unique_ptr<SacUpdate> update_;
  int64_t updates_ = 0;
  UpdateStats last_;  // actor-step figures kept across updates without an actor step

  // The checkpoint's parts in order, walked by save() (a writer) and load() (a reader).
  template <class Archive>
  void checkpoint_parts(Archive& archive);
};

/// DDPG (Lillicrap et al. 2016) and TD3 (Fujimoto et al. 2018), one class as Stable-Baselines3
/// derives DDPG from TD3: a deterministic tanh actor with Gaussian exploration noise and Polyak
/// target copies of actor and critics.
/// - TD3: twin critics (clipped double Q in the target), target policy smoothing, the actor
///   (on critic 1) every actor_update_interval and the targets every target_update_interval
///   updates (both 2 by default).
/// - DDPG: TD3 with one critic and no target smoothing (DeterministicRule::ddpg()), both
///   intervals 1 by default.
class DeterministicAgent final : public Agent {
 public:
  /// config.algorithm ("ddpg" or "td3") names the agent; `rule` is what its update does.
  DeterministicAgent(DeterministicRule rule, const AgentConfig& config, const AgentDims& dims,
                     uint64_t trial_seed);
  ~DeterministicAgent() override;

  /// Exploration: a = clip(mu(s) + exploration_noise * N(0, 1), -1, 1), noise from the
  /// "exploration" stream (core::normal01, row-major order).
  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  void observe(const float* obs_goal, int n) override;
  /// Random draws: TD3's target smoothing noise [B, A] from the torch generator; DDPG none.
  UpdateStats update(const core::Batch& batch) override;
  void save(const std::string& path) const override;
  void load(const std::string& path) override;
  void export_policy(const std::string& path, const ExportInfo& info) const override;
  int64_t update_count() const override { return updates_; }
  std::string algorithm() const override { return config_.algorithm; }
  AgentDims dims() const override { return dims_; }
  const AgentConfig& config() const override { return config_; }

  /// The actor MLP; the policy is tanh(actor(s)).
  Mlp& actor() { return actor_; }
  Mlp& target_actor() { return actor_target_; }
  /// Critic i (0, and 1 with twin critics) and its target copy.
  Mlp& critic(size_t i = 0) { return critics_.at(i); }
  Mlp& target_critic(size_t i = 0) { return target_critics_.at(i); }
  size_t critic_count() const { return critics_.size(); }
  at::Generator& generator() { return generator_; }
  ObsNormalizer& normalizer() { return normalizer_; }
  /// The update: flat buffers, explicit gradients (flat_update.h).
  const DeterministicUpdate& flat_update() const { return *update_; }

 private:
  template <class Archive>
  void checkpoint_parts(Archive& archive);  // as SacAgent's

  DeterministicRule rule_;
  AgentConfig config_;
  AgentDims dims_;
  torch::Device device_;
  at::Generator generator_;
  core::Rng exploration_;
  ObsNormalizer normalizer_;
  Mlp actor_{nullptr}, actor_target_{nullptr};
  std::vector<Mlp> critics_, target_critics_;
  std::unique_ptr<DeterministicUpdate> update_;  // as SacAgent's
  int64_t updates_ = 0;
  UpdateStats last_;
};

}  // namespace sacher::agents
