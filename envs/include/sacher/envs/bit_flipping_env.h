#pragma once
// Bit flipping with continuous actions: the task of the HER paper (Andrychowicz et al. 2017,
// sec. 3.1) in the form of stable-baselines3's BitFlippingEnv(continuous=True)
// (`stable_baselines3/common/envs/bit_flipping_env.py`).
//
// observation = achieved goal = the n bits as floats 0/1, desired goal = n target bits; action
// a [n]: bit i flips where a_i > 0 (raw action; a clip would not change its sign). Reward -1
// while the reached bits differ from the goal and 0 on equality, which terminates the episode
// (info.success); max_steps (default n, as SB3) truncates it. Reward and termination are pure
// batched functions of (next_achieved, goal), so HER can relabel; exact float equality of the
// bits, as SB3's `distance > 0`.
//
// Choices where the references differ or are silent:
// - goal: "random" (default) draws a goal uniform over the 2^n bit strings per episode, as the
//   paper does; "ones" fixes it to all ones, as SB3 does.
// - The start is uniform over the 2^n bit strings (both references), redrawn while it equals the
//   goal, so that every episode needs a step of control (SB3 does not redraw, the paper is
//   silent; the chance of a redraw is 2^-n). Bits are drawn one by one, bit 0 first, each as
//   core::Rng's next output's lowest bit; the goal first, then the start.
// - An arrival on the last step is terminated, not also truncated (SB3 sets both).
// - info.distance is the Euclidean distance between the bit vectors (SB3's `distance`).
// - A task is [start bits..., goal bits...] (2n numbers, each 0 or 1).
// - Besides random actions, an "oracle" reference controller flips exactly the differing bits
//   (one step): the best any policy can do.
#include <string>
#include <vector>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// Parameters of the bit-flipping environment.
struct BitFlippingConfig {
  int n_bits = 10;              ///< number of bits n
  int max_steps = 10;           ///< truncation (the reader's default: n_bits)
  std::string goal = "random";  ///< "random" (HER paper) or "ones" (SB3)
};

/// Reads an `env` mapping (name: bit_flipping): keys n_bits, max_steps (default n_bits), goal.
BitFlippingConfig load_bit_flipping_config(core::Config& node);

/// The continuous bit-flipping goal environment.
class BitFlippingEnv final : public GoalEnv {
 public:
  explicit BitFlippingEnv(BitFlippingConfig config = BitFlippingConfig());

  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t seed) override { rng_.seed(seed); }
  /// [start bits..., goal bits...], the start different from the goal.
  Task sample_task(core::Rng& rng) const override;
  const GoalObs& reset() override { return reset(sample_task(rng_)); }
  const GoalObs& reset(const Task& task) override;
  const StepResult& step(const float* action) override;
  /// 0 where next_achieved[i] equals goal[i] bit for bit, -1 elsewhere.
  void compute_reward(const float* next_obs, const float* next_achieved, const float* goal, int n,
                      float* reward) const override;
  /// next_achieved[i] equals goal[i] bit for bit.
  void compute_terminated(const float* next_obs, const float* next_achieved, const float* goal,
                          int n, uint8_t* terminated) const override;
  /// Random actions, then the one-step oracle.
  std::vector<ReferenceController> reference_controllers() const override;
  /// Goal radius 0 (exact equality); no arena, obstacles or flight.
  EnvLayout layout() const override { return EnvLayout(); }
  /// Zeros: the bits have no coordinate to draw.
  PathState path_state() const override { return {0.0, 0.0, 0.0, 0.0}; }
  std::string rng_state() const override { return core::rng_state(rng_); }
  void set_rng_state(const std::string& state) override { core::set_rng_state(rng_, state); }

  const BitFlippingConfig& config() const { return config_; }

 private:
  BitFlippingConfig config_;
  EnvSpec spec_;
  core::Rng rng_;
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
};

}  // namespace sacher::envs
