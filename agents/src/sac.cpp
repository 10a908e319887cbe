// Soft actor-critic, paper Sec. 2.1 (eqs. 2-6) and Algorithm 1; Haarnoja et al. 2018 with the
// learned temperature of "Soft Actor-Critic Algorithms and Applications". Structure and
// defaults as CleanRL sac_continuous_action.py and Stable-Baselines3 SAC.
#include <cmath>

#include "agent_io.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/fast_update.h"

namespace sacher::agents {

SacAgent::SacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed)
    : config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::parse_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  actor_ = SquashedGaussianActor(in, config_.hidden, a, activation, config_.log_std_min,
                                 config_.log_std_max);
  q1_ = Mlp(critic_sizes, activation, false);
  q2_ = Mlp(critic_sizes, activation, false);
  // Targets are separate instances holding copies (a holder copy would alias the network).
  q1_target_ = Mlp(critic_sizes, activation, false);
  q2_target_ = Mlp(critic_sizes, activation, false);
  init_linear_layers(*actor_, generator_);
  init_linear_layers(*q1_, generator_);
  init_linear_layers(*q2_, generator_);
  copy_parameters(q1_target_->parameters(), q1_->parameters());
  copy_parameters(q2_target_->parameters(), q2_->parameters());
  for (auto& p : parameters_of({q1_target_.get(), q2_target_.get()})) p.requires_grad_(false);
  actor_->to(device_);
  for (Mlp* m : {&q1_, &q2_, &q1_target_, &q2_target_}) (*m)->to(device_);

  log_alpha_ =
      torch::full({1}, std::log(config_.initial_alpha), torch::TensorOptions().device(device_))
          .requires_grad_(true);
  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(parameters_of({q1_.get(), q2_.get()}), config_.lr_critic);
  alpha_optimizer_ = make_adam({log_alpha_}, config_.lr_alpha);
  if (config_.implementation == "fast" && device_.is_cpu()) {
    fast_ = std::make_unique<SacFastUpdate>(config_, dims_, actor_, q1_, q2_, q1_target_,
                                            q2_target_, log_alpha_);
  }
}

SacAgent::~SacAgent() = default;

double SacAgent::alpha() const { return std::exp(log_alpha_.item<double>()); }

void SacAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  if (fast_) {
    fast_->act(obs_goal, n, deterministic, action, normalizer_, generator_);
    return;
  }
  c10::InferenceMode inference;
  const torch::Tensor x = normalizer_.normalize(detail::input_tensor(obs_goal, n, dims_, device_));
  const auto [mean, log_std] = actor_->forward(x);
  detail::write_actions(deterministic ? torch::tanh(mean)
                                      : sample_squashed_gaussian(mean, log_std, generator_).action,
                        action);
}

void SacAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats SacAgent::update(const core::Batch& batch) {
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
  const torch::Tensor alpha = log_alpha_.detach().exp();
  stats.alpha = alpha.item<double>();

  // Critic target, eqs. (2) and (4): y = r + gamma_i (1 - done) V_target(s'), with the soft value
  // V_target(s') = min_j Q_target_j(s', a') - alpha log pi(a' | s'), a' ~ pi(. | s').
  torch::Tensor target_q;
  {
    torch::NoGradGuard no_grad;
    const auto [next_mean, next_log_std] = actor_->forward(next_obs);
    const SquashedSample next = sample_squashed_gaussian(next_mean, next_log_std, generator_);
    const torch::Tensor next_in = torch::cat({next_obs, next.action}, 1);
    const torch::Tensor min_next_q =
        torch::min(q1_target_->forward(next_in), q2_target_->forward(next_in));
    target_q = b.reward + b.discount * (1.0 - b.done) * (min_next_q - alpha * next.log_prob);
  }

  // Critic step, eq. (4): J_Q = 1/2 E[(Q_j(s, a) - y)^2] for both critics (one optimiser).
  const torch::Tensor critic_in = torch::cat({obs, b.action}, 1);
  const torch::Tensor q1 = q1_->forward(critic_in);
  const torch::Tensor q2 = q2_->forward(critic_in);
  const torch::Tensor critic_loss =
      0.5 * (torch::mse_loss(q1, target_q) + torch::mse_loss(q2, target_q));
  adam_step(*critic_optimizer_, critic_loss);
  stats.critic_loss = critic_loss.item<double>();
  stats.q_mean = q1.detach().mean().item<double>();

  if (updates_ % config_.actor_update_interval == 0) {
    // Actor step, eq. (5): J_pi = E[alpha log pi(a | s) - min_j Q_j(s, a)], a reparameterised.
    // The critics are frozen: the loss needs their gradient with respect to the action only.
    torch::Tensor log_prob;
    {
      FrozenParameters frozen_critics(parameters_of({q1_.get(), q2_.get()}));
      const auto [mean, log_std] = actor_->forward(obs);
      const SquashedSample pi = sample_squashed_gaussian(mean, log_std, generator_);
      const torch::Tensor pi_in = torch::cat({obs, pi.action}, 1);
      const torch::Tensor min_q_pi = torch::min(q1_->forward(pi_in), q2_->forward(pi_in));
      const torch::Tensor actor_loss = (alpha * pi.log_prob - min_q_pi).mean();
      adam_step(*actor_optimizer_, actor_loss);
      log_prob = pi.log_prob.detach();
      stats.actor_loss = actor_loss.item<double>();
      stats.entropy = -log_prob.mean().item<double>();
    }

    // Temperature step, eq. (6): J(alpha) = E[-alpha (log pi(a | s) + H_target)]; its gradient
    // (entropy - H_target) lowers alpha while the entropy exceeds the target.
    if (config_.learn_alpha) {
      const torch::Tensor alpha_loss =
          -(log_alpha_.exp() * (log_prob + config_.target_entropy)).mean();
      adam_step(*alpha_optimizer_, alpha_loss);
      stats.alpha_loss = alpha_loss.item<double>();
    }
  }

  // Target critics, Algorithm 1: theta_target <- (1 - tau) theta_target + tau theta.
  if (updates_ % config_.target_update_interval == 0) {
    polyak_update(q1_target_->parameters(), q1_->parameters(), config_.tau);
    polyak_update(q2_target_->parameters(), q2_->parameters(), config_.tau);
  }
  last_ = stats;
  return stats;
}

// The checkpoint's parts, in order: save() and load() both walk this one list.
template <class Archive>
void SacAgent::checkpoint_parts(Archive& archive) {
  archive.module("actor", *actor_);
  archive.module("critic1", *q1_);
  archive.module("critic2", *q2_);
  archive.module("target_critic1", *q1_target_);
  archive.module("target_critic2", *q2_target_);
  archive.tensor("log_alpha", log_alpha_);
  archive.optimizer("actor_optimizer", *actor_optimizer_);
  archive.optimizer("critic_optimizer", *critic_optimizer_);
  archive.optimizer("alpha_optimizer", *alpha_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.normalizer(normalizer_);
}

void SacAgent::save(const std::string& path) const {
  if (fast_) fast_->export_optimizers(*actor_optimizer_, *critic_optimizer_, *alpha_optimizer_);
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<SacAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void SacAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
  // Module::load gave the parameters new storage: bind them to the flat buffers again.
  if (fast_)
    fast_->import_checkpoint(*actor_optimizer_, *critic_optimizer_, *alpha_optimizer_, path);
}

void SacAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  // The deterministic policy is tanh(mean head(trunk(s))).
  detail::PolicyChain chain;
  chain.activation = actor_->trunk()->activation();
  for (const auto& layer : actor_->trunk()->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  chain.weights.push_back(actor_->mean_head()->weight);
  chain.biases.push_back(actor_->mean_head()->bias);
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
