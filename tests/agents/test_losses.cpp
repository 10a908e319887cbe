// The loss operations of the updates (agents/src/losses.h) against hand computations and finite
// differences. The updates built from them are checked against autograd in
// test_agents_reference.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "losses.h"

namespace sacher::agents::losses {
namespace {

TEST(Losses, SquaredErrorGivesItsMeanAndAddsItsGradient) {
  const std::vector<float> q = {1, 2, 4}, y = {0, 2, 1};
  std::vector<float> dq(3);
  // weight 0.5: J = 1/2 mean (q - y)^2 = 10 / 6, dJ/dq = (q - y) / 3.
  EXPECT_DOUBLE_EQ(squared_error(q.data(), y.data(), 3, 0.5f, dq.data()), 10.0 / 6.0);
  EXPECT_FLOAT_EQ(dq[0], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(dq[1], 0.0f);
  EXPECT_FLOAT_EQ(dq[2], 1.0f);
  // J = mean (q - y)^2 = 10 / 3; its gradient 2 (q - y) / 3 adds to the one already there.
  EXPECT_DOUBLE_EQ(squared_error(q.data(), y.data(), 3, 1.0f, dq.data()), 10.0 / 3.0);
  EXPECT_FLOAT_EQ(dq[2], 3.0f);
}

TEST(Losses, TdTargetUsesThePerRowDiscountWhenTheBatchHasOne) {
  core::Batch batch;
  batch.resize(2, 1, 0, 1);
  batch.reward = {1.0f, 2.0f};
  batch.done = {0.0f, 1.0f};
  const std::vector<float> next_value = {10.0f, 10.0f};
  std::vector<float> y(2);
  td_target(batch, 0.9f, next_value.data(), y.data());
  EXPECT_FLOAT_EQ(y[0], 10.0f);  // 1 + 0.9 * 10
  EXPECT_FLOAT_EQ(y[1], 2.0f);   // terminal: no bootstrap
  batch.discount = {0.5f, 0.25f};
  td_target(batch, 0.9f, next_value.data(), y.data());
  EXPECT_FLOAT_EQ(y[0], 6.0f);  // 1 + 0.5 * 10
  EXPECT_FLOAT_EQ(y[1], 2.0f);
  td_target(batch, 0.9f, next_value.data(), y.data(), 2.5f, 4.0f);  // clipped to [2.5, 4]
  EXPECT_FLOAT_EQ(y[0], 4.0f);
  EXPECT_FLOAT_EQ(y[1], 2.5f);
}

TEST(Losses, TwinMinSendsTheGradientToTheSmallerAndSplitsTies) {
  const std::vector<float> q1 = {1, 3, 2}, q2 = {2, 1, 2};
  std::vector<float> min_q(3), dq1(3), dq2(3);
  twin_min(q1.data(), q2.data(), 3, min_q.data());
  EXPECT_EQ(min_q, (std::vector<float>{1, 1, 2}));
  twin_min_backward(q1.data(), q2.data(), 3, -1.0f, dq1.data(), dq2.data());
  EXPECT_EQ(dq1, (std::vector<float>{-1, 0, -0.5}));
  EXPECT_EQ(dq2, (std::vector<float>{0, -1, -0.5}));
  twin_min_backward(q1.data(), q2.data(), 3, 2.0f, dq1.data(), dq2.data());  // adds
  EXPECT_EQ(dq1, (std::vector<float>{1, 0, 0.5}));
  EXPECT_EQ(dq2, (std::vector<float>{0, 1, 0.5}));
}

// log pi(a) of the squashed Gaussian by its textbook form: log N(u; mean, std) - log(1 - a^2).
double textbook_log_prob(double mean, double log_std, double noise) {
  const double std = std::exp(log_std), u = mean + std * noise, a = std::tanh(u);
  return -0.5 * noise * noise - log_std - 0.5 * std::log(2 * M_PI) - std::log(1 - a * a);
}

TEST(Losses, SquashedGaussianSampleGivesTheTextbookLogProbability) {
  const SquashedGaussian head{2, -5.0f, 2.0f};
  // Row 0 inside the clamp; row 1's second log std (5) clamped to 2.
  const std::vector<float> rows = {0.5f, -0.2f, -1.0f, 0.3f, 0.1f, 1.5f, -2.0f, 5.0f};
  const std::vector<float> noise = {0.3f, -1.2f, 0.7f, 0.05f};
  std::vector<float> action(4), std(4), log_prob(2);
  head.sample(rows.data(), noise.data(), 2, action.data(), 2, std.data(), log_prob.data());
  EXPECT_NEAR(log_prob[0], textbook_log_prob(0.5, -1.0, 0.3) + textbook_log_prob(-0.2, 0.3, -1.2),
              1e-5);
  EXPECT_NEAR(log_prob[1], textbook_log_prob(0.1, -2.0, 0.7) + textbook_log_prob(1.5, 2.0, 0.05),
              1e-5);
  EXPECT_FLOAT_EQ(std[3], std::exp(2.0f));
  EXPECT_FLOAT_EQ(action[1], std::tanh(-0.2f + std::exp(0.3f) * -1.2f));
}

TEST(Losses, SquashedGaussianBackwardMatchesFiniteDifferences) {
  const SquashedGaussian head{2, -3.0f, 1.0f};
  std::vector<float> rows = {0.4f, -0.3f, -0.5f, 0.2f, -0.6f, 0.8f, 1.7f, -4.0f};  // 2 rows
  const std::vector<float> noise = {0.9f, -0.4f, 0.2f, 1.1f};
  const std::vector<float> d_action = {0.3f, -1.1f, 0.6f, 0.25f};  // J = sum d_action a + c log pi
  const float d_log_prob = 0.45f;
  auto loss = [&](const std::vector<float>& r) {
    std::vector<float> a(4), s(4), lp(2);
    head.sample(r.data(), noise.data(), 2, a.data(), 2, s.data(), lp.data());
    double j = d_log_prob * (static_cast<double>(lp[0]) + lp[1]);
    for (int k = 0; k < 4; ++k) j += d_action[k] * static_cast<double>(a[k]);
    return j;
  };
  std::vector<float> a(4), s(4), lp(2), d_head(8);
  head.sample(rows.data(), noise.data(), 2, a.data(), 2, s.data(), lp.data());
  head.backward(rows.data(), noise.data(), s.data(), a.data(), 2, d_action.data(), d_log_prob, 2,
                d_head.data());
  for (int k = 0; k < 8; ++k) {
    std::vector<float> up = rows, down = rows;
    up[k] += 1e-2f;
    down[k] -= 1e-2f;
    const double numeric = (loss(up) - loss(down)) / 2e-2;
    EXPECT_NEAR(d_head[k], numeric, 2e-3 + 1e-2 * std::abs(numeric)) << "head entry " << k;
  }
  // The clamped log stds (1.7 above 1, -4 below -3) pass no gradient.
  EXPECT_EQ(d_head[6], 0.0f);
  EXPECT_EQ(d_head[7], 0.0f);
}

// gSDE's head on one latent row h [2] and two actions, by hand in double as SB3 writes it: mu =
// hardtanh(m, -2, 2), u = mu + h E, a = tanh(u), sigma_j^2 = sum_i h_i^2 S_ij^2 + 1e-6 and
// log pi = sum_j [log N(u_j; mu_j, sigma_j) - log(1 - tanh(u_j)^2 + 1e-6)] (atanh(tanh(u)) = u).
TEST(Losses, StateDependentNoiseGivesSb3sLogProbability) {
  const StateDependentNoise head{2, 2, 2.0f, 1e-6f};
  const double h[2] = {0.5, 1.5}, m[2] = {0.4, 2.5};  // the second mean is clipped to 2
  const double log_std[2][2] = {{-1.0, -0.5}, {0.2, -2.0}}, z[2][2] = {{0.3, -1.1}, {0.8, 0.4}};
  std::vector<float> latent(2), mean(2), std(4), matrix(4);
  for (int i = 0; i < 2; ++i) {
    latent[i] = static_cast<float>(h[i]);
    mean[i] = static_cast<float>(m[i]);
    for (int j = 0; j < 2; ++j) {
      std[i * 2 + j] = std::exp(static_cast<float>(log_std[i][j]));
      matrix[i * 2 + j] = std[i * 2 + j] * static_cast<float>(z[i][j]);
    }
  }
  double expected = 0.0, u[2];
  for (int j = 0; j < 2; ++j) {
    const double mu = std::min(std::max(m[j], -2.0), 2.0);
    double noise = 0.0, variance = 1e-6;
    for (int i = 0; i < 2; ++i) {
      const double s = std::exp(log_std[i][j]);
      noise += h[i] * s * z[i][j];
      variance += h[i] * h[i] * s * s;
    }
    u[j] = mu + noise;
    expected += -(noise * noise) / (2 * variance) - 0.5 * std::log(variance) -
                0.5 * std::log(2 * M_PI) - std::log(1 - std::pow(std::tanh(u[j]), 2) + 1e-6);
  }
  StateDependentNoise::Kept kept;
  kept.resize(1, 2);
  std::vector<float> action(2), log_prob(1);
  head.sample(mean.data(), latent.data(), 2, std.data(), matrix.data(), 1, action.data(), 2,
              log_prob.data(), kept);
  EXPECT_NEAR(log_prob[0], expected, 1e-4 * std::abs(expected));
  EXPECT_NEAR(action[0], std::tanh(u[0]), 1e-6);
  EXPECT_NEAR(action[1], std::tanh(u[1]), 1e-6);
  EXPECT_FLOAT_EQ(kept.mu[1], 2.0f);
  // A saturated action (tanh(u) rounds to 1 in float) is read back as atanh(1 - float eps), as
  // SB3's TanhBijector.inverse does: its log pi stays finite.
  const std::vector<float> far = {1.0f, 0.0f};  // h E = 20 for the first action
  const std::vector<float> big_matrix = {40.0f, 0.0f, 0.0f, 0.0f};
  head.sample(mean.data(), far.data(), 2, std.data(), big_matrix.data(), 1, action.data(), 2,
              log_prob.data(), kept);
  EXPECT_EQ(action[0], 1.0f);
  EXPECT_NEAR(kept.x[0], std::atanh(1.0 - std::numeric_limits<float>::epsilon()), 1e-4);
  EXPECT_TRUE(std::isfinite(log_prob[0]));
}

// Its backward against finite differences of J = sum d_action a + d_log_prob sum log pi, in the
// means, the latent features and log_std (E = exp(log_std) z moves with log_std).
TEST(Losses, StateDependentNoiseBackwardMatchesFiniteDifferences) {
  const StateDependentNoise head{2, 3, 2.0f, 1e-6f};
  const int rows = 2, A = 2, H = 3;
  std::vector<float> mean = {0.4f, -0.7f, 2.3f, 0.1f};  // 2.3: clipped, no gradient
  std::vector<float> latent = {0.5f, 1.2f, 0.0f, 0.9f, 0.3f, 1.6f};
  std::vector<float> log_std = {-1.0f, -0.4f, -0.6f, -1.3f, -0.2f, -0.8f};
  const std::vector<float> z = {0.7f, -1.1f, 0.4f, 0.9f, -0.3f, 1.5f};
  const std::vector<float> d_action = {0.3f, -1.1f, 0.6f, 0.25f};
  const float d_log_prob = 0.45f;
  const auto forward = [&](const std::vector<float>& m, const std::vector<float>& h,
                           const std::vector<float>& ls, std::vector<float>& s,
                           std::vector<float>& e, std::vector<float>& a,
                           StateDependentNoise::Kept& kept) {
    s.resize(H * A);
    e.resize(H * A);
    for (int k = 0; k < H * A; ++k) {
      s[k] = std::exp(ls[k]);
      e[k] = s[k] * z[k];
    }
    kept.resize(rows, A);
    a.resize(rows * A);
    std::vector<float> lp(rows);
    head.sample(m.data(), h.data(), H, s.data(), e.data(), rows, a.data(), A, lp.data(), kept);
    double j = d_log_prob * (static_cast<double>(lp[0]) + lp[1]);
    for (int k = 0; k < rows * A; ++k) j += d_action[k] * static_cast<double>(a[k]);
    return j;
  };
  std::vector<float> s, e, a;
  StateDependentNoise::Kept kept;
  forward(mean, latent, log_std, s, e, a, kept);
  std::vector<float> d_mean(rows * A), d_latent(rows * H), d_log_std(H * A, 0.0f);
  head.backward(mean.data(), latent.data(), H, s.data(), e.data(), a.data(), A, d_action.data(),
                d_log_prob, rows, kept, d_mean.data(), d_latent.data(), d_log_std.data());
  const auto numeric = [&](std::vector<float>& x, int k) {
    const float keep = x[k];
    std::vector<float> s2, e2, a2;
    StateDependentNoise::Kept k2;
    x[k] = keep + 1e-2f;
    const double up = forward(mean, latent, log_std, s2, e2, a2, k2);
    x[k] = keep - 1e-2f;
    const double down = forward(mean, latent, log_std, s2, e2, a2, k2);
    x[k] = keep;
    return (up - down) / 2e-2;
  };
  for (int k = 0; k < rows * A; ++k) {
    const double n = numeric(mean, k);
    EXPECT_NEAR(d_mean[k], n, 2e-3 + 1e-2 * std::abs(n)) << "mean " << k;
  }
  EXPECT_EQ(d_mean[2], 0.0f);
  for (int k = 0; k < rows * H; ++k) {
    const double n = numeric(latent, k);
    EXPECT_NEAR(d_latent[k], n, 2e-3 + 1e-2 * std::abs(n)) << "latent " << k;
  }
  for (int k = 0; k < H * A; ++k) {
    const double n = numeric(log_std, k);
    EXPECT_NEAR(d_log_std[k], n, 2e-3 + 1e-2 * std::abs(n)) << "log_std " << k;
  }
}

TEST(Losses, TemperatureLossIsMinusAlphaTimesTheEntropyGap) {
  const std::vector<float> log_prob = {-1.0f, -3.0f};
  // -(0.5 ((-1 - 2) + (-3 - 2))) / 2 = 2.
  EXPECT_FLOAT_EQ(temperature_loss(log_prob.data(), 2, 0.5f, -2.0), 2.0f);
}

TEST(Losses, SquashAndSmoothedActions) {
  const std::vector<float> mu = {0.0f, 5.0f, -0.3f};
  std::vector<float> action(3), d_mu(3);
  squash(mu.data(), 3, 1, action.data(), 1);
  EXPECT_FLOAT_EQ(action[2], std::tanh(-0.3f));
  const std::vector<float> d_action = {1.0f, 1.0f, 2.0f};
  d_mu[0] = 0.5f;  // squash_backward adds to what is there
  squash_backward(action.data(), 1, d_action.data(), 3, 1, d_mu.data());
  EXPECT_FLOAT_EQ(d_mu[0], 1.5f);
  EXPECT_FLOAT_EQ(d_mu[2], 2.0f * (1.0f - action[2] * action[2]));
  // Noise 10 * 0.2 clipped to 0.5; tanh(5) + 0.2 clipped to 1; -0.3 noise 0.
  const std::vector<float> noise = {10.0f, 1.0f, 0.0f};
  smoothed_action(mu.data(), noise.data(), 3, 1, 0.2f, 0.5f, action.data(), 1);
  EXPECT_FLOAT_EQ(action[0], 0.5f);
  EXPECT_FLOAT_EQ(action[1], 1.0f);
  EXPECT_FLOAT_EQ(action[2], std::tanh(-0.3f));
}

TEST(Losses, ActionPenaltyAddsItsGradient) {
  const std::vector<float> action = {0.5f, -1.0f, 0.0f, 0.25f};  // 2 rows, stride 2
  std::vector<float> d_action = {1.0f, 1.0f, 1.0f, 1.0f};
  // weight 0.3: J = 0.3 (0.25 + 1 + 0 + 0.0625) / 2, dJ/da = 0.3 a (added to what was there).
  EXPECT_NEAR(action_penalty(action.data(), 2, 2, 2, 0.3f, d_action.data()), 0.3 * 1.3125 / 2,
              1e-7);
  EXPECT_FLOAT_EQ(d_action[0], 1.0f + 0.3f * 0.5f);
  EXPECT_FLOAT_EQ(d_action[1], 1.0f - 0.3f);
  EXPECT_FLOAT_EQ(d_action[2], 1.0f);
}

TEST(Losses, LogSumExpPenaltyIsStableAndItsGradientIsTheSoftmax) {
  // Two rows, three samples each, q [3, 2]: row 0 values {1, 2, 3}, row 1 {1000, 1000, 1000}.
  const std::vector<float> q = {1, 1000, 2, 1000, 3, 1000};
  std::vector<float> dq(6);
  // J = weight mean_i logsumexp_k q[k, i], weight 2 over 2 rows: the sum of the two.
  const double value = logsumexp_penalty(q.data(), 3, 2, 2.0f, dq.data());
  const double lse0 = std::log(std::exp(1.0) + std::exp(2.0) + std::exp(3.0));
  EXPECT_NEAR(value, lse0 + 1000.0 + std::log(3.0), 1e-3);
  // dq = weight softmax / n: 2 / 2 * softmax.
  EXPECT_NEAR(dq[4], std::exp(3.0 - lse0), 1e-6);
  EXPECT_NEAR(dq[0], std::exp(1.0 - lse0), 1e-6);
  EXPECT_NEAR(dq[1], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(dq[0] + dq[2] + dq[4], 1.0, 1e-6);
}

}  // namespace
}  // namespace sacher::agents::losses
