// The UAV environment against hand computations of eq. (7)-(9) and the rules of uav-env.md.
#include <gtest/gtest.h>

#include <cmath>

#include "sacher/core/check.h"
#include "sacher/envs/point_env.h"
#include "sacher/envs/registry.h"
#include "sacher/envs/uav_env.h"

namespace sacher::envs {
namespace {

UavConfig config_with(const std::string& yaml) {
  auto node = core::Config::from_string(yaml, "test.yaml");
  UavConfig c = load_uav_config(node);
  node.finish();
  return c;
}

float reward_at(const UavEnv& env, float x, float y, float z, float gx, float gy) {
  const float obs[5] = {x, y, z, 0.0f, 0.0f};
  const float achieved[2] = {x, y};
  const float goal[2] = {gx, gy};
  float r = 0;
  env.compute_reward(obs, achieved, goal, 1, &r);
  return r;
}

TEST(UavDynamics, ThreeStepsMatchEquation7ByHand) {
  // GIVEN x=3, y=4, z=10, psi=0.3, psi_dot=0 and actions 1, -0.4, 0.6, 2 (clipped to 1)
  UavEnv env;
  env.reset({3.0, 4.0, 0.3, 12.0, 2.0});
  // THEN each state is eq. (7) with every right-hand side at time t: psi uses the old
  // psi_dot and psi_dot the new torque (values computed by hand in double precision).
  const double expected[4][5] = {{3.1910672978251213, 4.059104041332268, 9.95, 0.3, 0.05},
                                 {3.3821345956502427, 4.118208082664536, 9.9, 0.305, 0.03},
                                 {3.572903986163788, 4.178266717706388, 9.85, 0.308, 0.06},
                                 {3.763492342580858, 4.238897389797664, 9.8, 0.314, 0.11}};
  const float actions[4] = {1.0f, -0.4f, 0.6f, 2.0f};
  for (int t = 0; t < 4; ++t) {
    const StepResult& r = env.step(&actions[t]);
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(r.obs.observation[k], expected[t][k], 2e-6) << "step " << t << " k " << k;
    EXPECT_FLOAT_EQ(r.obs.achieved_goal[0], r.obs.observation[0]);
    EXPECT_FLOAT_EQ(r.obs.achieved_goal[1], r.obs.observation[1]);
    EXPECT_FALSE(r.terminated);
    EXPECT_FALSE(r.truncated);
  }
}

TEST(UavDynamics, ObservedYawIsWrappedButDynamicsAreNot) {
  UavEnv env;
  env.reset({10.0, 1.0, 3.1, 10.0, 19.0});
  const float a = 1.0f;
  double last = 0;
  for (int t = 0; t < 60; ++t) {
    const auto& r = env.step(&a);
    EXPECT_GE(r.obs.observation[3], -M_PI);
    EXPECT_LT(r.obs.observation[3], M_PI);
    EXPECT_NEAR(r.obs.observation[3], wrap_angle(env.psi_unwrapped()), 1e-6);
    last = env.psi_unwrapped();
  }
  EXPECT_GT(last, M_PI);  // the true yaw went past pi
  EXPECT_NEAR(wrap_angle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), -M_PI, 1e-12);
}

TEST(UavReward, FarFromObstaclesIsDistanceAndAltitudeOnly) {
  UavEnv env;
  // -k1 * (10^2 + 0^2) - k2 * 10^2 = -0.1 - 0.01
  EXPECT_NEAR(reward_at(env, 2, 2, 10, 12, 2), -0.11, 1e-7);
}

TEST(UavReward, InsideAnObstacleAddsMinusC1) {
  UavEnv env;
  // (5, 5) is an obstacle centre; distance^2 to (12, 2) = 49 + 9 = 58; z = 0.
  EXPECT_NEAR(reward_at(env, 5, 5, 0, 12, 2), -0.058 - 10.0, 1e-6);
}

TEST(UavReward, MarginC2PenalisesJustInsideAndNotJustOutside) {
  UavEnv env;
  // d^2 - r^2 = 1.09^2 - 1 = 0.1881 <= c2 = 0.2: penalised, although outside the cylinder.
  const float inside = reward_at(env, 6.09f, 5, 0, 6.09f, 5);
  EXPECT_NEAR(inside, -10.0, 1e-6);
  // d^2 - r^2 = 1.1^2 - 1 = 0.21 > 0.2: no penalty.
  const float outside = reward_at(env, 6.1f, 5, 0, 6.1f, 5);
  EXPECT_NEAR(outside, 0.0, 1e-6);
  // Collision (eq. 8) is the cylinder itself, not the margin.
  EXPECT_FALSE(env.in_collision(6.09, 5));
  EXPECT_TRUE(env.in_collision(5.99, 5));
}

TEST(UavReward, SeveralObstaclesAtOncePenaliseEach) {
  UavEnv env(config_with("obstacles: [[0, 0, 1], [1.5, 0, 1], [10, 10, 1]]"));
  // (0.75, 0) is inside the first two cylinders: -2 c1.
  EXPECT_NEAR(reward_at(env, 0.75f, 0, 0, 0.75f, 0), -20.0, 1e-6);
  EXPECT_NEAR(reward_at(env, 10.0f, 10.0f, 0, 10.0f, 10.0f), -10.0, 1e-6);
}

TEST(UavReward, AltitudeTermIsMinusK2ZSquared) {
  UavEnv env;
  const float high = reward_at(env, 2, 2, 4, 2, 2);
  const float low = reward_at(env, 2, 2, 0, 2, 2);
  EXPECT_NEAR(low, 0.0, 1e-9);
  EXPECT_NEAR(high - low, -1e-4 * 16, 1e-8);
}

TEST(UavEpisode, ArrivalInTheLandingAreaSucceedsAndEndsTheEpisode) {
  UavEnv env;
  env.reset({2.0, 2.0, 0.0, 4.5, 2.0});  // straight along +x at 0.2 m per step
  const float a = 0.0f;
  for (int t = 1; t <= 7; ++t) {
    const auto& r = env.step(&a);
    EXPECT_FALSE(r.terminated) << t;
    EXPECT_FALSE(r.info.success) << t;
  }
  const auto& r = env.step(&a);  // x = 3.6: 0.9 m from the goal
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(r.info.success);
  EXPECT_NEAR(r.info.distance, 0.9, 1e-5);
  EXPECT_THROW(env.step(&a), core::Error);
}

TEST(UavEpisode, TouchdownModeNeedsTheAreaAtStep200) {
  // Passing through the area does not count and does not end the episode.
  {
    UavEnv env(config_with("success_mode: touchdown"));
    env.reset({2.0, 2.0, 0.0, 4.5, 2.0});
    const float a = 0.0f;
    for (int t = 1; t < 200; ++t) {
      const auto& r = env.step(&a);
      ASSERT_FALSE(r.terminated) << t;
      ASSERT_FALSE(r.info.success) << t;
    }
    const auto& last = env.step(&a);
    EXPECT_TRUE(last.terminated);
    EXPECT_FALSE(last.truncated);
    EXPECT_FALSE(last.info.success);
  }
  // A slow vehicle hovering near the goal is inside at touchdown: success at step 200.
  {
    UavEnv env(config_with("success_mode: touchdown\nv1: 0.01"));
    env.reset({10.0, 1.5, 0.0, 10.0, 2.0});
    const float a = 0.0f;
    for (int t = 1; t < 200; ++t) ASSERT_FALSE(env.step(&a).terminated) << t;
    const auto& last = env.step(&a);
    EXPECT_TRUE(last.terminated);
    EXPECT_TRUE(last.info.success);
    EXPECT_NEAR(last.obs.observation[2], 0.0, 1e-5);
  }
}

TEST(UavEpisode, CollisionIsPenalisedCountedAndTheFlightGoesOn) {
  UavEnv env;
  env.reset({2.0, 5.0, 0.0, 8.5, 5.0});  // straight through the obstacle at (5, 5)
  const float a = 0.0f;
  bool collided = false, succeeded = false;
  int steps = 0;
  for (int t = 1; t <= 200 && !succeeded; ++t, ++steps) {
    const auto& r = env.step(&a);
    const double x = r.obs.observation[0];
    EXPECT_EQ(r.info.collision, std::abs(x - 5.0) <= 1.0) << "x = " << x;
    if (r.info.collision) {
      collided = true;
      EXPECT_LT(r.reward, -9.0);
      EXPECT_FALSE(r.terminated);
    }
    succeeded = r.info.success;
  }
  EXPECT_TRUE(collided);
  EXPECT_TRUE(succeeded);  // success, but not a clean one
  EXPECT_EQ(steps, 28);    // x = 2 + 0.2 * 28 = 7.6, 0.9 m short of 8.5
}

TEST(UavEpisode, ArrivalAndTouchdownTogetherAtStep200AreTerminal) {
  UavEnv env;
  env.reset({2.0, 2.0, 0.0, 42.9, 2.0});  // first within 1 m at x = 42 (step 200)
  const float a = 0.0f;
  for (int t = 1; t < 200; ++t) ASSERT_FALSE(env.step(&a).terminated) << t;
  const auto& r = env.step(&a);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(r.info.success);
}

TEST(UavEpisode, TouchdownWithoutArrivalIsTerminalNotTruncated) {
  UavEnv env;
  env.reset({2.0, 2.0, M_PI / 2, 18.0, 2.0});
  const float a = 0.3f;
  int steps = 0;
  for (;;) {
    const auto& r = env.step(&a);
    ++steps;
    if (r.terminated || r.truncated) {
      EXPECT_TRUE(r.terminated);
      EXPECT_FALSE(r.truncated);
      EXPECT_FALSE(r.info.success);
      break;
    }
  }
  EXPECT_EQ(steps, 200);
}

TEST(UavEpisode, ReplacedGoalRewardAndTerminalAgreeWithStep) {
  // Fly once with goal g and record the transitions; a goal g' visited at step 12 is then
  // relabelled with compute_reward / compute_terminated; flying the same actions with g'
  // must give the same rewards and flags, step by step.
  UavEnv env;
  const Task task{3.0, 12.0, 0.4, 17.0, 3.0};
  env.reset(task);
  std::vector<std::vector<float>> next_obs, achieved;
  std::vector<float> actions;
  core::Rng rng(7);
  for (int t = 0; t < 30; ++t) {
    actions.push_back(static_cast<float>(core::uniform(rng, -1, 1)));
    const auto& r = env.step(&actions.back());
    next_obs.push_back(r.obs.observation);
    achieved.push_back(r.obs.achieved_goal);
  }
  const std::vector<float> relabelled_goal = achieved[11];
  UavEnv replay;
  replay.reset({task[0], task[1], task[2], relabelled_goal[0], relabelled_goal[1]});
  for (int t = 0; t < 30; ++t) {
    float reward = 0;
    uint8_t terminated = 0;
    env.compute_reward(next_obs[t].data(), achieved[t].data(), relabelled_goal.data(), 1, &reward);
    env.compute_terminated(next_obs[t].data(), achieved[t].data(), relabelled_goal.data(), 1,
                           &terminated);
    const auto& r = replay.step(&actions[t]);
    EXPECT_EQ(r.reward, reward) << t;
    EXPECT_EQ(r.terminated, terminated != 0) << t;
    if (r.terminated) {
      EXPECT_LE(t, 11);  // arrival at g' no later than the step that visited it
      break;
    }
  }
}

TEST(UavSampler, TenThousandDrawsObeyTheRulesAndCoverTheArena) {
  UavEnv env;
  const UavConfig& c = env.config();
  core::Rng rng(123);
  int start_cells[4][4] = {}, goal_cells[4][4] = {};
  for (int i = 0; i < 10000; ++i) {
    const Task t = env.sample_task(rng);
    ASSERT_EQ(t.size(), 5u);
    for (const auto& o : c.obstacles) {
      ASSERT_GT(std::hypot(t[0] - o.x, t[1] - o.y), o.r + 0.5);
      ASSERT_GT(std::hypot(t[3] - o.x, t[4] - o.y), o.r + 0.5);
    }
    ASSERT_GE(std::hypot(t[3] - t[0], t[4] - t[1]), 2.0);
    ASSERT_GE(t[2], -M_PI);
    ASSERT_LT(t[2], M_PI);
    for (double v : {t[0], t[1], t[3], t[4]}) {
      ASSERT_GE(v, 0.0);
      ASSERT_LT(v, 20.0);
    }
    ++start_cells[static_cast<int>(t[0] / 5)][static_cast<int>(t[1] / 5)];
    ++goal_cells[static_cast<int>(t[3] / 5)][static_cast<int>(t[4] / 5)];
  }
  // Every 5 m x 5 m cell holds a fair share (each has ~1 - 1.5^2 pi / 25 ~ 72 % free area
  // or more; uniform would put ~625 draws in each).
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      EXPECT_GT(start_cells[i][j], 400) << i << "," << j;
      EXPECT_GT(goal_cells[i][j], 400) << i << "," << j;
    }
}

