#pragma once
// The agents behind make_agent(), one shell per algorithm family (SAC; DDPG and TD3), with
// torch-level access to their networks for tests and tools. A family's shell builds and
// initialises its networks and lists its checkpoint parts; what the families share (normaliser,
// generator, update count, the checkpoint walk) is AgentShell's; the learner (learner.h) does
// the update. The library's learners (flat_update.h: sac_update.cpp,
// deterministic_update.cpp) read top to bottom: critic target, critic step, actor step,
// temperature step (SAC), Polyak averaging, each loss a named operation (losses.h).
#include <memory>
#include <string>
#include <vector>

#include "learner.h"
#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/rng.h"

namespace sacher::agents {

namespace detail {
class CheckpointWriter;
class CheckpointReader;
}  // namespace detail

/// What both families' shells share: the checked config and dims, the device, the torch
/// generator (from the trial seed), the observation normaliser, the parameter store, the
/// learner, the update count and the last update's figures. It runs the policy and the update
/// through the learner and writes and reads the checkpoint: the family's parts
/// (checkpoint_parts), then its own, the store's Adams among them.
class AgentShell : public Agent {
 public:
  ~AgentShell() override;

  /// The learner's policy (DDPG and TD3 add their exploration noise).
  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  PolicyStats policy_stats(const float* obs_goal, int n) override;
  void observe(const float* obs_goal, int n) override;
  UpdateStats update(const core::Batch& batch) override;
  void set_learning_rate_scale(double scale) override;
  void save(const std::string& path) const override;
  void load(const std::string& path) override;
  int64_t update_count() const override { return updates_; }
  AgentDims dims() const override { return dims_; }
  const AgentConfig& config() const override { return config_; }

  at::Generator& generator() { return generator_; }
  ObsNormalizer& normalizer() { return normalizer_; }
  /// The learner stepping the networks.
  const Learner& learner() const { return *learner_; }
  /// The networks' values, gradients and Adam moments, by group.
  const ParameterStore& parameters() const { return store_; }

 protected:
  AgentShell(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed);
  /// The family's checkpoint parts (networks, optimisers, its own generators), written out
  /// and read in by one list: each family's checkpoint_parts(archive) template.
  virtual void family_parts(detail::CheckpointWriter& out) = 0;
  virtual void family_parts(detail::CheckpointReader& in) = 0;

  const AgentConfig config_;
  const AgentDims dims_;
  const torch::Device device_;
  at::Generator generator_;
  ObsNormalizer normalizer_;
  ParameterStore store_;              // built by the family from its networks, before the learner
  std::unique_ptr<Learner> learner_;  // set by the family; declared after store_, gone before it

 private:
  template <class Archive>
  void shell_parts(Archive& archive);

  int64_t updates_ = 0;
  UpdateStats last_;  // actor-step figures kept across updates without an actor step
};

/// Soft actor-critic (paper Sec. 2.1, eqs. 2-6; SB3/CleanRL): twin critics (or one, with
/// agent.critics: 1) with Polyak target copies, a tanh-squashed Gaussian policy, a learned
/// temperature alpha = exp(log_alpha). Random draws of an update, in order: next-action noise [B,
/// A], then policy noise [B, A] (actor step); with gSDE (agent.use_sde) one exploration matrix
/// [H, A] instead, used by both samples (SB3 resets the noise once per gradient step).
class SacAgent final : public AgentShell {
 public:
  /// The networks from `trial_seed`, stepped by the learner `make_learner` makes over them.
  SacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed,
           SacLearnerMaker make_learner = flat_sac_learner);
  ~SacAgent() override;

  /// With gSDE, a stochastic act uses the acting exploration matrix, sampled (from the torch
  /// generator, [H, A]) at the first noisy act, at start_episode() and every sde_sample_freq
  /// noisy acts after (SB3 collect_rollouts; its extra reset at the episode's first step is left
  /// out: the matrix is fresh then). One matrix serves all `n` rows.
  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  /// gSDE: a new acting exploration matrix; nothing without gSDE.
  void start_episode() override;
  void export_policy(const std::string& path, const ExportInfo& info) const override;
  std::string algorithm() const override { return "sac"; }

