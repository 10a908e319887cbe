// The SAC learner (flat_update.h), paper eqs. 2-6, with the backward passes written out, and
// gSDE's policy (losses::StateDependentNoise); the autograd learner it is checked against is
// tests/agents/autograd_learners.cpp. Notation: B batch
// rows, D = obs_dim + goal_dim, A = action_dim, C = D + A critic inputs; the critics are stacked
// networks 0 (Q1) and 1 (Q2; with agent.critics: 1, network 0 alone, Q, and min_j Q_j is Q).
#include "sac_update.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "agent_io.h"
#include "checkpoint.h"
#include "flat_internal.h"
#include "losses.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

float* ptr(const torch::Tensor& t) { return t.data_ptr<float>(); }

losses::SquashedGaussian squashed_gaussian(const AgentConfig& config, int64_t action_dim) {
  return {action_dim, static_cast<float>(config.sac.log_std_min),
          static_cast<float>(config.sac.log_std_max)};
}

}  // namespace

SacUpdate::SacUpdate(const AgentConfig& config, const AgentDims& dims, SacNetworks& networks,
                     ParameterStore& store)
    : config_(config),
      dims_(dims),
      in_dim_(detail::input_dim(dims)),
      action_dim_(dims.action_dim),
      critic_in_(detail::input_dim(dims) + dims.action_dim) {
  SquashedGaussianActor& actor = networks.actor;
  const std::vector<Mlp>&critics = networks.critics, &targets = networks.target_critics;
  SACHER_DEMAND((critics.size() == 1 || critics.size() == 2) &&
                    critics.size() == static_cast<size_t>(config.sac.critics) &&
                    targets.size() == critics.size(),
                "config.sac.critics (1 or 2) critics and as many targets");
  SACHER_CHECK(networks.log_alpha.device().is_cpu(), "the SAC update runs on the CPU only");
  sde_ = config.sac.use_sde;
  critic_terms_ = critic_terms(config);
  actor_terms_ = actor_terms(config);
  SACHER_DEMAND(actor->state_dependent() == sde_ && networks.sde_log_std.defined() == sde_,
                "a gSDE actor and log-std matrix exactly when config.sac.use_sde");
  const Activation activation = config.activation;
  actor_group_ = &store.group("actor");
  critic_group_ = &store.group("critics");
  alpha_group_ = &store.group("log_alpha");
  actor_ = StackedMlps({sac_actor_network(actor)}, actor_group_->flat, activation);
  critics_ = StackedMlps(network_parameters(critics), critic_group_->flat, activation);
  targets_ =
      StackedMlps(network_parameters(targets), store.group("target_critics").flat, activation);
  if (sde_) {
    sde_group_ = &store.group("sde_log_std");
    latent_dim_ = config.hidden.back();
    sde_noise_ = {action_dim_, latent_dim_, static_cast<float>(kSdeClipMean), 1e-6f};
    sde_matrix_ = networks.sde_matrix;  // the shell samples into it in place
    sde_z_ = torch::zeros({latent_dim_, action_dim_}, torch::kFloat32);
    sde_std_.assign(static_cast<size_t>(latent_dim_ * action_dim_), 0.0f);
    sde_e_.assign(sde_std_.size(), 0.0f);
  }
}

std::unique_ptr<Learner> flat_sac_learner(const AgentConfig& config, const AgentDims& dims,
                                          SacNetworks& networks, ParameterStore& store) {
  return std::make_unique<SacUpdate>(config, dims, networks, store);
}

void SacUpdate::ensure_workspace(int64_t batch) {
  if (batch == batch_) return;
  batch_ = batch;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  in_ = torch::zeros({batch, critic_in_}, f32);
  next_in_ = torch::zeros({batch, critic_in_}, f32);
  pi_in_ = torch::zeros({batch, critic_in_}, f32);
  noise_ = torch::zeros({batch, action_dim_}, f32);
  std_ = torch::zeros({batch, action_dim_}, f32);
  log_prob_.assign(batch, 0.0f);
  next_log_prob_.assign(batch, 0.0f);
  y_.assign(batch, 0.0f);
  min_q_.assign(batch, 0.0f);
  d_critic_action_.assign(critics_.count() * batch * action_dim_, 0.0f);
  d_action_.assign(batch * action_dim_, 0.0f);
  actor_.prepare(actor_ws_, batch);
  critics_.prepare(critic_ws_, batch);
  targets_.prepare(target_ws_, batch);
  if (sde_) {
    sde_kept_.resize(batch, action_dim_);
    d_latent_.assign(static_cast<size_t>(batch * latent_dim_), 0.0f);
  }
  const CriticStep sizes{nullptr, batch, in_dim_, action_dim_, &critics_, nullptr};
  for (auto& term : critic_terms_) term->prepare(sizes);
}