TEST(UavSeeding, SameSeedSameEpisodeDifferentSeedDifferent) {
  auto first_obs = [](uint64_t seed) {
    UavEnv env;
    env.seed(seed);
    env.reset();
    return env.reset().observation;  // the second episode of the stream
  };
  EXPECT_EQ(first_obs(5), first_obs(5));
  EXPECT_NE(first_obs(5), first_obs(6));
  UavEnv env;
  const auto problems = check_env(env, 11, 4);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

// The UAV env with a spec that hides that its reward reads the altitude (eq. 9).
class SpecHidesObservation final : public GoalEnv {
 public:
  SpecHidesObservation() : spec_(uav_.spec()) { spec_.reward_reads_observation = false; }
  const EnvSpec& spec() const override { return spec_; }
  void seed(uint64_t s) override { uav_.seed(s); }
  Task sample_task(core::Rng& rng) const override { return uav_.sample_task(rng); }
  const GoalObs& reset() override { return uav_.reset(); }
  const GoalObs& reset(const Task& task) override { return uav_.reset(task); }
  const StepResult& step(const float* action) override { return uav_.step(action); }
  void compute_reward(const float* o, const float* a, const float* g, int n,
                      float* r) const override {
    uav_.compute_reward(o, a, g, n, r);
  }
  void compute_terminated(const float* o, const float* a, const float* g, int n,
                          uint8_t* t) const override {
    uav_.compute_terminated(o, a, g, n, t);
  }
  EnvLayout layout() const override { return uav_.layout(); }
  PathState path_state() const override { return uav_.path_state(); }
  std::string rng_state() const override { return uav_.rng_state(); }
  void set_rng_state(const std::string& s) override { uav_.set_rng_state(s); }

 private:
  UavEnv uav_;
  EnvSpec spec_;
};

TEST(UavSeeding, CheckEnvFindsARewardThatReadsTheObservationUnsaid) {
  EXPECT_TRUE(UavEnv().spec().reward_reads_observation);
  SpecHidesObservation env;
  const auto problems = check_env(env, 11, 2);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("reward_reads_observation"), std::string::npos)
      << problems.front();
}

