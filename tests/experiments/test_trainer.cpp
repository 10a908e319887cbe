// The trainer: same seed same numbers, and a trial killed after a checkpoint and run again
// writes the same progress.csv as one that ran straight through.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "sacher/agents/agent.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"
#include "sacher/core/logging.h"
#include "sacher/core/tensorboard.h"
#include "sacher/envs/point_env.h"
#include "sacher/envs/uav_env.h"
#include "sacher/experiments/heldout.h"
#include "sacher/experiments/report.h"
#include "sacher/experiments/runner.h"
#include "sacher/experiments/trainer.h"
#include "test_helpers.h"

namespace sacher::experiments {
namespace {

const char* kPointExperiment =
    "name: point\n"
    "env: {name: point, reward: sparse, max_steps: 20}\n"
    "algorithms:\n"
    "  - name: sacher\n"
    "    agent: {hidden: [32, 32], batch_size: 32}\n"
    "  - name: ddpg\n"
    "    agent: {hidden: [32, 32], batch_size: 32}\n"
    "seeds: [3]\n"
    "train: {epochs: 4, episodes_per_epoch: 5, updates_per_episode: 10, random_steps: 60,\n"
    "        learning_starts: 60, checkpoint_every: 1}\n"
    "evaluation: {episodes: 10}\n";

// progress.csv without its wall-time column (the only one that depends on the clock).
std::vector<std::vector<double>> progress_without_time(const std::string& dir) {
  auto table = core::read_csv(dir + "/progress.csv");
  const size_t wall = table.column("wall_time_s");
  for (auto& row : table.rows) {
    row.erase(row.begin() + wall);
    for (double& v : row)
      if (std::isnan(v)) v = -1e300;  // "no value" (DDPG's policy_sigma): equal to itself
  }
  return table.rows;
}

// The env steps of the epoch events in <trial>/tb, over every event file, in file order.
std::vector<int64_t> logged_steps(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/tb"))
    files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  std::vector<int64_t> steps;
  for (const auto& file : files)
    for (const std::string& record : core::read_event_records(file))
      if (record.find("eval/success") != std::string::npos)
        steps.push_back(core::event_step(record));
  return steps;
}
std::vector<int64_t> progress_steps(const std::string& dir) {
  const auto table = core::read_csv(dir + "/progress.csv");
  std::vector<int64_t> steps;
  for (const auto& row : table.rows)
    steps.push_back(static_cast<int64_t>(row[table.column("env_steps")]));
  return steps;
}
int event_files(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir + "/tb")) ++n;
  return n;
}

void train(const ExperimentConfig& e, int trial, const std::string& dir) {
  set_torch_threads(1);
  auto log = core::make_logger("test", dir + "/train.log", false);
  Trainer(e, e.trials()[trial], dir, log).run();
}

TEST(Trainer, SameSeedGivesTheSameProgress) {
  const ExperimentConfig e = parse_experiment(kPointExperiment, "point.yaml");
  const std::string a = testing::fresh_dir("trainer_a"), b = testing::fresh_dir("trainer_b");
  train(e, 0, a);
  train(e, 0, b);
  const auto rows = progress_without_time(a);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows, progress_without_time(b));
  EXPECT_GT(rows.back()[2], 0);  // updates happened
  // Every update statistic by name (UpdateStats::fields()) is a column, each finite
  const auto table = core::read_csv(a + "/progress.csv");
  for (const auto& f : agents::UpdateStats::fields())
    EXPECT_TRUE(std::isfinite(table.rows.back()[table.column(f.name)])) << f.name;
  EXPECT_TRUE(core::path_exists(a + "/policy.pt"));
  EXPECT_TRUE(core::path_exists(a + "/checkpoint/latest"));
  // With the learning rates decayed after half the epochs, the epochs at scale 1 (progress
  // 0, 0.25 and 0.5) are the same and the last one (scale 0.5) is not.
  const ExperimentConfig decayed =
      parse_experiment(kPointExperiment, "point.yaml", {"train.lr_decay_start=0.5"});
  const std::string c = testing::fresh_dir("trainer_lr_decay");
  train(decayed, 0, c);
  const auto decayed_rows = progress_without_time(c);
  ASSERT_EQ(decayed_rows.size(), 4u);
  for (size_t epoch = 0; epoch < 3; ++epoch) EXPECT_EQ(decayed_rows[epoch], rows[epoch]) << epoch;
  EXPECT_NE(decayed_rows[3], rows[3]);
}

