#pragma once
// The UAV landing environment of Lee & Moon (ICT Express 2023), Sec. 3.2 and 4:
// kinematics eq. (7), cylindrical obstacles eq. (8), reward eq. (9). Where the paper is
// silent the choices of design/uav-env.md apply; every value is a config key.
//
// observation = [x, y, z, psi (wrapped to [-pi, pi)), psi_dot], achieved goal = [x, y],
// desired goal = [gx, gy], action a in [-1, 1] -> yaw torque tau = tau_max * clip(a).
//
// Layouts: `layout: fixed` (the default) flies the paper's map (`obstacles`); `layout: random`
// draws a map per episode, and the observation and the task then carry it: observation =
// [x, y, z, psi, psi_dot, (ox, oy, r) x obstacle_count_max], task = [x0, y0, psi0, gx, gy,
// (ox, oy, r) x obstacle_count_max], an unused slot with r = 0. So reward and termination stay
// pure functions of the reached observation (HER relabels within the episode's own map), and a
// task replays exactly. With `walls: true` a point outside the arena is a collision as well.
#include <optional>
#include <string>
#include <vector>

#include "sacher/core/angles.h"
#include "sacher/core/config.h"
#include "sacher/envs/goal_env.h"

namespace sacher::envs {

/// A cylinder (eq. 8) in the xy-plane.
struct Obstacle {
  double x = 0.0, y = 0.0, r = 1.0;
};

/// Every parameter of the UAV environment (defaults: paper values and uav-env.md choices).
struct UavConfig {
  double v1 = 2.0;                  ///< forward speed [m/s]
  double v2 = 0.5;                  ///< descent speed [m/s]
  double dt = 0.1;                  ///< sampling time [s]
  double tau_max = 0.5;             ///< yaw torque bound: tau in [-tau_max, tau_max]
  int max_steps = 200;              ///< steps per episode
  double z0 = 10.0;                 ///< start altitude [m]: z reaches 0 exactly at step 200
  double psi_dot0 = 0.0;            ///< start yaw rate [rad/s]
  std::vector<Obstacle> obstacles;  ///< eq. (8): 9 unit cylinders on {5,10,15}^2
  double k1 = 1e-3, k2 = 1e-4, c1 = 10.0, c2 = 0.2;             ///< eq. (9) weights
  double x_min = 0.0, x_max = 20.0, y_min = 0.0, y_max = 20.0;  ///< sampling arena [m]
  double obstacle_clearance = 0.5;  ///< starts/goals closer than r + this to a centre are redrawn
  double min_start_goal_distance = 2.0;  ///< start-goal pairs closer than this are redrawn
  double goal_radius = 1.0;              ///< landing area radius [m]
  std::string success_mode =
      "arrival";                     ///< "arrival" (reach the area, episode ends) or "touchdown"
  bool walls = false;                ///< leaving the arena is a collision (reward penalty c1)
  double wall_margin = 4.0;          ///< with walls: starts and goals lie this far inside [m]
  std::string layout = "fixed";      ///< "fixed": `obstacles`; "random": a map drawn per episode
  int obstacle_count_min = 6;        ///< random layouts: obstacles per map, uniform in [min, max]
  int obstacle_count_max = 12;       ///< (also the observation's obstacle slots)
  double obstacle_radius_min = 0.5;  ///< random layouts: radius uniform in [min, max] [m]
  double obstacle_radius_max = 1.5;
  double obstacle_gap = 1.0;  ///< random layouts: least surface-to-surface gap [m]
  uint64_t layout_seed = 0;   ///< mixed into each map's draw: another seed, other maps
  /// Offer the map-aware reference controllers "planner" and, in arrival mode, "search" and
  /// "search_sensed" (uav_planner.h); unset: with random layouts only, so the fixed map's
  /// reports keep their reference rows.
  std::optional<bool> planner_reference;
  int sensed_obstacles = 3;   ///< k of the "sensed_nearest" feature set
  int rays = 16;              ///< rays of the "range_sensor" feature set, evenly round the body
  double sensor_range = 5.0;  ///< range of both sensed feature sets [m]

