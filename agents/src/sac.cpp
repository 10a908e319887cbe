// Soft actor-critic, paper Sec. 2.1 (eqs. 2-6) and Algorithm 1; Haarnoja et al. 2018 with the
// learned temperature of "Soft Actor-Critic Algorithms and Applications". Structure and
// defaults as CleanRL sac_continuous_action.py and Stable-Baselines3 SAC. The networks, their
// initialisation, checkpoints and export live here; the update is sac_update.cpp's (the
// autograd version it is checked against is tests/agents/reference_agents.cpp).
#include <cmath>

#include "agent_io.h"
#include "algorithms.h"
#include "checkpoint.h"
#include "flat_update.h"

namespace sacher::agents {

SacAgent::SacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed)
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
  // The update (sac_update.cpp) binds the networks to its flat buffers and keeps the Adam
  // states.
  update_ = std::make_unique<SacUpdate>(config_, dims_, actor_, q1_, q2_, q1_target_, q2_target_,
                                        log_alpha_);
  log_alpha_ = update_->log_alpha();
}

SacAgent::~SacAgent() = default;

double SacAgent::alpha() const { return std::exp(log_alpha_.item<double>()); }

void SacAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  update_->act(obs_goal, n, deterministic, action, normalizer_, generator_);
}

PolicyStats SacAgent::policy_stats(const float* obs_goal, int n) {
  return update_->policy_stats(obs_goal, n, normalizer_);
}

void SacAgent::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats SacAgent::update(const core::Batch& batch) {
  last_ = update_->update(batch, updates_ + 1, last_, normalizer_, generator_);
  ++updates_;
  return last_;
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
  archive.adam("actor_optimizer", update_->actor_adam());
  archive.adam("critic_optimizer", update_->critic_adam());
  archive.adam("alpha_optimizer", update_->alpha_adam());
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.normalizer(normalizer_);
}

void SacAgent::save(const std::string& path) const {
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  const_cast<SacAgent*>(this)->checkpoint_parts(out);
  out.write(path);
}

void SacAgent::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  checkpoint_parts(in);  // copies into the parameters, the views of the update's buffers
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
