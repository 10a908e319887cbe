// Kernels of the updates (flat_kernels.h). Built with -fno-math-errno (see
// agents/CMakeLists.txt) so that sqrt vectorises; results do not depend on it.
#include "flat_kernels.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
// An AVX2 build beside the baseline one, picked by the loader from the processor.
#define SACHER_KERNEL __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef SACHER_KERNEL
#define SACHER_KERNEL
#endif

namespace sacher::agents::kernels {

namespace {

constexpr int kLanes = 8;

// sum_j a[j] b[j] over n values, in kLanes partial sums (a fixed order that vectorises).
inline float dot(const float* a, const float* b, int64_t n) {
  float acc[kLanes] = {0, 0, 0, 0, 0, 0, 0, 0};
  int64_t j = 0;
  for (; j + kLanes <= n; j += kLanes)
    for (int l = 0; l < kLanes; ++l) acc[l] += a[j + l] * b[j + l];
  float tail = 0.0f;
  for (; j < n; ++j) tail += a[j] * b[j];
  return ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7])) + tail;
}

}  // namespace

SACHER_KERNEL void bias_relu(float* z, const float* b, int64_t rows, int64_t cols) {
  for (int64_t r = 0; r < rows; ++r) {
    float* row = z + r * cols;
    for (int64_t c = 0; c < cols; ++c) {
      const float v = row[c] + b[c];
      row[c] = v < 0.0f ? 0.0f : v;
    }
  }
}

SACHER_KERNEL void add_bias(float* z, const float* b, int64_t rows, int64_t cols) {
  for (int64_t r = 0; r < rows; ++r) {
    float* row = z + r * cols;
    for (int64_t c = 0; c < cols; ++c) row[c] += b[c];
  }
}

SACHER_KERNEL void relu_backward(float* g, const float* h, int64_t rows, int64_t cols, float* gb) {
  if (gb) std::fill(gb, gb + cols, 0.0f);
  for (int64_t r = 0; r < rows; ++r) {
    float* gr = g + r * cols;
    const float* hr = h + r * cols;
    for (int64_t c = 0; c < cols; ++c) gr[c] = hr[c] > 0.0f ? gr[c] : 0.0f;
    if (gb)
      for (int64_t c = 0; c < cols; ++c) gb[c] += gr[c];
  }
}

SACHER_KERNEL void tanh_backward(float* g, const float* h, int64_t rows, int64_t cols, float* gb) {
  if (gb) std::fill(gb, gb + cols, 0.0f);
  for (int64_t r = 0; r < rows; ++r) {
    float* gr = g + r * cols;
    const float* hr = h + r * cols;
    for (int64_t c = 0; c < cols; ++c) gr[c] *= 1.0f - hr[c] * hr[c];
    if (gb)
      for (int64_t c = 0; c < cols; ++c) gb[c] += gr[c];
  }
}

SACHER_KERNEL void column_sums(const float* g, int64_t rows, int64_t cols, float* gb) {
  std::fill(gb, gb + cols, 0.0f);
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t c = 0; c < cols; ++c) gb[c] += g[r * cols + c];
}

SACHER_KERNEL void narrow_forward(const float* h, int64_t h_stride, int64_t rows, int64_t k,
                                  const float* w, const float* b, int64_t n_out, float* out,
                                  int64_t out_stride) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < n_out; ++o)
      out[r * out_stride + o] = (b ? b[o] : 0.0f) + dot(h + r * h_stride, w + o * k, k);
}

SACHER_KERNEL void narrow_weight_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                                      const float* h, int64_t h_stride, int64_t k, float* gw,
                                      float* gb) {
  std::fill(gw, gw + n_out * k, 0.0f);
  std::fill(gb, gb + n_out, 0.0f);
  for (int64_t r = 0; r < rows; ++r) {
    const float* hr = h + r * h_stride;
    for (int64_t o = 0; o < n_out; ++o) {
      const float gro = g[r * g_stride + o];
      gb[o] += gro;
      float* gwo = gw + o * k;
      for (int64_t j = 0; j < k; ++j) gwo[j] += gro * hr[j];
    }
  }
}

SACHER_KERNEL void narrow_input_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                                     const float* w, int64_t k, float* dh) {
  for (int64_t r = 0; r < rows; ++r) {
    float* dr = dh + r * k;
    const float g0 = g[r * g_stride];
    for (int64_t j = 0; j < k; ++j) dr[j] = g0 * w[j];
    for (int64_t o = 1; o < n_out; ++o) {
      const float gro = g[r * g_stride + o];
      const float* wo = w + o * k;
      for (int64_t j = 0; j < k; ++j) dr[j] += gro * wo[j];
    }
  }
}

SACHER_KERNEL void adam(float* p, const float* g, float* m, float* v, int64_t n,
                        const AdamStep& s) {
  const AdamStep c = s;  // locals: the loop must not reload them through the reference
  for (int64_t i = 0; i < n; ++i) {
    // exp_avg.mul_(beta1).add_(grad, 1 - beta1); exp_avg_sq.mul_(beta2).addcmul_(grad, grad,
    // 1 - beta2); p.addcdiv_(exp_avg, sqrt(exp_avg_sq) / sqrt(bc2) + eps, -lr / bc1).
    const float mi = m[i] * c.beta1 + c.one_minus_beta1 * g[i];
    const float vi = v[i] * c.beta2 + c.one_minus_beta2 * g[i] * g[i];
    m[i] = mi;
    v[i] = vi;
    p[i] = p[i] + c.neg_step_size * mi / (std::sqrt(vi) / c.sqrt_bias_correction2 + c.eps);
  }
}

}  // namespace sacher::agents::kernels
