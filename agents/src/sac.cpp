// Soft actor-critic, paper Sec. 2.1 (eqs. 2-6) and Algorithm 1; Haarnoja et al. 2018 with the
// learned temperature of "Soft Actor-Critic Algorithms and Applications". Structure and
// defaults as CleanRL sac_continuous_action.py and Stable-Baselines3 SAC. The shell: networks,
// their initialisation, checkpoints and export; the update is the learner's (sac_update.cpp,
// checked against the autograd learner of tests/agents/autograd_learners.cpp).
#include <cmath>

#include "agent_io.h"
#include "algorithms.h"
#include "checkpoint.h"

namespace sacher::agents {

SacAgent::SacAgent(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed,
                   SacLearnerMaker make_learner)
    : AgentShell(config, dims, trial_seed) {
  const Activation activation = config_.activation;
  const int64_t in = detail::input_dim(dims_), a = dims_.action_dim;
  const std::vector<int64_t> critic_sizes = detail::mlp_sizes(in + a, config_.hidden, 1);
  nets_.actor = SquashedGaussianActor(in, config_.hidden, a, activation, config_.sac.log_std_min,
                                      config_.sac.log_std_max);
  nets_.q1 = Mlp(critic_sizes, activation, false);
  nets_.q2 = Mlp(critic_sizes, activation, false);
  // Targets are separate instances holding copies (a holder copy would alias the network).
  nets_.q1_target = Mlp(critic_sizes, activation, false);
  nets_.q2_target = Mlp(critic_sizes, activation, false);
  init_linear_layers(*nets_.actor, generator_);
  init_linear_layers(*nets_.q1, generator_);
  init_linear_layers(*nets_.q2, generator_);
  copy_parameters(nets_.q1_target->parameters(), nets_.q1->parameters());
  copy_parameters(nets_.q2_target->parameters(), nets_.q2->parameters());
  for (auto& p : parameters_of({nets_.q1_target.get(), nets_.q2_target.get()}))
    p.requires_grad_(false);
  nets_.actor->to(device_);
  for (Mlp* m : {&nets_.q1, &nets_.q2, &nets_.q1_target, &nets_.q2_target}) (*m)->to(device_);
  nets_.log_alpha =
      torch::full({1}, std::log(config_.sac.initial_alpha), torch::TensorOptions().device(device_))
          .requires_grad_(true);
  learner_ = make_learner(config_, dims_, nets_);
}

SacAgent::~SacAgent() = default;

double SacAgent::alpha() const { return std::exp(nets_.log_alpha.item<double>()); }

// The family's checkpoint parts, in order (AgentShell adds its own): save() and load() both
// walk this one list.
template <class Archive>
void SacAgent::checkpoint_parts(Archive& archive) {
  archive.module("actor", *nets_.actor);
  archive.module("critic1", *nets_.q1);
  archive.module("critic2", *nets_.q2);
  archive.module("target_critic1", *nets_.q1_target);
  archive.module("target_critic2", *nets_.q2_target);
  archive.tensor("log_alpha", nets_.log_alpha);
  for (const char* key : {"actor_optimizer", "critic_optimizer", "alpha_optimizer"})
    learner_->optimizer(key, archive);
}

void SacAgent::family_parts(detail::CheckpointWriter& out) { checkpoint_parts(out); }
void SacAgent::family_parts(detail::CheckpointReader& in) { checkpoint_parts(in); }

void SacAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  // The deterministic policy is tanh(mean head(trunk(s))).
  detail::PolicyChain chain;
  const SquashedGaussianActor& actor = nets_.actor;
  chain.activation = actor->trunk()->activation();
  for (const auto& layer : actor->trunk()->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  chain.weights.push_back(actor->mean_head()->weight);
  chain.biases.push_back(actor->mean_head()->bias);
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
