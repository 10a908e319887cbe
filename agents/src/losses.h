#pragma once
// The loss operations of the updates (flat_update.h), each with its value and its gradient, on
// row-major float arrays; private to the library. An update is one block of these calls per
// equation, between the networks' forward and backward passes. Each computes what the autograd
// learner (tests/agents/autograd_learners.cpp) computes, in the same float operations.
//
// One convention: an operation ADDS its gradient into its output arrays (the caller zeroes them
// once per step, so several terms can add into the same gradient in any order) and returns its
// value as a MEAN over the rows, in double.
#include <cstdint>
#include <vector>

#include "sacher/core/replay.h"

namespace sacher::agents::losses {

/// The bootstrap discount of each row: batch.discount[i], or gamma when the batch has none.
inline float row_discount(const core::Batch& batch, int64_t i, float gamma) {
  return batch.discount.empty() ? gamma : batch.discount[i];
}

/// The mean of x [n], summed in double (the updates' statistics).
double mean(const float* x, int64_t n);

/// The loss weight * mean_i (q_i - y_i)^2 over n rows: adds its gradient
/// 2 weight (q_i - y_i) / n into dq_i and returns its value.
double squared_error(const float* q, const float* y, int64_t n, float weight, float* dq);

/// The temporal-difference target y_i = r_i + discount_i (1 - done_i) next_value_i, where
/// discount_i is the batch's per-row discount when it has one (n-step returns), gamma otherwise;
/// clipped to [lo, hi] when lo < hi (the HER paper's target clip).
void td_target(const core::Batch& batch, float gamma, const float* next_value, float* y,
               float lo = 0.0f, float hi = 0.0f);

/// The smaller of two critics' values: min_q_i = min(q1_i, q2_i).
void twin_min(const float* q1, const float* q2, int64_t n, float* min_q);
/// twin_min's backward with torch::min's rule: d_min (the same for every row) goes to the smaller
/// input, split in half on a tie; adds into dq1 and dq2 [n].
void twin_min_backward(const float* q1, const float* q2, int64_t n, float d_min, float* dq1,
                       float* dq2);

/// SAC's squashed Gaussian policy head on rows [mean (dim), raw log std (dim)]: the log std is
/// clamped to [log_std_min, log_std_max], u = mean + exp(log_std) noise, a = tanh(u).
struct SquashedGaussian {
  int64_t dim = 0;
  float log_std_min = 0, log_std_max = 0;

  /// Draws a from the head's rows [rows, 2 dim] and noise [rows, dim]: writes a into action (row
  /// stride action_stride), std = exp(log_std) [rows, dim] for backward and log pi(a) [rows] =
  /// sum_j [-noise^2 / 2 - log_std - log(2 pi) / 2 - 2 (log 2 - u - softplus(-2 u))].
  void sample(const float* head, const float* noise, int64_t rows, float* action,
              int64_t action_stride, float* std, float* log_prob) const;
  /// Back-propagates dJ/da (d_action [rows, dim]) and dJ/dlog pi (d_log_prob, the same for every
  /// row) through a = tanh(u), u = mean + std noise and log pi to the head: writes d_head
  /// [rows, 2 dim]. dlog pi/du = 2 tanh(u), dlog pi/dlog_std = -1 (direct), and the clamp passes
  /// the log std's gradient inside its bounds only; adds into d_head.
  void backward(const float* head, const float* noise, const float* std, const float* action,
                int64_t action_stride, const float* d_action, float d_log_prob, int64_t rows,
                float* d_head) const;
};

/// SAC's gSDE policy head (Raffin et al. 2022; SB3 StateDependentNoiseDistribution as SAC's Actor
/// uses it: full_std, exp, learn_features, tanh-squashed, mean clipped). Per row, from the mean
/// head's output m [dim], the latent features h [latent_dim] (the actor's last hidden layer), the
/// std matrix S = exp(log_std) [latent_dim, dim] and an exploration matrix E = S z [latent_dim,
/// dim] (z ~ N(0, 1)):
///   mu = hardtanh(m, -clip_mean, clip_mean), u = mu + h E, a = tanh(u),
///   sigma_j = sqrt(sum_i h_i^2 S_ij^2 + epsilon),
///   log pi(a) = sum_j [log N(x_j; mu_j, sigma_j) - log(1 - tanh(x_j)^2 + epsilon)], where
///   x = atanh(clamp(a, -1 + float eps, 1 - float eps)): SB3 reads u back from the action
///   (TanhBijector.inverse), so a saturated action stops the log-density's gradient in u.
struct StateDependentNoise {
  int64_t dim = 0, latent_dim = 0;
  float clip_mean = 2.0f;
  float epsilon = 1e-6f;  ///< SB3's epsilon, in the variance and in the tanh correction

