#include "sacher/core/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sacher/core/check.h"
#include "sacher/core/rng.h"

namespace sacher::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The percentile interval of bootstrap replicates.
Interval percentile_interval(std::vector<double> replicates, double confidence) {
  const double tail = (1.0 - confidence) / 2.0;
  return {quantile(replicates, tail), quantile(std::move(replicates), 1.0 - tail)};
}

void check_options(const BootstrapOptions& o) {
  SACHER_CHECK(o.resamples >= 1, "bootstrap: expected at least one resample, got " << o.resamples);
  SACHER_CHECK(o.confidence > 0 && o.confidence < 1,
               "bootstrap: expected a confidence in (0, 1), got " << o.confidence);
}

// `n` indices drawn uniformly from [0, n) with replacement.
void draw_indices(Rng& rng, size_t n, std::vector<size_t>& out) {
  out.resize(n);
  for (auto& i : out) i = static_cast<size_t>(uniform_index(rng, n));
}

}  // namespace

Interval wilson_interval(double successes, double n, double z) {
  SACHER_CHECK(
      n >= 1 && successes >= 0 && successes <= n,
      "wilson_interval: expected 0 <= successes <= n and n >= 1, got " << successes << " of " << n);
  const double p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double iqm(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t cut = values.size() / 4;  // scipy: int(0.25 * n)
  double sum = 0;
  for (size_t i = cut; i < values.size() - cut; ++i) sum += values[i];
  return sum / static_cast<double>(values.size() - 2 * cut);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, values.size() - 1);
  const double w = position - static_cast<double>(below);
  return values[below] + w * (values[above] - values[below]);
}

Estimate stratified_bootstrap(const std::vector<std::vector<double>>& runs_by_task,
                              const Statistic& statistic, const BootstrapOptions& options) {
  check_options(options);
  std::vector<double> flat;
  for (const auto& task : runs_by_task) flat.insert(flat.end(), task.begin(), task.end());
  Estimate e;
  e.value = statistic(flat);
  if (flat.empty()) {
    e.ci = {kNaN, kNaN};
    return e;
  }
  Rng rng(options.seed);
  std::vector<double> replicates, sample;
  std::vector<size_t> picks;
  replicates.reserve(options.resamples);
  for (int r = 0; r < options.resamples; ++r) {
    sample.clear();
    for (const auto& task : runs_by_task) {
      draw_indices(rng, task.size(), picks);
      for (size_t i : picks) sample.push_back(task[i]);
    }
    replicates.push_back(statistic(sample));
  }
  e.ci = percentile_interval(std::move(replicates), options.confidence);
  return e;
}

Estimate task_bootstrap(const std::vector<std::vector<double>>& scores, const Statistic& statistic,
                        const BootstrapOptions& options) {
  check_options(options);
  const size_t tasks = scores.empty() ? 0 : scores.front().size();
  for (const auto& run : scores)
    SACHER_CHECK(run.size() == tasks, "task_bootstrap: every run needs the same tasks ("
                                          << tasks << "), got " << run.size());
  auto statistic_of = [&](const std::vector<size_t>& picks) {
    std::vector<double> per_run;
    for (const auto& run : scores) {
      double sum = 0;
      for (size_t t : picks) sum += run[t];
      per_run.push_back(sum / static_cast<double>(picks.size()));
    }
    return statistic(per_run);
  };
  Estimate e;
  if (tasks == 0) {
    e.value = kNaN;
    e.ci = {kNaN, kNaN};
    return e;
  }
  std::vector<size_t> all(tasks);
  for (size_t t = 0; t < tasks; ++t) all[t] = t;
  e.value = statistic_of(all);
  Rng rng(options.seed);
  std::vector<double> replicates;
  std::vector<size_t> picks;
  for (int r = 0; r < options.resamples; ++r) {
    draw_indices(rng, tasks, picks);
    replicates.push_back(statistic_of(picks));
  }
  e.ci = percentile_interval(std::move(replicates), options.confidence);
  return e;
}

double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) return kNaN;
  double wins = 0;
  for (double a : x)
    for (double b : y) wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  return wins / static_cast<double>(x.size() * y.size());
}

