// The SAC update (flat_update.h), paper eqs. 2-6, with the backward passes written out; the
// autograd version it is checked against is tests/agents/reference_agents.cpp. Notation: B batch
// rows, D = obs_dim + goal_dim, A = action_dim, C = D + A critic inputs; the critics are stacked
// networks 0 (Q1) and 1 (Q2).
#include <algorithm>
#include <cmath>
#include <utility>

#include "agent_io.h"
#include "flat_internal.h"
#include "sacher/agents/flat_update.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

float* ptr(const torch::Tensor& t) { return t.data_ptr<float>(); }

// torch's softplus with beta 1 and threshold 20.
float softplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

// The actor as one network: trunk layers, then the mean and log-std heads side by side.
NetworkParameters actor_network(const SquashedGaussianActor& actor) {
  NetworkParameters net = network_parameters(actor->trunk());
  net.push_back({{actor->mean_head()->weight, actor->log_std_head()->weight},
                 {actor->mean_head()->bias, actor->log_std_head()->bias}});
  return net;
}

}  // namespace

SacUpdate::SacUpdate(const AgentConfig& config, const AgentDims& dims, SquashedGaussianActor actor,
                     Mlp q1, Mlp q2, Mlp q1_target, Mlp q2_target, torch::Tensor log_alpha)
    : config_(config),
      dims_(dims),
      in_dim_(detail::input_dim(dims)),
      action_dim_(dims.action_dim),
      critic_in_(detail::input_dim(dims) + dims.action_dim) {
  const torch::Device device = log_alpha.device();
  SACHER_CHECK(device.is_cpu(), "the SAC update runs on the CPU only");
  const Activation activation = config.activation;
  actor_ = StackedMlps({actor_network(actor)}, /*with_grads=*/true, activation);
  critics_ = StackedMlps({network_parameters(q1), network_parameters(q2)}, /*with_grads=*/true,
                         activation);
  targets_ = StackedMlps({network_parameters(q1_target), network_parameters(q2_target)},
                         /*with_grads=*/false, activation);
  log_alpha_ = FlatParameters({log_alpha}, /*with_grads=*/true);
  // From here on the modules' parameters are the views of the buffers.
  actor_.parameters().place_into(*actor);
  for (Mlp* q : {&q1, &q2}) critics_.parameters().place_into(**q);
  for (Mlp* q : {&q1_target, &q2_target}) targets_.parameters().place_into(**q);
  actor_order_ = actor->parameters();
  critic_order_ = q1->parameters();
  for (const auto& p : q2->parameters()) critic_order_.push_back(p);
  actor_adam_ = FlatAdam(actor_.parameters().size(), config_.lr_actor, device);
  critic_adam_ = FlatAdam(critics_.parameters().size(), config_.lr_critic, device);
  alpha_adam_ = FlatAdam(1, config_.sac.lr_alpha, device);
}

void SacUpdate::ensure_workspace(int64_t batch) {
  if (batch == batch_) return;
  batch_ = batch;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  in_ = torch::zeros({batch, critic_in_}, f32);
  next_in_ = torch::zeros({batch, critic_in_}, f32);
  pi_in_ = torch::zeros({batch, critic_in_}, f32);
  noise_ = torch::zeros({batch, action_dim_}, f32);
  pre_tanh_ = torch::zeros({batch, action_dim_}, f32);
  std_ = torch::zeros({batch, action_dim_}, f32);
  log_prob_.assign(batch, 0.0f);
  next_log_prob_.assign(batch, 0.0f);
  y_.assign(batch, 0.0f);
  d_action_.assign(2 * batch * action_dim_, 0.0f);
  actor_.prepare(actor_ws_, batch);
  critics_.prepare(critic_ws_, batch);
  targets_.prepare(target_ws_, batch);
}

