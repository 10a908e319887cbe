// DDPG and TD3 (algorithms.h): Lillicrap et al. 2016 ("Continuous control with deep
// reinforcement learning"), the baseline of paper Sec. 4, and Fujimoto et al. 2018
// ("Addressing function approximation error in actor-critic methods"): clipped double
// Q-learning, target policy smoothing, delayed actor and target updates. Losses, Gaussian
// action noise and defaults as Stable-Baselines3 DDPG / TD3 and the authors' TD3.py.
#include "agent_io.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/fast_update.h"

namespace sacher::agents {

DeterministicAgent::DeterministicAgent(Kind kind, const AgentConfig& config, const AgentDims& dims,
                                       uint64_t trial_seed)
    : kind_(kind),
      config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::parse_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      exploration_(core::make_rng(trial_seed, "exploration")),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> actor_sizes = detail::mlp_sizes(in, config_.hidden, a);
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  const size_t count = kind_ == Kind::kTd3 ? 2 : 1;
  actor_ = Mlp(actor_sizes, activation, false);
  for (size_t i = 0; i < count; ++i) critics_.push_back(Mlp(critic_sizes, activation, false));
  // Targets are separate instances holding copies (a holder copy would alias the network).
  actor_target_ = Mlp(actor_sizes, activation, false);
  for (size_t i = 0; i < count; ++i) target_critics_.push_back(Mlp(critic_sizes, activation, false));
  init_linear_layers(*actor_, generator_);
  for (Mlp& q : critics_) init_linear_layers(*q, generator_);
  copy_parameters(actor_target_->parameters(), actor_->parameters());
  for (size_t i = 0; i < count; ++i) copy_parameters(target_critics_[i]->parameters(), critics_[i]->parameters());
  for (auto& p : actor_target_->parameters()) p.requires_grad_(false);
  for (Mlp& q : target_critics_)
    for (auto& p : q->parameters()) p.requires_grad_(false);
  actor_->to(device_);
  actor_target_->to(device_);
  for (Mlp& q : critics_) q->to(device_);
  for (Mlp& q : target_critics_) q->to(device_);

  std::vector<torch::Tensor> critic_parameters;
  for (Mlp& q : critics_)
    for (const auto& p : q->parameters()) critic_parameters.push_back(p);
  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(critic_parameters, config_.lr_critic);
  if (config_.implementation == "fast" && device_.is_cpu()) {
    fast_ = std::make_unique<DeterministicFastUpdate>(config_, dims_, kind_ == Kind::kTd3, actor_, actor_target_,
                                                      critics_, target_critics_);
  }
}

DeterministicAgent::~DeterministicAgent() = default;

void DeterministicAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  if (fast_) {
    fast_->act(obs_goal, n, normalizer_, action);
  } else {
    c10::InferenceMode inference;
    const torch::Tensor x = normalizer_.normalize(detail::input_tensor(obs_goal, n, dims_, device_));
    detail::write_actions(torch::tanh(actor_->forward(x)), action);
  }
  if (!deterministic) {
    detail::add_exploration_noise(action, static_cast<int64_t>(n) * dims_.action_dim, config_.exploration_noise,
                                  exploration_);
  }
}

void DeterministicAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats DeterministicAgent::update(const core::Batch& batch) {
  if (fast_) {
    last_ = fast_->update(batch, updates_ + 1, last_, normalizer_, generator_);
    ++updates_;
    return last_;
  }
  const bool td3 = kind_ == Kind::kTd3;
  const detail::BatchTensors b = detail::batch_tensors(batch, dims_, device_, config_.gamma);
  const torch::Tensor obs = normalizer_.normalize(b.obs_goal);
  const torch::Tensor next_obs = normalizer_.normalize(b.next_obs_goal);
  ++updates_;
  UpdateStats stats = last_;

  // Critic target: y = r + gamma_i (1 - done) min_j Q_target_j(s', a'), a' = mu_target(s')
  // (DDPG: one critic); TD3 smooths the target policy:
  // a' = clip(mu_target(s') + clip(N(0, policy_noise), -c, c), -1, 1).
  torch::Tensor target_q;
  {
    torch::NoGradGuard no_grad;
    torch::Tensor next_action = torch::tanh(actor_target_->forward(next_obs));
    if (td3) {
      const torch::Tensor noise =
          (torch::randn({b.action.size(0), b.action.size(1)}, generator_, torch::kFloat32).to(device_) *
           config_.policy_noise)
              .clamp(-config_.noise_clip, config_.noise_clip);
      next_action = (next_action + noise).clamp(-1.0, 1.0);
    }
    const torch::Tensor next_in = torch::cat({next_obs, next_action}, 1);
    torch::Tensor next_q = target_critics_[0]->forward(next_in);
    for (size_t j = 1; j < target_critics_.size(); ++j)
      next_q = torch::min(next_q, target_critics_[j]->forward(next_in));
    target_q = b.reward + b.discount * (1.0 - b.done) * next_q;
  }

  // Critic step: J_Q = sum_j E[(Q_j(s, a) - y)^2] (one optimiser for every critic).
  const torch::Tensor critic_in = torch::cat({obs, b.action}, 1);
  torch::Tensor critic_loss, q1;
  for (size_t j = 0; j < critics_.size(); ++j) {
    const torch::Tensor q = critics_[j]->forward(critic_in);
    const torch::Tensor loss = torch::mse_loss(q, target_q);
    critic_loss = j == 0 ? loss : critic_loss + loss;
    if (j == 0) q1 = q;
  }
  adam_step(*critic_optimizer_, critic_loss);
  stats.critic_loss = critic_loss.item<double>();
  stats.q_mean = q1.detach().mean().item<double>();

  // Actor step: J_mu = -E[Q_1(s, mu(s))]; the critic is frozen (only its action gradient is
  // used). TD3 delays it, and the targets, to every policy_delay updates.
  const int actor_every = td3 ? config_.policy_delay : config_.actor_update_interval;
  const int targets_every = td3 ? config_.policy_delay : config_.target_update_interval;
  if (updates_ % actor_every == 0) {
    FrozenParameters frozen_critic(critics_[0]->parameters());
    const torch::Tensor pi_action = torch::tanh(actor_->forward(obs));
    const torch::Tensor actor_loss = -critics_[0]->forward(torch::cat({obs, pi_action}, 1)).mean();
    adam_step(*actor_optimizer_, actor_loss);
    stats.actor_loss = actor_loss.item<double>();
  }

  // Targets: theta_target <- (1 - tau) theta_target + tau theta, for the critics and the actor.
  if (updates_ % targets_every == 0) {
    for (size_t j = 0; j < critics_.size(); ++j)
      polyak_update(target_critics_[j]->parameters(), critics_[j]->parameters(), config_.tau);
    polyak_update(actor_target_->parameters(), actor_->parameters(), config_.tau);
  }
  last_ = stats;
  return stats;
}

// The checkpoint's parts, in order: save() and load() both walk this one list. DDPG's critic
// is "critic", TD3's "critic1" and "critic2" (and their targets).
template <class Archive>
void DeterministicAgent::checkpoint_parts(Archive& archive) {
  const bool td3 = kind_ == Kind::kTd3;
  const auto name = [td3](const std::string& base, size_t j) {
    return td3 ? base + std::to_string(j + 1) : base;
  };
  archive.module("actor", *actor_);
  for (size_t j = 0; j < critics_.size(); ++j) archive.module(name("critic", j), *critics_[j]);
  archive.module("target_actor", *actor_target_);
  for (size_t j = 0; j < critics_.size(); ++j) archive.module(name("target_critic", j), *target_critics_[j]);
  archive.optimizer("actor_optimizer", *actor_optimizer_);
  archive.optimizer("critic_optimizer", *critic_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.rng("exploration_rng", exploration_);
  archive.normalizer(normalizer_);
}

void DeterministicAgent::save(const std::string& path) const {
  if (fast_) fast_->export_optimizers(*actor_optimizer_, *critic_optimizer_);
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<DeterministicAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void DeterministicAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
  // Module::load gave the parameters new storage: bind them to the flat buffers again.
  if (fast_) fast_->import_checkpoint(*actor_optimizer_, *critic_optimizer_, path);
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
