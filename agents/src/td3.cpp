// Twin delayed DDPG, Fujimoto et al. 2018 ("Addressing function approximation error in
// actor-critic methods"): clipped double Q-learning, target policy smoothing, delayed actor and
// target updates. Losses and defaults as the authors' TD3.py and Stable-Baselines3 TD3.
#include "agent_io.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/fast_update.h"

namespace sacher::agents {

Td3Agent::Td3Agent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed)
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
  q1_ = Mlp(critic_sizes, activation, false);
  q2_ = Mlp(critic_sizes, activation, false);
  // Targets are separate instances holding copies (a holder copy would alias the network).
  actor_target_ = Mlp(actor_sizes, activation, false);
  q1_target_ = Mlp(critic_sizes, activation, false);
  q2_target_ = Mlp(critic_sizes, activation, false);
  init_linear_layers(*actor_, generator_);
  init_linear_layers(*q1_, generator_);
  init_linear_layers(*q2_, generator_);
  copy_parameters(actor_target_->parameters(), actor_->parameters());
  copy_parameters(q1_target_->parameters(), q1_->parameters());
  copy_parameters(q2_target_->parameters(), q2_->parameters());
  for (auto& p : parameters_of({actor_target_.get(), q1_target_.get(), q2_target_.get()}))
    p.requires_grad_(false);
  for (Mlp* m : {&actor_, &q1_, &q2_, &actor_target_, &q1_target_, &q2_target_}) (*m)->to(device_);

  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(parameters_of({q1_.get(), q2_.get()}), config_.lr_critic);
  if (config_.implementation == "fast" && device_.is_cpu()) {
    fast_ = std::make_unique<DeterministicFastUpdate>(config_, dims_, /*td3=*/true, actor_,
                                                      actor_target_, std::vector<Mlp>{q1_, q2_},
                                                      std::vector<Mlp>{q1_target_, q2_target_});
  }
}

Td3Agent::~Td3Agent() = default;

void Td3Agent::act(const float* obs_goal, int n, bool deterministic, float* action) {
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

void Td3Agent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats Td3Agent::update(const core::Batch& batch) {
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

  // Critic target with target policy smoothing and clipped double Q:
  // a' = clip(mu_target(s') + clip(N(0, policy_noise), -c, c), -1, 1),
  // y = r + gamma_i (1 - done) min_j Q_target_j(s', a').
  torch::Tensor target_q;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor noise =
        (torch::randn({b.action.size(0), b.action.size(1)}, generator_, torch::kFloat32)
             .to(device_) *
         config_.policy_noise)
            .clamp(-config_.noise_clip, config_.noise_clip);
    const torch::Tensor next_action =
        (torch::tanh(actor_target_->forward(next_obs)) + noise).clamp(-1.0, 1.0);
    const torch::Tensor next_in = torch::cat({next_obs, next_action}, 1);
    const torch::Tensor min_next_q =
        torch::min(q1_target_->forward(next_in), q2_target_->forward(next_in));
    target_q = b.reward + b.discount * (1.0 - b.done) * min_next_q;
  }

  // Critic step: J_Q = E[(Q_1(s, a) - y)^2] + E[(Q_2(s, a) - y)^2] (one optimiser).
  const torch::Tensor critic_in = torch::cat({obs, b.action}, 1);
  const torch::Tensor q1 = q1_->forward(critic_in);
  const torch::Tensor q2 = q2_->forward(critic_in);
  const torch::Tensor critic_loss = torch::mse_loss(q1, target_q) + torch::mse_loss(q2, target_q);
  adam_step(*critic_optimizer_, critic_loss);
  stats.critic_loss = critic_loss.item<double>();
  stats.q_mean = q1.detach().mean().item<double>();

  // Delayed actor and targets, every policy_delay updates.
  if (updates_ % config_.policy_delay == 0) {
    // Actor step: J_mu = -E[Q_1(s, mu(s))]; the critic is frozen (only its action gradient).
    {
      FrozenParameters frozen_critic(q1_->parameters());
      const torch::Tensor pi_action = torch::tanh(actor_->forward(obs));
      const torch::Tensor actor_loss = -q1_->forward(torch::cat({obs, pi_action}, 1)).mean();
      adam_step(*actor_optimizer_, actor_loss);
      stats.actor_loss = actor_loss.item<double>();
    }
    // Targets: theta_target <- (1 - tau) theta_target + tau theta.
    polyak_update(q1_target_->parameters(), q1_->parameters(), config_.tau);
    polyak_update(q2_target_->parameters(), q2_->parameters(), config_.tau);
    polyak_update(actor_target_->parameters(), actor_->parameters(), config_.tau);
  }
  last_ = stats;
  return stats;
}

// The checkpoint's parts, in order: save() and load() both walk this one list.
template <class Archive>
void Td3Agent::checkpoint_parts(Archive& archive) {
  archive.module("actor", *actor_);
  archive.module("critic1", *q1_);
  archive.module("critic2", *q2_);
  archive.module("target_actor", *actor_target_);
  archive.module("target_critic1", *q1_target_);
  archive.module("target_critic2", *q2_target_);
  archive.optimizer("actor_optimizer", *actor_optimizer_);
  archive.optimizer("critic_optimizer", *critic_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.rng("exploration_rng", exploration_);
  archive.normalizer(normalizer_);
}

void Td3Agent::save(const std::string& path) const {
  if (fast_) fast_->export_optimizers(*actor_optimizer_, *critic_optimizer_);
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<Td3Agent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void Td3Agent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
  // Module::load gave the parameters new storage: bind them to the flat buffers again.
  if (fast_) fast_->import_checkpoint(*actor_optimizer_, *critic_optimizer_, path);
}

void Td3Agent::export_policy(const std::string& path, const ExportInfo& info) const {
  detail::PolicyChain chain;
  chain.activation = actor_->activation();
  for (const auto& layer : actor_->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