// With an env-step budget (train.steps_per_epoch) each epoch runs whole episodes until the
// trial has flown its share: epoch k ends at the first episode end at or after k * 45 steps
// (the point env's episodes are at most 20 steps, so it passes by less than 20), whatever the
// episodes' lengths. Giving episodes_per_epoch as well is an error naming both keys.
TEST(Trainer, StepsPerEpochEndsEachEpochAtItsShareOfTheSteps) {
  std::string text = kPointExperiment;
  const std::string episodes = "episodes_per_epoch: 5, ";
  text.replace(text.find(episodes), episodes.size(), "steps_per_epoch: 45, ");
  const ExperimentConfig e = parse_experiment(text, "point.yaml");
  EXPECT_EQ(e.train.steps_per_epoch, 45);
  // The resolved file (a run's config.yaml, read again on --resume) reads back as itself.
  EXPECT_EQ(parse_experiment(e.resolved_yaml, "config.yaml").resolved_yaml, e.resolved_yaml);
  const std::string dir = testing::fresh_dir("trainer_steps_per_epoch");
  train(e, 0, dir);
  const std::vector<int64_t> steps = progress_steps(dir);
  ASSERT_EQ(steps.size(), 4u);
  for (size_t k = 0; k < steps.size(); ++k) {
    EXPECT_GE(steps[k], 45 * static_cast<int64_t>(k + 1)) << k;
    EXPECT_LT(steps[k], 45 * static_cast<int64_t>(k + 1) + 20) << k;
  }
  try {
    parse_experiment(kPointExperiment, "point.yaml", {"train.steps_per_epoch=45"});
    ADD_FAILURE() << "expected an error";
  } catch (const core::Error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("train.episodes_per_epoch"), std::string::npos) << what;
    EXPECT_NE(what.find("steps_per_epoch 45"), std::string::npos) << what;
  }
}

// The UAV task with input features and n-step returns (relabelled when sampled) for SACHER,
// and features with n-step uniform sampling for DDPG; the learning rates decay after the first
// epoch, so a resumed trial must set the scale of the epoch it continues with.
const char* kUavLeversExperiment =
    "name: levers\n"
    "env: {name: uav}\n"
    "algorithms:\n"
    "  - name: sacher\n"
    "    agent: {hidden: [32, 32], batch_size: 32, input_features: goal_obstacle}\n"
    "    replay: {her_strategy: future, her_variant: sampled, n_step: 3}\n"
    "  - name: ddpg\n"
    "    agent: {hidden: [32, 32], batch_size: 32, input_features: goal_relative}\n"
    "    replay: {n_step: 4}\n"
    "seeds: [5]\n"
    "train: {epochs: 4, episodes_per_epoch: 2, updates_per_episode: 10, random_steps: 200,\n"
    "        learning_starts: 200, checkpoint_every: 1, lr_decay_start: 0.25, lr_final_scale: "
    "0.2}\n"
    "evaluation: {episodes: 5}\n";

// `name` keeps each test's folders apart (ctest runs the suites in parallel).
void expect_killed_and_resumed_matches_straight(const ExperimentConfig& e,
                                                const std::string& name) {
  for (int trial : {0, 1}) {
    const std::string straight = testing::fresh_dir(name + "_straight");
    train(e, trial, straight);
    const std::string killed = testing::fresh_dir(name + "_killed");
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      train(e, trial, killed);
      _exit(0);
    }
    // Kill the trial as soon as its second checkpoint is committed.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string latest = killed + "/checkpoint/latest";
      if (core::path_exists(latest) && core::read_file(latest) == "epoch_000002\n") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    const auto partial = progress_without_time(killed);
    ASSERT_GE(partial.size(), 2u);
    ASSERT_LT(partial.size(), 4u) << "the trial finished before it could be killed";
    train(e, trial, killed);
    EXPECT_EQ(progress_without_time(killed), progress_without_time(straight)) << "trial " << trial;
    // The TensorBoard log: one more event file, every epoch's step exactly once.
    EXPECT_EQ(logged_steps(killed), progress_steps(killed)) << "trial " << trial;
    EXPECT_EQ(logged_steps(straight), progress_steps(straight)) << "trial " << trial;
    EXPECT_EQ(event_files(killed), 2) << "trial " << trial;
  }
}

TEST(Trainer, TensorBoardLogIsOnByDefaultAndOneKeyTurnsItOff) {
  const ExperimentConfig on = parse_experiment(kPointExperiment, "point.yaml");
  const std::string a = testing::fresh_dir("trainer_tb_on");
  train(on, 0, a);
  EXPECT_EQ(event_files(a), 1);
  EXPECT_EQ(logged_steps(a), progress_steps(a));
  const ExperimentConfig off =
      parse_experiment(kPointExperiment, "point.yaml", {"train.tensorboard=false"});
  const std::string b = testing::fresh_dir("trainer_tb_off");
  train(off, 0, b);
  EXPECT_FALSE(std::filesystem::exists(b + "/tb"));
  EXPECT_EQ(progress_without_time(a), progress_without_time(b));  // logging changes no number
}

