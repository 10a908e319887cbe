// Kernels of the updates (flat_kernels.h). Built with -fno-math-errno (see
// agents/CMakeLists.txt) so that sqrt vectorises, and -ffp-contract=off so that no build fuses a
// multiply and an add: every build gives the same bits.
#include "flat_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
// An AVX2 build beside the baseline one, picked by the loader from the processor; elementwise
// kernels also get an AVX-512 build (Adam runs twice as fast with it, while GCC's AVX-512 code
// for the dot products is several times slower than its AVX2 code).
#define SACHER_KERNEL __attribute__((target_clones("avx2", "default")))
#define SACHER_ELEMENTWISE_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
#endif
#ifndef SACHER_KERNEL
#define SACHER_KERNEL
#define SACHER_ELEMENTWISE_KERNEL
#endif

namespace sacher::agents::kernels {

namespace {

constexpr int kLanes = 8;
// kLanes floats with lane-wise arithmetic (GCC vector extension): the same operations on every
// build, in AVX registers where there are some.
using Lanes = float __attribute__((vector_size(kLanes * sizeof(float))));

inline Lanes load(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The fixed order in which a dot product's lane sums are added.
inline float lane_sum(Lanes a) {
  return ((a[0] + a[4]) + (a[1] + a[5])) + ((a[2] + a[6]) + (a[3] + a[7]));
}

// sum_{j >= from} a[j] b[j], in order.
inline float tail_dot(const float* a, const float* b, int64_t from, int64_t n) {
  float tail = 0.0f;
  for (int64_t j = from; j < n; ++j) tail += a[j] * b[j];
  return tail;
}

// sum_j a[j] b[j] over n values: kLanes partial sums over the first n - n % kLanes values, then
// the rest in order (a fixed order that vectorises).
inline float dot(const float* a, const float* b, int64_t n) {
  const int64_t full = n - n % kLanes;
  Lanes acc = {};
  for (int64_t j = 0; j < full; j += kLanes) acc += load(a + j) * load(b + j);
  return lane_sum(acc) + tail_dot(a, b, full, n);
}

}  // namespace

SACHER_ELEMENTWISE_KERNEL void bias_relu(float* z, const float* b, int64_t rows, int64_t cols) {
  for (int64_t r = 0; r < rows; ++r) {
    float* row = z + r * cols;
    for (int64_t c = 0; c < cols; ++c) {
      const float v = row[c] + b[c];
      row[c] = v < 0.0f ? 0.0f : v;
    }
  }
}

SACHER_ELEMENTWISE_KERNEL void add_bias(float* z, const float* b, int64_t rows, int64_t cols) {
  for (int64_t r = 0; r < rows; ++r) {
    float* row = z + r * cols;
    for (int64_t c = 0; c < cols; ++c) row[c] += b[c];
  }
}

SACHER_ELEMENTWISE_KERNEL void relu_backward(float* g, const float* h, int64_t rows, int64_t cols,
                                             float* gb) {
  for (int64_t r = 0; r < rows; ++r) {
    float* gr = g + r * cols;
    const float* hr = h + r * cols;
    for (int64_t c = 0; c < cols; ++c) gr[c] = hr[c] > 0.0f ? gr[c] : 0.0f;
    if (gb)
      for (int64_t c = 0; c < cols; ++c) gb[c] += gr[c];
  }
}

SACHER_ELEMENTWISE_KERNEL void tanh_backward(float* g, const float* h, int64_t rows, int64_t cols,
                                             float* gb) {
  for (int64_t r = 0; r < rows; ++r) {
    float* gr = g + r * cols;
    const float* hr = h + r * cols;
    for (int64_t c = 0; c < cols; ++c) gr[c] *= 1.0f - hr[c] * hr[c];
    if (gb)
      for (int64_t c = 0; c < cols; ++c) gb[c] += gr[c];
  }
}

SACHER_ELEMENTWISE_KERNEL void column_sums(const float* g, int64_t rows, int64_t cols, float* gb) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t c = 0; c < cols; ++c) gb[c] += g[r * cols + c];
}

