// The autograd learners (autograd_learners.h): SAC's and DDPG/TD3's updates with autograd and
// torch::optim::Adam over the networks of the library's agent shells, the oracles of the
// library's explicit-gradient learners.
#include "autograd_learners.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <utility>

#include "agent_io.h"
#include "algorithms.h"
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

// What both autograd learners share: a torch::optim::Adam per stepped group of the shell's
// parameter store, over the group's parameters in the modules' order, whose per-parameter
// states are views of the group's Adam moments. The store owns the moments (a checkpoint, the
// learning-rate scale and a load reach them there), the torch optimiser computes the steps; the
// step count, one per group in the store, is handed to torch before each step and back after.
class AutogradLearner : public Learner {
 protected:
  explicit AutogradLearner(ParameterStore& store) : store_(store) {}

  /// A torch Adam for the group whose optimiser key is `key`.
  void add_adam(const std::string& key) {
    ParameterGroup* group = nullptr;
    for (ParameterGroup& g : store_.groups())
      if (g.optimizer == key) group = &g;
    SACHER_DEMAND(group, "an optimiser key of the store");
    auto optimizer = make_adam(group->order, group->adam.lr());
    for (const torch::Tensor& p : group->order) {
      const int64_t at = group->flat.offset(group->flat.index_of(p)), n = p.numel();
      auto state = std::make_unique<torch::optim::AdamParamState>();
      state->exp_avg(group->adam.exp_avg().narrow(0, at, n).view(p.sizes()));
      state->exp_avg_sq(group->adam.exp_avg_sq().narrow(0, at, n).view(p.sizes()));
      optimizer->state()[c10::guts::to_string(p.unsafeGetTensorImpl())] = std::move(state);
    }
    optimizers_[key] = {std::move(optimizer), group};
  }
  /// Zeroes the group's gradient buffer, of which the parameters' grads are views (torch's own
  /// zero_grad would detach them in place, which a view refuses); backward adds into them.
  void zero_grad(const std::string& key) { optimizer(key).group->flat.zero_grads(); }
  /// One step of `key`'s optimiser at the store's step count and learning rate (its configured
  /// rate times the store's scale).
  void step(const std::string& key) {
    Optimizer& o = optimizer(key);
    const int64_t steps = o.group->adam.steps();
    for (auto& [id, state] : o.adam->state())
      static_cast<torch::optim::AdamParamState&>(*state).step(steps);
    static_cast<torch::optim::AdamOptions&>(o.adam->param_groups().at(0).options())
        .lr(o.group->adam.lr() * o.group->adam.lr_scale());
    o.adam->step();
    o.group->adam.set_steps(steps + 1);
  }
  /// zero_grad, backward, step.
  void adam_step(const std::string& key, const torch::Tensor& loss) {
    zero_grad(key);
    loss.backward();
    step(key);
  }

 private:
  struct Optimizer {
    std::unique_ptr<torch::optim::Adam> adam;
    ParameterGroup* group = nullptr;
  };
  Optimizer& optimizer(const std::string& key) {
    const auto found = optimizers_.find(key);
    SACHER_DEMAND(found != optimizers_.end(), "an optimiser key of the learner");
    return found->second;
  }

  ParameterStore& store_;
  std::map<std::string, Optimizer> optimizers_;
};

// gSDE's policy as SB3 writes it: StateDependentNoiseDistribution with full_std, exp,
// learn_features (SAC's Actor: the latent features are not detached) and a tanh bijector, the
// Actor's mean through Hardtanh(-clip_mean, clip_mean). Normal(mu, sqrt(h^2 S^2 + eps)).log_prob
// of the action read back through TanhBijector.inverse (atanh of the action clamped to float32's
// eps inside +-1), minus sum log(1 - tanh(x)^2 + eps), eps 1e-6.
struct SdePolicy {
  torch::Tensor latent, mu, scale;