void SacUpdate::sample_policy(at::Generator& generator, float* action_out, int64_t action_stride,
                              float* log_prob) {
  // sample_squashed_gaussian: u = mean + exp(log_std) noise, a = tanh(u), log pi = sum_j
  // [-noise^2 / 2 - log_std - log(2 pi) / 2 - 2 (log 2 - u - softplus(-2 u))].
  noise_.normal_(0.0, 1.0, generator);
  const int64_t a_dim = action_dim_;
  const float lo = static_cast<float>(config_.sac.log_std_min);
  const float hi = static_cast<float>(config_.sac.log_std_max);
  const float half_log_2pi = static_cast<float>(0.5 * std::log(2 * M_PI));
  const float log2 = static_cast<float>(std::log(2.0));
  const float* head = actor_.output(0, actor_ws_);
  const float* noise = ptr(noise_);
  float* pre = ptr(pre_tanh_);
  float* sd = ptr(std_);
  for (int64_t i = 0; i < batch_; ++i) {
    float lp = 0.0f;
    for (int64_t j = 0; j < a_dim; ++j) {
      const float mean = head[i * 2 * a_dim + j];
      const float log_std = std::min(std::max(head[i * 2 * a_dim + a_dim + j], lo), hi);
      const float s = std::exp(log_std);
      const float n = noise[i * a_dim + j];
      const float u = mean + s * n;
      pre[i * a_dim + j] = u;
      sd[i * a_dim + j] = s;
      action_out[i * action_stride + j] = std::tanh(u);
      const float gaussian = -0.5f * (n * n) - log_std - half_log_2pi;
      const float log_det_tanh = 2.0f * (log2 - u - softplus(-2.0f * u));
      lp += gaussian - log_det_tanh;
    }
    log_prob[i] = lp;
  }
}