TEST(UavSeeding, RngStateRoundTrip) {
  UavEnv env;
  env.seed(3);
  env.reset();
  const std::string state = env.rng_state();
  const auto next = env.reset().observation;
  UavEnv other;
  other.set_rng_state(state);
  EXPECT_EQ(other.reset().observation, next);
}

TEST(UavConfigKeys, DefaultsAreThePapersAndErrorsNameTheKey) {
  UavEnv env;
  const UavConfig& c = env.config();
  EXPECT_EQ(c.obstacles.size(), 9u);
  EXPECT_DOUBLE_EQ(c.v1, 2.0);
  EXPECT_DOUBLE_EQ(c.tau_max, 0.5);
  EXPECT_EQ(env.spec().obs_dim, 5);
  EXPECT_EQ(env.spec().max_steps, 200);
  try {
    config_with("goal_radius: -1");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:1: goal_radius: expected a value > 0, got -1"),
              std::string::npos)
        << e.what();
  }
  try {
    config_with("obstacles: [[1, 2]]");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles"), std::string::npos) << e.what();
  }
  try {
    config_with("success_mode: hover");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(
        std::string(e.what()).find("success_mode: expected one of {arrival, touchdown}, got hover"),
        std::string::npos)
        << e.what();
  }
}

TEST(EnvRegistry, BuildsByNameAndRefusesUnknownNames) {
  auto node = core::Config::from_string("name: point\nreward: dense", "e.yaml");
  auto env = make_env(node);
  node.finish();
  EXPECT_EQ(env->spec().id, "point-goal-v0");
  auto bad = core::Config::from_string("name: cartpole", "e.yaml");
  EXPECT_THROW(make_env(bad), core::Error);
}

