#include "losses.h"

#include <algorithm>
#include <cmath>

#include "agent_io.h"

namespace sacher::agents::losses {

namespace {

// torch's softplus with beta 1 and threshold 20.
float softplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

float clamp(float x, float lo, float hi) { return std::min(std::max(x, lo), hi); }

}  // namespace

double mean(const float* x, int64_t n) {
  double sum = 0.0;
  for (int64_t i = 0; i < n; ++i) sum += x[i];
  return sum / static_cast<double>(n);
}

double squared_error(const float* q, const float* y, int64_t n, float weight, float* dq) {
  const float scale = 2.0f * weight / static_cast<float>(n);
  double sum_sq = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    const float e = q[i] - y[i];
    sum_sq += static_cast<double>(e) * e;
    dq[i] = e * scale;
  }
  return sum_sq;
}

void td_target(const core::Batch& batch, float gamma, const float* next_value, float* y) {
  for (int64_t i = 0; i < batch.size; ++i)
    y[i] = batch.reward[i] +
           detail::row_discount(batch, i, gamma) * (1.0f - batch.done[i]) * next_value[i];
}

void twin_min(const float* q1, const float* q2, int64_t n, float* min_q) {
  for (int64_t i = 0; i < n; ++i) min_q[i] = std::min(q1[i], q2[i]);
}

void twin_min_backward(const float* q1, const float* q2, int64_t n, float d_min, float* dq1,
                       float* dq2) {
  for (int64_t i = 0; i < n; ++i) {
    const float w1 = q1[i] < q2[i] ? 1.0f : (q1[i] > q2[i] ? 0.0f : 0.5f);
    dq1[i] = w1 * d_min;
    dq2[i] = (1.0f - w1) * d_min;
  }
}

void SquashedGaussian::sample(const float* head, const float* noise, int64_t rows, float* action,
                              int64_t action_stride, float* std, float* log_prob) const {
  const float half_log_2pi = static_cast<float>(0.5 * std::log(2 * M_PI));
  const float log2 = static_cast<float>(std::log(2.0));
  const int64_t A = dim;
  for (int64_t i = 0; i < rows; ++i) {
    float lp = 0.0f;
    for (int64_t j = 0; j < A; ++j) {
      const float mean = head[i * 2 * A + j];
      const float log_std = clamp(head[i * 2 * A + A + j], log_std_min, log_std_max);
      const float s = std::exp(log_std);
      const float n = noise[i * A + j];
      const float u = mean + s * n;
      std[i * A + j] = s;
      action[i * action_stride + j] = std::tanh(u);
      const float gaussian = -0.5f * (n * n) - log_std - half_log_2pi;
      const float log_det_tanh = 2.0f * (log2 - u - softplus(-2.0f * u));
      lp += gaussian - log_det_tanh;
    }
    log_prob[i] = lp;
  }
}

void SquashedGaussian::backward(const float* head, const float* noise, const float* std,
                                const float* action, int64_t action_stride, const float* d_action,
                                float d_log_prob, int64_t rows, float* d_head) const {
  const int64_t A = dim;
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < A; ++j) {
      const float a = action[i * action_stride + j];
      const float du = d_action[i * A + j] * (1.0f - a * a) + d_log_prob * 2.0f * a;
      const float raw = head[i * 2 * A + A + j];
      const float d_log_std = du * std[i * A + j] * noise[i * A + j] - d_log_prob;
      d_head[i * 2 * A + j] = du;
      d_head[i * 2 * A + A + j] = (raw >= log_std_min && raw <= log_std_max) ? d_log_std : 0.0f;
    }
}

float temperature_loss(const float* log_prob, int64_t n, float alpha, double target_entropy) {
  double sum = 0.0;
  for (int64_t i = 0; i < n; ++i) sum += log_prob[i] + target_entropy;
  return static_cast<float>(-(alpha * sum) / static_cast<double>(n));
}

double action_penalty(const float* action, int64_t action_stride, int64_t rows, int64_t dim,
                      float weight, float* d_action) {
  const float scale = 2.0f * weight / static_cast<float>(rows);
  double sum_sq = 0.0;
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < dim; ++j) {
      const float a = action[i * action_stride + j];
      sum_sq += static_cast<double>(a) * a;
      d_action[i * dim + j] += scale * a;
    }
  return sum_sq;
}

double logsumexp_penalty(const float* q, int64_t samples, int64_t n, float weight, float* dq) {
  const float scale = weight / static_cast<float>(n);
  double sum = 0.0;
  for (int64_t i = 0; i < n; ++i) {
    float max_q = q[i];
    for (int64_t k = 1; k < samples; ++k) max_q = std::max(max_q, q[k * n + i]);
    float exp_sum = 0.0f;
    for (int64_t k = 0; k < samples; ++k) exp_sum += std::exp(q[k * n + i] - max_q);
    for (int64_t k = 0; k < samples; ++k)
      dq[k * n + i] = scale * (std::exp(q[k * n + i] - max_q) / exp_sum);
    sum += static_cast<double>(max_q) + std::log(static_cast<double>(exp_sum));
  }
  return sum;
}

void squash(const float* mu, int64_t rows, int64_t dim, float* action, int64_t action_stride) {
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < dim; ++j) action[i * action_stride + j] = std::tanh(mu[i * dim + j]);
}

void squash_backward(const float* action, int64_t action_stride, const float* d_action,
                     int64_t rows, int64_t dim, float* d_mu) {
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < dim; ++j) {
      const float a = action[i * action_stride + j];
      d_mu[i * dim + j] = d_action[i * dim + j] * (1.0f - a * a);
    }
}

void smoothed_action(const float* mu, const float* noise, int64_t rows, int64_t dim, float scale,
                     float clip, float* action, int64_t action_stride) {
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < dim; ++j) {
      const float eps = clamp(noise[i * dim + j] * scale, -clip, clip);
      action[i * action_stride + j] = clamp(std::tanh(mu[i * dim + j]) + eps, -1.0f, 1.0f);
    }
}

}  // namespace sacher::agents::losses