Estimate probability_of_improvement_ci(const std::vector<double>& x, const std::vector<double>& y,
                                       const BootstrapOptions& options) {
  check_options(options);
  Estimate e;
  e.value = probability_of_improvement(x, y);
  if (x.empty() || y.empty()) {
    e.ci = {kNaN, kNaN};
    return e;
  }
  Rng rng(options.seed);
  std::vector<double> replicates, xs, ys;
  std::vector<size_t> picks;
  for (int r = 0; r < options.resamples; ++r) {
    draw_indices(rng, x.size(), picks);
    xs.clear();
    for (size_t i : picks) xs.push_back(x[i]);
    draw_indices(rng, y.size(), picks);
    ys.clear();
    for (size_t i : picks) ys.push_back(y[i]);
    replicates.push_back(probability_of_improvement(xs, ys));
  }
  e.ci = percentile_interval(std::move(replicates), options.confidence);
  return e;
}

std::vector<ProfilePoint> performance_profile(const std::vector<double>& runs,
                                              const std::vector<double>& taus,
                                              const BootstrapOptions& options) {
  check_options(options);
  auto share_above = [](const std::vector<double>& scores, double tau) {
    double above = 0;
    for (double s : scores) above += s > tau;
    return scores.empty() ? kNaN : above / static_cast<double>(scores.size());
  };
  std::vector<ProfilePoint> profile;
  for (double tau : taus) profile.push_back({tau, {share_above(runs, tau), {kNaN, kNaN}}});
  if (runs.empty()) return profile;
  Rng rng(options.seed);
  std::vector<std::vector<double>> replicates(taus.size());
  std::vector<size_t> picks;
  std::vector<double> sample;
  for (int r = 0; r < options.resamples; ++r) {
    draw_indices(rng, runs.size(), picks);
    sample.clear();
    for (size_t i : picks) sample.push_back(runs[i]);
    for (size_t k = 0; k < taus.size(); ++k) replicates[k].push_back(share_above(sample, taus[k]));
  }
  for (size_t k = 0; k < taus.size(); ++k)
    profile[k].share.ci = percentile_interval(std::move(replicates[k]), options.confidence);
  return profile;
}

std::optional<double> sustained_milestone(const std::vector<double>& steps,
                                          const std::vector<double>& values, double level,
                                          int window) {
  SACHER_CHECK(
      steps.size() == values.size(),
      "sustained_milestone: " << steps.size() << " steps for " << values.size() << " values");
  SACHER_CHECK(window >= 1, "sustained_milestone: expected a window >= 1, got " << window);
  const size_t w = static_cast<size_t>(window);
  double sum = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= w) sum -= values[i - w];
    // Compare the sum with level * w: the mean of five 0.8s is not below 0.8 by rounding.
    if (i + 1 >= w && sum >= level * static_cast<double>(w) - 1e-9) return steps[i];
  }
  return std::nullopt;
}

double sign_test_two_sided(int64_t a, int64_t b) {
  SACHER_CHECK(a >= 0 && b >= 0, "sign_test_two_sided: negative counts " << a << ", " << b);
  const int64_t n = a + b, k = std::min(a, b);
  if (n == 0) return 1.0;
  // P(X <= k) summed in log space: the binomial coefficients of thousands of tasks overflow.
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  double largest = -std::numeric_limits<double>::infinity();
  std::vector<double> logs;
  for (int64_t i = 0; i <= k; ++i) {
    const double l = std::lgamma(static_cast<double>(n) + 1) -
                     std::lgamma(static_cast<double>(i) + 1) -
                     std::lgamma(static_cast<double>(n - i) + 1) + log_half_n;
    logs.push_back(l);
    largest = std::max(largest, l);
  }
  double sum = 0;
  for (double l : logs) sum += std::exp(l - largest);
  return std::min(1.0, 2.0 * std::exp(largest + std::log(sum)));
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  for (double v : p)
    SACHER_CHECK(v >= 0 && v <= 1, "holm_adjust: " << v << " is not a p-value in [0, 1]");
  std::vector<size_t> order(p.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&p](size_t x, size_t y) { return p[x] < p[y]; });
  std::vector<double> adjusted(p.size());
  double running = 0;
  const size_t m = p.size();
  for (size_t rank = 0; rank < m; ++rank) {
    const size_t i = order[rank];
    running = std::max(running, std::min(1.0, p[i] * static_cast<double>(m - rank)));
    adjusted[i] = running;
  }
  return adjusted;
}

}  // namespace sacher::core
