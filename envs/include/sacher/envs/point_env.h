#pragma once
// A tiny goal environment for fast learning tests: a point in the plane moves by
// step_size * clip(a) per step and must come within goal_radius of a goal. Reward is
// "sparse" (-1 until arrival, 0 on arrival, as the HER paper's tasks) or "dense"
// (minus the distance after the step). Arrival ends the episode; max_steps truncates it.
//
// observation = achieved goal = [x, y], desired goal = [gx, gy], action [2] in [-1, 1].
#include <string>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// Parameters of the point environment.
struct PointConfig {
  double half_width = 1.0;        ///< starts and goals uniform in [-half_width, half_width]^2
  double step_size = 0.1;         ///< displacement per step at |a| = 1
  double goal_radius = 0.1;       ///< arrival distance
  int max_steps = 30;             ///< truncation
  std::string reward = "sparse";  ///< "sparse" or "dense"
};

/// Reads an `env` mapping (name: point).
PointConfig load_point_config(core::Config& node);

/// The point-mass goal environment.
class PointEnv final : public GoalEnv {
 public:
  explicit PointEnv(PointConfig config = PointConfig());

  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t seed) override { rng_.seed(seed); }
  Task sample_task(core::Rng& rng) const override;
  const GoalObs& reset() override { return reset(sample_task(rng_)); }
  const GoalObs& reset(const Task& task) override;
  const StepResult& step(const float* action) override;
  void compute_reward(const float* next_obs, const float* next_achieved, const float* goal, int n,
                      float* reward) const override;
  void compute_terminated(const float* next_obs, const float* next_achieved, const float* goal,
                          int n, uint8_t* terminated) const override;
  /// The goal radius only: no arena file, no obstacles, nothing to fly.
  EnvLayout layout() const override;
  /// [x, y, 0, 0], x and y as observed (float).
  PathState path_state() const override;
  std::string rng_state() const override { return core::rng_state(rng_); }
  void set_rng_state(const std::string& state) override { core::set_rng_state(rng_, state); }

  const PointConfig& config() const { return config_; }

 private:
  PointConfig config_;
  bool sparse_;
  EnvSpec spec_;
  core::Rng rng_;
  double x_ = 0, y_ = 0, gx_ = 0, gy_ = 0;
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
};

}  // namespace sacher::envs
