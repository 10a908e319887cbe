// The DDPG and TD3 learner (flat_update.h) with the backward passes written out; the autograd
// learner it is checked against is tests/agents/autograd_learners.cpp. Notation as
// sac_update.cpp; the critics are stacked networks 0 (Q or Q1) and 1 (Q2, TD3 only).
#include "deterministic_update.h"

#include <algorithm>

#include "agent_io.h"
#include "checkpoint.h"
#include "flat_internal.h"
#include "losses.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

float* ptr(const torch::Tensor& t) { return t.data_ptr<float>(); }

}  // namespace

DeterministicUpdate::DeterministicUpdate(const AgentConfig& config, const AgentDims& dims,
                                         DeterministicRule rule, DeterministicNetworks& networks,
                                         ParameterStore& store)
    : config_(config),
      dims_(dims),
      rule_(rule),
      in_dim_(detail::input_dim(dims)),
      action_dim_(dims.action_dim),
      critic_in_(detail::input_dim(dims) + dims.action_dim),
      critic_terms_(critic_terms(config)),
      actor_terms_(actor_terms(config)) {
  const std::vector<Mlp>&critics = networks.critics, &target_critics = networks.target_critics;
  SACHER_DEMAND((rule.critics == 1 || rule.critics == 2) &&
                    critics.size() == static_cast<size_t>(rule.critics) &&
                    target_critics.size() == critics.size(),
                "the rule's critic count (1 or 2) and the networks given");
  SACHER_CHECK(networks.actor->layers().front()->weight.device().is_cpu(),
               "the DDPG/TD3 update runs on the CPU only");
  const Activation activation = config.activation;
  actor_group_ = &store.group("actor");
  critic_group_ = &store.group("critics");
  actor_ = StackedMlps({network_parameters(networks.actor)}, actor_group_->flat, activation);
  target_actor_ = StackedMlps({network_parameters(networks.target_actor)},
                              store.group("target_actor").flat, activation);
  critics_ = StackedMlps(network_parameters(critics), critic_group_->flat, activation);
  target_critics_ = StackedMlps(network_parameters(target_critics),
                                store.group("target_critics").flat, activation);
}

std::unique_ptr<Learner> flat_deterministic_learner(const AgentConfig& config,
                                                    const AgentDims& dims, DeterministicRule rule,
                                                    DeterministicNetworks& networks,
                                                    ParameterStore& store) {
  return std::make_unique<DeterministicUpdate>(config, dims, rule, networks, store);
}

void DeterministicUpdate::ensure_workspace(int64_t batch) {
  if (batch == batch_) return;
  batch_ = batch;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  in_ = torch::zeros({batch, critic_in_}, f32);
  next_in_ = torch::zeros({batch, critic_in_}, f32);
  pi_in_ = torch::zeros({batch, critic_in_}, f32);
  noise_ = torch::zeros({batch, action_dim_}, f32);
  y_.assign(batch, 0.0f);
  min_q_.assign(batch, 0.0f);
  d_action_.assign(batch * action_dim_, 0.0f);
  actor_.prepare(actor_ws_, batch);
  target_actor_.prepare(target_actor_ws_, batch);
  critics_.prepare(critic_ws_, batch);
  target_critics_.prepare(target_ws_, batch);
  const CriticStep sizes{nullptr, batch, in_dim_, action_dim_, &critics_, nullptr};
  for (auto& term : critic_terms_) term->prepare(sizes);
}