TEST(Trainer, KilledAfterACheckpointAndRunAgainMatchesTheStraightRun) {
  expect_killed_and_resumed_matches_straight(parse_experiment(kPointExperiment, "point.yaml"),
                                             "trainer_point");
}

TEST(Trainer, ResumeWithInputFeaturesAndNStepReturnsMatchesTheStraightRun) {
  // 50 held-out tasks, not 1000: the final evaluation is not what this test compares, and four
  // trial ends of 1000 UAV tasks (each with its forced-collision search) took most of a minute.
  expect_killed_and_resumed_matches_straight(
      parse_experiment(kUavLeversExperiment, "levers.yaml", {"evaluation.validation_episodes=50"}),
      "trainer_levers");
}

TEST(HeldOut, TheTrialEvaluatesItsFinalPolicyOnTheTestSetAsSacherEvalWould) {
  const ExperimentConfig e =
      parse_experiment(kUavLeversExperiment, "levers.yaml",
                       {"evaluation.validation_episodes=60", "evaluation.validation_seed=9"});
  const std::string dir = testing::fresh_dir("trainer_heldout");
  train(e, 1, dir);
  const auto held = read_held_out(dir);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->epoch, 4);
  EXPECT_EQ(held->seed, 9u);
  ASSERT_EQ(held->tasks.size(), 60u);
  // The same numbers from policy.pt on the same tasks (what `sacher eval --test-set` flies).
  auto env = e.make_env();
  const auto again = evaluate_held_out(*env, evaluation_tasks(*env, 9, 60),
                                       load_policy_fn(dir + "/policy.pt", env->spec()), 4, 9);
  for (size_t i = 0; i < 60; ++i) {
    EXPECT_EQ(held->tasks[i].success, again.tasks[i].success) << i;
    EXPECT_EQ(held->tasks[i].collision, again.tasks[i].collision) << i;
    EXPECT_EQ(held->tasks[i].collision_forced, again.tasks[i].collision_forced) << i;
    EXPECT_EQ(held->tasks[i].length, again.tasks[i].length) << i;
  }
  EXPECT_DOUBLE_EQ(held->clean_success(), again.clean_success());
  EXPECT_TRUE(std::isfinite(held->forced()));  // the UAV env tells forced collisions
  // Disjoint from the fixed tasks.
  const auto fixed = evaluation_tasks(*env, e.evaluation.seed, e.evaluation.episodes);
  const auto test = evaluation_tasks(*env, 9, 60);
  for (const auto& t : fixed) EXPECT_EQ(std::count(test.begin(), test.end(), t), 0);
  // The files read back as written.
  write_held_out(dir, again);
  const auto back = read_held_out(dir);
  ASSERT_TRUE(back.has_value());
  EXPECT_DOUBLE_EQ(back->success(), again.success());
  EXPECT_DOUBLE_EQ(back->clean_success_unforced(), again.clean_success_unforced());
  // Run again on a done trial: nothing to train, and the evaluation is not repeated.
  const auto stamp = std::filesystem::last_write_time(dir + "/heldout.yaml");
  train(e, 1, dir);
  EXPECT_EQ(std::filesystem::last_write_time(dir + "/heldout.yaml"), stamp);
}

// A kill between the final checkpoint and its policy export leaves the previous epoch's
// policy.pt beside a checkpoint of the last epoch; one between heldout.yaml and the stochastic
// evaluation leaves the latter missing. Run again, the trial must export and fly the final
// policy and write what is missing, as the straight run did.
TEST(HeldOut, AKillBeforeTheFinalExportOrEvaluationIsRepairedOnTheNextRun) {
  const ExperimentConfig e =
      parse_experiment(kUavLeversExperiment, "levers.yaml", {"evaluation.validation_episodes=40"});
  const std::string dir = testing::fresh_dir("trainer_final_export");
  train(e, 0, dir);  // SACHER: a deterministic and a stochastic evaluation
  const std::string policy = core::read_file(dir + "/policy.pt");
  const std::string held = core::read_file(dir + "/heldout.csv");
  const std::string stochastic = core::read_file(dir + "/heldout_stochastic.csv");
  ASSERT_NE(held, stochastic);

  // An untrained policy of the same shape stands in for the previous epoch's.
  auto env = e.make_env();
  const auto& spec = env->spec();
  const AlgorithmSpec& algo = e.algorithms[0];
  agents::ExportInfo info;
  info.env_id = spec.id;
  info.action_scale = spec.action_scale;
  agents::make_agent(algo.agent, {spec.obs_dim, spec.goal_dim, spec.action_dim}, 99,
                     env->input_features(algo.agent.input_features))
      ->export_policy(dir + "/policy.pt", info);
  ASSERT_NE(core::read_file(dir + "/policy.pt"), policy);
  for (const char* f :
       {"heldout.csv", "heldout.yaml", "heldout_stochastic.csv", "heldout_stochastic.yaml"})
    std::filesystem::remove(dir + "/" + f);
  train(e, 0, dir);
  EXPECT_EQ(core::read_file(dir + "/policy.pt"), policy);
  EXPECT_EQ(core::read_file(dir + "/heldout.csv"), held);
  EXPECT_EQ(core::read_file(dir + "/heldout_stochastic.csv"), stochastic);

  // Only the stochastic evaluation missing: it alone is flown again.
  const auto stamp = std::filesystem::last_write_time(dir + "/heldout.yaml");
  std::filesystem::remove(dir + "/heldout_stochastic.yaml");
  train(e, 0, dir);
  EXPECT_EQ(std::filesystem::last_write_time(dir + "/heldout.yaml"), stamp);
  ASSERT_TRUE(read_held_out(dir, "heldout_stochastic").has_value());
  EXPECT_EQ(core::read_file(dir + "/heldout_stochastic.csv"), stochastic);
}

