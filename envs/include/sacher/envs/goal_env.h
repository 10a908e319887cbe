#pragma once
// The goal-conditioned environment interface (Gymnasium-Robotics GoalEnv, in C++).
//
// An observation has three parts: `observation` (the state the agent sees), `achieved_goal`
// (the goal-space point the state reaches) and `desired_goal`. Networks see
// [observation, desired_goal]. Reward and termination are pure, const, batched functions of
// the reached observation, its achieved goal and a goal, so HER can ask them for relabelled
// goals: the step reward always equals compute_reward for the state the step reached.
// Agents act in [-1, 1]^action_dim; the environment scales and clips.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sacher/core/input_features.h"
#include "sacher/core/rng.h"
#include "sacher/core/samplers.h"

namespace sacher::envs {

/// The figure an env's policies are judged by: the report's headline, Fig. 2's curve, the held-out
/// tables and the statistics over seeds. kCleanSuccess: arrival without any collision (the UAV);
/// kSuccess: arrival; kReturn: the undiscounted episode return (Pendulum, MountainCar).
enum class Headline { kCleanSuccess, kSuccess, kReturn };

/// "clean_success", "success" or "return".
const char* headline_name(Headline headline);

/// The one of three figures that `headline` ranks by.
template <class T>
const T& by_headline(Headline headline, const T& clean_success, const T& success,
                     const T& episode_return) {
  if (headline == Headline::kSuccess) return success;
  if (headline == Headline::kReturn) return episode_return;
  return clean_success;
}

/// Sizes and limits of an environment.
struct EnvSpec {
  std::string id;                               ///< e.g. "uav-landing-v0"
  int obs_dim = 0;                              ///< size of `observation`
  int goal_dim = 0;                             ///< size of achieved and desired goals
  int action_dim = 0;                           ///< agent actions lie in [-1, 1]^action_dim
  int max_steps = 0;                            ///< steps before truncation (or the terminal step)
  std::vector<float> action_scale;              ///< env action = clip(a, -1, 1) * action_scale
  Headline headline = Headline::kCleanSuccess;  ///< what the report ranks policies by
  /// For an env ranked by return: the returns whose first sustained reach on the curve the
  /// report gives in env steps (as "env steps to 80 %" for success), in increasing order.
  std::vector<double> return_milestones;
  /// Whether compute_reward / compute_terminated read `next_obs` beyond the goals (the UAV's
  /// altitude term of eq. 9): a caller that relabels with the goals alone (Gymnasium's
  /// compute_reward(achieved, desired, info)) must then also pass the reached observation.
  bool reward_reads_observation = false;
  /// Where the observation ends with a description of the map (the UAV's random layouts): the
  /// leading columns that hold the vehicle's own state, so that a policy trained on a fixed map
  /// (which saw only those) can fly this env; 0 where the observation is all state.
  int state_dim = 0;
  /// The report's words for this env's tasks, where it has obstacles (empty otherwise): why a
  /// collision can be forced from the start, and what the success headline leaves out.
  std::string forced_collision_cause;
  std::string success_note;
};

/// What the agent sees at one instant.
struct GoalObs {
  std::vector<float> observation;    ///< [obs_dim]
  std::vector<float> achieved_goal;  ///< [goal_dim]
  std::vector<float> desired_goal;   ///< [goal_dim]
};

/// Per-step facts, for metrics (not seen by the agent).
struct StepInfo {
  bool success = false;    ///< the goal is achieved (landing area reached)
  bool collision = false;  ///< the reached state lies inside an obstacle
  double distance = 0.0;   ///< goal-space distance from achieved to desired goal
};

/// The result of one step.
struct StepResult {
  GoalObs obs;  ///< the state reached
  float reward = 0.0f;
  bool terminated = false;  ///< a true terminal: no bootstrapping past it
  bool truncated = false;   ///< a time limit: bootstrapping continues
  StepInfo info;
};

/// A start/goal pair (env-specific numbers: the UAV uses [x0, y0, psi0, gx, gy]).
using Task = std::vector<double>;

/// A circle in the goal plane (an obstacle to draw).
struct Circle {
  double x = 0.0, y = 0.0, r = 0.0;
};

/// What the report draws and the tracking stage needs (Fig. 3 and 4), told by the env.
struct EnvLayout {
  double goal_radius = 0.0;                    ///< success distance in the goal space
  std::optional<std::array<double, 4>> arena;  ///< x_min, x_max, y_min, y_max where tasks are drawn
  std::vector<Circle> obstacles;               ///< obstacles in the goal plane
  /// Seconds per step where path states (GoalEnv::path_state) are a vehicle's flown positions
  /// and yaw that the tracking stage can follow; nullopt where they are not.
  std::optional<double> flight_dt;
};

/// The state of a flown path at one step: x, y, z and yaw (unwrapped) [m, rad].
using PathState = std::array<double, 4>;

/// A controller acting on one raw input row [observation, desired_goal] -> action
/// [action_dim] in agent units; it may keep state (a random stream).
using ControllerFn = std::function<void(const float* obs_goal, float* action)>;

/// A policy that needs no learning, evaluated beside the learned ones so that a reader sees
/// what learning adds (the report's reference rows and the horizontal lines of Fig. 2).
struct ReferenceController {
  std::string name;         ///< e.g. "random", "pursuit"
  std::string description;  ///< one line: what it does
  /// A fresh controller; `seed` seeds its random stream, if it has one.
  std::function<ControllerFn(uint64_t seed)> make;
};

/// Uniform random actions in [-1, 1]^action_dim from core::Rng(seed): chance level in any env.
ReferenceController random_controller(int action_dim);

/// A goal-conditioned environment with pure batched reward and termination.
class GoalEnv {
 public:
  virtual ~GoalEnv() = default;
  virtual const EnvSpec& spec() const = 0;
  /// Seeds the training task stream.
  virtual void seed(uint64_t seed) = 0;
  /// Draws a task from `rng` (the same rules as reset()).
  virtual Task sample_task(core::Rng& rng) const = 0;
  /// Starts an episode with a task drawn from the env's own stream.
  virtual const GoalObs& reset() = 0;
  /// Starts an episode with the given task (evaluation sets, tests).
  virtual const GoalObs& reset(const Task& task) = 0;
  /// Applies `action` ([action_dim], agent units in [-1, 1]); the result refers to the env.
  virtual const StepResult& step(const float* action) = 0;
  /// reward[i] for reaching `next_obs[i]` (with `next_achieved[i]`) when the goal is `goal[i]`.
  /// next_obs: [n, obs_dim], next_achieved, goal: [n, goal_dim], reward: [n].
  virtual void compute_reward(const float* next_obs, const float* next_achieved, const float* goal,
                              int n, float* reward) const = 0;
  /// terminated[i] for the same transition (arrival at goal[i], touchdown, ...).
  virtual void compute_terminated(const float* next_obs, const float* next_achieved,
                                  const float* goal, int n, uint8_t* terminated) const = 0;
  /// Names of the input feature sets this env offers (core/input_features.h), "raw" first.
  virtual std::vector<std::string> input_feature_sets() const { return {"raw"}; }
  /// The feature set `name`; throws Error naming the sets on offer for any other name.
  virtual core::InputFeatures input_features(const std::string& name) const;
  /// Whether every policy collides from this task's start (it begins too close to an obstacle,
  /// heading for it, to turn away); nullopt where the env cannot tell. The share of forced
  /// tasks bounds the clean success (arrival without a collision) a task set allows.
  virtual std::optional<bool> collision_forced(const Task& /*task*/) const { return std::nullopt; }
  /// How tight the task's start is: the steps the env's zero action can be held from it with
  /// a collision still avoidable afterwards, up to `max_steps`; -1 where a collision is forced
  /// from the start (collision_forced); nullopt where the env cannot tell.
  virtual std::optional<int> start_margin(const Task& /*task*/, int /*max_steps*/) const {
    return std::nullopt;
  }
  /// The controllers that need no learning this env offers (random first); the report
  /// evaluates each on the same tasks as the learned policies.
  virtual std::vector<ReferenceController> reference_controllers() const {
    return {random_controller(spec().action_dim)};
  }
  /// The arena, obstacles, goal radius and step time, for the report's figures and tracking.
  virtual EnvLayout layout() const = 0;
  /// The current state (after reset() or step()) as a path records it; zeros where the env has
  /// no such coordinate.
  virtual PathState path_state() const = 0;
  /// The random stream's state, for checkpoints.
  virtual std::string rng_state() const = 0;
  virtual void set_rng_state(const std::string& state) = 0;
};

/// The env's batched reward and termination as the replay samplers take them (HER relabelling);
/// the env must outlive the result.
core::GoalFunctions goal_functions(const GoalEnv& env);

}  // namespace sacher::envs