  SdePolicy(SquashedGaussianActor& actor, const torch::Tensor& obs, const torch::Tensor& log_std) {
    latent = actor->latent(obs);
    mu = torch::hardtanh(actor->mean_head()->forward(latent), -kSdeClipMean, kSdeClipMean);
    scale = torch::sqrt(torch::mm(latent.square(), log_std.exp().square()) + kEpsilon);
  }
  /// SB3 sample() with the exploration matrix E [H, A]: tanh(mu + latent E), and its log pi.
  SquashedSample sample(const torch::Tensor& matrix) const {
    const torch::Tensor action = torch::tanh(mu + torch::mm(latent, matrix));
    const double eps = std::numeric_limits<float>::epsilon();
    const torch::Tensor y = action.clamp(-1.0 + eps, 1.0 - eps);
    const torch::Tensor x = 0.5 * (y.log1p() - (-y).log1p());
    const torch::Tensor gaussian =
        -(x - mu).pow(2) / (2 * scale.pow(2)) - scale.log() - std::log(std::sqrt(2 * M_PI));
    const torch::Tensor correction = torch::log(1.0 - torch::tanh(x).pow(2) + kEpsilon);
    return {action, gaussian.sum(1, /*keepdim=*/true) - correction.sum(1, /*keepdim=*/true)};
  }
  static constexpr double kEpsilon = 1e-6;
};

// SAC with autograd (paper Sec. 2.1, eqs. 2-6; SB3 / CleanRL): twin critics (or one) with Polyak
// target copies, a tanh-squashed Gaussian policy (or gSDE's, SdePolicy), a learned temperature
// alpha = exp(log_alpha).
class AutogradSacLearner final : public AutogradLearner {
 public:
  AutogradSacLearner(const AgentConfig& config, const AgentDims& dims, SacNetworks& networks,
                     ParameterStore& store)
      : AutogradLearner(store), config_(config), dims_(dims), n_(networks) {
    add_adam("actor_optimizer");
    add_adam("critic_optimizer");
    add_adam("alpha_optimizer");
    // SB3 steps log_std with the actor's optimiser; one Adam per tensor is the same steps.
    if (sde()) add_adam("sde_optimizer");
  }

  void act(const float* obs_goal, int n, bool deterministic, float* action,
           const ObsNormalizer& normalizer, at::Generator& generator) override {
    c10::InferenceMode inference;
    const torch::Tensor x = normalizer.normalize(input_tensor(obs_goal, n, dims_));
    if (sde()) {  // the shell's acting matrix
      const SdePolicy policy(n_.actor, x, n_.sde_log_std);
      write_actions(deterministic ? torch::tanh(policy.mu) : policy.sample(n_.sde_matrix).action,
                    action);
      return;
    }
    const auto [mean, log_std] = n_.actor->forward(x);
    write_actions(deterministic ? torch::tanh(mean)
                                : sample_squashed_gaussian(mean, log_std, generator).action,
                  action);
  }