TEST(EnvLayout, UavTellsArenaObstaclesGoalRadiusAndStepTimePointOnlyItsRadius) {
  const UavEnv uav(config_with("{arena: [-1, 21, 0, 20], goal_radius: 0.5, dt: 0.05}"));
  const EnvLayout layout = uav.layout();
  EXPECT_EQ(layout.goal_radius, 0.5);
  ASSERT_TRUE(layout.arena.has_value());
  EXPECT_EQ(*layout.arena, (std::array<double, 4>{-1.0, 21.0, 0.0, 20.0}));
  ASSERT_EQ(layout.obstacles.size(), 9u);
  EXPECT_EQ(layout.obstacles[4].x, 10.0);
  EXPECT_EQ(layout.obstacles[4].y, 10.0);
  EXPECT_EQ(layout.obstacles[4].r, 1.0);
  EXPECT_EQ(layout.flight_dt, std::optional<double>(0.05));
  const EnvLayout point = PointEnv().layout();
  EXPECT_EQ(point.goal_radius, PointConfig().goal_radius);
  EXPECT_FALSE(point.arena.has_value());
  EXPECT_TRUE(point.obstacles.empty());
  EXPECT_FALSE(point.flight_dt.has_value());
}

TEST(EnvLayout, PathStateIsTheObservedPositionAndTheUnwrappedYaw) {
  UavEnv env;
  env.reset({3.0, 4.0, 3.1, 12.0, 2.0});
  const float action = 1.0f;
  for (int k = 0; k < 30; ++k) {
    const StepResult& r = env.step(&action);
    const PathState s = env.path_state();
    EXPECT_EQ(s[0], r.obs.observation[0]);
    EXPECT_EQ(s[1], r.obs.observation[1]);
    EXPECT_EQ(s[2], r.obs.observation[2]);
    EXPECT_EQ(s[3], env.psi_unwrapped());
  }
  EXPECT_GT(env.path_state()[3], M_PI);  // turned past pi: unwrapped
  PointEnv point;
  point.reset({0.25, -0.5, 0.5, 0.5});
  EXPECT_EQ(point.path_state(), (PathState{0.25, -0.5, 0.0, 0.0}));
}

