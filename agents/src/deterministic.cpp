// DDPG and TD3 (algorithms.h): Lillicrap et al. 2016 ("Continuous control with deep
// reinforcement learning"), the baseline of paper Sec. 4, and Fujimoto et al. 2018
// ("Addressing function approximation error in actor-critic methods"): clipped double
// Q-learning, target policy smoothing, delayed actor and target updates. Losses, Gaussian and
// Ornstein-Uhlenbeck action noise (SB3 common/noise.py) and defaults as Stable-Baselines3 DDPG /
// TD3 and the authors' TD3.py. The shell: networks, initialisation, exploration, checkpoints and
// export; the update is the learner's (deterministic_update.cpp, checked against
// tests/agents/autograd_learners.cpp).
#include "agent_io.h"
#include "algorithms.h"
#include "checkpoint.h"
#include "sacher/core/check.h"

namespace sacher::agents {

DeterministicAgent::DeterministicAgent(DeterministicRule rule, const AgentConfig& config,
                                       const AgentDims& dims, uint64_t trial_seed,
                                       DeterministicLearnerMaker make_learner)
    : AgentShell(config, dims, trial_seed),
      rule_(rule),
      exploration_(core::make_rng(trial_seed, "exploration")) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> actor_sizes = detail::mlp_sizes(in, config_.hidden, a);
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  DeterministicNetworks& n = nets_;
  n.actor = Mlp(actor_sizes, activation, false);
  // Targets are separate instances holding copies (a holder copy would alias the network).
  n.target_actor = Mlp(actor_sizes, activation, false);
  init_linear_layers(*n.actor, generator_);  // the actor's draws first, then the critics'
  detail::make_critics(static_cast<size_t>(rule_.critics), critic_sizes, activation, generator_,
                       device_, n.critics, n.target_critics);
  copy_parameters(n.target_actor->parameters(), n.actor->parameters());
  for (auto& p : n.target_actor->parameters()) p.requires_grad_(false);
  n.actor->to(device_);
  n.target_actor->to(device_);
  build_deterministic_parameters(config_, nets_, store_);  // the modules' parameters: its views
  learner_ = make_learner(config_, dims_, rule_, nets_, store_);
}

DeterministicAgent::~DeterministicAgent() = default;

void DeterministicAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  learner_->act(obs_goal, n, /*deterministic=*/true, action, normalizer_, generator_);
  if (deterministic) return;
  const int64_t count = static_cast<int64_t>(n) * dims_.action_dim;
  if (config_.noise_type != "ornstein_uhlenbeck") {
    detail::add_exploration_noise(action, count, config_.exploration_noise, exploration_);
    return;
  }
  // One process per row and action: the episode's first noisy act decides how many rows.
  if (ou_state_.empty()) ou_state_.assign(static_cast<size_t>(count), 0.0);
  const int64_t rows = static_cast<int64_t>(ou_state_.size()) / dims_.action_dim;
  SACHER_CHECK(rows == n,
               "act: the Ornstein-Uhlenbeck noise runs one process per row and this "
               "episode acts on "
                   << rows << " rows, got " << n
                   << " (start_episode() lets the next act choose again)");
  detail::add_ornstein_uhlenbeck_noise(action, count, config_.exploration_noise, config_.ou_theta,
                                       config_.ou_dt, ou_state_.data(), exploration_);
}

void DeterministicAgent::start_episode() { ou_state_.clear(); }

// The family's checkpoint parts, in order (AgentShell adds its own, the optimisers among them):
// save() and load() both walk this one list. One critic is "critic", twin critics "critic1" and
// "critic2" (and their targets; detail::critic_entry).
template <class Archive>
void DeterministicAgent::checkpoint_parts(Archive& archive) {
  const size_t n = nets_.critics.size();
  archive.module("actor", *nets_.actor);
  for (size_t j = 0; j < n; ++j)
    archive.module(detail::critic_entry("critic", j, n), *nets_.critics[j]);
  archive.module("target_actor", *nets_.target_actor);
  for (size_t j = 0; j < n; ++j)
    archive.module(detail::critic_entry("target_critic", j, n), *nets_.target_critics[j]);
  archive.rng("exploration_rng", exploration_);
  archive.numbers("ou_state", ou_state_);  // absent from older checkpoints: all at 0
}

void DeterministicAgent::family_parts(detail::CheckpointWriter& out) { checkpoint_parts(out); }
void DeterministicAgent::family_parts(detail::CheckpointReader& in) { checkpoint_parts(in); }

void DeterministicAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  detail::PolicyChain chain;
  chain.activation = nets_.actor->activation();
  for (const auto& layer : nets_.actor->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