  PolicyStats policy_stats(const float* obs_goal, int n, const ObsNormalizer& normalizer) override {
    c10::InferenceMode inference;
    const torch::Tensor x = normalizer.normalize(input_tensor(obs_goal, n, dims_));
    if (sde()) {
      const SdePolicy policy(n_.actor, x, n_.sde_log_std);
      return {policy.mu.abs().mean().item<double>(), policy.scale.mean().item<double>()};
    }
    const auto [mean, log_std] = n_.actor->forward(x);
    return {mean.abs().mean().item<double>(), log_std.exp().mean().item<double>()};
  }

  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator) override {
    const BatchTensors b = batch_tensors(batch, dims_, config_.gamma);
    const torch::Tensor obs = normalizer.normalize(b.obs_goal);
    const torch::Tensor next_obs = normalizer.normalize(b.next_obs_goal);
    const torch::Tensor alpha = n_.log_alpha.detach().exp();
    stats.alpha = alpha.item<double>();
    // gSDE: SB3's actor.reset_noise() at the start of the gradient step, one exploration matrix
    // for both samples: Normal(0, exp(log_std)).rsample(), differentiable in log_std.
    torch::Tensor matrix;
    if (sde()) {
      const torch::Tensor std = n_.sde_log_std.exp();
      matrix = torch::zeros_like(std) +
               torch::randn(std.sizes(), generator, torch::kFloat32).to(std.device()) * std;
    }
    // The policy's reparameterised sample at `states` (the noise drawn here without gSDE).
    const auto policy_sample = [&](const torch::Tensor& states) {
      if (sde()) return SdePolicy(n_.actor, states, n_.sde_log_std).sample(matrix);
      const auto [mean, log_std] = n_.actor->forward(states);
      return sample_squashed_gaussian(mean, log_std, generator);
    };

    // Critic target, eqs. (2) and (4): y = r + gamma_i (1 - done) V_target(s'), with the soft
    // value V_target(s') = min_j Q_target_j(s', a') - alpha log pi(a' | s'), a' ~ pi(. | s').
    torch::Tensor target_q;
    {
      torch::NoGradGuard no_grad;
      const SquashedSample next = policy_sample(next_obs);
      const torch::Tensor next_in = torch::cat({next_obs, next.action}, 1);
      const torch::Tensor min_next_q = min_q(n_.target_critics, next_in);
      target_q = b.reward + b.discount * (1.0 - b.done) * (min_next_q - alpha * next.log_prob);
      if (config_.clips_target()) target_q = target_q.clamp(config_.target_min, config_.target_max);
    }

    // Critic step, eq. (4): J_Q = 1/2 sum_j E[(Q_j(s, a) - y)^2] over the critics (one
    // optimiser).
    const torch::Tensor critic_in = torch::cat({obs, b.action}, 1);
    std::vector<torch::Tensor> q;
    torch::Tensor bellman_loss = torch::zeros({});
    for (Mlp& net : n_.critics) {
      q.push_back(net->forward(critic_in));
      bellman_loss = bellman_loss + 0.5 * torch::mse_loss(q.back(), target_q);
    }
    torch::Tensor critic_loss = bellman_loss;
    torch::Tensor cql_penalty = torch::zeros({});
    if (config_.sac.cql_weight > 0) {
      // CQL's penalty with uniform actions: w sum_j mean_i [logsumexp_k Q_j(s_i, u_ik) -
      // Q_j(s_i, a_i)], u drawn as [K * B, A] (row k * B + i).
      const int64_t k = config_.sac.cql_actions, rows = obs.size(0);
      const torch::Tensor u =
          torch::empty({k * rows, b.action.size(1)}).uniform_(-1.0, 1.0, generator);
      const torch::Tensor cql_in = torch::cat({obs.repeat({k, 1}), u}, 1);
      for (size_t j = 0; j < n_.critics.size(); ++j) {
        const torch::Tensor lse =
            torch::logsumexp(n_.critics[j]->forward(cql_in).view({k, rows}), 0);
        cql_penalty = cql_penalty + config_.sac.cql_weight * (lse - q[j].squeeze(1)).mean();
      }
      critic_loss = critic_loss + cql_penalty;
      stats.cql_penalty = cql_penalty.item<double>();
    }
    adam_step("critic_optimizer", critic_loss);
    stats.critic_loss = bellman_loss.item<double>();
    stats.q_mean = q.front().detach().mean().item<double>();

    if (update_index % config_.actor_update_interval == 0) {
      // Actor step, eq. (5): J_pi = E[alpha log pi(a | s) - min_j Q_j(s, a)], a
      // reparameterised. The critics are frozen: only their gradient in the action is needed.
      torch::Tensor log_prob;
      {
        FrozenParameters frozen_critics(critic_parameters());
        const SquashedSample pi = policy_sample(obs);
        const torch::Tensor pi_in = torch::cat({obs, pi.action}, 1);
        const torch::Tensor min_q_pi = min_q(n_.critics, pi_in);
        const torch::Tensor sac_loss = (alpha * pi.log_prob - min_q_pi).mean();
        torch::Tensor actor_loss = sac_loss;
        if (config_.action_penalty > 0) {
          const torch::Tensor penalty = config_.action_penalty * pi.action.pow(2).sum(1).mean();
          actor_loss = actor_loss + penalty;
          stats.action_penalty = penalty.item<double>();
        }
        if (sde()) {  // the actor's parameters and log_std: one backward, two optimisers
          zero_grad("actor_optimizer");
          zero_grad("sde_optimizer");
          actor_loss.backward();
          step("actor_optimizer");
          step("sde_optimizer");
        } else {
          adam_step("actor_optimizer", actor_loss);
        }
        log_prob = pi.log_prob.detach();
        stats.actor_loss = sac_loss.item<double>();
        stats.entropy = -log_prob.mean().item<double>();
      }

      // Temperature step, eq. (6): J(alpha) = E[-alpha (log pi(a | s) + H_target)]; its gradient
      // (entropy - H_target) lowers alpha while the entropy exceeds the target.
      if (config_.sac.learn_alpha) {
        const torch::Tensor alpha_loss =
            -(n_.log_alpha.exp() * (log_prob + config_.sac.target_entropy)).mean();
        adam_step("alpha_optimizer", alpha_loss);
        stats.alpha_loss = alpha_loss.item<double>();
      }
    }

    // Target critics, Algorithm 1: theta_target <- (1 - tau) theta_target + tau theta.
    if (update_index % config_.target_update_interval == 0) {
      for (size_t j = 0; j < n_.critics.size(); ++j)
        polyak_update(n_.target_critics[j]->parameters(), n_.critics[j]->parameters(), config_.tau);
    }
    return stats;
  }

 private:
  std::vector<torch::Tensor> critic_parameters() const {
    std::vector<torch::Tensor> out;
    for (const Mlp& net : n_.critics)
      for (const auto& p : net->parameters()) out.push_back(p);
    return out;
  }
  bool sde() const { return config_.sac.use_sde; }
  // min_j Q_j(x) over the critics (torch::min of twins; the critic itself when single).
  static torch::Tensor min_q(std::vector<Mlp>& nets, const torch::Tensor& x) {
    torch::Tensor out = nets.front()->forward(x);
    for (size_t j = 1; j < nets.size(); ++j) out = torch::min(out, nets[j]->forward(x));
    return out;
  }

  AgentConfig config_;
  AgentDims dims_;
  SacNetworks n_;  // holders: the shell's modules and log alpha themselves
};