TEST(EnvLayout, KinematicsStepIsEquation7AndGoalFunctionsAreTheEnvs) {
  // One step from psi = 0.3, psi_dot = 0.2 with tau = -0.4, by hand.
  const UavState s = uav_kinematics_step(UavConfig(), {1.0, 2.0, 10.0, 0.3, 0.2}, -0.4);
  EXPECT_DOUBLE_EQ(s.x, 1.0 + 0.2 * std::cos(0.3));
  EXPECT_DOUBLE_EQ(s.y, 2.0 + 0.2 * std::sin(0.3));
  EXPECT_DOUBLE_EQ(s.z, 9.95);
  EXPECT_DOUBLE_EQ(s.psi, 0.32);
  EXPECT_DOUBLE_EQ(s.psi_dot, 0.16);
  const UavEnv env;
  const core::GoalFunctions f = goal_functions(env);
  const float obs[10] = {4.5f, 5.0f, 3.0f, 0.0f, 0.0f, 12.0f, 2.0f, 1.0f, 0.0f, 0.0f};
  const float achieved[4] = {4.5f, 5.0f, 12.0f, 2.0f};
  const float goal[4] = {12.0f, 2.0f, 12.0f, 2.5f};
  float via_f[2], direct[2];
  uint8_t t_f[2], t_direct[2];
  f.reward(obs, achieved, goal, 2, via_f);
  env.compute_reward(obs, achieved, goal, 2, direct);
  f.terminated(obs, achieved, goal, 2, t_f);
  env.compute_terminated(obs, achieved, goal, 2, t_direct);
  EXPECT_EQ(via_f[0], direct[0]);
  EXPECT_EQ(via_f[1], direct[1]);
  EXPECT_EQ(t_f[0], t_direct[0]);
  EXPECT_EQ(t_f[1], t_direct[1]);
  EXPECT_EQ(t_f[1], 1);  // 0.5 m from its goal: arrived
}

}  // namespace
}  // namespace sacher::envs

