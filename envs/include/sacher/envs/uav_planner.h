#pragma once
// A classical planner for the UAV env: A* on an 8-connected occupancy grid around inflated
// circular obstacles, shortcut by line of sight, and a pure-pursuit follower of its path that
// turns the path into yaw-torque actions: the env's map-aware reference controller "planner".
// Torch-free.
#include <array>
#include <optional>
#include <vector>

#include "sacher/envs/uav_env.h"

namespace sacher::envs {

/// A point in the xy-plane [m].
using Point2 = std::array<double, 2>;

/// The plane the planner searches: the arena, whether its edges are walls, the obstacles.
struct PlannerMap {
  double x_min = 0.0, x_max = 20.0, y_min = 0.0, y_max = 20.0;
  /// With walls the path stays inside the arena shrunk by the inflation; without, it may use
  /// PlannerOptions::margin of free space beyond the arena (the UAV env has no walls).
  bool walls = false;
  std::vector<Obstacle> obstacles;
};

/// The UAV env's arena, walls and (fixed) obstacles.
PlannerMap planner_map(const UavConfig& config);
/// One episode's map (UavEnv::map(), uav_map(config, task)).
PlannerMap planner_map(const UavMap& map);

/// Grid, clearance and start turn. Defaults measured on the first 200 tasks of
/// UavEnv(UavConfig()) drawn by core::Rng(20220614) (the only tasks tuned on), flown by
/// plan_flight_path and WaypointPursuit's defaults (tests/envs/test_uav_planner.cpp): 165 clean.
/// The UAV turns slowly (0.5 rad/s^2: 2 s to reach 1 rad/s, 4 m of flight), so the clearance
/// and the start turn matter more than the grid: inflation + turn_radius near 3 m does best
/// (0.75 + 2.5 or 3, 1 + 2 or 2.5, 1.25 + 1.5: 163-165 clean); a turn radius of 1 m gives
/// 107-156, an inflation of 2 m closes the 3 m gaps between the unit circles (75-102), and
/// plan_path alone, blind to the heading, 79-89. Any cell from 0.1 to 0.5 m gives 165-166;
/// 0.25 m plans the default map in about 0.3 ms (plan_flight_path 0.5 ms).
struct PlannerOptions {
  double cell = 0.25;        ///< grid spacing [m]
  double inflation = 1.0;    ///< clearance kept from every obstacle (and wall) [m]
  double margin = 4.0;       ///< free space searched beyond an arena without walls [m]
  double turn_radius = 2.0;  ///< plan_flight_path: radius of the two turn circles [m]
  double lead_in = 2.0;      ///< plan_flight_path: straight flight before the planned path [m]
};

/// The shortest collision-free path on the grid by A* (octile heuristic, ties broken by the
/// smaller heuristic, then the lower node index), shortcut by line of sight against the
/// inflated circles (exact segment-circle distances): waypoints from `start` to `goal`.
/// A start or goal inside an inflated obstacle (or within the inflation of a wall) but outside
/// the real one is allowed: the segments that leave it or reach it may not get closer to that
/// obstacle than the point itself. nullopt where the goal cannot be reached, or where the start
/// or the goal lies inside a real obstacle (or, with walls, outside the arena).
std::optional<std::vector<Point2>> plan_path(const PlannerMap& map, Point2 start, Point2 goal,
                                             const PlannerOptions& options = {});

/// A path for a vehicle that starts at `start` heading `heading` [rad] and cannot turn on the
/// spot: `lead_in` m straight ahead, then plan_path from there around two circles of radius
/// `turn_radius` tangent to the heading at the start (left and right, inflated like the
/// obstacles), so that the path leaves forward and turns about one side, as a Dubins path does.
/// Where that finds none (or the lead-in is not clear, or turn_radius or lead_in is 0), plan_path
/// from the start. On the fixed tasks it doubles plan_path's clean arrivals (see PlannerOptions).
std::optional<std::vector<Point2>> plan_flight_path(const PlannerMap& map, Point2 start,
                                                    double heading, Point2 goal,
                                                    const PlannerOptions& options = {});

/// The sum of the segment lengths [m].
double path_length(const std::vector<Point2>& path);

/// Whether any collision-free path joins start and goal, with zero inflation: plan_path on a
/// grid of `cell` m, so a gap narrower than about a cell counts as closed. False for a goal
/// enclosed by obstacles (an unsolvable task).
bool goal_reachable(const PlannerMap& map, Point2 start, Point2 goal, double cell = 0.1);

/// Gains of WaypointPursuit, measured like PlannerOptions: kp = kd from 2 to 16 with a
/// look-ahead of 3 to 5 m give 156-165 clean (4 m, 4, 4: 165); a 6 m look-ahead cuts the
/// corners into the obstacles (131-139), kd = 0.75 kp or 1.5 kp do worse (118-144), and the
/// pursuit controller's kp = kd = 1 gives 120-144.
struct PursuitGains {
  double lookahead = 4.0;  ///< distance of the pursued point beyond the closest point [m]
  double kp = 4.0;         ///< yaw torque per rad of bearing error [1/s^2]
  double kd = 4.0;         ///< yaw torque per rad/s of yaw rate [1/s]
};

/// Pure pursuit of a path: the pursued point lies `lookahead` m along the path beyond the
/// closest point, which only moves forward; tau = clip(kp e - kd psi_dot, +-tau_max), e the
/// bearing error to the pursued point wrapped to [-pi, pi).
class WaypointPursuit {
 public:
  WaypointPursuit(std::vector<Point2> path, const UavConfig& config, PursuitGains gains = {});