  UavConfig();
  bool random_layout() const { return layout == "random"; }
  bool offers_planner() const { return planner_reference.value_or(random_layout()); }
  /// Obstacle slots in the observation and the task: obstacle_count_max, or 0 (fixed layout).
  int layout_slots() const { return random_layout() ? obstacle_count_max : 0; }
};

/// Whether (x, y) lies outside the config's arena shrunk by `margin` on every side.
bool outside_arena(const UavConfig& config, double x, double y, double margin = 0.0);

/// The obstacles and walls one episode flies among, and what counts as a collision there.
struct UavMap {
  std::vector<Obstacle> obstacles;
  bool walls = false;
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  /// Inside an obstacle (eq. 8 set: d^2 - r^2 <= 0), or outside the arena with walls.
  bool collides(double x, double y) const;
};

/// The map of a task: the config's obstacles (fixed layout) or the task's own (random), with
/// the config's arena and walls. Throws Error naming the expected size for a task of any other.
UavMap uav_map(const UavConfig& config, const Task& task);

/// A random layout as the env draws one: obstacle_count_min..max circles with centres uniform in
/// the arena and radii uniform in [radius_min, radius_max], each at least obstacle_gap from the
/// others' surfaces (a candidate that is not is redrawn, up to 1000 times, then dropped), all
/// values rounded to float so that the observation carries them exactly.
std::vector<Obstacle> draw_uav_layout(const UavConfig& config, core::Rng& rng);

/// The UAV's state in eq. (7): position, altitude, yaw (unwrapped) and yaw rate.
struct UavState {
  double x = 0.0, y = 0.0, z = 0.0, psi = 0.0, psi_dot = 0.0;
};

/// One step of eq. (7), explicit Euler with every right-hand side at time t, for the yaw
/// torque `tau` [rad/s^2] (not clipped): x += v1 cos(psi) dt, y += v1 sin(psi) dt,
/// z -= v2 dt, psi += psi_dot dt, psi_dot += tau dt. The one copy of the kinematics: the
/// env, the forced-collision search, the benchmark and the tracking tests all step with it.
UavState uav_kinematics_step(const UavConfig& config, UavState state, double tau);

/// Reads an `env` mapping (name: uav) into a UavConfig; rules name the key on error.
UavConfig load_uav_config(core::Config& node);

/// The UAV landing environment.
class UavEnv final : public GoalEnv {
 public:
  static constexpr int kStateDim = 5;  ///< x, y, z, psi, psi_dot: the observation before the map

  explicit UavEnv(UavConfig config = UavConfig());

  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t seed) override;
  Task sample_task(core::Rng& rng) const override;
  const GoalObs& reset() override;
  const GoalObs& reset(const Task& task) override;
  const StepResult& step(const float* action) override;
  void compute_reward(const float* next_obs, const float* next_achieved, const float* goal, int n,
                      float* reward) const override;
  void compute_terminated(const float* next_obs, const float* next_achieved, const float* goal,
                          int n, uint8_t* terminated) const override;
  /// "raw"; "goal_relative": cos e, sin e (e = bearing to the goal minus heading), distance,
  /// altitude, yaw rate, position scaled to [-1, 1], cos psi, sin psi; "goal_obstacle" and
  /// "goal_obstacles2": the same plus the centre of the nearest (two nearest) obstacles in the
  /// body frame (forward, left). Distances are divided by the arena's half size L (10 m by
  /// default), obstacle offsets by L / 2, the altitude by z0. Sensed sets (no map: what
  /// sensors on the vehicle see within sensor_range R): "sensed_nearest": goal_relative plus,
  /// for each of the k = sensed_obstacles nearest obstacles by surface distance within R,
  /// cos b, sin b (b: bearing of its centre in the body frame), surface distance / R, radius /
  /// (L / 2), nearest first, an unseen slot [0, 0, 1, 0]; "range_sensor": goal_relative plus
  /// `rays` ranges / R (ray j at heading + 2 pi j / rays; an obstacle or, with walls, the
  /// arena's edge; 1 where nothing lies within R, 0 from inside an obstacle).
  std::vector<std::string> input_feature_sets() const override;
  core::InputFeatures input_features(const std::string& name) const override;
  /// True where uav_clear_start finds no clear path (a collision within 4 s is forced) on the
  /// task's map, or, with a random layout, where no collision-free path joins start and goal
  /// (goal_reachable: an unsolvable task). Every fixed-map goal is reachable (tests/envs).
  std::optional<bool> collision_forced(const Task& task) const override;
  /// uav_start_margin: the start heading held with zero torque.
  std::optional<int> start_margin(const Task& task, int max_steps) const override;
  /// "random" (uniform torque), "straight" (zero torque: the start heading held) and
  /// "pursuit": tau = kp * e - kd * psi_dot with kp = kd = 1, e the bearing to the goal minus
  /// the heading wrapped to [-pi, pi), clipped to +-tau_max; it ignores the obstacles. With
  /// planner_reference, "planner" (map-aware): plan_flight_path on the episode's map when the
  /// episode starts, flown by WaypointPursuit (a straight line to the goal where none exists),
  /// and in arrival mode "search" (map- and model-aware): search_flight's torque sequence,
  /// found when the episode starts and flown open loop (the planner where it finds none), and
  /// "search_sensed": search_flight on the obstacles within sensor_range only, made again from
  /// the state reached whenever the obstacles in sight change.
  std::vector<ReferenceController> reference_controllers() const override;
  /// Arena, obstacles (the current episode's with a random layout), goal radius; the paths are
  /// flights with dt seconds per step.
  EnvLayout layout() const override;
  /// [x, y, z] as observed (float) and the unwrapped yaw.
  PathState path_state() const override;
  std::string rng_state() const override;
  void set_rng_state(const std::string& state) override;