  /// What sample() keeps for backward: mu, sigma and x, [rows, dim] each.
  struct Kept {
    std::vector<float> mu, sigma, x;
    void resize(int64_t rows, int64_t dim);
  };

  /// From mean [rows, dim], latent [rows, latent_dim] (row stride latent_stride), std and matrix
  /// [latent_dim, dim]: writes a into action (row stride action_stride) and log pi(a) [rows].
  void sample(const float* mean, const float* latent, int64_t latent_stride, const float* std,
              const float* matrix, int64_t rows, float* action, int64_t action_stride,
              float* log_prob, Kept& kept) const;
  /// Back-propagates dJ/da (d_action [rows, dim]) and dJ/dlog pi (d_log_prob, the same for every
  /// row) through sample()'s function of m, h and log_std (S = exp(log_std), E = S z: both the
  /// noise and the variance depend on log_std): adds into d_mean [rows, dim], d_latent [rows,
  /// latent_dim] and d_log_std [latent_dim, dim]. hardtanh passes the mean's gradient
  /// strictly inside its bounds, the action's clamp inside or on them (torch's rules).
  void backward(const float* mean, const float* latent, int64_t latent_stride, const float* std,
                const float* matrix, const float* action, int64_t action_stride,
                const float* d_action, float d_log_prob, int64_t rows, const Kept& kept,
                float* d_mean, float* d_latent, float* d_log_std) const;
};

/// The temperature loss J(alpha) = -mean_i alpha (log pi_i + target_entropy), eq. (6) with
/// alpha = exp(log alpha): returns its value, which is also its derivative with respect to
/// log alpha.
float temperature_loss(const float* log_prob, int64_t n, float alpha, double target_entropy);

/// The action penalty weight * mean_i sum_j a_ij^2 over the policy's actions a [rows, dim] (row
/// stride action_stride): adds its gradient 2 weight a_ij / rows into d_action [rows, dim] and
/// returns its value.
double action_penalty(const float* action, int64_t action_stride, int64_t rows, int64_t dim,
                      float weight, float* d_action);

/// CQL's penalty weight * mean_i logsumexp_k q[k, i] over q [samples, n] (block k: the values at
/// the k-th sampled action of each row): adds its gradient weight softmax_k(q[., i]) / n into
/// dq[k, i] and returns its value.
double logsumexp_penalty(const float* q, int64_t samples, int64_t n, float weight, float* dq);

/// A deterministic head's action a = tanh(mu) for mu [rows, dim], into action (row stride
/// action_stride).
void squash(const float* mu, int64_t rows, int64_t dim, float* action, int64_t action_stride);
/// squash's backward: adds d_action (1 - a^2) into d_mu; d_action, d_mu: [rows, dim].
void squash_backward(const float* action, int64_t action_stride, const float* d_action,
                     int64_t rows, int64_t dim, float* d_mu);
/// TD3's target policy smoothing: a = clip(tanh(mu) + clip(scale noise, -clip, clip), -1, 1).
void smoothed_action(const float* mu, const float* noise, int64_t rows, int64_t dim, float scale,
                     float clip, float* action, int64_t action_stride);

}  // namespace sacher::agents::losses