  /// The agent action tau / tau_max in [-1, 1] for the state (x, y, psi, psi_dot).
  double action(double x, double y, double psi, double psi_dot);

  PursuitGains gains;

 private:
  Point2 point_at(double s) const;  // the path point at arc length s (clamped to the path)

  std::vector<Point2> path_;
  std::vector<double> arc_;  // arc length at each waypoint
  double tau_max_;
  size_t segment_ = 0;     // the segment holding the closest point so far
  double progress_ = 0.0;  // its arc length: never decreases
};

/// Settings of search_flight. Defaults chosen on the first 200 tasks of the random maps with walls
/// drawn by core::Rng(20220614) (the curve seed; tests/envs/test_uav_search.cpp), 17 of them
/// forced: the defaults find all 183 others in about 4 ms a plan (max 40 ms); weights 1.5 and 3
/// and holds of 10 steps find the same 183, and max_expansions = 2000 only 149.
struct FlightSearchOptions {
  int hold_steps = 5;  ///< env steps each action of a branch is held for
  std::vector<double> actions = {-1.0, -0.5, 0.0, 0.5, 1.0};  ///< in units of tau_max
  double cell = 0.25;          ///< position bin of the visited states and the distance field [m]
  int heading_bins = 64;       ///< heading bins of the visited states
  double yaw_rate_bin = 0.05;  ///< yaw-rate bin of the visited states [rad/s]
  double weight = 2.0;         ///< f = steps flown + weight x steps left by the distance field
  int max_expansions = 20000;  ///< the search gives up after expanding this many states
};

/// A yaw-torque sequence (agent actions in [-1, 1], one per env step) that flies the task from
/// its start to the goal disc with no collision on any step, before the episode ends: a
/// weighted hybrid A* over the env's own kinematics (uav_kinematics_step), branching on
/// `actions` held for `hold_steps` steps, each reached state binned by position, heading and
/// yaw rate (a bin is expanded once), guided by the shortest grid distance to the goal disc
/// round the real obstacles. Flown open loop through UavEnv from the task's start, the sequence
/// arrives cleanly: the search tests the env's float positions, and keeps 1 mm farther from
/// obstacles and walls and 1 mm nearer the goal than the env asks. nullopt where it finds none
/// within max_expansions: an unsolvable task, or one it failed on. Arrival mode
/// (success_mode: arrival) only: in landing mode the goal must be reached at touchdown.
std::optional<std::vector<double>> search_flight(const UavConfig& config, const Task& task,
                                                 const FlightSearchOptions& options = {});
/// The same from any state of an episode that has flown `steps_flown` steps, on `map` (for
/// instance only the obstacles a sensor sees), to the goal disc round `goal`.
std::optional<std::vector<double>> search_flight(const UavConfig& config, UavMap map,
                                                 const UavState& start, int steps_flown,
                                                 Point2 goal,
                                                 const FlightSearchOptions& options = {});

/// The env's map-aware reference controllers, fed the raw row [x, y, z, psi, psi_dot, (the map),
/// gx, gy] of `obs_dim` + 2 numbers: "planner" (plan_flight_path flown by WaypointPursuit), and
/// in arrival mode "search" (search_flight's sequence flown open loop, the planner where it
/// finds none) and "search_sensed" (search_flight on the obstacles within sensor_range only,
/// again whenever those change). Each makes its plan when an episode starts: where the goal or
/// the map changes or the UAV is not where the last step left it.
std::vector<ReferenceController> uav_map_aware_controllers(const UavConfig& config, int obs_dim,
                                                           bool arrival_mode);

/// The controller behind "search_sensed": search_flight on the obstacles whose surface lies
/// within config.sensor_range of the UAV (none remembered), from the state reached, when an
/// episode starts and whenever the obstacles in sight change; with `every_step`, at every step,
/// so that its action follows from the current row alone (as a feed-forward policy's does).
ControllerFn sensed_search_controller(const UavConfig& config, int obs_dim, bool every_step);

}  // namespace sacher::envs
