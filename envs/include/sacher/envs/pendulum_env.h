#pragma once
// Pendulum-v1, an exact port of Gymnasium 0.29.1 `envs/classic_control/pendulum.py` (with the
// 200-step TimeLimit of its registration). A pendulum swings about a fixed pivot; torque at the
// pivot must swing it up and hold it upright.
//
// observation = [cos theta, sin theta, theta_dot] (float32), no goal (goal_dim 0), action a in
// [-1, 1] -> torque u = 2 clip(a, -1, 1), which equals Gymnasium's clip(2 a, -2, 2).
// Per step, from the state (theta, theta_dot) before it:
//   reward = -(angle_normalize(theta)^2 + 0.1 theta_dot^2 + 0.001 u^2)
//   theta_dot' = clip(theta_dot + (3 g / (2 l) sin theta + 3 / (m l^2) u) dt, -8, 8)
//   theta' = theta + theta_dot' dt   (theta is never wrapped)
// with m = l = 1, dt = 0.05. The episode never terminates; it is truncated after max_steps.
// Computed in double as numpy does (NumPy 1.x promotion: the float32 torque is widened to
// double before any arithmetic; u^2 is rounded to float32, as numpy squares a float32 scalar).
// The reward depends on the action and the state before the step, not on the state reached,
// so there is nothing to relabel: compute_reward and compute_terminated throw.
//
// Where the reference is silent: a task is [theta0, theta_dot0] (Gymnasium's reset draws theta0
// ~ U[-pi, pi), theta_dot0 ~ U[-1, 1) and so does sample_task, from core::uniform); info.success
// and info.collision are always false, info.distance 0; a non-finite action is refused.
#include <string>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// Parameters of Pendulum-v1 (the reference exposes g only).
struct PendulumConfig {
  double g = 10.0;      ///< gravity [m/s^2] (Gymnasium's `g`)
  int max_steps = 200;  ///< truncation (Gymnasium's registered limit)
};

/// Reads an `env` mapping (name: pendulum): keys g, max_steps.
PendulumConfig load_pendulum_config(core::Config& node);

/// Gymnasium's Pendulum-v1.
class PendulumEnv final : public GoalEnv {
 public:
  explicit PendulumEnv(PendulumConfig config = PendulumConfig());

  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t seed) override { rng_.seed(seed); }
  /// [theta0, theta_dot0] with theta0 ~ U[-pi, pi), theta_dot0 ~ U[-1, 1).
  Task sample_task(core::Rng& rng) const override;
  const GoalObs& reset() override { return reset(sample_task(rng_)); }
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
  /// [cos theta, sin theta, 0, theta]: the pendulum tip's position and its angle.
  PathState path_state() const override;
  std::string rng_state() const override { return core::rng_state(rng_); }
  void set_rng_state(const std::string& state) override { core::set_rng_state(rng_, state); }

  const PendulumConfig& config() const { return config_; }
  /// The state (theta unwrapped, theta_dot), in double as the reference keeps it.
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }

 private:
  void observe(GoalObs& obs) const;

  PendulumConfig config_;
  EnvSpec spec_;
  core::Rng rng_;
  double theta_ = 0, theta_dot_ = 0;
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
};

}  // namespace sacher::envs
