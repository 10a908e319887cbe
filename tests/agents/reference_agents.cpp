// The reference updates: SAC, DDPG and TD3 written with autograd and torch::optim::Adam, as
// the papers and Stable-Baselines3 / CleanRL write them. They are the oracles the production
// updates (agents/, explicit gradients on flat buffers) are checked against: the same
// networks, initialisation and random draws from the same seed, so one update of each from
// the same batch must give the same losses, gradients, Adam steps and targets (to float
// rounding), and their checkpoints are the production format, readable by either.
#include "reference_agents.h"

#include <cmath>
#include <cstring>
#include <utility>

#include "agent_io.h"
#include "checkpoint.h"
#include "sacher/core/check.h"

namespace sacher::agents::testing {

void polyak_update(const std::vector<torch::Tensor>& target,
                   const std::vector<torch::Tensor>& source, double tau) {
  SACHER_DEMAND(target.size() == source.size(), "parameter lists differ in length");
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < target.size(); ++i) target[i].mul_(1.0 - tau).add_(source[i], tau);
}

std::unique_ptr<torch::optim::Adam> make_adam(const std::vector<torch::Tensor>& params, double lr) {
  return std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(lr));
}

void adam_step(torch::optim::Adam& optimizer, const torch::Tensor& loss) {
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
}

FrozenParameters::FrozenParameters(std::vector<torch::Tensor> params) : params_(std::move(params)) {
  for (auto& p : params_) p.requires_grad_(false);
}

FrozenParameters::~FrozenParameters() {
  for (auto& p : params_) p.requires_grad_(true);
}

namespace {
torch::Tensor wrap(const float* data, std::vector<int64_t> shape) {
  // from_blob neither copies nor owns: the tensor is only read while the caller's data lives.
  return torch::from_blob(const_cast<float*>(data), shape, torch::kFloat32);
}
}  // namespace

BatchTensors batch_tensors(const core::Batch& batch, const AgentDims& dims, double gamma) {
  detail::check_batch(batch, dims);
  const int64_t b = batch.size, d = detail::input_dim(dims), a = dims.action_dim;
  const torch::Tensor discount = batch.discount.empty()
                                     ? torch::full({b, 1}, static_cast<float>(gamma))
                                     : wrap(batch.discount.data(), {b, 1});
  return {wrap(batch.obs_goal.data(), {b, d}), wrap(batch.action.data(), {b, a}),
          wrap(batch.reward.data(), {b, 1}),   wrap(batch.next_obs_goal.data(), {b, d}),
          wrap(batch.done.data(), {b, 1}),     discount};
}

torch::Tensor input_tensor(const float* obs_goal, int n, const AgentDims& dims) {
  SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
  return wrap(obs_goal, {n, detail::input_dim(dims)});
}

void write_actions(const torch::Tensor& action, float* out) {
  const torch::Tensor cpu = action.to(torch::kCPU).to(torch::kFloat32).contiguous();
  std::memcpy(out, cpu.data_ptr<float>(), sizeof(float) * cpu.numel());
}

namespace {

// A torch optimiser's state set from moments as checkpoints store them (its parameter order).
void set_torch_moments(torch::optim::Adam& optimizer, const AdamMoments& moments) {
  const auto& params = optimizer.param_groups().at(0).params();
  optimizer.state().clear();
  if (moments.steps == 0) return;
  for (size_t i = 0; i < params.size(); ++i) {
    auto state = std::make_unique<torch::optim::AdamParamState>();
    state->step(moments.steps);
    state->exp_avg(moments.exp_avg.at(i).clone());
    state->exp_avg_sq(moments.exp_avg_sq.at(i).clone());
    optimizer.state()[c10::guts::to_string(params[i].unsafeGetTensorImpl())] = std::move(state);
  }
}

// One optimiser as a checkpoint part: written from, or read into, the torch optimiser.
void adam_part(detail::CheckpointWriter& out, const std::string& key,
               torch::optim::Adam& optimizer) {
  out.adam_moments(key, detail::torch_adam_moments(optimizer, key));
}
void adam_part(detail::CheckpointReader& in, const std::string& key,
               torch::optim::Adam& optimizer) {
  set_torch_moments(optimizer, in.adam_moments(key, optimizer.param_groups().at(0).params()));
}

}  // namespace

