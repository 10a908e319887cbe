// The update kernels (agents/src/flat_kernels.h) against hand computations and against the plain
// loops whose bits they promise: the fused and blocked kernels must equal, bit for bit, the
// simple forms they replace (torch-free, so this suite builds in seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "flat_kernels.h"

namespace sacher::agents::kernels {
namespace {

std::vector<float> values(int64_t n, float scale, float shift) {
  std::vector<float> out(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i)
    out[i] = scale * std::sin(0.37f * static_cast<float>(i) + shift);  // mixed signs, no pattern
  return out;
}

// The dot product in the order flat_kernels.h fixes: 8 lane sums over the whole blocks of 8,
// added ((0 + 4) + (1 + 5)) + ((2 + 6) + (3 + 7)), then the remaining values in order.
float fixed_order_dot(const float* a, const float* b, int64_t n) {
  float lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const int64_t full = n - n % 8;
  for (int64_t j = 0; j < full; j += 8)
    for (int l = 0; l < 8; ++l) {
      const float product = a[j + l] * b[j + l];
      lane[l] = lane[l] + product;
    }
  float tail = 0.0f;
  for (int64_t j = full; j < n; ++j) {
    const float product = a[j] * b[j];
    tail = tail + product;
  }
  return (((lane[0] + lane[4]) + (lane[1] + lane[5])) +
          ((lane[2] + lane[6]) + (lane[3] + lane[7]))) +
         tail;
}

TEST(Kernels, NarrowForwardIsEachRowsDotProductInTheFixedOrder) {
  // 7 rows: one block of four and three single rows; k = 21: two lane blocks and a tail of 5.
  const int64_t rows = 7, k = 21, n_out = 3, h_stride = 24, out_stride = 5;
  const auto h = values(rows * h_stride, 1.5f, 0.1f);
  const auto w = values(n_out * k, 0.8f, 2.0f);
  const auto b = values(n_out, 0.3f, 4.0f);
  std::vector<float> out(rows * out_stride, -7.0f);
  narrow_forward(h.data(), h_stride, rows, k, w.data(), b.data(), n_out, out.data(), out_stride);
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t o = 0; o < n_out; ++o) {
      const float expected = b[o] + fixed_order_dot(h.data() + r * h_stride, w.data() + o * k, k);
      EXPECT_EQ(out[r * out_stride + o], expected) << "row " << r << " output " << o;
      double exact = b[o];
      for (int64_t j = 0; j < k; ++j)
        exact += static_cast<double>(h[r * h_stride + j]) * w[o * k + j];
      EXPECT_NEAR(out[r * out_stride + o], exact, 1e-5);
    }
  // Columns beyond the outputs are left alone; without a bias the sum starts at zero.
  EXPECT_EQ(out[out_stride - 1], -7.0f);
  narrow_forward(h.data(), h_stride, rows, k, w.data(), nullptr, n_out, out.data(), out_stride);
  EXPECT_EQ(out[2 * out_stride + 1],
            0.0f + fixed_order_dot(h.data() + 2 * h_stride, w.data() + k, k));
}

TEST(Kernels, FusedInputGradientAndReluBackwardEqualTheTwoKernels) {
  const int64_t rows = 6, k = 19, n_out = 2, g_stride = 3;
  const auto g = values(rows * g_stride, 0.9f, 0.5f);
  const auto w = values(n_out * k, 1.1f, 1.3f);
  const auto h_signed = values(rows * k, 1.0f, 0.2f);
  std::vector<float> h(h_signed.size());
  for (size_t i = 0; i < h.size(); ++i) h[i] = h_signed[i] > 0.0f ? h_signed[i] : 0.0f;  // ReLU out

  std::vector<float> two_step(rows * k), two_step_gb(k, 5.0f);
  narrow_input_grad(g.data(), g_stride, rows, n_out, w.data(), k, two_step.data());
  relu_backward(two_step.data(), h.data(), rows, k, two_step_gb.data());
  std::vector<float> fused(rows * k, 3.0f), fused_gb(k, 5.0f);  // both add onto 5
  narrow_input_grad(g.data(), g_stride, rows, n_out, w.data(), k, fused.data(), h.data(),
                    fused_gb.data());
  EXPECT_EQ(fused, two_step);
  EXPECT_EQ(fused_gb, two_step_gb);

  // By hand for one entry: dh = sum_o g[r, o] w[o, j] where h > 0, else 0.
  for (int64_t j = 0; j < k; ++j) {
    const float by_hand =
        h[1 * k + j] > 0.0f ? g[1 * g_stride] * w[j] + g[1 * g_stride + 1] * w[k + j] : 0.0f;
    EXPECT_FLOAT_EQ(fused[1 * k + j], by_hand) << "column " << j;
  }
  // Without a bias gradient the same input gradient.
  std::vector<float> no_gb(rows * k);
  narrow_input_grad(g.data(), g_stride, rows, n_out, w.data(), k, no_gb.data(), h.data(), nullptr);
  EXPECT_EQ(no_gb, two_step);
}

TEST(Kernels, BiasReluAndItsBackwardByHand) {
  std::vector<float> z = {1.0f, -2.0f, 0.5f, -0.25f, 3.0f, -1.0f};  // [2, 3]
  const std::vector<float> b = {0.5f, 1.0f, -1.0f};
  bias_relu(z.data(), b.data(), 2, 3);
  EXPECT_EQ(z, (std::vector<float>{1.5f, 0.0f, 0.0f, 0.25f, 4.0f, 0.0f}));
  std::vector<float> g = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f};
  std::vector<float> gb(3);
  relu_backward(g.data(), z.data(), 2, 3, gb.data());
  EXPECT_EQ(g, (std::vector<float>{1.0f, 0.0f, 0.0f, 4.0f, 5.0f, 0.0f}));
  EXPECT_EQ(gb, (std::vector<float>{5.0f, 5.0f, 0.0f}));
  // Parameter gradients are added into: a second pass doubles them.
  relu_backward(g.data(), z.data(), 2, 3, gb.data());
  EXPECT_EQ(gb, (std::vector<float>{10.0f, 10.0f, 0.0f}));
}