  const UavConfig& config() const { return config_; }
  /// Whether the xy point collides in the current episode's map (an obstacle, or a wall).
  bool in_collision(double x, double y) const { return map_.collides(x, y); }
  /// The current episode's map.
  const UavMap& map() const { return map_; }
  /// The unwrapped yaw of the current state [rad] (the observation wraps it).
  double psi_unwrapped() const { return state_.psi; }

 private:
  void write_obs(GoalObs& obs) const;

  /// Calls f(x, y, r) for each obstacle of the map an observation row flies in: the config's
  /// (fixed layout) or the row's own slots (random).
  template <class F>
  void for_each_obstacle(const float* obs_row, F f) const {
    if (!config_.random_layout()) {
      for (const auto& o : config_.obstacles) f(o.x, o.y, o.r);
      return;
    }
    for (int k = 0; k < config_.obstacle_count_max; ++k) {
      const float* slot = obs_row + kStateDim + 3 * k;
      if (slot[2] > 0.0f) f(slot[0], slot[1], slot[2]);
    }
  }

  UavConfig config_;
  UavMap map_;  // the current episode's (the config's for a fixed layout)
  EnvSpec spec_;
  core::Rng rng_;
  bool arrival_mode_;
  UavState state_;  // in double, eq. (7)
  double gx_ = 0, gy_ = 0;
  int t_ = 0;
  bool done_ = true;
  GoalObs obs_;
  StepResult result_;
  const GoalObs* current_ = &obs_;  // the observation of the current state (obs_ or result_.obs)
};

/// A yaw-torque sequence (agent units, one per step) that keeps the UAV out of every obstacle
/// (and inside the walls) of the task's map for `horizon_steps` from the task's start, or nullopt
/// if none exists: the yaw rate starts at `psi_dot0` and changes by at most tau_max * dt per step,
/// so a UAV that starts close to an obstacle and heads for it cannot turn away in time. Searched
/// depth first over actions +1, -1, 0 held for `hold_steps` steps each (an extreme turn is what a
/// dodge needs; one-step holds find clear paths in the same tasks, tests/envs). 40 steps = 4 s,
/// after which the yaw rate can be anything up to 2 rad/s. Two shortcuts leave what it finds
/// unchanged (tests/envs: TheShortcutsFindWhatThePlainSearchFinds): where nothing lies within
/// the rest of the flight's length, the first branch (+1) at every level is taken at once;
/// where the least possible progress towards a wall passes it, the branch is given up.
std::optional<std::vector<double>> uav_clear_start(const UavConfig& config, const Task& task,
                                                   int horizon_steps = 40, int hold_steps = 2);

/// How many steps the UAV can fly on from the task's start with zero torque and still find a
/// clear path (uav_clear_start from the state reached): -1 where the start itself has none
/// (a forced collision), else the largest such k up to `max_steps`. Each step on holds the
/// heading 0.2 m closer to whatever lies ahead, so a start k steps back along the same line
/// has k more.
int uav_start_margin(const UavConfig& config, const Task& task, int max_steps,
                     int horizon_steps = 40, int hold_steps = 2);

/// psi wrapped to [-pi, pi) (core/angles.h: the project's one convention).
using core::wrap_angle;

}  // namespace sacher::envs