namespace sacher::envs {
namespace {

// Success and clean success of a controller on `n` tasks drawn from seed 1.
std::pair<double, double> fly(UavEnv& env, const ReferenceController& c, int n) {
  core::Rng tasks(1);
  const ControllerFn act = c.make(5);
  int success = 0, clean = 0;
  for (int i = 0; i < n; ++i) {
    const GoalObs* o = &env.reset(env.sample_task(tasks));
    bool arrived = false, hit = false;
    for (;;) {
      float in[7], a = 0;
      std::copy(o->observation.begin(), o->observation.end(), in);
      std::copy(o->desired_goal.begin(), o->desired_goal.end(), in + 5);
      act(in, &a);
      const StepResult& r = env.step(&a);
      arrived = arrived || r.info.success;
      hit = hit || r.info.collision;
      if (r.terminated || r.truncated) break;
      o = &r.obs;
    }
    success += arrived;
    clean += arrived && !hit;
  }
  return {static_cast<double>(success) / n, static_cast<double>(clean) / n};
}

TEST(UavReferenceControllers, PursuitTurnsTowardTheGoalByHand) {
  UavEnv env;
  const auto controllers = env.reference_controllers();
  ASSERT_EQ(controllers.size(), 3u);
  EXPECT_EQ(controllers[0].name, "random");
  EXPECT_EQ(controllers[1].name, "straight");
  EXPECT_EQ(controllers[2].name, "pursuit");
  const ControllerFn pursuit = controllers[2].make(0);
  // At (0, 0) heading 0 with the goal at (0, 10): e = pi/2, psi_dot = 0.2 -> tau = 1.3708 ->
  // clipped to tau_max 0.5 -> action 1.
  float in[7] = {0, 0, 10, 0, 0.2f, 0, 10}, a = 0;
  pursuit(in, &a);
  EXPECT_FLOAT_EQ(a, 1.0f);
  // Goal slightly to the right: e = atan2(-1, 10) = -0.0996687, psi_dot = 0.05 -> tau = -0.1496687
  // -> action -0.2993374.
  float in2[7] = {0, 0, 10, 0, 0.05f, 10, -1};
  pursuit(in2, &a);
  EXPECT_NEAR(a, (std::atan2(-1.0, 10.0) - 0.05) / 0.5, 1e-6);
  // The bearing error wraps: heading 3 rad, goal behind at bearing -3 rad -> e = -6 + 2 pi = 0.283.
  float in3[7] = {0,
                  0,
                  10,
                  3.0f,
                  0,
                  static_cast<float>(10 * std::cos(-3.0)),
                  static_cast<float>(10 * std::sin(-3.0))};
  pursuit(in3, &a);
  EXPECT_NEAR(a, (2 * M_PI - 6.0) / 0.5, 1e-4);
  float zero = 1;
  controllers[1].make(0)(in, &zero);
  EXPECT_EQ(zero, 0.0f);
}

TEST(UavReferenceControllers, RandomRepeatsWithItsSeedWithinTheBounds) {
  UavEnv env;
  const auto random = env.reference_controllers()[0];
  const ControllerFn a = random.make(3), b = random.make(3), c = random.make(4);
  float in[7] = {}, x = 0, y = 0, z = 0;
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    a(in, &x);
    b(in, &y);
    c(in, &z);
    EXPECT_EQ(x, y);
    EXPECT_GE(x, -1.0f);
    EXPECT_LE(x, 1.0f);
    differs = differs || x != z;
  }
  EXPECT_TRUE(differs);
}

TEST(UavReferenceControllers, PursuitArrivesButCollidesOftenStraightAndRandomRarelyArrive) {
  // comparison.md measured pursuit at ~98 % success and ~35 % clean on 1000 tasks, random ~5 %.
  UavEnv env;
  const auto controllers = env.reference_controllers();
  const auto [pursuit_success, pursuit_clean] = fly(env, controllers[2], 300);
  EXPECT_GT(pursuit_success, 0.9);
  EXPECT_LT(pursuit_clean, 0.6);
  EXPECT_GT(pursuit_clean, 0.15);
  EXPECT_LT(fly(env, controllers[0], 300).first, 0.15);
  EXPECT_LT(fly(env, controllers[1], 300).first, 0.15);
}

}  // namespace
}  // namespace sacher::envs
