// Soft actor-critic, paper Sec. 2.1 (eqs. 2-6) and Algorithm 1; Haarnoja et al. 2018 with the
// learned temperature of "Soft Actor-Critic Algorithms and Applications". Structure and
// defaults as CleanRL sac_continuous_action.py and Stable-Baselines3 SAC; gSDE (Raffin et al.
// 2022, "Smooth exploration for robotic reinforcement learning") as SB3's use_sde. The shell:
// networks, their initialisation, gSDE's acting matrix, checkpoints and export; the update is
// the learner's (sac_update.cpp, checked against the autograd learner of
// tests/agents/autograd_learners.cpp).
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
  const bool sde = config_.sac.use_sde;
  nets_.actor = SquashedGaussianActor(in, config_.hidden, a, activation, config_.sac.log_std_min,
                                      config_.sac.log_std_max, sde);
  init_linear_layers(*nets_.actor, generator_);  // the actor's draws first, then the critics'
  detail::make_critics(static_cast<size_t>(config_.sac.critics), critic_sizes, activation,
                       generator_, device_, nets_.critics, nets_.target_critics);
  nets_.actor->to(device_);
  const auto on_device = torch::TensorOptions().device(device_);
  nets_.log_alpha =
      torch::full({1}, std::log(config_.sac.initial_alpha), on_device).requires_grad_(true);
  if (sde) {
    // SB3 proba_distribution_net: log_std = log_std_init everywhere, [latent, action] (full_std).
    const int64_t h = config_.hidden.back();
    nets_.sde_log_std =
        torch::full({h, a}, config_.sac.log_std_init, on_device).requires_grad_(true);
    nets_.sde_matrix = torch::zeros({h, a}, on_device);  // sampled by the first noisy act
  }
  build_sac_parameters(config_, nets_, store_);  // the modules' parameters become its views
  learner_ = make_learner(config_, dims_, nets_, store_);
}

SacAgent::~SacAgent() = default;

void SacAgent::resample_sde_matrix() {
  torch::NoGradGuard no_grad;
  nets_.sde_matrix.copy_(sample_sde_matrix(nets_.sde_log_std, generator_));
  sde_acts_ = 0;
}

void SacAgent::start_episode() {
  if (config_.sac.use_sde) resample_sde_matrix();
}

void SacAgent::act(const float* obs_goal, int n, bool deterministic, float* action) {
  if (config_.sac.use_sde && !deterministic) {
    const int64_t every = config_.sac.sde_sample_freq;
    if (sde_acts_ < 0 || (every > 0 && sde_acts_ > 0 && sde_acts_ % every == 0))
      resample_sde_matrix();
    ++sde_acts_;
  }
  AgentShell::act(obs_goal, n, deterministic, action);
}

double SacAgent::alpha() const { return std::exp(nets_.log_alpha.item<double>()); }

// The family's checkpoint parts, in order (AgentShell adds its own, the optimisers among them):
// save() and load() both walk this one list. Twin critics are "critic1" and "critic2" (and their
// targets), a single one "critic" (detail::critic_entry).
template <class Archive>
void SacAgent::checkpoint_parts(Archive& archive) {
  const size_t n = nets_.critics.size();
  archive.module("actor", *nets_.actor);
  for (size_t j = 0; j < n; ++j)
    archive.module(detail::critic_entry("critic", j, n), *nets_.critics[j]);
  for (size_t j = 0; j < n; ++j)
    archive.module(detail::critic_entry("target_critic", j, n), *nets_.target_critics[j]);
  archive.tensor("log_alpha", nets_.log_alpha);
  if (config_.sac.use_sde) {  // a checkpoint without these does not load into a gSDE agent
    archive.tensor("sde_log_std", nets_.sde_log_std);  // its Adam: the shell's store walk
    archive.tensor("sde_matrix", nets_.sde_matrix);
    archive.integer("sde_acts", sde_acts_);
  }
}

void SacAgent::family_parts(detail::CheckpointWriter& out) { checkpoint_parts(out); }
void SacAgent::family_parts(detail::CheckpointReader& in) { checkpoint_parts(in); }

void SacAgent::export_policy(const std::string& path, const ExportInfo& info) const {
  // The deterministic policy is tanh(mean head(trunk(s))); with gSDE the mean is clipped first.
  detail::PolicyChain chain;
  const SquashedGaussianActor& actor = nets_.actor;
  chain.activation = actor->trunk()->activation();
  for (const auto& layer : actor->trunk()->layers()) {
    chain.weights.push_back(layer->weight);
    chain.biases.push_back(layer->bias);
  }
  chain.weights.push_back(actor->mean_head()->weight);
  chain.biases.push_back(actor->mean_head()->bias);
  if (config_.sac.use_sde) chain.clip_last = kSdeClipMean;
  detail::export_tanh_policy(path, info, algorithm(), dims_, chain, normalizer_);
}

}  // namespace sacher::agents