// DDPG and TD3 with autograd, one learner as SB3 derives DDPG from TD3: rule.critics critics
// (clipped double Q in the target with two), target policy smoothing when rule.target_smoothing,
// the actor (on critic 1) every actor_update_interval and the targets every
// target_update_interval updates.
class AutogradDeterministicLearner final : public AutogradLearner {
 public:
  AutogradDeterministicLearner(const AgentConfig& config, const AgentDims& dims,
                               DeterministicRule rule, DeterministicNetworks& networks,
                               ParameterStore& store)
      : AutogradLearner(store), config_(config), dims_(dims), rule_(rule), n_(networks) {
    add_adam("actor_optimizer");
    add_adam("critic_optimizer");
  }

  void act(const float* obs_goal, int n, bool /*deterministic*/, float* action,
           const ObsNormalizer& normalizer, at::Generator& /*generator*/) override {
    c10::InferenceMode inference;
    const torch::Tensor x = normalizer.normalize(input_tensor(obs_goal, n, dims_));
    write_actions(torch::tanh(n_.actor->forward(x)), action);
  }

  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator) override {
    const BatchTensors b = batch_tensors(batch, dims_, config_.gamma);
    const torch::Tensor obs = normalizer.normalize(b.obs_goal);
    const torch::Tensor next_obs = normalizer.normalize(b.next_obs_goal);

    // Critic target: y = r + gamma_i (1 - done) min_j Q_target_j(s', a'), a' = mu_target(s')
    // (one critic: no min); target smoothing:
    // a' = clip(mu_target(s') + clip(N(0, policy_noise), -c, c), -1, 1).
    torch::Tensor target_q;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor next_action = torch::tanh(n_.target_actor->forward(next_obs));
      if (rule_.target_smoothing) {
        const torch::Tensor noise =
            (torch::randn({b.action.size(0), b.action.size(1)}, generator, torch::kFloat32) *
             config_.td3.policy_noise)
                .clamp(-config_.td3.noise_clip, config_.td3.noise_clip);
        next_action = (next_action + noise).clamp(-1.0, 1.0);
      }
      const torch::Tensor next_in = torch::cat({next_obs, next_action}, 1);
      torch::Tensor next_q = n_.target_critics[0]->forward(next_in);
      for (size_t j = 1; j < n_.target_critics.size(); ++j)
        next_q = torch::min(next_q, n_.target_critics[j]->forward(next_in));
      target_q = b.reward + b.discount * (1.0 - b.done) * next_q;
      if (config_.clips_target()) target_q = target_q.clamp(config_.target_min, config_.target_max);
    }

    // Critic step: J_Q = sum_j E[(Q_j(s, a) - y)^2] (one optimiser for every critic).
    const torch::Tensor critic_in = torch::cat({obs, b.action}, 1);
    torch::Tensor critic_loss, q1;
    for (size_t j = 0; j < n_.critics.size(); ++j) {
      const torch::Tensor q = n_.critics[j]->forward(critic_in);
      const torch::Tensor loss = torch::mse_loss(q, target_q);
      critic_loss = j == 0 ? loss : critic_loss + loss;
      if (j == 0) q1 = q;
    }
    adam_step("critic_optimizer", critic_loss);
    stats.critic_loss = critic_loss.item<double>();
    stats.q_mean = q1.detach().mean().item<double>();

    // Actor step: J_mu = -E[Q_1(s, mu(s))]; the critic is frozen (only its action gradient is
    // used).
    if (update_index % config_.actor_update_interval == 0) {
      FrozenParameters frozen_critic(n_.critics[0]->parameters());
      const torch::Tensor pi_action = torch::tanh(n_.actor->forward(obs));
      const torch::Tensor q_loss = -n_.critics[0]->forward(torch::cat({obs, pi_action}, 1)).mean();
      torch::Tensor actor_loss = q_loss;
      if (config_.action_penalty > 0) {
        const torch::Tensor penalty = config_.action_penalty * pi_action.pow(2).sum(1).mean();
        actor_loss = actor_loss + penalty;
        stats.action_penalty = penalty.item<double>();
      }
      adam_step("actor_optimizer", actor_loss);
      stats.actor_loss = q_loss.item<double>();
    }

    // Targets: theta_target <- (1 - tau) theta_target + tau theta, critics and actor.
    if (update_index % config_.target_update_interval == 0) {
      for (size_t j = 0; j < n_.critics.size(); ++j)
        polyak_update(n_.target_critics[j]->parameters(), n_.critics[j]->parameters(), config_.tau);
      polyak_update(n_.target_actor->parameters(), n_.actor->parameters(), config_.tau);
    }
    return stats;
  }

 private:
  AgentConfig config_;
  AgentDims dims_;
  DeterministicRule rule_;
  DeterministicNetworks n_;  // holders: the shell's modules themselves
};

}  // namespace

std::unique_ptr<Learner> autograd_sac_learner(const AgentConfig& config, const AgentDims& dims,
                                              SacNetworks& networks, ParameterStore& store) {
  return std::make_unique<AutogradSacLearner>(config, dims, networks, store);
}

std::unique_ptr<Learner> autograd_deterministic_learner(const AgentConfig& config,
                                                        const AgentDims& dims,
                                                        DeterministicRule rule,
                                                        DeterministicNetworks& networks,
                                                        ParameterStore& store) {
  return std::make_unique<AutogradDeterministicLearner>(config, dims, rule, networks, store);
}

std::unique_ptr<Agent> make_reference_agent(const AgentConfig& config, const AgentDims& dims,
                                            uint64_t seed) {
  if (config.algorithm == "sac")
    return std::make_unique<SacAgent>(config, dims, seed, autograd_sac_learner);
  const DeterministicRule rule =
      config.algorithm == "td3" ? DeterministicRule::td3() : DeterministicRule::ddpg();
  return std::make_unique<DeterministicAgent>(rule, config, dims, seed,
                                              autograd_deterministic_learner);
}

}  // namespace sacher::agents::testing
