#pragma once
// Episode-aware replay storage (torch-free), after Stable-Baselines3's HerReplayBuffer.
//
// A ring of `capacity` transition slots filled with whole episodes, each written at the
// ring position where the previous one ended (an episode may wrap around the ring end).
// Live episodes therefore form one contiguous ring region that ends at the write position.
// Writing a new episode over any slot of an old episode makes the whole old episode
// unsampleable (its remaining slots are never read again), so a sample never mixes
// episodes and never sees a partly overwritten one. Sampling is refused until the first
// episode is complete.
//
// Episodes produced by HerRelabeller::expand_episode (the paper's Algorithm 1: each step
// stored with k relabelled copies) are stored as one episode of T * (k + 1) rows; every
// stored row counts against the capacity.
//
// A slot holds one record of 2 obs_dim + action_dim + 2 goal_dim + 3 floats (a sampled row
// is one or two cache lines) and 16 bytes of bookkeeping: 88 MB for 1e6 UAV transitions.
// Memory grows with the slots filled, never beyond the capacity.
//
// save()/load() write and read the whole storage as one binary file (native byte order,
// magic, version, dims, checksum) so a resumed training samples the same batches bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "sacher/core/rng.h"

namespace sacher::core {

/// Fixed sizes of a stored transition.
struct ReplayDims {
  int obs_dim = 0;     ///< size of `observation`
  int goal_dim = 0;    ///< size of achieved and desired goals
  int action_dim = 0;  ///< size of an action
};

/// One finished episode of T steps, row-major; `reward` defines T.
struct EpisodeData {
  std::vector<float> obs;                 ///< [T, obs_dim]
  std::vector<float> action;              ///< [T, action_dim]
  std::vector<float> reward;              ///< [T]
  std::vector<float> next_obs;            ///< [T, obs_dim]
  std::vector<float> next_achieved_goal;  ///< [T, goal_dim]
  std::vector<float> desired_goal;        ///< [T, goal_dim], or [goal_dim] for the whole episode
  std::vector<uint8_t> terminated;        ///< [T], 1 for a true terminal
  std::vector<uint8_t> truncated;         ///< [T], 1 for a time limit (bootstrapping continues)
  /// Stored rows per environment step: 1 for a plain episode, k + 1 for an expansion.
  int rows_per_step = 1;

  /// T, the number of rows.
  int length() const { return static_cast<int>(reward.size()); }
  /// Empties every array (keeping their memory) and sets rows_per_step to 1.
  void clear();
  /// Appends one step; obs, next_obs: [obs_dim], action: [action_dim], next_achieved_goal,
  /// desired_goal: [goal_dim] (desired_goal is stored per step).
  void add_step(const ReplayDims& dims, const float* obs, const float* action, float reward,
                const float* next_obs, const float* next_achieved_goal, const float* desired_goal,
                bool terminated, bool truncated);
};

/// Throws Error unless every array of `episode` has the size its length and `dims` imply.
void check_episode_sizes(const ReplayDims& dims, const EpisodeData& episode);

/// Ring storage of whole episodes with per-slot episode bookkeeping.
class ReplayStorage {
 public:
  static constexpr int64_t kDefaultCapacity = 1000000;

  /// An empty storage of `capacity` transition slots (memory grows as slots are filled).
  explicit ReplayStorage(ReplayDims dims, int64_t capacity = kDefaultCapacity);

  /// Stores a finished episode (checks every array size and that values are finite).
  void add_episode(const EpisodeData& episode);

  const ReplayDims& dims() const { return dims_; }
  int64_t capacity() const { return capacity_; }
  /// Number of sampleable transitions (the rows of live episodes).
  int64_t size() const { return live_size_; }
  /// Number of sampleable (complete, not overwritten) episodes.
  int64_t num_episodes() const { return live_episodes_; }
  /// Episodes ever added (also the id the next episode gets).
  int64_t episodes_added() const { return episodes_added_; }
  /// Rows ever added.
  int64_t transitions_added() const { return transitions_added_; }
  /// Rows per environment step of the stored episodes (0 before the first episode).
  int rows_per_step() const { return rows_per_step_; }
  /// Whether at least one complete episode can be sampled.
  bool can_sample() const { return live_size_ > 0; }

