#pragma once
// Elementwise and narrow-product kernels of the updates (flat_update.h) (torch-free, row-major
// float arrays). Each has AVX-512, AVX2 and baseline builds chosen at load time; all give the same
// bits (no fused multiply-add, fixed summation order). Parameter gradients (gw, gb) are added
// into, never written: the caller zeroes them once per loss (FlatParameters::zero_grads), so
// several losses can add their gradients; activation gradients (g, dh, out) are written.
#include <cstdint>

namespace sacher::agents::kernels {

/// z[r, c] = max(z[r, c] + b[c], 0); z: [rows, cols], b: [cols].
void bias_relu(float* z, const float* b, int64_t rows, int64_t cols);
/// z[r, c] += b[c]; z: [rows, cols], b: [cols].
void add_bias(float* z, const float* b, int64_t rows, int64_t cols);
/// g[r, c] = h[r, c] > 0 ? g[r, c] : 0 (ReLU backward from its output h); then, when gb is not
/// null, gb[c] += sum_r g[r, c]. g, h: [rows, cols], gb: [cols].
void relu_backward(float* g, const float* h, int64_t rows, int64_t cols, float* gb);
/// g[r, c] *= 1 - h[r, c]^2 (tanh backward from its output h); gb as relu_backward.
void tanh_backward(float* g, const float* h, int64_t rows, int64_t cols, float* gb);

/// gb[c] += sum_r g[r, c]; g: [rows, cols], gb: [cols].
void column_sums(const float* g, int64_t rows, int64_t cols, float* gb);

/// A layer with few outputs: out[r * out_stride + o] = b[o] + sum_j h[r * h_stride + j] w[o, j];
/// h: [rows, k], w: [n_out, k], b: [n_out] (null: no bias).
void narrow_forward(const float* h, int64_t h_stride, int64_t rows, int64_t k, const float* w,
                    const float* b, int64_t n_out, float* out, int64_t out_stride);
/// Its weight and bias gradients: gw[o, j] += sum_r g[r, o] h[r, j], gb[o] += sum_r g[r, o];
/// g: [rows, n_out] with row stride g_stride, h: [rows, k] with row stride h_stride,
/// gw: [n_out, k], gb: [n_out] (null: no bias gradient).
void narrow_weight_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                        const float* h, int64_t h_stride, int64_t k, float* gw, float* gb);
/// Its input gradient: dh[r, j] = sum_o g[r, o] w[o, j]; dh: [rows, k]. With `relu_out` (the
/// ReLU output [rows, k] that dh is the gradient of), also the ReLU backward in the same pass:
/// dh[r, j] = 0 where relu_out[r, j] <= 0, and gb (when not null) += column sums of dh; the same
/// bits as relu_backward on the plain result.
void narrow_input_grad(const float* g, int64_t g_stride, int64_t rows, int64_t n_out,
                       const float* w, int64_t k, float* dh, const float* relu_out = nullptr,
                       float* gb = nullptr);

/// Polyak averaging: target = keep target + tau source (keep = 1 - tau, rounded once to float),
/// two products and a sum in float, over n values.
void polyak(float* target, const float* source, int64_t n, float keep, float tau);

/// The scalars of one Adam step (torch::optim::Adam's, as float).
struct AdamStep {
  float beta1, one_minus_beta1, beta2, one_minus_beta2;
  float sqrt_bias_correction2, eps, neg_step_size;  // neg_step_size = -lr / bias_correction1
};
/// m = beta1 m + (1 - beta1) g; v = beta2 v + (1 - beta2) g g;
/// p = p + neg_step_size m / (sqrt(v) / sqrt_bias_correction2 + eps), over n values.
void adam(float* p, const float* g, float* m, float* v, int64_t n, const AdamStep& s);

}  // namespace sacher::agents::kernels