void SacUpdate::sample_policy(at::Generator& generator, float* action_out, int64_t action_stride,
                              float* log_prob) {
  noise_.normal_(0.0, 1.0, generator);
  squashed_gaussian(config_, action_dim_)
      .sample(actor_.output(0, actor_ws_), ptr(noise_), batch_, action_out, action_stride,
              ptr(std_), log_prob);
}

void SacUpdate::sample_sde_policy(float* action_out, int64_t action_stride, float* log_prob) {
  sde_noise_.sample(actor_.output(0, actor_ws_), actor_.last_hidden(0, actor_ws_), latent_dim_,
                    sde_std_.data(), sde_e_.data(), batch_, action_out, action_stride, log_prob,
                    sde_kept_);
}

UpdateStats SacUpdate::update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                              const ObsNormalizer& normalizer, at::Generator& generator) {
  torch::NoGradGuard no_grad;
  detail::check_batch(batch, dims_);
  ensure_workspace(batch.size);
  const int64_t B = batch_, D = in_dim_, A = action_dim_, C = critic_in_;
  const int n_critics = critics_.count();
  const float inv_b = 1.0f / static_cast<float>(B);
  detail::critic_inputs(batch, normalizer, ptr(in_), ptr(next_in_));
  const float* obs = ptr(in_);  // [B, D] with row stride C
  float* pi_action = ptr(pi_in_) + D;
  const float alpha = std::exp(ptr(alpha_group_->flat.values())[0]);
  stats.alpha = alpha;
  if (sde_) {
    // gSDE's exploration matrix of this update (SB3 resets the noise once per gradient step):
    // E = exp(log_std) z, z ~ N(0, 1) [H, A], for the next action and the policy sample alike.
    sde_z_.normal_(0.0, 1.0, generator);
    const float* log_std = ptr(sde_group_->flat.values());
    for (size_t k = 0; k < sde_e_.size(); ++k) {
      sde_std_[k] = std::exp(log_std[k]);
      sde_e_[k] = ptr(sde_z_)[k] * sde_std_[k];
    }
  }

  // Critic target, eqs. (2) and (4): y = r + gamma (1 - done) (min_j Q_target_j(s', a') -
  // alpha log pi(a' | s')), a' ~ pi(. | s').
  actor_.forward(0, ptr(next_in_), C, actor_ws_);
  if (sde_)
    sample_sde_policy(ptr(next_in_) + D, C, next_log_prob_.data());
  else
    sample_policy(generator, ptr(next_in_) + D, C, next_log_prob_.data());
  for (int c = 0; c < n_critics; ++c) targets_.forward(c, ptr(next_in_), C, target_ws_);
  if (n_critics == 2)
    losses::twin_min(targets_.output(0, target_ws_), targets_.output(1, target_ws_), B,
                     min_q_.data());
  else
    std::copy_n(targets_.output(0, target_ws_), B, min_q_.data());
  for (int64_t i = 0; i < B; ++i) min_q_[i] -= alpha * next_log_prob_[i];
  losses::td_target(batch, static_cast<float>(config_.gamma), min_q_.data(), y_.data(),
                    static_cast<float>(config_.target_min), static_cast<float>(config_.target_max));

  // Critic step, eq. (4): J_Q = 1/2 sum_j mean (Q_j(s, a) - y)^2, and the critic terms.
  critics_.parameters().zero_grads();  // the backward passes add into the gradients
  const CriticStep critic_step{obs, B, D, A, &critics_, &generator};
  double bellman = 0.0;
  for (auto& term : critic_terms_) stats.*term->stat() = 0.0;
  for (int c = 0; c < n_critics; ++c) {
    critics_.forward(c, ptr(in_), C, critic_ws_);
    const float* q = critics_.output(c, critic_ws_);
    float* dq = critics_.output_grad(c, critic_ws_);
    std::fill(dq, dq + B, 0.0f);
    bellman += losses::squared_error(q, y_.data(), B, 0.5f, dq);
    for (auto& term : critic_terms_) stats.*term->stat() += term->add(critic_step, c, q, dq);
    critics_.backward(c, ptr(in_), C, /*weights=*/true, critic_ws_);
  }
  stats.critic_loss = bellman;
  stats.q_mean = losses::mean(critics_.output(0, critic_ws_), B);
  critic_group_->step();

  if (update_index % config_.actor_update_interval == 0) {
    // Actor step, eq. (5): J_pi = mean(alpha log pi(a | s) - min_j Q_j(s, a)) through the
    // updated critics, a reparameterised; back-propagated to the action only in the critics
    // (+ the actor terms).
    pi_in_.narrow(1, 0, D).copy_(in_.narrow(1, 0, D));
    actor_.forward(0, obs, C, actor_ws_);
    if (sde_)
      sample_sde_policy(pi_action, C, log_prob_.data());
    else
      sample_policy(generator, pi_action, C, log_prob_.data());
    for (int c = 0; c < n_critics; ++c) critics_.forward(c, ptr(pi_in_), C, critic_ws_);
    const float* q1 = critics_.output(0, critic_ws_);
    for (int c = 0; c < n_critics; ++c) {
      float* dq = critics_.output_grad(c, critic_ws_);
      std::fill(dq, dq + B, 0.0f);
    }
    if (n_critics == 2) {
      const float* q2 = critics_.output(1, critic_ws_);
      losses::twin_min(q1, q2, B, min_q_.data());
      losses::twin_min_backward(q1, q2, B, -inv_b, critics_.output_grad(0, critic_ws_),
                                critics_.output_grad(1, critic_ws_));
    } else {
      std::copy_n(q1, B, min_q_.data());
      float* dq = critics_.output_grad(0, critic_ws_);
      for (int64_t i = 0; i < B; ++i) dq[i] -= inv_b;
    }
    for (int c = 0; c < n_critics; ++c)
      critics_.backward(c, ptr(pi_in_), C, /*weights=*/false, critic_ws_,
                        d_critic_action_.data() + c * B * A, D, A);
    for (int64_t k = 0; k < B * A; ++k) {
      d_action_[k] = d_critic_action_[k];
      if (n_critics == 2) d_action_[k] += d_critic_action_[B * A + k];
    }
    const ActorStep actor_step{pi_action, B, A, C};
    for (auto& term : actor_terms_) stats.*term->stat() = term->add(actor_step, d_action_.data());
    actor_.parameters().zero_grads();
    if (sde_) {
      // gSDE: the means, the latent features (SB3's SAC learns them: its gradient enters the
      // trunk below the mean head) and the log-std matrix, through the noise and the variance.
      sde_group_->flat.zero_grads();
      std::fill(d_latent_.begin(), d_latent_.end(), 0.0f);
      float* d_mean = actor_.output_grad(0, actor_ws_);
      std::fill(d_mean, d_mean + B * A, 0.0f);
      sde_noise_.backward(actor_.output(0, actor_ws_), actor_.last_hidden(0, actor_ws_),
                          latent_dim_, sde_std_.data(), sde_e_.data(), pi_action, C,
                          d_action_.data(), /*d_log_prob=*/alpha * inv_b, B, sde_kept_,
                          actor_.output_grad(0, actor_ws_), d_latent_.data(),
                          ptr(sde_group_->flat.grads()));
      actor_.backward(0, obs, C, /*weights=*/true, actor_ws_, nullptr, 0, 0, d_latent_.data());
      sde_group_->step();
    } else {
      float* d_head = actor_.output_grad(0, actor_ws_);
      std::fill(d_head, d_head + B * 2 * A, 0.0f);
      squashed_gaussian(config_, A)
          .backward(actor_.output(0, actor_ws_), ptr(noise_), ptr(std_), pi_action, C,
                    d_action_.data(), /*d_log_prob=*/alpha * inv_b, B,
                    actor_.output_grad(0, actor_ws_));
      actor_.backward(0, obs, C, /*weights=*/true, actor_ws_);
    }
    actor_group_->step();
    double loss_sum = 0.0;
    for (int64_t i = 0; i < B; ++i) loss_sum += alpha * log_prob_[i] - min_q_[i];
    stats.actor_loss = loss_sum / static_cast<double>(B);
    stats.entropy = -losses::mean(log_prob_.data(), B);

    // Temperature step, eq. (6), on log alpha.
    if (config_.sac.learn_alpha) {
      const float alpha_loss =
          losses::temperature_loss(log_prob_.data(), B, alpha, config_.sac.target_entropy);
      ptr(alpha_group_->flat.grads())[0] = alpha_loss;
      alpha_group_->step();
      stats.alpha_loss = alpha_loss;
    }
  }

  // Target critics, Algorithm 1: theta_target <- (1 - tau) theta_target + tau theta.
  if (update_index % config_.target_update_interval == 0)
    polyak_average(targets_.parameters(), critics_.parameters(), config_.tau);
  return stats;
}

