#pragma once
// The reference updates: SAC, DDPG and TD3 written with autograd and torch::optim::Adam, as
// the papers and Stable-Baselines3 / CleanRL write them. They are the oracles the production
// updates (agents/, explicit gradients on flat buffers) are checked against: the same
// networks, initialisation and random draws from the same seed, so one update of each from
// the same batch must give the same losses, gradients, Adam steps and targets (to float
// rounding), and their checkpoints are the production format, readable by either.
#include <memory>
#include <string>
#include <vector>

#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"
#include "sacher/core/rng.h"

namespace sacher::agents::testing {

// The torch pieces the oracles use (the library's updates need none of them).

/// Polyak averaging under NoGradGuard: target = (1 - tau) * target + tau * source, computed
/// as target.mul_(1 - tau).add_(source, tau).
void polyak_update(const std::vector<torch::Tensor>& target,
                   const std::vector<torch::Tensor>& source, double tau);
/// Adam with torch's defaults (betas 0.9, 0.999, eps 1e-8) and learning rate `lr`.
std::unique_ptr<torch::optim::Adam> make_adam(const std::vector<torch::Tensor>& params, double lr);
/// One optimiser step on `loss`: zero_grad, backward, step.
void adam_step(torch::optim::Adam& optimizer, const torch::Tensor& loss);

/// Turns requires_grad off for `params` while alive (e.g. critics while the actor loss
/// back-propagates through them: only the action gradient is needed).
class FrozenParameters {
 public:
  explicit FrozenParameters(std::vector<torch::Tensor> params);
  ~FrozenParameters();
  FrozenParameters(const FrozenParameters&) = delete;
  FrozenParameters& operator=(const FrozenParameters&) = delete;

 private:
  std::vector<torch::Tensor> params_;
};

/// A core::Batch as CPU tensors (views of the batch's arrays).
struct BatchTensors {
  torch::Tensor obs_goal;       ///< [B, D]
  torch::Tensor action;         ///< [B, A]
  torch::Tensor reward;         ///< [B, 1]
  torch::Tensor next_obs_goal;  ///< [B, D]
  torch::Tensor done;           ///< [B, 1]
  torch::Tensor discount;       ///< [B, 1]: batch.discount, or gamma in every row when empty
};
/// Checks the batch (detail::check_batch) and wraps it.
BatchTensors batch_tensors(const core::Batch& batch, const AgentDims& dims, double gamma);
/// Raw inputs obs_goal: [n, D] as a CPU tensor (a view, not a copy).
torch::Tensor input_tensor(const float* obs_goal, int n, const AgentDims& dims);
/// Copies action: [n, A] into out (row-major float32).
void write_actions(const torch::Tensor& action, float* out);

/// Soft actor-critic (paper Sec. 2.1, eqs. 2-6; SB3/CleanRL): twin critics with Polyak target
/// copies, a tanh-squashed Gaussian policy, a learned temperature alpha = exp(log_alpha).
class ReferenceSacAgent final : public Agent {
 public:
  ReferenceSacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed);
  ~ReferenceSacAgent() override;

  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  void observe(const float* obs_goal, int n) override;
  /// Random draws, in order: next-action noise [B, A], then policy noise [B, A] (actor step).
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

 private:
  AgentConfig config_;
  AgentDims dims_;
  torch::Device device_;
  at::Generator generator_;
  ObsNormalizer normalizer_;
  SquashedGaussianActor actor_{nullptr};
  Mlp q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  int64_t updates_ = 0;
  UpdateStats last_;  // actor-step figures kept across updates without an actor step

  // The checkpoint's parts in order, walked by save() (a writer) and load() (a reader).
  template <class Archive>
  void checkpoint_parts(Archive& archive);
};

/// DDPG (Lillicrap et al. 2016) and TD3 (Fujimoto et al. 2018), one class as Stable-Baselines3
/// derives DDPG from TD3: a deterministic tanh actor with Gaussian exploration noise and Polyak
/// target copies of actor and critics.
/// - DDPG: one critic; the actor steps every actor_update_interval updates and the targets
///   every target_update_interval updates.
/// - TD3: twin critics (clipped double Q in the target), target policy smoothing, the actor
///   (on critic 1) and the targets every policy_delay updates.
class ReferenceDeterministicAgent final : public Agent {
 public:
  enum class Kind { kDdpg, kTd3 };
  ReferenceDeterministicAgent(Kind kind, const AgentConfig& config, const AgentDims& dims,
                              uint64_t trial_seed);
  ~ReferenceDeterministicAgent() override;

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
  std::string algorithm() const override { return kind_ == Kind::kTd3 ? "td3" : "ddpg"; }
  AgentDims dims() const override { return dims_; }
  const AgentConfig& config() const override { return config_; }

  /// The actor MLP; the policy is tanh(actor(s)).
  Mlp& actor() { return actor_; }
  Mlp& target_actor() { return actor_target_; }
  /// Critic i (DDPG: 0; TD3: 0 and 1) and its target copy.
  Mlp& critic(size_t i = 0) { return critics_.at(i); }
  Mlp& target_critic(size_t i = 0) { return target_critics_.at(i); }
  size_t critic_count() const { return critics_.size(); }
  at::Generator& generator() { return generator_; }
  ObsNormalizer& normalizer() { return normalizer_; }

 private:
  template <class Archive>
  void checkpoint_parts(Archive& archive);  // as ReferenceSacAgent's

  Kind kind_;
  AgentConfig config_;
  AgentDims dims_;
  torch::Device device_;
  at::Generator generator_;
  core::Rng exploration_;
  ObsNormalizer normalizer_;
  Mlp actor_{nullptr}, actor_target_{nullptr};
  std::vector<Mlp> critics_, target_critics_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_;
  int64_t updates_ = 0;
  UpdateStats last_;
};

/// The reference agent for config.algorithm (sac, ddpg or td3), made as make_agent makes the
/// production one from the same seed.
std::unique_ptr<Agent> make_reference_agent(const AgentConfig& config, const AgentDims& dims,
                                            uint64_t seed);

}  // namespace sacher::agents::testing