SACHER_KERNEL void narrow_forward(const float* h, int64_t h_stride, int64_t rows, int64_t k,
                                  const float* w, const float* b, int64_t n_out, float* out,
                                  int64_t out_stride) {
  // Four rows at a time: four independent sums in flight instead of one chain of additions;
  // each output is the same dot() as a single row's.
  const int64_t full = k - k % kLanes;
  int64_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    const float* h0 = h + r * h_stride;
    const float* h1 = h0 + h_stride;
    const float* h2 = h1 + h_stride;
    const float* h3 = h2 + h_stride;
    for (int64_t o = 0; o < n_out; ++o) {
      const float* wo = w + o * k;
      Lanes a0 = {}, a1 = {}, a2 = {}, a3 = {};
      for (int64_t j = 0; j < full; j += kLanes) {
        const Lanes wj = load(wo + j);
        a0 += load(h0 + j) * wj;
        a1 += load(h1 + j) * wj;
        a2 += load(h2 + j) * wj;
        a3 += load(h3 + j) * wj;
      }
      const float bias = b ? b[o] : 0.0f;
      out[r * out_stride + o] = bias + (lane_sum(a0) + tail_dot(h0, wo, full, k));
      out[(r + 1) * out_stride + o] = bias + (lane_sum(a1) + tail_dot(h1, wo, full, k));
      out[(r + 2) * out_stride + o] = bias + (lane_sum(a2) + tail_dot(h2, wo, full, k));
      out[(r + 3) * out_stride + o] = bias + (lane_sum(a3) + tail_dot(h3, wo, full, k));
    }
  }
  for (; r < rows; ++r)
    for (int64_t o = 0; o < n_out; ++o)
      out[r * out_stride + o] = (b ? b[o] : 0.0f) + dot(h + r * h_stride, w + o * k, k);
}

SACHER_KERNEL void narrow_weight_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                                      const float* h, int64_t h_stride, int64_t k, float* gw,
                                      float* gb) {
  for (int64_t r = 0; r < rows; ++r) {
    const float* hr = h + r * h_stride;
    for (int64_t o = 0; o < n_out; ++o) {
      const float gro = g[r * g_stride + o];
      if (gb) gb[o] += gro;
      float* gwo = gw + o * k;
      for (int64_t j = 0; j < k; ++j) gwo[j] += gro * hr[j];
    }
  }
}

SACHER_KERNEL void narrow_input_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                                     const float* w, int64_t k, float* dh, const float* relu_out,
                                     float* gb) {
  const int64_t full = k - k % kLanes;
  const Lanes zero = {};
  for (int64_t r = 0; r < rows; ++r) {
    const float* gr = g + r * g_stride;
    const float* hr = relu_out ? relu_out + r * k : nullptr;
    float* dr = dh + r * k;
    for (int64_t j = 0; j < full; j += kLanes) {
      Lanes d = gr[0] * load(w + j);
      for (int64_t o = 1; o < n_out; ++o) d += gr[o] * load(w + o * k + j);
      if (hr) d = load(hr + j) > zero ? d : zero;
      std::memcpy(dr + j, &d, sizeof d);
      if (gb) {
        const Lanes sum = load(gb + j) + d;
        std::memcpy(gb + j, &sum, sizeof sum);
      }
    }
    for (int64_t j = full; j < k; ++j) {
      float d = gr[0] * w[j];
      for (int64_t o = 1; o < n_out; ++o) d += gr[o] * w[o * k + j];
      dr[j] = (!hr || hr[j] > 0.0f) ? d : 0.0f;
      if (gb) gb[j] += dr[j];
    }
  }
}

SACHER_ELEMENTWISE_KERNEL void polyak(float* target, const float* source, int64_t n, float keep,
                                      float tau) {
  for (int64_t i = 0; i < n; ++i) target[i] = target[i] * keep + tau * source[i];
}

SACHER_ELEMENTWISE_KERNEL void adam(float* p, const float* g, float* m, float* v, int64_t n,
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