ReferenceSacAgent::ReferenceSacAgent(const AgentConfig& config, const AgentDims& dims,
                                     uint64_t trial_seed)
    : config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::torch_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  actor_ = SquashedGaussianActor(in, config_.hidden, a, activation, config_.sac.log_std_min,
                                 config_.sac.log_std_max);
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
      torch::full({1}, std::log(config_.sac.initial_alpha), torch::TensorOptions().device(device_))
          .requires_grad_(true);
  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(parameters_of({q1_.get(), q2_.get()}), config_.lr_critic);
  alpha_optimizer_ = make_adam({log_alpha_}, config_.sac.lr_alpha);
}

ReferenceSacAgent::~ReferenceSacAgent() = default;

double ReferenceSacAgent::alpha() const { return std::exp(log_alpha_.item<double>()); }

void ReferenceSacAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  c10::InferenceMode inference;
  const torch::Tensor x = normalizer_.normalize(input_tensor(obs_goal, n, dims_));
  const auto [mean, log_std] = actor_->forward(x);
  write_actions(deterministic ? torch::tanh(mean)
                              : sample_squashed_gaussian(mean, log_std, generator_).action,
                action);
}

void ReferenceSacAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats ReferenceSacAgent::update(const core::Batch& batch) {
  const BatchTensors b = batch_tensors(batch, dims_, config_.gamma);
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
  const torch::Tensor bellman_loss =
      0.5 * (torch::mse_loss(q1, target_q) + torch::mse_loss(q2, target_q));
  torch::Tensor critic_loss = bellman_loss;
  if (config_.sac.cql_weight > 0) {
    // CQL's penalty with uniform actions: w sum_j mean_i [logsumexp_k Q_j(s_i, u_ik) - Q_j(s_i,
    // a_i)], u drawn as [K * B, A] (row k * B + i).
    const int64_t k = config_.sac.cql_actions, rows = obs.size(0);
    const torch::Tensor u =
        torch::empty({k * rows, b.action.size(1)}).uniform_(-1.0, 1.0, generator_);
    const torch::Tensor cql_in = torch::cat({obs.repeat({k, 1}), u}, 1);
    for (const auto& [q, net] : {std::pair{q1, q1_.get()}, std::pair{q2, q2_.get()}}) {
      const torch::Tensor lse = torch::logsumexp(net->forward(cql_in).view({k, rows}), 0);
      critic_loss = critic_loss + config_.sac.cql_weight * (lse - q.squeeze(1)).mean();
    }
  }
  adam_step(*critic_optimizer_, critic_loss);
  stats.critic_loss = bellman_loss.item<double>();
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
      torch::Tensor actor_loss = (alpha * pi.log_prob - min_q_pi).mean();
      if (config_.action_penalty > 0)
        actor_loss = actor_loss + config_.action_penalty * pi.action.pow(2).sum(1).mean();
      adam_step(*actor_optimizer_, actor_loss);
      log_prob = pi.log_prob.detach();
      stats.actor_loss = actor_loss.item<double>();
      stats.entropy = -log_prob.mean().item<double>();
    }

    // Temperature step, eq. (6): J(alpha) = E[-alpha (log pi(a | s) + H_target)]; its gradient
    // (entropy - H_target) lowers alpha while the entropy exceeds the target.
    if (config_.sac.learn_alpha) {
      const torch::Tensor alpha_loss =
          -(log_alpha_.exp() * (log_prob + config_.sac.target_entropy)).mean();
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
void ReferenceSacAgent::checkpoint_parts(Archive& archive) {
  archive.module("actor", *actor_);
  archive.module("critic1", *q1_);
  archive.module("critic2", *q2_);
  archive.module("target_critic1", *q1_target_);
  archive.module("target_critic2", *q2_target_);
  archive.tensor("log_alpha", log_alpha_);
  adam_part(archive, "actor_optimizer", *actor_optimizer_);
  adam_part(archive, "critic_optimizer", *critic_optimizer_);
  adam_part(archive, "alpha_optimizer", *alpha_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.normalizer(normalizer_);
}

void ReferenceSacAgent::save(const std::string& path) const {
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<ReferenceSacAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void ReferenceSacAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
}

void ReferenceSacAgent::export_policy(const std::string& path, const ExportInfo& info) const {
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

ReferenceDeterministicAgent::ReferenceDeterministicAgent(Kind kind, const AgentConfig& config,
                                                         const AgentDims& dims, uint64_t trial_seed)
    : kind_(kind),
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
  const size_t count = kind_ == Kind::kTd3 ? 2 : 1;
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

  std::vector<torch::Tensor> critic_parameters;
  for (Mlp& q : critics_)
    for (const auto& p : q->parameters()) critic_parameters.push_back(p);
  actor_optimizer_ = make_adam(actor_->parameters(), config_.lr_actor);
  critic_optimizer_ = make_adam(critic_parameters, config_.lr_critic);
}

ReferenceDeterministicAgent::~ReferenceDeterministicAgent() = default;

void ReferenceDeterministicAgent::act(const float* obs_goal, int n, bool deterministic,
                                      float* action) {
  {
    c10::InferenceMode inference;
    const torch::Tensor x = normalizer_.normalize(input_tensor(obs_goal, n, dims_));
    write_actions(torch::tanh(actor_->forward(x)), action);
  }
  if (!deterministic) {
    detail::add_exploration_noise(action, static_cast<int64_t>(n) * dims_.action_dim,
                                  config_.exploration_noise, exploration_);
  }
}

void ReferenceDeterministicAgent::observe(const float* obs_goal, int n) {
  normalizer_.update(obs_goal, n);
}

UpdateStats ReferenceDeterministicAgent::update(const core::Batch& batch) {
  const bool td3 = kind_ == Kind::kTd3;
  const BatchTensors b = batch_tensors(batch, dims_, config_.gamma);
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
          (torch::randn({b.action.size(0), b.action.size(1)}, generator_, torch::kFloat32)
               .to(device_) *
           config_.td3.policy_noise)
              .clamp(-config_.td3.noise_clip, config_.td3.noise_clip);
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
  // used). Every actor_update_interval updates (TD3's policy delay), the targets every
  // target_update_interval.
  const int targets_every = config_.target_update_interval;
  if (updates_ % config_.actor_update_interval == 0) {
    FrozenParameters frozen_critic(critics_[0]->parameters());
    const torch::Tensor pi_action = torch::tanh(actor_->forward(obs));
    torch::Tensor actor_loss = -critics_[0]->forward(torch::cat({obs, pi_action}, 1)).mean();
    if (config_.action_penalty > 0)
      actor_loss = actor_loss + config_.action_penalty * pi_action.pow(2).sum(1).mean();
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
void ReferenceDeterministicAgent::checkpoint_parts(Archive& archive) {
  const bool td3 = kind_ == Kind::kTd3;
  const auto name = [td3](const std::string& base, size_t j) {
    return td3 ? base + std::to_string(j + 1) : base;
  };
  archive.module("actor", *actor_);
  for (size_t j = 0; j < critics_.size(); ++j) archive.module(name("critic", j), *critics_[j]);
  archive.module("target_actor", *actor_target_);
  for (size_t j = 0; j < critics_.size(); ++j)
    archive.module(name("target_critic", j), *target_critics_[j]);
  adam_part(archive, "actor_optimizer", *actor_optimizer_);
  adam_part(archive, "critic_optimizer", *critic_optimizer_);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.rng("exploration_rng", exploration_);
  archive.normalizer(normalizer_);
}

void ReferenceDeterministicAgent::save(const std::string& path) const {
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<ReferenceDeterministicAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void ReferenceDeterministicAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);
}

void ReferenceDeterministicAgent::export_policy(const std::string& path,
                                                const ExportInfo& info) const {
  detail::PolicyChain chain;
  chain.activation = actor_->activation();
  for (const auto& layer : actor_->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

std::unique_ptr<Agent> make_reference_agent(const AgentConfig& config, const AgentDims& dims,
                                            uint64_t seed) {
  if (config.algorithm == "sac") return std::make_unique<ReferenceSacAgent>(config, dims, seed);
  const auto kind = config.algorithm == "td3" ? ReferenceDeterministicAgent::Kind::kTd3
                                              : ReferenceDeterministicAgent::Kind::kDdpg;
  return std::make_unique<ReferenceDeterministicAgent>(kind, config, dims, seed);
}

}  // namespace sacher::agents::testing