  SquashedGaussianActor& actor() { return nets_.actor; }
  /// Critic i (0, and 1 with twin critics) and its target copy.
  Mlp& critic(size_t i = 0) { return nets_.critics.at(i); }
  Mlp& target_critic(size_t i = 0) { return nets_.target_critics.at(i); }
  size_t critic_count() const { return nets_.critics.size(); }
  /// log alpha: [1] float32, a leaf that requires grad.
  const torch::Tensor& log_alpha() const { return nets_.log_alpha; }
  /// The current temperature exp(log_alpha).
  double alpha() const;
  /// gSDE's log-std matrix [H, A] (a leaf that requires grad) and acting exploration matrix
  /// [H, A]; undefined without gSDE.
  const torch::Tensor& sde_log_std() const { return nets_.sde_log_std; }
  const torch::Tensor& sde_matrix() const { return nets_.sde_matrix; }

 private:
  void family_parts(detail::CheckpointWriter& out) override;
  void family_parts(detail::CheckpointReader& in) override;
  template <class Archive>
  void checkpoint_parts(Archive& archive);
  void resample_sde_matrix();

  SacNetworks nets_;
  int64_t sde_acts_ = -1;  // gSDE: noisy acts on the current acting matrix; -1: none sampled yet
};

/// DDPG (Lillicrap et al. 2016) and TD3 (Fujimoto et al. 2018), one class as Stable-Baselines3
/// derives DDPG from TD3: a deterministic tanh actor with Gaussian (or Ornstein-Uhlenbeck)
/// exploration noise and Polyak target copies of actor and critics.
/// - TD3: twin critics (clipped double Q in the target), target policy smoothing, the actor
///   (on critic 1) every actor_update_interval and the targets every target_update_interval
///   updates (both 2 by default).
/// - DDPG: TD3 with one critic and no target smoothing (DeterministicRule::ddpg()), both
///   intervals 1 by default.
/// Random draws of an update: TD3's target smoothing noise [B, A] from the torch generator;
/// DDPG none.
class DeterministicAgent final : public AgentShell {
 public:
  /// config.algorithm ("ddpg" or "td3") names the agent; `rule` is what its update does.
  DeterministicAgent(DeterministicRule rule, const AgentConfig& config, const AgentDims& dims,
                     uint64_t trial_seed,
                     DeterministicLearnerMaker make_learner = flat_deterministic_learner);
  ~DeterministicAgent() override;

  /// Exploration: a = clip(mu(s) + exploration_noise * N(0, 1), -1, 1), noise from the
  /// "exploration" stream (core::normal01, row-major order). With noise_type
  /// ornstein_uhlenbeck, a = clip(mu(s) + x, -1, 1) with x one Ornstein-Uhlenbeck step per call
  /// (detail::add_ornstein_uhlenbeck_noise, the same stream and order): one process per row and
  /// action, started at 0 by the first noisy act of an episode, whose row count the episode's
  /// later noisy acts must keep (Error otherwise).
  void act(const float* obs_goal, int n, bool deterministic, float* action) override;
  /// The Ornstein-Uhlenbeck processes return to 0 (their row count is set again by the next
  /// noisy act); nothing with normal noise.
  void start_episode() override;
  void export_policy(const std::string& path, const ExportInfo& info) const override;
  std::string algorithm() const override { return config_.algorithm; }

  /// The actor MLP; the policy is tanh(actor(s)).
  Mlp& actor() { return nets_.actor; }
  Mlp& target_actor() { return nets_.target_actor; }
  /// Critic i (0, and 1 with twin critics) and its target copy.
  Mlp& critic(size_t i = 0) { return nets_.critics.at(i); }
  Mlp& target_critic(size_t i = 0) { return nets_.target_critics.at(i); }
  size_t critic_count() const { return nets_.critics.size(); }

 private:
  void family_parts(detail::CheckpointWriter& out) override;
  void family_parts(detail::CheckpointReader& in) override;
  template <class Archive>
  void checkpoint_parts(Archive& archive);

  DeterministicRule rule_;
  core::Rng exploration_;
  // The Ornstein-Uhlenbeck states [rows, A] of this episode; empty: none yet (all at 0).
  std::vector<double> ou_state_;
  DeterministicNetworks nets_;
};

}  // namespace sacher::agents
