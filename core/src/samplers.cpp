#include "sacher/core/samplers.h"

#include <algorithm>

#include "sacher/core/check.h"

namespace sacher::core {

namespace {

void check_her_setup(const HerConfig& config, const GoalFunctions& functions, const char* who) {
  SACHER_CHECK(config.k >= 0,
               who << ": k (additional goals per transition) must be >= 0, got " << config.k);
  SACHER_CHECK(functions.reward && functions.terminated,
               who << ": GoalFunctions.reward and GoalFunctions.terminated must both be set");
}

void prepare_batch(const ReplayStorage& storage, int batch_size, Batch& batch, const char* who) {
  SACHER_CHECK(batch_size > 0, who << ": batch size must be > 0, got " << batch_size);
  storage.check_can_sample();
  const ReplayDims& d = storage.dims();
  batch.resize(batch_size, d.obs_dim, d.goal_dim, d.action_dim);
}

// A plain loop: for a handful of floats it is several times faster than a memmove call.
inline void copy_floats(const float* from, int n, float* to) {
  for (int i = 0; i < n; ++i) to[i] = from[i];
}

// Copies the observation, next observation and action of `slot` into row `row` of `batch`.
void copy_transition(const ReplayStorage& storage, int64_t slot, int row, Batch& batch) {
  const ReplayDims& d = storage.dims();
  const size_t row_width = static_cast<size_t>(d.obs_dim + d.goal_dim);
  copy_floats(storage.obs(slot), d.obs_dim, batch.obs_goal.data() + row * row_width);
  copy_floats(storage.next_obs(slot), d.obs_dim, batch.next_obs_goal.data() + row * row_width);
  copy_floats(storage.action(slot), d.action_dim,
              batch.action.data() + static_cast<size_t>(row) * d.action_dim);
}

// Writes `goal` into the goal part of both inputs of row `row`.
void copy_goal(const float* goal, int obs_dim, int goal_dim, int row, Batch& batch) {
  const size_t at = static_cast<size_t>(row) * (obs_dim + goal_dim) + obs_dim;
  copy_floats(goal, goal_dim, batch.obs_goal.data() + at);
  copy_floats(goal, goal_dim, batch.next_obs_goal.data() + at);
}

// A uniform value in [0, n) from the high part of bits * n; the low part stays in `bits`
// for the next choice (Lemire's multiply-shift, reused). Two choices from one 64-bit draw
// are uniform up to a relative error of n1 * n2 / 2^64.
inline uint64_t take_index(uint64_t& bits, uint64_t n) {
  const Uint128 product = static_cast<Uint128>(bits) * n;
  bits = static_cast<uint64_t>(product);
  return static_cast<uint64_t>(product >> 64);
}

// The goal step for step t of an episode of `length` steps, from the draw `bits`.
inline int goal_step_from(HerStrategy strategy, int t, int length, uint64_t& bits) {
  switch (strategy) {
    case HerStrategy::kEpisode:
      return static_cast<int>(take_index(bits, static_cast<uint64_t>(length)));
    case HerStrategy::kFuture:
      return t + static_cast<int>(take_index(bits, static_cast<uint64_t>(length - t)));
    case HerStrategy::kFinal:
      return length - 1;
  }
  SACHER_DEMAND(false, "unknown HER strategy " << static_cast<int>(strategy));
  return 0;
}

}  // namespace

HerStrategy parse_her_strategy(const std::string& name) {
  if (name == "episode") return HerStrategy::kEpisode;
  if (name == "future") return HerStrategy::kFuture;
  if (name == "final") return HerStrategy::kFinal;
  SACHER_CHECK(false, "HER strategy must be one of episode, future, final; got '" << name << "'");
}

std::string her_strategy_name(HerStrategy strategy) {
  switch (strategy) {
    case HerStrategy::kEpisode:
      return "episode";
    case HerStrategy::kFuture:
      return "future";
    case HerStrategy::kFinal:
      return "final";
  }
  SACHER_DEMAND(false, "unknown HER strategy " << static_cast<int>(strategy));
  return {};
}

void check_n_step(const NStepConfig& config) {
  SACHER_CHECK(config.n >= 1, "replay.n_step: expected a value >= 1, got " << config.n);
  SACHER_CHECK(0 <= config.gamma && config.gamma <= 1,
               "n-step returns: gamma must lie in [0, 1], got " << config.gamma);
}

void Sampler::write_n_step(const ReplayStorage& storage, const std::vector<uint8_t>& relabelled,
                           const GoalFunctions* functions, Batch& batch) {
  if (n_step_.n == 1) return;
  SACHER_CHECK(storage.rows_per_step() == 1,
               "replay.n_step = " << n_step_.n << ": n-step returns need plain episodes, but the "
                                  << "storage holds HER-expanded ones (her_variant: stored); use "
                                     "her_variant: sampled");
  const ReplayDims& d = storage.dims();
  const int rows = batch.size;
  const size_t row_width = static_cast<size_t>(d.obs_dim + d.goal_dim);
  // The steps each row spans: m_max = min(n, T - t) from its own step on.
  first_step_.resize(rows + 1);
  step_slots_.clear();
  first_step_[0] = 0;
  for (int i = 0; i < rows; ++i) {
    const int64_t slot = slots_[i];
    const int t = storage.step_index(slot);
    const int m_max = std::min(n_step_.n, storage.episode_length(slot) - t);
    const int64_t start = storage.episode_start(slot);
    for (int j = 0; j < m_max; ++j) step_slots_.push_back(storage.slot_at(start, t + j));
    first_step_[i + 1] = static_cast<int>(step_slots_.size());
  }
  // Rewards and terminal flags of relabelled rows' steps for their goal, in one batched call.
  const size_t steps = step_slots_.size();
  step_reward_.resize(steps);
  step_terminated_.resize(steps);
  step_next_obs_.resize(steps * d.obs_dim);
  step_achieved_.resize(steps * d.goal_dim);
  step_goal_.resize(steps * d.goal_dim);
  int n_her = 0;
  her_index_.assign(steps, -1);
  for (int i = 0; i < rows; ++i) {
    if (!relabelled[i]) continue;
    const float* goal = batch.obs_goal.data() + i * row_width + d.obs_dim;
    for (int k = first_step_[i]; k < first_step_[i + 1]; ++k) {
      copy_floats(storage.next_obs(step_slots_[k]), d.obs_dim,
                  step_next_obs_.data() + static_cast<size_t>(n_her) * d.obs_dim);
      copy_floats(storage.next_achieved_goal(step_slots_[k]), d.goal_dim,
                  step_achieved_.data() + static_cast<size_t>(n_her) * d.goal_dim);
      copy_floats(goal, d.goal_dim, step_goal_.data() + static_cast<size_t>(n_her) * d.goal_dim);
      her_index_[k] = n_her++;
    }
  }
  if (n_her > 0) {
    SACHER_DEMAND(functions != nullptr, "relabelled n-step rows need goal functions");
    functions->reward(step_next_obs_.data(), step_achieved_.data(), step_goal_.data(), n_her,
                      step_reward_.data());
    functions->terminated(step_next_obs_.data(), step_achieved_.data(), step_goal_.data(), n_her,
                          step_terminated_.data());
  }
  batch.discount.resize(rows);
  for (int i = 0; i < rows; ++i) {
    double ret = 0.0, discount = 1.0;
    bool done = false;
    int64_t last = slots_[i];
    for (int k = first_step_[i]; k < first_step_[i + 1]; ++k) {
      const int64_t slot = step_slots_[k];
      const bool her = her_index_[k] >= 0;
      const float r = her ? step_reward_[her_index_[k]] : storage.reward(slot);
      done = her ? step_terminated_[her_index_[k]] != 0 : storage.terminated(slot);
      ret += discount * r;
      discount *= n_step_.gamma;
      last = slot;
      if (done) break;
    }
    batch.reward[i] = static_cast<float>(ret);
    batch.done[i] = done ? 1.0f : 0.0f;
    batch.discount[i] = static_cast<float>(discount);
    copy_floats(storage.next_obs(last), d.obs_dim, batch.next_obs_goal.data() + i * row_width);
  }
}

UniformSampler::UniformSampler(NStepConfig n_step) {
  check_n_step(n_step);
  n_step_ = n_step;
}

void UniformSampler::sample(const ReplayStorage& storage, int batch_size, Rng& rng, Batch& batch) {
  prepare_batch(storage, batch_size, batch, "uniform sampler");
  const ReplayDims& d = storage.dims();
  slots_.resize(batch_size);
  // Draw every row first and start its cache loads, then copy: the random reads of a large
  // storage then overlap instead of stalling one after the other.
  for (int i = 0; i < batch_size; ++i) {
    slots_[i] = storage.sample_slot(rng);
    storage.prefetch_transition(slots_[i]);
  }
  for (int i = 0; i < batch_size; ++i) {
    const int64_t slot = slots_[i];
    copy_transition(storage, slot, i, batch);
    copy_goal(storage.desired_goal(slot), d.obs_dim, d.goal_dim, i, batch);
    batch.reward[i] = storage.reward(slot);
    batch.done[i] = storage.terminated(slot) ? 1.0f : 0.0f;
  }
  if (n_step_.n > 1) {
    relabelled_.assign(batch_size, 0);
    write_n_step(storage, relabelled_, nullptr, batch);
  }
}

HerSampler::HerSampler(HerConfig config, GoalFunctions functions, NStepConfig n_step)
    : config_(config), functions_(std::move(functions)) {
  check_her_setup(config_, functions_, "HER sampler");
  check_n_step(n_step);
  n_step_ = n_step;
}

void HerSampler::sample(const ReplayStorage& storage, int batch_size, Rng& rng, Batch& batch) {
  prepare_batch(storage, batch_size, batch, "HER sampler");
  SACHER_CHECK(storage.rows_per_step() == 1,
               "HER sampler: the storage holds HER-expanded episodes ("
                   << storage.rows_per_step()
                   << " rows per step, relabelled already); sample it with the uniform sampler");
  const ReplayDims& d = storage.dims();
  const size_t rows = static_cast<size_t>(batch_size);
  slots_.resize(rows);
  goal_steps_.resize(rows);
  goal_slots_.resize(rows);
  her_rows_.resize(rows);
  scratch_next_obs_.resize(rows * d.obs_dim);
  scratch_achieved_.resize(rows * d.goal_dim);
  scratch_goal_.resize(rows * d.goal_dim);
  scratch_reward_.resize(rows);
  scratch_terminated_.resize(rows);

  // Three passes so that the random reads of a large storage overlap: draw the rows and
  // start loading them; draw the goals and start loading them; copy. Each row takes two
  // 64-bit draws: its slot, then whether to relabel and the goal step.
  for (int i = 0; i < batch_size; ++i) {
    slots_[i] = storage.sample_slot(rng);
    storage.prefetch_bookkeeping(slots_[i]);
    storage.prefetch_transition(slots_[i]);
  }
  const uint64_t choices = static_cast<uint64_t>(config_.k) + 1;
  for (int i = 0; i < batch_size; ++i) {
    const int64_t slot = slots_[i];
    uint64_t bits = rng();
    // Relabel with probability k / (k + 1).
    if (take_index(bits, choices) != 0) {
      const int step = goal_step_from(config_.strategy, storage.step_index(slot),
                                      storage.episode_length(slot), bits);
      goal_steps_[i] = step;
      goal_slots_[i] = storage.slot_at(storage.episode_start(slot), step);
      storage.prefetch_achieved_goal(goal_slots_[i]);
    } else {
      goal_steps_[i] = -1;
    }
  }
  int n_her = 0;
  for (int i = 0; i < batch_size; ++i) {
    const int64_t slot = slots_[i];
    copy_transition(storage, slot, i, batch);
    if (goal_steps_[i] >= 0) {
      const float* goal = storage.next_achieved_goal(goal_slots_[i]);
      copy_goal(goal, d.obs_dim, d.goal_dim, i, batch);
      if (n_step_.n > 1) continue;  // write_n_step computes every relabelled row's rewards
      copy_floats(storage.next_obs(slot), d.obs_dim,
                  scratch_next_obs_.data() + static_cast<size_t>(n_her) * d.obs_dim);
      copy_floats(storage.next_achieved_goal(slot), d.goal_dim,
                  scratch_achieved_.data() + static_cast<size_t>(n_her) * d.goal_dim);
      copy_floats(goal, d.goal_dim, scratch_goal_.data() + static_cast<size_t>(n_her) * d.goal_dim);
      her_rows_[n_her++] = i;
    } else {
      copy_goal(storage.desired_goal(slot), d.obs_dim, d.goal_dim, i, batch);
      batch.reward[i] = storage.reward(slot);
      batch.done[i] = storage.terminated(slot) ? 1.0f : 0.0f;
    }
  }
  if (n_step_.n > 1) {
    relabelled_.resize(rows);
    for (int i = 0; i < batch_size; ++i) relabelled_[i] = goal_steps_[i] >= 0;
    write_n_step(storage, relabelled_, &functions_, batch);
    return;
  }
  if (n_her == 0) return;
  functions_.reward(scratch_next_obs_.data(), scratch_achieved_.data(), scratch_goal_.data(), n_her,
                    scratch_reward_.data());
  functions_.terminated(scratch_next_obs_.data(), scratch_achieved_.data(), scratch_goal_.data(),
                        n_her, scratch_terminated_.data());
  for (int j = 0; j < n_her; ++j) {
    batch.reward[her_rows_[j]] = scratch_reward_[j];
    batch.done[her_rows_[j]] = scratch_terminated_[j] ? 1.0f : 0.0f;
  }
}

HerRelabeller::HerRelabeller(ReplayDims dims, HerConfig config, GoalFunctions functions)
    : dims_(dims), config_(config), functions_(std::move(functions)) {
  check_her_setup(config_, functions_, "HER relabeller");
}

void HerRelabeller::expand_episode(const EpisodeData& episode, Rng& rng, EpisodeData& out) {
  SACHER_CHECK(&episode != &out, "HER relabeller: the output must be another EpisodeData");
  check_episode_sizes(dims_, episode);
  SACHER_CHECK(episode.rows_per_step == 1, "HER relabeller: the episode is an expansion already ("
                                               << episode.rows_per_step << " rows per step)");
  const int t_len = episode.length();
  const int k = config_.k;
  const size_t rows = static_cast<size_t>(t_len) * (k + 1);
  const int obs_dim = dims_.obs_dim, goal_dim = dims_.goal_dim, act_dim = dims_.action_dim;
  const bool one_goal = static_cast<int>(episode.desired_goal.size()) == goal_dim;

  out.obs.resize(rows * obs_dim);
  out.action.resize(rows * act_dim);
  out.reward.resize(rows);
  out.next_obs.resize(rows * obs_dim);
  out.next_achieved_goal.resize(rows * goal_dim);
  out.desired_goal.resize(rows * goal_dim);
  out.terminated.resize(rows);
  out.truncated.resize(rows);
  out.rows_per_step = k + 1;
  goal_steps_.resize(rows);

  // Row `to` of out becomes step `t` of the episode (all but reward and terminated).
  const auto copy_step = [&](int t, size_t to) {
    std::copy_n(episode.obs.data() + static_cast<size_t>(t) * obs_dim, obs_dim,
                out.obs.data() + to * obs_dim);
    std::copy_n(episode.action.data() + static_cast<size_t>(t) * act_dim, act_dim,
                out.action.data() + to * act_dim);
    std::copy_n(episode.next_obs.data() + static_cast<size_t>(t) * obs_dim, obs_dim,
                out.next_obs.data() + to * obs_dim);
    std::copy_n(episode.next_achieved_goal.data() + static_cast<size_t>(t) * goal_dim, goal_dim,
                out.next_achieved_goal.data() + to * goal_dim);
    out.truncated[to] = episode.truncated[t];
  };

  for (int t = 0; t < t_len; ++t) {
    copy_step(t, t);
    const float* goal =
        episode.desired_goal.data() + (one_goal ? 0 : static_cast<size_t>(t) * goal_dim);
    std::copy_n(goal, goal_dim, out.desired_goal.data() + static_cast<size_t>(t) * goal_dim);
    out.reward[t] = episode.reward[t];
    out.terminated[t] = episode.terminated[t];
    goal_steps_[t] = -1;
  }
  for (int t = 0; t < t_len; ++t) {
    for (int j = 0; j < k; ++j) {
      const size_t to = static_cast<size_t>(t_len) + static_cast<size_t>(t) * k + j;
      copy_step(t, to);
      uint64_t bits = rng();
      const int step = goal_step_from(config_.strategy, t, t_len, bits);
      std::copy_n(episode.next_achieved_goal.data() + static_cast<size_t>(step) * goal_dim,
                  goal_dim, out.desired_goal.data() + to * goal_dim);
      goal_steps_[to] = step;
    }
  }
  // One batched call of each goal function for all relabelled rows (they are contiguous).
  const size_t first = static_cast<size_t>(t_len);
  const int n_her = t_len * k;
  if (n_her == 0) return;
  functions_.reward(out.next_obs.data() + first * obs_dim,
                    out.next_achieved_goal.data() + first * goal_dim,
                    out.desired_goal.data() + first * goal_dim, n_her, out.reward.data() + first);
  functions_.terminated(
      out.next_obs.data() + first * obs_dim, out.next_achieved_goal.data() + first * goal_dim,
      out.desired_goal.data() + first * goal_dim, n_her, out.terminated.data() + first);
}

}  // namespace sacher::core
