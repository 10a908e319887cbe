// Learning on the toy point env (design: an agent must visibly learn it within seconds).
// Budgets are env steps and updates, fixed by the experiment text; each run takes seconds.
#include <gtest/gtest.h>

#include <algorithm>

#include "sacher/core/logging.h"
#include "sacher/experiments/runner.h"
#include "sacher/experiments/trainer.h"
#include "test_helpers.h"

namespace sacher::experiments {
namespace {

struct Learned {
  double final_success;  // the last evaluation
  double best_success;   // the best evaluation within the budget
};

// Evaluation success of `preset` on the point env within `epochs` epochs of 20 episodes and
// 30 updates each (600 updates per epoch).
Learned learn(const std::string& preset, const std::string& reward, int epochs,
              const std::string& agent_extra = "", double goal_radius = 0.1) {
  const std::string yaml =
      "name: learn\n"
      "env: {name: point, reward: " +
      reward + ", max_steps: 30, goal_radius: " + std::to_string(goal_radius) +
      "}\n"
      "algorithms:\n"
      "  - name: " +
      preset +
      "\n"
      "    agent: {hidden: [64, 64], batch_size: 128" +
      agent_extra +
      "}\n"
      "seeds: [0]\n"
      "train: {epochs: " +
      std::to_string(epochs) +
      ", episodes_per_epoch: 20, updates_per_episode: 30,\n"
      "        random_steps: 300, learning_starts: 300, checkpoint_every: 100}\n"
      "evaluation: {episodes: 100}\n";
  const ExperimentConfig e = parse_experiment(yaml, "learn.yaml");
  const std::string dir = testing::fresh_dir("learn_" + preset + "_" + reward);
  set_torch_threads(1);
  Trainer(e, e.trials()[0], dir, core::make_logger("learn", dir + "/train.log", false)).run();
  const auto table = core::read_csv(dir + "/progress.csv");
  Learned out{0, 0};
  for (const auto& row : table.rows)
    out.best_success = std::max(out.best_success, row[table.column("eval_success")]);
  out.final_success = table.rows.back()[table.column("eval_success")];
  std::printf("%s, %s reward, %d epochs: eval success final %.2f, best %.2f\n", preset.c_str(),
              reward.c_str(), epochs, out.final_success, out.best_success);
  return out;
}

TEST(Learning, SacherSolvesTheSparseTaskThatPlainSacDoesNot) {
  // Same budget (12 epochs, 7200 updates), same sparse reward: only HER sees successes.
  EXPECT_GE(learn("sacher", "sparse", 12).final_success, 0.9);
  EXPECT_LT(learn("sac", "sparse", 12).best_success, 0.5);
}

TEST(Learning, DdpgWithHerSolvesTheSparseTask) {
  EXPECT_GE(learn("ddpg_her", "sparse", 8).final_success, 0.9);
}

TEST(Learning, Td3WithHerSolvesTheSparseTask) {
  EXPECT_GE(learn("td3_her", "sparse", 8).final_success, 0.9);
}

TEST(Learning, SacSolvesTheDenseTask) {
  EXPECT_GE(learn("sac", "dense", 12, ", initial_alpha: 0.1").final_success, 0.9);
}

TEST(Learning, DdpgSolvesTheDenseTask) {
  // DDPG reaches 90 % and then oscillates (its known instability): the budget asks it to
  // reach the threshold once, on a landing area twice as wide.
  EXPECT_GE(learn("ddpg", "dense", 10, "", 0.2).best_success, 0.9);
}

// The standard tasks' envs, each learned in seconds at small sizes (experiments/standard has
// the published protocols). `yaml` is a whole experiment with one algorithm and one seed; the
// result is its progress.csv column `column` per epoch.
std::vector<double> learn_curve(const std::string& name, const std::string& yaml,
                                const std::string& column) {
  const ExperimentConfig e = parse_experiment(yaml, name + ".yaml");
  const std::string dir = testing::fresh_dir("learn_" + name);
  set_torch_threads(1);
  Trainer(e, e.trials()[0], dir, core::make_logger("learn", dir + "/train.log", false)).run();
  const auto table = core::read_csv(dir + "/progress.csv");
  std::vector<double> curve;
  for (const auto& row : table.rows) curve.push_back(row[table.column(column)]);
  std::printf("%s: %s per epoch:", name.c_str(), column.c_str());
  for (double v : curve) std::printf(" %.3g", v);
  std::printf("\n");
  return curve;
}

TEST(Learning, SacRaisesThePendulumReturnFromChance) {
  // 6000 env steps (30 episodes of 200), one update per step at RLtools' sizes. Uniform
  // random torques score about -1200 per episode; a swung-up pendulum about -150.
  const auto curve =
      learn_curve("pendulum_sac",
                  "name: p\nenv: {name: pendulum}\nalgorithms:\n  - name: sac\n"
                  "    agent: {hidden: [64, 64], batch_size: 100, lr_actor: 1.0e-3,\n"
                  "            lr_critic: 1.0e-3, lr_alpha: 1.0e-3}\n"
                  "seeds: [0]\n"
                  "train: {epochs: 6, episodes_per_epoch: 5, schedule: per_step,\n"
                  "        random_steps: 100, learning_starts: 100,\n"
                  "        checkpoint_every: 100, tensorboard: false}\n"
                  "evaluation: {episodes: 10, test_episodes: 10}\n",
                  "eval_return");
  EXPECT_LT(curve.front(), -700);
  EXPECT_GT(curve.back(), -400);
}

// Bit flipping with 8 bits and a random goal per episode: only HER sees a success. A low
// initial temperature: from SB3's 1.0 the entropy bonus outweighs the -1 rewards for
// thousands of steps.
std::vector<double> learn_bits(const std::string& preset, int epochs) {
  return learn_curve(
      "bits_" + preset,
      "name: b\nenv: {name: bit_flipping, n_bits: 8}\nalgorithms:\n  - name: " + preset +
          "\n    agent: {hidden: [64, 64], batch_size: 128, gamma: 0.98, "
          "initial_alpha: 0.05}\n" +
          (preset == "sacher" ? "    replay: {her_strategy: future}\n" : "") +
          "seeds: [0]\n"
          "train: {epochs: " +
          std::to_string(epochs) +
          ", episodes_per_epoch: 50, schedule: per_step,\n"
          "        random_steps: 400, learning_starts: 400,\n"
          "        checkpoint_every: 100, tensorboard: false}\n"
          "evaluation: {episodes: 100, test_episodes: 10}\n",
      "eval_success");
}

TEST(Learning, SacherFlipsTheBitsThatPlainSacCannot) {
  // 20 epochs of 50 episodes (at most 8000 env steps, one update per step).
  const auto her = learn_bits("sacher", 20);
  EXPECT_GE(her.back(), 0.8);
  const auto plain = learn_bits("sac", 20);
  EXPECT_LE(*std::max_element(plain.begin(), plain.end()), 0.1);
}

TEST(Learning, SacherLearnsToPark) {
  // parking-v0 (2021): at most 20k env steps, one update per step, small networks. Random
  // actions park about 1 % of the time (the report's reference row).
  const auto curve = learn_curve(
      "parking_sacher",
      "name: p\nenv: {name: parking}\nalgorithms:\n  - name: sacher\n"
      "    agent: {hidden: [64, 64], batch_size: 256, gamma: 0.98, lr_actor: 1.0e-3,\n"
      "            lr_critic: 1.0e-3, lr_alpha: 1.0e-3}\n"
      "    replay: {her_strategy: future, her_k: 4, her_variant: sampled}\n"
      "seeds: [0]\n"
      "train: {epochs: 10, episodes_per_epoch: 20, schedule: per_step, random_steps: 100,\n"
      "        learning_starts: 100, checkpoint_every: 100, tensorboard: false}\n"
      "evaluation: {episodes: 50, test_episodes: 10}\n",
      "eval_success");
  EXPECT_LE(curve.front(), 0.1);
  EXPECT_GE(*std::max_element(curve.end() - 3, curve.end()), 0.2);
}

TEST(Learning, OrnsteinUhlenbeckNoiseFindsTheMountainCarGoal) {
  // MountainCarContinuous: the goal needs momentum, which temporally correlated noise builds
  // and independent noise of the same std (0.5) does not. 12 training episodes of TD3 each.
  const auto episodes_at_goal = [](const std::string& noise) {
    const auto curve = learn_curve(
        "mountain_car_" + noise,
        "name: m\nenv: {name: mountain_car}\nalgorithms:\n  - name: td3\n"
        "    agent: {hidden: [64, 64], batch_size: 100, lr_actor: 1.0e-3, lr_critic: 1.0e-3,\n"
        "            exploration_noise: 0.5, noise_type: " +
            noise +
            "}\n"
            "seeds: [0]\n"
            "train: {epochs: 4, episodes_per_epoch: 3, schedule: per_step, random_steps: 100,\n"
            "        learning_starts: 100, checkpoint_every: 100, tensorboard: false}\n"
            "evaluation: {episodes: 3, test_episodes: 3}\n",
        "train_success");
    double episodes = 0;
    for (double share : curve) episodes += 3 * share;
    return episodes;
  };
  EXPECT_GE(episodes_at_goal("ornstein_uhlenbeck"), 1.0);
  EXPECT_EQ(episodes_at_goal("normal"), 0.0);
}

}  // namespace
}  // namespace sacher::experiments
