#pragma once
// HighwayEnv's parking-v0 with its 2021 semantics, ported exactly (no walls, no parked cars).
//
// Reference: Farama-Foundation/HighwayEnv at c278039df13cc0283d829c097a083a5ae02079cd,
// highway_env/envs/parking_env.py (ParkingEnv, default config), envs/common/abstract.py
// (step, _simulate), envs/common/action.py (ContinuousAction), envs/common/observation.py
// (KinematicsGoalObservation), vehicle/kinematics.py (Vehicle.step, clip_actions, velocity),
// vehicle/objects.py (Landmark), road/lane.py (StraightLane), utils.py (lmap). Replayed
// against episodes recorded from that code (tests/envs/data/reference/highway_env/).
//
// Dynamics. An action a [2] (agent units: [acceleration, steering]) is clipped to [-1, 1] in
// float, as np.clip on the float32 action, then mapped with lmap (computed in double, as NumPy
// 1.x promotes a float32 scalar with Python numbers) to acceleration in [-5, 5] m/s^2 and
// steering delta in [-pi/4, pi/4] rad. The action is set once per policy step and held for
// 15 / 5 = 3 simulation steps of dt = 1/15 s; each does, in this order (Vehicle.step):
//   clip_actions: speed > 40: acc = min(acc, 40 - speed); speed < -40: acc = max(acc, 40 -
//     speed) (sic: the reference's bound for reversing; it persists for the rest of the
//     policy step as the reference's stored action does)
//   beta = atan(tan(delta) / 2)
//   x += speed cos(psi + beta) dt, y += speed sin(psi + beta) dt   (the old speed)
//   psi += speed sin(beta) / (L / 2) dt, L = 5                     (the old speed; no wrap)
//   speed += acc dt
// The ego vehicle starts at [0, 0] with speed 0 and heading start_heading.
//
// Observation = achieved goal = [x / 100, y / 100, vx / 5, vy / 5, cos psi, sin psi] with
// [vx, vy] = speed [cos psi, sin psi] (the reference's velocity ignores beta); no
// normalisation, no clipping. Desired goal = [gx / 100, gy / 100, 0, 0, cos gpsi, sin gpsi]
// (the Landmark at a spot's centre with its lane's heading). The reference computes in
// double; here the state is double and the observation is its float rounding.
//
// Reward = -(|ag - g| . w)^0.5 with w = reward_weights = [1, 0.3, 0, 0, 0.02, 0.02], computed
// in double from the float goal vectors (a pure batched function, so HER relabels as SB3's
// HER example does); success = reward > -success_goal_reward (0.12). The reference's done =
// crashed or success or steps >= duration (100): here success is `terminated` (a true
// terminal), the time limit `truncated` (max_steps, default 100 policy steps); a crash never
// happens (no other vehicles, no obstacles, and the goal Landmark only records a hit).
//
// Tasks: [start_heading, goal_x, goal_y, goal_heading] (rad, m, m, rad). reset() draws them
// as the reference's _create_vehicles does: start heading 2 pi U[0, 1), goal the centre of
// one of the lot's 30 lanes (15 spots of width 4 m and length 8 m on each side of the
// aisle, centres x = -30, -26, ..., 26, y = +14 heading pi/2 and y = -14 heading -pi/2),
// each equally likely; the draws come from core::Rng, not NumPy's stream.
//
// Choices where the reference is silent: action_scale = {5, pi/4}, so that env action =
// clip(a, -1, 1) * action_scale holds in physical units (lmap from [-1, 1] is exactly that
// scaling). The success threshold is on the weighted L1 distance d = |ag - g| . w, not on a
// Euclidean one: info.distance = d and layout().goal_radius = success_goal_reward^2 (0.0144),
// so success is d < goal_radius; in the x-y plane of the goal space that is 1.44 m along x
// (4.8 m along y) with the heading exact. layout() and path_state() use the goal space's
// units, as the report draws desired goals: arena = the lot's extent [-32, 28] x [-18, 18] m
// divided by 100, path_state = [x / 100, y / 100, 0, psi] (x, y as observed, psi unwrapped).
// No flight_dt: the path is a car's, not one the tracking stage can fly.
#include <vector>

#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// Parameters of the parking environment (HighwayEnv's config keys where they exist).
struct ParkingConfig {
  int max_steps = 100;  ///< the reference's `duration`, in policy steps
  std::vector<double> reward_weights = {1.0, 0.3, 0.0, 0.0, 0.02, 0.02};  ///< [6]
  double success_goal_reward = 0.12;  ///< success where reward > -success_goal_reward
};

/// Reads an `env` mapping (name: parking): max_steps, reward_weights, success_goal_reward.
ParkingConfig load_parking_config(core::Config& node);

/// A parking spot: the centre of one lane of the lot and the lane's heading [m, rad].
struct ParkingSpot {
  double x = 0.0, y = 0.0, heading = 0.0;
};

/// The lot's 30 spots in the reference's lanes_list order (the 15 lanes "a"->"b" at y = 14,
/// then the 15 lanes "b"->"c" at y = -14, x ascending).
const std::vector<ParkingSpot>& parking_spots();

/// The ego vehicle's kinematic state [m, m, rad, m/s].
struct ParkingVehicle {
  double x = 0.0, y = 0.0, heading = 0.0, speed = 0.0;
};

/// One simulation step of the reference's Vehicle.step (the header's order) with the stored
/// action; `acceleration` is updated in place by clip_actions as the reference's is.
void parking_vehicle_step(ParkingVehicle& v, double& acceleration, double steering, double dt);

/// The parking-v0 goal environment (2021).
class ParkingEnv final : public GoalEnv {
 public:
  static constexpr int kObsDim = 6;
  static constexpr int kSimulationSteps = 3;       ///< 15 Hz simulation / 5 Hz policy
  static constexpr double kDt = 1.0 / 15.0;        ///< simulation step [s]
  static constexpr double kMaxSpeed = 40.0;        ///< Vehicle.MAX_SPEED [m/s]
  static constexpr double kLength = 5.0;           ///< Vehicle.LENGTH [m]
  static constexpr double kMaxAcceleration = 5.0;  ///< ContinuousAction.ACCELERATION_RANGE

  explicit ParkingEnv(ParkingConfig config = ParkingConfig());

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
  /// Random, and "pursuit": a steer-to-a-point-behind-the-spot controller (no learning).
  std::vector<ReferenceController> reference_controllers() const override;
  EnvLayout layout() const override;
  PathState path_state() const override;
  std::string rng_state() const override { return core::rng_state(rng_); }
  void set_rng_state(const std::string& state) override { core::set_rng_state(rng_, state); }

  const ParkingConfig& config() const { return config_; }
  /// The ego vehicle's current state (double, as simulated).
  const ParkingVehicle& vehicle() const { return vehicle_; }

  /// The weighted L1 goal distance d = |ag - g| . w of one row (double).
  double goal_distance(const float* achieved, const float* goal) const;

 private:
  void observe(GoalObs& o) const;

  ParkingConfig config_;
  EnvSpec spec_;
  core::Rng rng_;
  ParkingVehicle vehicle_;
  double goal_x_ = 0, goal_y_ = 0, goal_heading_ = 0;
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
};

}  // namespace sacher::envs
