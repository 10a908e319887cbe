#include "sacher/core/replay_storage.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::core {

namespace {

bool all_finite(const std::vector<float>& values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

template <class T>
void append(std::vector<T>& to, const T* from, int n) {
  to.insert(to.end(), from, from + n);
}

}  // namespace

void EpisodeData::clear() {
  obs.clear();
  action.clear();
  reward.clear();
  next_obs.clear();
  next_achieved_goal.clear();
  desired_goal.clear();
  terminated.clear();
  truncated.clear();
  rows_per_step = 1;
}

void EpisodeData::add_step(const ReplayDims& dims, const float* step_obs, const float* step_action,
                           float step_reward, const float* step_next_obs,
                           const float* step_next_achieved_goal, const float* step_desired_goal,
                           bool step_terminated, bool step_truncated) {
  append(obs, step_obs, dims.obs_dim);
  append(action, step_action, dims.action_dim);
  reward.push_back(step_reward);
  append(next_obs, step_next_obs, dims.obs_dim);
  append(next_achieved_goal, step_next_achieved_goal, dims.goal_dim);
  append(desired_goal, step_desired_goal, dims.goal_dim);
  terminated.push_back(step_terminated ? 1 : 0);
  truncated.push_back(step_truncated ? 1 : 0);
}

void check_episode_sizes(const ReplayDims& dims, const EpisodeData& e) {
  const int64_t t_len = e.length();
  SACHER_CHECK(t_len > 0, "replay episode: an episode needs at least one step");
  const auto check_size = [t_len](size_t size, int width, const char* name) {
    SACHER_CHECK(static_cast<int64_t>(size) == t_len * width,
                 "replay episode: field " << name << " has " << size << " values, expected "
                                          << t_len << " x " << width);
  };
  check_size(e.obs.size(), dims.obs_dim, "obs");
  check_size(e.action.size(), dims.action_dim, "action");
  check_size(e.next_obs.size(), dims.obs_dim, "next_obs");
  check_size(e.next_achieved_goal.size(), dims.goal_dim, "next_achieved_goal");
  if (static_cast<int>(e.desired_goal.size()) != dims.goal_dim) {
    check_size(e.desired_goal.size(), dims.goal_dim, "desired_goal");
  }
  check_size(e.terminated.size(), 1, "terminated");
  check_size(e.truncated.size(), 1, "truncated");
}

ReplayStorage::ReplayStorage(ReplayDims dims, int64_t capacity)
    : dims_(dims),
      capacity_(capacity),
      next_obs_at_(dims.obs_dim),
      action_at_(2 * dims.obs_dim),
      achieved_at_(2 * dims.obs_dim + dims.action_dim),
      desired_at_(2 * dims.obs_dim + dims.action_dim + dims.goal_dim),
      reward_at_(2 * dims.obs_dim + dims.action_dim + 2 * dims.goal_dim),
      record_width_(reward_at_ + 3) {
  // goal_dim 0: an env without a goal (Pendulum); the uniform sampler stores no goal columns.
  SACHER_CHECK(dims.obs_dim > 0 && dims.goal_dim >= 0 && dims.action_dim > 0,
               "replay storage: obs_dim and action_dim must be > 0, goal_dim >= 0, got obs_dim "
                   << dims.obs_dim << ", goal_dim " << dims.goal_dim << ", action_dim "
                   << dims.action_dim);
  SACHER_CHECK(capacity > 0 && capacity <= INT32_MAX,
               "replay storage: capacity must be in [1, " << INT32_MAX << "], got " << capacity);
}

void ReplayStorage::check_can_sample() const {
  SACHER_CHECK(can_sample(),
               "replay storage: cannot sample before the first complete episode is stored ("
                   << episodes_added_ << " episodes added, none sampleable)");
}

void ReplayStorage::grow_to(int64_t rows) {
  if (rows <= filled_) return;
  // Geometric growth, never beyond the capacity: amortised O(1) per row, no 2x overshoot.
  const int64_t target = std::min(capacity_, std::max(rows, 2 * filled_));
  const auto grow = [target](auto& array, int width) {
    array.reserve(static_cast<size_t>(target) * width);
    array.resize(static_cast<size_t>(target) * width);
  };
  grow(records_, record_width_);
  grow(slot_episode_, 1);
  grow(episode_id_, 1);
  filled_ = target;
}

void ReplayStorage::write_rows(const EpisodeData& e, int first_row, int rows, int64_t slot) {
  const int obs_dim = dims_.obs_dim, goal_dim = dims_.goal_dim, act_dim = dims_.action_dim;
  const bool one_goal = static_cast<int>(e.desired_goal.size()) == goal_dim;
  for (int i = 0; i < rows; ++i) {
    const size_t t = static_cast<size_t>(first_row + i);
    float* r = records_.data() + (slot + i) * record_width_;
    std::copy_n(e.obs.data() + t * obs_dim, obs_dim, r);
    std::copy_n(e.next_obs.data() + t * obs_dim, obs_dim, r + next_obs_at_);
    std::copy_n(e.action.data() + t * act_dim, act_dim, r + action_at_);
    std::copy_n(e.next_achieved_goal.data() + t * goal_dim, goal_dim, r + achieved_at_);
    std::copy_n(e.desired_goal.data() + (one_goal ? 0 : t * goal_dim), goal_dim, r + desired_at_);
    r[reward_at_] = e.reward[t];
    r[reward_at_ + 1] = e.terminated[t] ? 1.0f : 0.0f;
    r[reward_at_ + 2] = e.truncated[t] ? 1.0f : 0.0f;
  }
}

void ReplayStorage::add_episode(const EpisodeData& e) {
  check_episode_sizes(dims_, e);
  const int64_t t_len = e.length();
  SACHER_CHECK(t_len <= capacity_, "replay storage: an episode of "
                                       << t_len << " rows does not fit the capacity of "
                                       << capacity_);
  SACHER_CHECK(e.rows_per_step >= 1 && t_len % e.rows_per_step == 0,
               "replay storage: an episode of " << t_len << " rows cannot hold " << e.rows_per_step
                                                << " rows per step");
  SACHER_CHECK(rows_per_step_ == 0 || e.rows_per_step == rows_per_step_,
               "replay storage: an episode with "
                   << e.rows_per_step << " rows per step cannot join a storage of episodes with "
                   << rows_per_step_ << " (plain and HER-expanded episodes do not mix)");
  SACHER_CHECK(all_finite(e.obs) && all_finite(e.action) && all_finite(e.reward) &&
                   all_finite(e.next_obs) && all_finite(e.next_achieved_goal) &&
                   all_finite(e.desired_goal),
               "replay storage: episode " << episodes_added_ << " holds a NaN or infinite value");

  // Retire the oldest episodes that the new rows would touch, whole. The live region stays
  // [oldest_start_, pos_) on the ring, so it is empty exactly when oldest_start_ == pos_.
  while (live_size_ + t_len > capacity_) {
    const int32_t oldest_length = slot_episode_[oldest_start_].length;
    oldest_start_ = slot_at(oldest_start_, oldest_length);
    live_size_ -= oldest_length;
    --live_episodes_;
  }

  const int64_t start = pos_;
  const int first_part = static_cast<int>(std::min<int64_t>(t_len, capacity_ - start));
  grow_to(start + first_part);
  write_rows(e, 0, first_part, start);
  if (first_part < t_len) write_rows(e, first_part, static_cast<int>(t_len) - first_part, 0);
  for (int i = 0; i < t_len; ++i) {
    const int64_t slot = slot_at(start, i);
    episode_id_[slot] = episodes_added_;
    slot_episode_[slot] = SlotEpisode{static_cast<int32_t>(start), static_cast<int32_t>(t_len)};
  }

  pos_ = slot_at(start, static_cast<int>(t_len));
  live_size_ += t_len;
  ++live_episodes_;
  ++episodes_added_;
  transitions_added_ += t_len;
  rows_per_step_ = e.rows_per_step;
}

}  // namespace sacher::core