const float* SacUpdate::actor_head(const float* obs_goal, int n, const ObsNormalizer& normalizer) {
  SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
  const int64_t D = in_dim_;
  act_in_.resize(static_cast<size_t>(n) * D);
  detail::normalized_rows(obs_goal, n, D, normalizer, act_in_.data(), D);
  actor_.prepare(act_ws_, n);
  actor_.forward(0, act_in_.data(), D, act_ws_);
  return actor_.output(0, act_ws_);
}

PolicyStats SacUpdate::policy_stats(const float* obs_goal, int n, const ObsNormalizer& normalizer) {
  const float* head = actor_head(obs_goal, n, normalizer);
  const int64_t A = action_dim_;
  if (sde_) {
    // gSDE: |mu| of the clipped means and sigma_j = sqrt(sum_i h_i^2 exp(log_std_ij)^2 + eps).
    const float* h = actor_.last_hidden(0, act_ws_);
    const float* log_std = ptr(sde_group_->flat.values());
    const int64_t H = latent_dim_;
    double mu = 0, sigma = 0;
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < A; ++j) {
        double variance = 0;
        for (int64_t k = 0; k < H; ++k)
          variance += std::pow(h[i * H + k], 2) * std::exp(2.0 * log_std[k * A + j]);
        mu += std::min(std::abs(static_cast<double>(head[i * A + j])), kSdeClipMean);
        sigma += std::sqrt(variance + sde_noise_.epsilon);
      }
    const double count = static_cast<double>(n * A);
    return {mu / count, sigma / count};
  }
  const double lo = config_.sac.log_std_min, hi = config_.sac.log_std_max;
  double mu = 0, sigma = 0;
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < A; ++j) {
      mu += std::abs(head[i * 2 * A + j]);
      sigma += std::exp(std::min(std::max(static_cast<double>(head[i * 2 * A + A + j]), lo), hi));
    }
  const double count = static_cast<double>(n * A);
  return {mu / count, sigma / count};
}

