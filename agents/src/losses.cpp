#include "losses.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    dq[i] += e * scale;
  }
  return weight * sum_sq / static_cast<double>(n);
}

void td_target(const core::Batch& batch, float gamma, const float* next_value, float* y, float lo,
               float hi) {
  for (int64_t i = 0; i < batch.size; ++i)
    y[i] = batch.reward[i] + row_discount(batch, i, gamma) * (1.0f - batch.done[i]) * next_value[i];
  if (lo < hi)
    for (int64_t i = 0; i < batch.size; ++i) y[i] = clamp(y[i], lo, hi);
}

void twin_min(const float* q1, const float* q2, int64_t n, float* min_q) {
  for (int64_t i = 0; i < n; ++i) min_q[i] = std::min(q1[i], q2[i]);
}

void twin_min_backward(const float* q1, const float* q2, int64_t n, float d_min, float* dq1,
                       float* dq2) {
  for (int64_t i = 0; i < n; ++i) {
    const float w1 = q1[i] < q2[i] ? 1.0f : (q1[i] > q2[i] ? 0.0f : 0.5f);
    dq1[i] += w1 * d_min;
    dq2[i] += (1.0f - w1) * d_min;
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
      d_head[i * 2 * A + j] += du;
      if (raw >= log_std_min && raw <= log_std_max) d_head[i * 2 * A + A + j] += d_log_std;
    }
}

void StateDependentNoise::Kept::resize(int64_t rows, int64_t dim) {
  const size_t n = static_cast<size_t>(rows * dim);
  mu.resize(n);
  sigma.resize(n);
  x.resize(n);
}

namespace {
// TanhBijector.inverse's clamp of the action, float32's eps inside the bounds (SB3).
constexpr float kActionBound = 1.0f - std::numeric_limits<float>::epsilon();
}  // namespace

void StateDependentNoise::sample(const float* mean, const float* latent, int64_t latent_stride,
                                 const float* std, const float* matrix, int64_t rows, float* action,
                                 int64_t action_stride, float* log_prob, Kept& kept) const {
  // torch.distributions.Normal.log_prob: -(x - mu)^2 / (2 sigma^2) - log sigma - log sqrt(2 pi).
  const float log_sqrt_2pi = static_cast<float>(std::log(std::sqrt(2 * M_PI)));
  const int64_t A = dim, H = latent_dim;
  for (int64_t r = 0; r < rows; ++r) {
    const float* h = latent + r * latent_stride;
    float lp = 0.0f;
    for (int64_t j = 0; j < A; ++j) {
      float noise = 0.0f, variance = 0.0f;  // (h E)_j and (h^2 S^2)_j
      for (int64_t i = 0; i < H; ++i) {
        const float s = std[i * A + j];
        noise += h[i] * matrix[i * A + j];
        variance += (h[i] * h[i]) * (s * s);
      }
      const float mu = clamp(mean[r * A + j], -clip_mean, clip_mean);
      const float a = std::tanh(mu + noise);
      const float sigma = std::sqrt(variance + epsilon);
      const float y = clamp(a, -kActionBound, kActionBound);
      const float x = 0.5f * (std::log1p(y) - std::log1p(-y));  // atanh as SB3 writes it
      const float t = std::tanh(x), d = x - mu;
      lp += -(d * d) / (2.0f * (sigma * sigma)) - std::log(sigma) - log_sqrt_2pi;
      lp -= std::log(1.0f - t * t + epsilon);
      action[r * action_stride + j] = a;
      kept.mu[r * A + j] = mu;
      kept.sigma[r * A + j] = sigma;
      kept.x[r * A + j] = x;
    }
    log_prob[r] = lp;
  }
}

void StateDependentNoise::backward(const float* mean, const float* latent, int64_t latent_stride,
                                   const float* std, const float* matrix, const float* action,
                                   int64_t action_stride, const float* d_action, float d_log_prob,
                                   int64_t rows, const Kept& kept, float* d_mean, float* d_latent,
                                   float* d_log_std) const {
  const int64_t A = dim, H = latent_dim;
  for (int64_t r = 0; r < rows; ++r) {
    const float* h = latent + r * latent_stride;
    float* dh = d_latent + r * H;
    for (int64_t j = 0; j < A; ++j) {
      const int64_t k = r * A + j;
      const float mu = kept.mu[k], sigma = kept.sigma[k], x = kept.x[k];
      const float a = action[r * action_stride + j];
      const float d = x - mu, inv_var = 1.0f / (sigma * sigma);
      const float t = std::tanh(x), sech2 = 1.0f - t * t;
      // log pi's gradients in x (the Gaussian and the tanh correction), mu and sigma.
      const float dx = d_log_prob * (-d * inv_var + 2.0f * t * sech2 / (sech2 + epsilon));
      float dmu = d_log_prob * d * inv_var;
      const float dsigma = d_log_prob * (d * d * inv_var / sigma - 1.0f / sigma);
      // x = atanh(clamp(a)): d atanh(y) / dy = (1 / (1 + y) + 1 / (1 - y)) / 2 inside the clamp.
      const bool inside = a >= -kActionBound && a <= kActionBound;
      const float da =
          d_action[k] + (inside ? dx * 0.5f * (1.0f / (1.0f + a) + 1.0f / (1.0f - a)) : 0.0f);
      const float du = da * (1.0f - a * a);  // u = mu + h E, a = tanh(u)
      dmu += du;
      const float m = mean[k];
      if (m > -clip_mean && m < clip_mean) d_mean[k] += dmu;
      // The noise h E and the variance h^2 S^2, in h and in log_std (dS/dlog_std = S and
      // dE/dlog_std = E, as E = S z).
      const float dvar = dsigma / (2.0f * sigma);
      for (int64_t i = 0; i < H; ++i) {
        const float s = std[i * A + j], e = matrix[i * A + j];
        const float s2 = s * s;
        dh[i] += du * e + dvar * 2.0f * h[i] * s2;
        d_log_std[i * A + j] += h[i] * du * e + dvar * (h[i] * h[i]) * 2.0f * s2;
      }
    }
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
  return weight * sum_sq / static_cast<double>(rows);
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
      dq[k * n + i] += scale * (std::exp(q[k * n + i] - max_q) / exp_sum);
    sum += static_cast<double>(max_q) + std::log(static_cast<double>(exp_sum));
  }
  return weight * sum / static_cast<double>(n);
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
      d_mu[i * dim + j] += d_action[i * dim + j] * (1.0f - a * a);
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
