// DDPG and TD3 (algorithms.h): Lillicrap et al. 2016 ("Continuous control with deep
// reinforcement learning"), the baseline of paper Sec. 4, and Fujimoto et al. 2018
// ("Addressing function approximation error in actor-critic methods"): clipped double
// Q-learning, target policy smoothing, delayed actor and target updates. Losses, Gaussian
// action noise and defaults as Stable-Baselines3 DDPG / TD3 and the authors' TD3.py. The
// networks, initialisation, checkpoints and export live here; the update is
// deterministic_update.cpp's (checked against tests/agents/reference_agents.cpp).
#include "agent_io.h"
#include "algorithms.h"
#include "checkpoint.h"
#include "flat_update.h"

namespace sacher::agents {

DeterministicAgent::DeterministicAgent(DeterministicRule rule, const AgentConfig& config,
                                       const AgentDims& dims, uint64_t trial_seed)
    : rule_(rule),
      config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::torch_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      exploration_(core::make_rng(trial_seed, "exploration")),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> actor_sizes = detail::mlp_sizes(in, config_.hidden, a);
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  const size_t count = static_cast<size_t>(rule_.critics);
  actor_ = Mlp(actor_sizes, activation, false);
  for (size_t i = 0; i < count; ++i) critics_.push_back(Mlp(critic_sizes, activation, false));
  // Targets are separate instances holding copies (a holder copy would alias the network).
  actor_target_ = Mlp(actor_sizes, activation, false);
  for (size_t i = 0; i < count; ++i)
    target_critics_.push_back(Mlp(critic_sizes, activation, false));
  init_linear_layers(*actor_, generator_);
  for (Mlp& q : critics_) init_linear_layers(*q, generator_);
  copy_parameters(actor_target_->parameters(), actor_->parameters());
  for (size_t i = 0; i < count; ++i)
    copy_parameters(target_critics_[i]->parameters(), critics_[i]->parameters());
  for (auto& p : actor_target_->parameters()) p.requires_grad_(false);
  for (Mlp& q : target_critics_)
    for (auto& p : q->parameters()) p.requires_grad_(false);
  actor_->to(device_);
  actor_target_->to(device_);
  for (Mlp& q : critics_) q->to(device_);
  for (Mlp& q : target_critics_) q->to(device_);

  // The update (deterministic_update.cpp) binds the networks to its flat buffers and keeps the
  // Adam states.
  update_ = std::make_unique<DeterministicUpdate>(config_, dims_, rule_, actor_, actor_target_,
                                                  critics_, target_critics_);
}

DeterministicAgent::~DeterministicAgent() = default;

void DeterministicAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  update_->act(obs_goal, n, normalizer_, action);
  if (!deterministic) {
    detail::add_exploration_noise(action, static_cast<int64_t>(n) * dims_.action_dim,
                                  config_.exploration_noise, exploration_);
  }
}

void DeterministicAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats DeterministicAgent::update(const core::Batch& batch) {
  last_ = update_->update(batch, updates_ + 1, last_, normalizer_, generator_);
  ++updates_;
  return last_;
}

// The checkpoint's parts, in order: save() and load() both walk this one list. One critic is
// "critic", twin critics "critic1" and "critic2" (and their targets).
template <class Archive>
void DeterministicAgent::checkpoint_parts(Archive& archive) {
  const bool twin = critics_.size() == 2;
  const auto name = [twin](const std::string& base, size_t j) {
    return twin ? base + std::to_string(j + 1) : base;
  };
  archive.module("actor", *actor_);
  for (size_t j = 0; j < critics_.size(); ++j) archive.module(name("critic", j), *critics_[j]);
  archive.module("target_actor", *actor_target_);
  for (size_t j = 0; j < critics_.size(); ++j)
    archive.module(name("target_critic", j), *target_critics_[j]);
  archive.adam("actor_optimizer", update_->actor_adam());
  archive.adam("critic_optimizer", update_->critic_adam());
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.rng("exploration_rng", exploration_);
  archive.normalizer(normalizer_);
}

void DeterministicAgent::save(const std::string& path) const {
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<DeterministicAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void DeterministicAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);  // copies into the parameters, the views of the update's buffers
}

void DeterministicAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  detail::PolicyChain chain;
  chain.activation = actor_->activation();
  for (const auto& layer : actor_->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