void SacUpdate::act(const float* obs_goal, int n, bool deterministic, float* action,
                    const ObsNormalizer& normalizer, at::Generator& generator) {
  const float* head = actor_head(obs_goal, n, normalizer);
  const int64_t A = action_dim_;
  if (sde_) {
    // gSDE: tanh(mu) deterministic, tanh(mu + h E) with the shell's acting matrix E otherwise.
    const float* h = actor_.last_hidden(0, act_ws_);
    const float* e = ptr(sde_matrix_);
    const int64_t H = latent_dim_;
    const float clip = static_cast<float>(kSdeClipMean);
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < A; ++j) {
        float noise = 0.0f;
        if (!deterministic)
          for (int64_t k = 0; k < H; ++k) noise += h[i * H + k] * e[k * A + j];
        action[i * A + j] = std::tanh(std::min(std::max(head[i * A + j], -clip), clip) + noise);
      }
    return;
  }
  if (deterministic) {
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < A; ++j) action[i * A + j] = std::tanh(head[i * 2 * A + j]);
    return;
  }
  // sample_squashed_gaussian's action: tanh(mean + exp(clamped log_std) noise).
  if (!act_noise_.defined() || act_noise_.size(0) != n)
    act_noise_ = torch::empty({n, A}, torch::kFloat32);
  act_noise_.normal_(0.0, 1.0, generator);
  const float* noise = ptr(act_noise_);
  const float lo = static_cast<float>(config_.sac.log_std_min);
  const float hi = static_cast<float>(config_.sac.log_std_max);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < A; ++j) {
      const float log_std = std::min(std::max(head[i * 2 * A + A + j], lo), hi);
      action[i * A + j] = std::tanh(head[i * 2 * A + j] + std::exp(log_std) * noise[i * A + j]);
    }
}

}  // namespace sacher::agents
