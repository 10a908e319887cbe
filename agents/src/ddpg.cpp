// Deep deterministic policy gradient, Lillicrap et al. 2016 ("Continuous control with deep
// reinforcement learning"), the baseline of paper Sec. 4; Gaussian action noise and losses as
// Stable-Baselines3 DDPG.
#include "agent_io.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/fast_update.h"

namespace sacher::agents {

DdpgAgent::DdpgAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed)
    : config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::parse_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      exploration_(core::make_rng(trial_seed, "exploration")),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {
  const Activation activation = parse_activation(config_.activation);
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> actor_sizes = detail::mlp_sizes(in, config_.hidden, a);
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  actor_ = Mlp(actor_sizes, activation, false);
  q_ = Mlp(critic_sizes, activation, false);
  // Targets are separate instances holding copies (a holder copy would alias the network).
  actor_target_ = Mlp(actor_sizes, activation, false);
  q_target_ = Mlp(critic_sizes, activation, false);
  init_linear_layers(*actor_, generator_);
  init_linear_layers(*q_, generator_);
  copy_parameters(actor_target_->parameters(), actor_->parameters());
  copy_parameters(q_target_->parameters(), q_->parameters());
  for (auto& p : parameters_of({actor_target_.get(), q_target_.get()})) p.requires_grad_(false);
  for (Mlp* m : {&actor_, &q_, &actor_target_, &q_target_}) (*m)->to(device_);

  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(q_->parameters(), config_.lr_critic);
  if (config_.implementation == "fast" && device_.is_cpu()) {
    fast_ = std::make_unique<DeterministicFastUpdate>(config_, dims_, /*td3=*/false, actor_,
                                                      actor_target_, std::vector<Mlp>{q_},
                                                      std::vector<Mlp>{q_target_});
  }
}

DdpgAgent::~DdpgAgent() = default;

void DdpgAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  if (fast_) {
    fast_->act(obs_goal, n, normalizer_, action);
  } else {
    c10::InferenceMode inference;
    const torch::Tensor x =
        normalizer_.normalize(detail::input_tensor(obs_goal, n, dims_, device_));
    detail::write_actions(torch::tanh(actor_->forward(x)), action);
  }
  if (!deterministic) {
    detail::add_exploration_noise(action, static_cast<int64_t>(n) * dims_.action_dim,
                                  config_.exploration_noise, exploration_);
  }
}

void DdpgAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats DdpgAgent::update(const core::Batch& batch) {
  if (fast_) {
    last_ = fast_->update(batch, updates_ + 1, last_, normalizer_, generator_);
    ++updates_;
    return last_;
  }
  const detail::BatchTensors b = detail::batch_tensors(batch, dims_, device_, config_.gamma);
  const torch::Tensor obs = normalizer_.normalize(b.obs_goal);
  const torch::Tensor next_obs = normalizer_.normalize(b.next_obs_goal);
  ++updates_;
  UpdateStats stats = last_;

  // Critic target: y = r + gamma_i (1 - done) Q_target(s', mu_target(s')).
  torch::Tensor target_q;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor next_action = torch::tanh(actor_target_->forward(next_obs));
    const torch::Tensor next_q = q_target_->forward(torch::cat({next_obs, next_action}, 1));
    target_q = b.reward + b.discount * (1.0 - b.done) * next_q;
  }

  // Critic step: J_Q = E[(Q(s, a) - y)^2].
  const torch::Tensor q = q_->forward(torch::cat({obs, b.action}, 1));
  const torch::Tensor critic_loss = torch::mse_loss(q, target_q);
  adam_step(*critic_optimizer_, critic_loss);
  stats.critic_loss = critic_loss.item<double>();
  stats.q_mean = q.detach().mean().item<double>();

  // Actor step: J_mu = -E[Q(s, mu(s))]; the critic is frozen (only its action gradient is used).
  if (updates_ % config_.actor_update_interval == 0) {
    FrozenParameters frozen_critic(q_->parameters());
    const torch::Tensor pi_action = torch::tanh(actor_->forward(obs));
    const torch::Tensor actor_loss = -q_->forward(torch::cat({obs, pi_action}, 1)).mean();
    adam_step(*actor_optimizer_, actor_loss);
    stats.actor_loss = actor_loss.item<double>();
  }

  // Targets: theta_target <- (1 - tau) theta_target + tau theta, for the critic and the actor.
  if (updates_ % config_.target_update_interval == 0) {
    polyak_update(q_target_->parameters(), q_->parameters(), config_.tau);
    polyak_update(actor_target_->parameters(), actor_->parameters(), config_.tau);
  }
  last_ = stats;
  return stats;
}

// The checkpoint's parts, in order: save() and load() both walk this one list.
template <class Archive>
void DdpgAgent::checkpoint_parts(Archive& archive) {
  archive.module("actor", *actor_);
  archive.module("critic", *q_);
  archive.module("target_actor", *actor_target_);
  archive.module("target_critic", *q_target_);
  archive.optimizer("actor_optimizer", *actor_optimizer_);
  archive.optimizer("critic_optimizer", *critic_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.rng("exploration_rng", exploration_);
  archive.normalizer(normalizer_);
}

void DdpgAgent::save(const std::string& path) const {
  if (fast_) fast_->export_optimizers(*actor_optimizer_, *critic_optimizer_);
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<DdpgAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void DdpgAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
  // Module::load gave the parameters new storage: bind them to the flat buffers again.
  if (fast_) fast_->import_checkpoint(*actor_optimizer_, *critic_optimizer_, path);
}

void DdpgAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  detail::PolicyChain chain;
  chain.activation = actor_->activation();
  for (const auto& layer : actor_->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