UpdateStats SacUpdate::update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                              const ObsNormalizer& normalizer, at::Generator& generator) {
  torch::NoGradGuard no_grad;
  detail::check_batch(batch, dims_);
  ensure_workspace(batch.size);
  const int64_t B = batch_, D = in_dim_, A = action_dim_, C = critic_in_;
  detail::critic_inputs(batch, normalizer, ptr(in_), ptr(next_in_));
  const float* obs = ptr(in_);  // [B, D] with row stride C
  const float alpha = std::exp(ptr(log_alpha_.values())[0]);
  stats.alpha = alpha;

  // Critic target, eqs. (2) and (4): y = r + gamma (1 - done) (min_j Q_target_j(s', a') -
  // alpha log pi(a' | s')), a' ~ pi(. | s').
  actor_.forward(0, ptr(next_in_), C, actor_ws_);
  sample_policy(generator, ptr(next_in_) + D, C, next_log_prob_.data());
  for (int c = 0; c < 2; ++c) targets_.forward(c, ptr(next_in_), C, target_ws_);
  {
    const float gamma = static_cast<float>(config_.gamma);
    const float *q1 = targets_.output(0, target_ws_), *q2 = targets_.output(1, target_ws_);
    for (int64_t i = 0; i < B; ++i) {
      const float min_q = std::min(q1[i], q2[i]);
      y_[i] = batch.reward[i] + detail::row_discount(batch, i, gamma) * (1.0f - batch.done[i]) *
                                    (min_q - alpha * next_log_prob_[i]);
    }
  }

  // Critic step, eq. (4): J_Q = 1/2 sum_j mean (Q_j(s, a) - y)^2; dJ/dQ_j = (Q_j - y) / B.
  {
    double sum_sq[2] = {0.0, 0.0};
    const float inv_b = 1.0f / static_cast<float>(B);
    critics_.parameters().zero_grads();  // the backward passes add into the gradients
    for (int c = 0; c < 2; ++c) {
      critics_.forward(c, ptr(in_), C, critic_ws_);
      const float* q = critics_.output(c, critic_ws_);
      float* dq = critics_.output_grad(c, critic_ws_);
      for (int64_t i = 0; i < B; ++i) {
        const float e = q[i] - y_[i];
        sum_sq[c] += static_cast<double>(e) * e;
        dq[i] = e * inv_b;
      }
      critics_.backward(c, ptr(in_), C, /*weights=*/true, critic_ws_);
    }
    double sum_q1 = 0.0;
    const float* q1 = critics_.output(0, critic_ws_);
    for (int64_t i = 0; i < B; ++i) sum_q1 += q1[i];
    stats.critic_loss = 0.5 * (sum_sq[0] + sum_sq[1]) / static_cast<double>(B);
    stats.q_mean = sum_q1 / static_cast<double>(B);
  }
  critic_adam_.step(critics_.parameters().values(), critics_.parameters().grads());

  if (update_index % config_.actor_update_interval == 0) {
    // Actor step, eq. (5): J_pi = mean(alpha log pi(a | s) - min_j Q_j(s, a)) through the
    // updated critics, a reparameterised; back-propagated to the action only in the critics.
    pi_in_.narrow(1, 0, D).copy_(in_.narrow(1, 0, D));
    actor_.forward(0, obs, C, actor_ws_);
    sample_policy(generator, ptr(pi_in_) + D, C, log_prob_.data());
    for (int c = 0; c < 2; ++c) critics_.forward(c, ptr(pi_in_), C, critic_ws_);
    const float inv_b = 1.0f / static_cast<float>(B);
    double loss_sum = 0.0, log_prob_sum = 0.0;
    {
      const float *q1 = critics_.output(0, critic_ws_), *q2 = critics_.output(1, critic_ws_);
      float* dq1 = critics_.output_grad(0, critic_ws_);
      float* dq2 = critics_.output_grad(1, critic_ws_);
      for (int64_t i = 0; i < B; ++i) {
        // torch::min's gradient: to the smaller input, split in half on a tie.
        const float w1 = q1[i] < q2[i] ? 1.0f : (q1[i] > q2[i] ? 0.0f : 0.5f);
        dq1[i] = -w1 * inv_b;
        dq2[i] = -(1.0f - w1) * inv_b;
        loss_sum += alpha * log_prob_[i] - std::min(q1[i], q2[i]);
        log_prob_sum += log_prob_[i];
      }
    }
    for (int c = 0; c < 2; ++c)
      critics_.backward(c, ptr(pi_in_), C, /*weights=*/false, critic_ws_,
                        d_action_.data() + c * B * A, D, A);
    {
      // Through a = tanh(u), u = mean + exp(log_std) noise and log pi: dlog pi/du = 2 tanh(u),
      // dlog pi/dlog_std = -1 (direct), the log-std clamp passing gradient inside its bounds.
      const float coef = alpha * inv_b;  // dJ/dlog pi_i
      const float lo = static_cast<float>(config_.sac.log_std_min);
      const float hi = static_cast<float>(config_.sac.log_std_max);
      const float* da = d_action_.data();
      const float* action = ptr(pi_in_) + D;
      const float* head = actor_.output(0, actor_ws_);
      const float* noise = ptr(noise_);
      const float* sd = ptr(std_);
      float* dhead = actor_.output_grad(0, actor_ws_);
      for (int64_t i = 0; i < B; ++i)
        for (int64_t j = 0; j < A; ++j) {
          const float a = action[i * C + j];
          const float d_action = da[i * A + j] + da[B * A + i * A + j];
          const float du = d_action * (1.0f - a * a) + coef * 2.0f * a;
          const float raw = head[i * 2 * A + A + j];
          const float d_log_std = du * sd[i * A + j] * noise[i * A + j] - coef;
          dhead[i * 2 * A + j] = du;
          dhead[i * 2 * A + A + j] = (raw >= lo && raw <= hi) ? d_log_std : 0.0f;
        }
    }
    actor_.parameters().zero_grads();
    actor_.backward(0, obs, C, /*weights=*/true, actor_ws_);
    actor_adam_.step(actor_.parameters().values(), actor_.parameters().grads());
    stats.actor_loss = loss_sum / static_cast<double>(B);
    stats.entropy = -log_prob_sum / static_cast<double>(B);

    // Temperature step, eq. (6): J(alpha) = -mean(exp(log_alpha) (log pi + H_target)), whose
    // derivative with respect to log alpha is J itself.
    if (config_.sac.learn_alpha) {
      double sum = 0.0;
      for (int64_t i = 0; i < B; ++i) sum += log_prob_[i] + config_.sac.target_entropy;
      const float alpha_loss = static_cast<float>(-(alpha * sum) / static_cast<double>(B));
      ptr(log_alpha_.grads())[0] = alpha_loss;
      alpha_adam_.step(log_alpha_.values(), log_alpha_.grads());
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