TEST(Kernels, PolyakIsTwoProductsAndASum) {
  const int64_t n = 37;
  auto target = values(n, 2.0f, 0.0f);
  const auto source = values(n, 1.0f, 1.0f);
  const double tau = 0.005;
  const float keep = static_cast<float>(1.0 - tau), tau_f = static_cast<float>(tau);
  std::vector<float> expected(n);
  for (int64_t i = 0; i < n; ++i) {
    const float kept = target[i] * keep, moved = tau_f * source[i];
    expected[i] = kept + moved;
  }
  const auto before = target;
  polyak(target.data(), source.data(), n, keep, tau_f);
  EXPECT_EQ(target, expected);
  for (int64_t i = 0; i < n; ++i)
    EXPECT_NEAR(target[i], (1.0 - tau) * before[i] + tau * source[i], 1e-6);
}

TEST(Kernels, AdamFirstStepByHand) {
  // Step 1 from zero moments: m = 0.1 g, v = 0.001 g^2, bias corrections 0.1 and 0.001, so the
  // step is lr g / (|g| + eps): p moves by lr against the gradient's sign.
  std::vector<float> p = {1.0f, -2.0f, 0.0f}, g = {0.5f, -4.0f, 0.0f}, m(3), v(3);
  const double lr = 1e-3, beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  AdamStep s;
  s.beta1 = static_cast<float>(beta1);
  s.one_minus_beta1 = static_cast<float>(1.0 - beta1);
  s.beta2 = static_cast<float>(beta2);
  s.one_minus_beta2 = static_cast<float>(1.0 - beta2);
  s.sqrt_bias_correction2 = static_cast<float>(std::sqrt(1.0 - beta2));
  s.eps = static_cast<float>(eps);
  s.neg_step_size = static_cast<float>(-lr / (1.0 - beta1));
  adam(p.data(), g.data(), m.data(), v.data(), 3, s);
  EXPECT_NEAR(p[0], 1.0 - lr, 1e-6);
  EXPECT_NEAR(p[1], -2.0 + lr, 1e-6);
  EXPECT_EQ(p[2], 0.0f);  // a zero gradient leaves the value (0 / eps)
  EXPECT_NEAR(m[0], 0.05, 1e-7);
  EXPECT_NEAR(v[1], 0.016, 1e-7);
}

}  // namespace
}  // namespace sacher::agents::kernels
