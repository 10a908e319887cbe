#pragma once
// MountainCarContinuous-v0, an exact port of Gymnasium 0.29.1
// `envs/classic_control/continuous_mountain_car.py` (with the 999-step TimeLimit of its
// registration). An underpowered car in a valley must rock back and forth to climb the right hill.
//
// observation = [position, velocity] (float32), no goal (goal_dim 0), action a [1] -> force
// f = clip(a, -1, 1). Per step, from the state (x, v) before it:
//   v' = clip(v + 0.0015 f - 0.0025 cos(3 x), -0.07, 0.07); x' = clip(x + v', -1.2, 0.6);
//   v' = 0 where x' is at the left wall (-1.2) and v' < 0;
//   terminated = x' >= 0.45 and v' >= goal_velocity (0); reward = 100 [terminated] - 0.1 a^2.
// As the reference: the reward squares the RAW action a (not the clipped force), so an action
// beyond [-1, 1] costs more than it pushes; the step computes in double and only then stores the
// state as float32 (the termination test sees the double values), while the start state of
// reset() is kept in double until the first step.
// The reward depends on the action, so there is nothing to relabel: compute_reward and
// compute_terminated throw (goal_dim 0); info.success tells arrival at the goal.
//
// Where the reference is silent: a task is [x0] (velocity 0; sample_task draws x0 ~ U[-0.6,
// -0.4) from core::uniform as Gymnasium's reset does) or [x0, v0], a full state (tests, replays);
// an arrival on the last step is terminated, not also truncated (Gymnasium's TimeLimit sets
// both); info.collision is always false; info.distance is how far x' is short of the goal position
// (0 past it); a non-finite action is refused.
#include <string>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// Parameters of MountainCarContinuous-v0 (the reference exposes goal_velocity only).
struct MountainCarConfig {
  double goal_velocity = 0.0;  ///< the velocity needed at the goal (Gymnasium's `goal_velocity`)
  int max_steps = 999;         ///< truncation (Gymnasium's registered limit)
};

/// Reads an `env` mapping (name: mountain_car): keys goal_velocity, max_steps.
MountainCarConfig load_mountain_car_config(core::Config& node);

/// Gymnasium's MountainCarContinuous-v0.
class MountainCarEnv final : public GoalEnv {
 public:
  explicit MountainCarEnv(MountainCarConfig config = MountainCarConfig());

  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t seed) override { rng_.seed(seed); }
  /// [x0] with x0 ~ U[-0.6, -0.4).
  Task sample_task(core::Rng& rng) const override;
  const GoalObs& reset() override { return reset(sample_task(rng_)); }
  /// Starts from [x0] (velocity 0) or [x0, v0].
  const GoalObs& reset(const Task& task) override;
  const StepResult& step(const float* action) override;
  /// Throws core::Error: the env has no goal (goal_dim 0) to relabel.
  void compute_reward(const float* next_obs, const float* next_achieved, const float* goal, int n,
                      float* reward) const override;
  /// Throws core::Error: the env has no goal (goal_dim 0) to relabel.
  void compute_terminated(const float* next_obs, const float* next_achieved, const float* goal,
                          int n, uint8_t* terminated) const override;
  /// Nothing to draw: no goal radius, arena, obstacles or flight.
  EnvLayout layout() const override { return EnvLayout(); }
  /// [x, sin(3 x) 0.45 + 0.55, 0, 0]: the car on the reference's drawn track.
  PathState path_state() const override;
  std::string rng_state() const override { return core::rng_state(rng_); }
  void set_rng_state(const std::string& state) override { core::set_rng_state(rng_, state); }

  const MountainCarConfig& config() const { return config_; }

 private:
  void observe(GoalObs& obs) const;

  MountainCarConfig config_;
  EnvSpec spec_;
  core::Rng rng_;
  double x_ = 0, v_ = 0;  // float32 values after a step, the drawn double after reset
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
};

}  // namespace sacher::envs