UpdateStats DeterministicUpdate::update(const core::Batch& batch, int64_t update_index,
                                        UpdateStats stats, const ObsNormalizer& normalizer,
                                        at::Generator& generator) {
  torch::NoGradGuard no_grad;
  detail::check_batch(batch, dims_);
  ensure_workspace(batch.size);
  const int64_t B = batch_, D = in_dim_, A = action_dim_, C = critic_in_;
  const int n_critics = critics_.count();
  detail::critic_inputs(batch, normalizer, ptr(in_), ptr(next_in_));

  // Critic target, TD3: target policy smoothing a' = clip(tanh(mu_target(s')) + clip(policy_noise
  // N(0, 1), -c, c), -1, 1) and clipped double Q, y = r + gamma (1 - done) min_j Q_target_j(s',
  // a'). DDPG (one critic, no smoothing): y = r + gamma (1 - done) Q_target(s',
  // tanh(mu_target(s'))).
  target_actor_.forward(0, ptr(next_in_), C, target_actor_ws_);
  const float* target_mu = target_actor_.output(0, target_actor_ws_);
  if (rule_.target_smoothing) {
    noise_.normal_(0.0, 1.0, generator);
    losses::smoothed_action(target_mu, ptr(noise_), B, A,
                            static_cast<float>(config_.td3.policy_noise),
                            static_cast<float>(config_.td3.noise_clip), ptr(next_in_) + D, C);
  } else {
    losses::squash(target_mu, B, A, ptr(next_in_) + D, C);
  }
  for (int c = 0; c < n_critics; ++c) target_critics_.forward(c, ptr(next_in_), C, target_ws_);
  const float* next_q = target_critics_.output(0, target_ws_);
  if (n_critics == 2) {
    losses::twin_min(next_q, target_critics_.output(1, target_ws_), B, min_q_.data());
    next_q = min_q_.data();
  }
  losses::td_target(batch, static_cast<float>(config_.gamma), next_q, y_.data(),
                    static_cast<float>(config_.target_min), static_cast<float>(config_.target_max));

  // Critic step: J_Q = sum_j mean (Q_j(s, a) - y)^2 (one critic for DDPG).
  critics_.parameters().zero_grads();  // the backward passes add into the gradients
  const CriticStep critic_step{ptr(in_), B, D, A, &critics_, &generator};
  double bellman = 0.0;
  for (auto& term : critic_terms_) stats.*term->stat() = 0.0;
  for (int c = 0; c < n_critics; ++c) {
    critics_.forward(c, ptr(in_), C, critic_ws_);
    const float* q = critics_.output(c, critic_ws_);
    float* dq = critics_.output_grad(c, critic_ws_);
    std::fill(dq, dq + B, 0.0f);
    bellman += losses::squared_error(q, y_.data(), B, 1.0f, dq);
    for (auto& term : critic_terms_) stats.*term->stat() += term->add(critic_step, c, q, dq);
    critics_.backward(c, ptr(in_), C, /*weights=*/true, critic_ws_);
  }
  stats.critic_loss = bellman;
  stats.q_mean = losses::mean(critics_.output(0, critic_ws_), B);
  critic_group_->step();

  // Actor step every actor_update_interval updates (TD3's policy delay): J_mu = -mean Q_1(s,
  // tanh(mu(s))) through the updated first critic, to its action only (+ the actor terms).
  if (update_index % config_.actor_update_interval == 0) {
    const float* obs = ptr(in_);
    float* action = ptr(pi_in_) + D;
    pi_in_.narrow(1, 0, D).copy_(in_.narrow(1, 0, D));
    actor_.forward(0, obs, C, actor_ws_);
    losses::squash(actor_.output(0, actor_ws_), B, A, action, C);
    critics_.forward(0, ptr(pi_in_), C, critic_ws_);
    float* dq = critics_.output_grad(0, critic_ws_);
    std::fill(dq, dq + B, -1.0f / static_cast<float>(B));
    critics_.backward(0, ptr(pi_in_), C, /*weights=*/false, critic_ws_, d_action_.data(), D, A);
    const ActorStep actor_step{action, B, A, C};
    for (auto& term : actor_terms_) stats.*term->stat() = term->add(actor_step, d_action_.data());
    float* d_mu = actor_.output_grad(0, actor_ws_);
    std::fill(d_mu, d_mu + B * A, 0.0f);
    losses::squash_backward(action, C, d_action_.data(), B, A, d_mu);
    actor_.parameters().zero_grads();
    actor_.backward(0, obs, C, /*weights=*/true, actor_ws_);
    actor_group_->step();
    stats.actor_loss = -losses::mean(critics_.output(0, critic_ws_), B);
  }

  // Targets every target_update_interval updates (TD3: with its delayed actor step, both 2):
  // theta_target <- (1 - tau) theta_target + tau theta, for the critics and the actor.
  if (update_index % config_.target_update_interval == 0) {
    polyak_average(target_critics_.parameters(), critics_.parameters(), config_.tau);
    polyak_average(target_actor_.parameters(), actor_.parameters(), config_.tau);
  }
  return stats;
}

void DeterministicUpdate::act(const float* obs_goal, int n, bool /*deterministic*/, float* action,
                              const ObsNormalizer& normalizer, at::Generator& /*generator*/) {
  SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
  const int64_t D = in_dim_, A = action_dim_;
  act_in_.resize(static_cast<size_t>(n) * D);
  detail::normalized_rows(obs_goal, n, D, normalizer, act_in_.data(), D);
  actor_.prepare(act_ws_, n);
  actor_.forward(0, act_in_.data(), D, act_ws_);
  losses::squash(actor_.output(0, act_ws_), n, A, action, A);
}

}  // namespace sacher::agents