  /// Throws Error unless can_sample() (names the storage state).
  void check_can_sample() const;
  /// The slot of live transition `i` in [0, size()), oldest first.
  int64_t live_slot(int64_t i) const {
    const int64_t slot = oldest_start_ + i;
    return slot < capacity_ ? slot : slot - capacity_;
  }
  /// A live slot drawn uniformly (requires can_sample()).
  int64_t sample_slot(Rng& rng) const {
    return live_slot(static_cast<int64_t>(uniform_index(rng, static_cast<uint64_t>(live_size_))));
  }

  /// Per-slot fields (slot in [0, capacity), filled by a live episode).
  const float* obs(int64_t slot) const { return record(slot); }
  const float* next_obs(int64_t slot) const { return record(slot) + next_obs_at_; }
  const float* action(int64_t slot) const { return record(slot) + action_at_; }
  const float* next_achieved_goal(int64_t slot) const { return record(slot) + achieved_at_; }
  const float* desired_goal(int64_t slot) const { return record(slot) + desired_at_; }
  float reward(int64_t slot) const { return record(slot)[reward_at_]; }
  bool terminated(int64_t slot) const { return record(slot)[reward_at_ + 1] != 0.0f; }
  bool truncated(int64_t slot) const { return record(slot)[reward_at_ + 2] != 0.0f; }
  /// Id of the slot's episode (0 for the first episode added, then counting up).
  int64_t episode_id(int64_t slot) const { return episode_id_[slot]; }
  /// Slot of the first row of the slot's episode.
  int64_t episode_start(int64_t slot) const { return slot_episode_[slot].start; }
  /// Rows of the slot's episode.
  int episode_length(int64_t slot) const { return slot_episode_[slot].length; }
  /// Index of the slot within its episode, in [0, episode_length(slot)).
  int step_index(int64_t slot) const {
    const int64_t step = slot - slot_episode_[slot].start;
    return static_cast<int>(step >= 0 ? step : step + capacity_);
  }
  /// Slot of row `step` of the episode starting at slot `start`.
  int64_t slot_at(int64_t start, int step) const {
    const int64_t slot = start + step;
    return slot < capacity_ ? slot : slot - capacity_;
  }

  /// Starts loading the episode bookkeeping of `slot` into the cache (a hint; changes no result).
  void prefetch_bookkeeping(int64_t slot) const { __builtin_prefetch(slot_episode_.data() + slot); }
  /// Starts loading the transition stored in `slot` (a hint; changes no result).
  void prefetch_transition(int64_t slot) const {
    __builtin_prefetch(record(slot));
    __builtin_prefetch(record(slot) + record_width_ - 1);
  }
  /// Starts loading the next achieved goal of `slot` (a hint; changes no result).
  void prefetch_achieved_goal(int64_t slot) const { __builtin_prefetch(next_achieved_goal(slot)); }

  /// Writes the whole storage to `path` atomically (temp file, fsync, rename).
  void save(const std::string& path) const;
  /// Replaces this storage by the one saved in `path`; throws Error naming the file when it
  /// is missing, not a replay file, of another version, dims or capacity, truncated or
  /// corrupted (checksum). On error this storage is unchanged.
  void load(const std::string& path);

 private:
  // The episode a slot belongs to.
  struct SlotEpisode {
    int32_t start;   // slot of the episode's first row
    int32_t length;  // rows of the episode
  };

  const float* record(int64_t slot) const { return records_.data() + slot * record_width_; }
  void grow_to(int64_t rows);
  void write_rows(const EpisodeData& episode, int first_row, int rows, int64_t slot);
  // Calls f(array, values per slot) for each per-slot array, in file order (save/load).
  template <class Self, class F>
  static void for_each_array(Self& self, F&& f);

  ReplayDims dims_;
  int64_t capacity_ = 0;
  // One record of floats per slot, so that a sampled row is one or two cache lines:
  // [obs | next_obs | action | next_achieved_goal | desired_goal | reward, terminated, truncated]
  int next_obs_at_, action_at_, achieved_at_, desired_at_, reward_at_, record_width_;

  int64_t filled_ = 0;        // slots [0, filled_) have ever been written
  int64_t pos_ = 0;           // next write slot
  int64_t oldest_start_ = 0;  // first slot of the oldest live episode
  int64_t live_size_ = 0;
  int64_t live_episodes_ = 0;
  int64_t episodes_added_ = 0;
  int64_t transitions_added_ = 0;
  int rows_per_step_ = 0;

  std::vector<float> records_;             // [filled, record_width]
  std::vector<SlotEpisode> slot_episode_;  // [filled]
  std::vector<int64_t> episode_id_;        // [filled]
};

}  // namespace sacher::core