TEST(Evaluation, TheTaskSetIsFixedBySeedAndSharedByAllTrials) {
  const ExperimentConfig e = parse_experiment(kPointExperiment, "point.yaml");
  auto env = e.make_env();
  const auto first = evaluation_tasks(*env, 7, 20);
  env->seed(123);
  env->reset();
  EXPECT_EQ(evaluation_tasks(*env, 7, 20), first);  // the env's own stream plays no part
  EXPECT_NE(evaluation_tasks(*env, 8, 20), first);
  // A policy that flies straight to the goal succeeds on every task.
  const PolicyFn to_goal = [](const float* in, float* out) {
    const float dx = in[2] - in[0], dy = in[3] - in[1];
    const float n = std::max(std::abs(dx), std::abs(dy));
    out[0] = dx / n, out[1] = dy / n;
  };
  std::vector<RolloutPath> paths;
  const EvalStats s = evaluate(*env, first, to_goal, &paths);
  EXPECT_DOUBLE_EQ(s.success, 1.0);
  EXPECT_DOUBLE_EQ(s.collision, 0.0);
  ASSERT_EQ(paths.size(), 20u);
  EXPECT_TRUE(paths[0].success);
  EXPECT_NEAR(paths[0].states.front()[0], first[0][0], 1e-6);  // starts at the task's start
  EXPECT_NEAR(paths[0].states.front()[1], first[0][1], 1e-6);
}

TEST(TrackingPipeline, ASmallExportedPolicyIsRolledOutAndFlown) {
  // GIVEN a small (untrained) SAC policy exported as TorchScript for the UAV env
  const std::string dir = testing::fresh_dir("pipeline");
  envs::UavEnv env;
  agents::AgentConfig config;
  config.hidden = {16, 16};
  auto agent = agents::make_agent(config, {5, 2, 1}, 1);
  agents::ExportInfo info;
  info.env_id = env.spec().id;
  info.action_scale = env.spec().action_scale;
  agent->export_policy(dir + "/policy.pt", info);
  // WHEN its path is rolled out from the file and flown by the hexarotor
  std::vector<RolloutPath> paths;
  evaluate(env, evaluation_tasks(env, 0, 1), load_policy_fn(dir + "/policy.pt", env.spec()),
           &paths);
  ASSERT_EQ(paths.size(), 1u);
  ASSERT_GE(paths[0].states.size(), 2u);
  const std::string md = run_tracking(paths[0], env.config().dt, "{}", dir + "/tracking", false);
  // THEN tracking.csv and tracking.md exist, every error is finite, and a path the vehicle
  // could not follow (an untrained policy may spin at full torque) is reported as such
  const auto table = core::read_csv(dir + "/tracking.csv");
  ASSERT_GT(table.rows.size(), 10u);
  double worst = 0;
  for (const auto& row : table.rows)
    for (const char* c : {"ex", "ey", "ez", "epsi"}) {
      ASSERT_TRUE(std::isfinite(row[table.column(c)]));
      worst = std::max(worst, std::abs(row[table.column(c)]));
    }
  EXPECT_NE(md.find("RMS position error"), std::string::npos);
  if (worst > 0.2) {
    EXPECT_NE(md.find("INFEASIBLE"), std::string::npos) << md;
  }
  // A policy file for another environment is refused by name.
  envs::PointEnv point;
  EXPECT_THROW(load_policy_fn(dir + "/policy.pt", point.spec()), core::Error);
}

}  // namespace
}  // namespace sacher::experiments
