#pragma once
// Statistics for comparing algorithms over seeds (Agarwal et al., "Deep RL at the edge of the
// statistical precipice", NeurIPS 2021; formulas as in the `rliable` library):
//   - the interquartile mean (IQM): scipy.stats.trim_mean(x, 0.25), i.e. floor(n / 4) runs cut
//     from each end of the sorted scores, the mean of the rest (4 runs: the middle two);
//   - percentile bootstrap intervals, seeded: stratified over tasks (runs resampled within each
//     task), or over tasks given the runs;
//   - the probability of improvement P(X > Y) = mean over run pairs of 1[x > y] + 0.5 1[x = y]
//     (the Mann-Whitney U statistic over n m), with X and Y resampled independently;
//   - performance profiles: the share of runs above each threshold;
//   - the Wilson interval of a proportion;
//   - sustained milestones: the first step where a trailing moving average reaches a level.
// Every bootstrap draws from core::Rng seeded by the caller, so the numbers repeat.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace sacher::core {

/// A two-sided interval.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// A point estimate with its bootstrap interval.
struct Estimate {
  double value = 0.0;
  Interval ci;
  /// The interval is a point (lo == hi): the resamples could not move the statistic (e.g. all
  /// runs equal, or too few runs for the statistic to take several values).
  bool degenerate() const { return ci.lo == ci.hi; }
};

/// The 95 % Wilson score interval of `successes` out of `n` (n >= 1), in [0, 1].
Interval wilson_interval(double successes, double n, double z = 1.959963984540054);

/// The interquartile mean, scipy.stats.trim_mean(values, 0.25); NaN when empty.
double iqm(std::vector<double> values);
/// The arithmetic mean; NaN when empty.
double mean(const std::vector<double>& values);
/// The q-quantile (q in [0, 1]) with linear interpolation between order statistics
/// (numpy.percentile's default); NaN when empty.
double quantile(std::vector<double> values, double q);

/// A statistic of the scores of one algorithm (all runs of all tasks, flattened).
using Statistic = std::function<double(const std::vector<double>&)>;

/// Bootstrap options: resamples, seed, interval size.
struct BootstrapOptions {
  int resamples = 10000;
  uint64_t seed = 0;
  double confidence = 0.95;
};

/// The statistic of `runs_by_task` (runs_by_task[t] = the runs' scores on task t, flattened
/// in task order) with its stratified percentile bootstrap interval: each resample draws, for
/// every task, as many runs as it has, with replacement, from that task's runs. With one task
/// this is the ordinary bootstrap over runs (seeds).
Estimate stratified_bootstrap(const std::vector<std::vector<double>>& runs_by_task,
                              const Statistic& statistic, const BootstrapOptions& options);

/// The statistic over runs of each run's mean over tasks, with the interval given the runs:
/// each resample draws the tasks (columns of `scores`, scores[run][task]) with replacement,
/// the same draw for every run (they were evaluated on the same tasks).
Estimate task_bootstrap(const std::vector<std::vector<double>>& scores, const Statistic& statistic,
                        const BootstrapOptions& options);

/// P(X > Y) over run pairs: mean of 1[x > y] + 0.5 1[x == y]; NaN when either is empty.
double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y);
/// The same with its bootstrap interval, X and Y resampled independently.
Estimate probability_of_improvement_ci(const std::vector<double>& x, const std::vector<double>& y,
                                       const BootstrapOptions& options);

/// One point of a performance profile: the share of runs with a score > tau, and its band.
struct ProfilePoint {
  double tau = 0.0;
  Estimate share;
};
/// The performance profile of `runs` at each threshold, with bootstrap bands over runs (the
/// same resamples for every threshold).
std::vector<ProfilePoint> performance_profile(const std::vector<double>& runs,
                                              const std::vector<double>& taus,
                                              const BootstrapOptions& options);

/// The first steps[i] (i >= window - 1) at which the trailing mean of values[i - window + 1 .. i]
/// reaches `level`; nullopt when it never does. Only full windows count, so one lucky
/// evaluation is not a milestone.
std::optional<double> sustained_milestone(const std::vector<double>& steps,
                                          const std::vector<double>& values, double level,
                                          int window);

/// The exact two-sided sign test of a paired comparison in which `a` items changed one way and
/// `b` the other (ties dropped): the probability, with each change either way at 1/2, of a
/// split of a + b at least as uneven, min(1, 2 P(X <= min(a, b))), X ~ Binomial(a + b, 1/2);
/// 1 when nothing changed.
double sign_test_two_sided(int64_t a, int64_t b);

/// Holm's step-down adjustment of a family of p-values (the family-wise error controlled at
/// any level): in increasing order, p_(i) * (m - i + 1), made monotone and capped at 1; returned
/// in the input order.
std::vector<double> holm_adjust(const std::vector<double>& p);

}  // namespace sacher::core
