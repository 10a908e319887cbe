// Strict config: every error kind names the file, the key path and (where known) the line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sacher/core/check.h"
#include "sacher/core/config.h"

namespace sacher::core {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << text

const char* kYaml =
    "env:\n"
    "  goal_radius: 0.5\n"
    "  name: uav\n"
    "agent:\n"
    "  tau: 0.005\n"
    "  hidden: [256, 256]\n"
    "seeds: [0, 1, 2, 3]\n";

TEST(Config, ReadsTypedValuesWithDefaultsAndRecordsTheResolvedTree) {
  auto root = Config::from_string(kYaml, "exp.yaml");
  auto env = root.child("env");
  EXPECT_DOUBLE_EQ(env.get("goal_radius", 1.0, greater_than(0.0)), 0.5);
  EXPECT_EQ(env.get<std::string>("name", "x"), "uav");
  EXPECT_EQ(env.get("max_steps", 200), 200);  // absent: default
  auto agent = root.child("agent");
  EXPECT_DOUBLE_EQ(agent.get("tau", 0.01, in_open_closed(0.0, 1.0)), 0.005);
  EXPECT_EQ(agent.get("hidden", std::vector<int>{64}), (std::vector<int>{256, 256}));
  EXPECT_EQ(root.get("seeds", std::vector<int>{}), (std::vector<int>{0, 1, 2, 3}));
  root.finish();
  const YAML::Node resolved = root.resolved();
  EXPECT_EQ(resolved["env"]["max_steps"].as<int>(), 200);
  EXPECT_DOUBLE_EQ(resolved["env"]["goal_radius"].as<double>(), 0.5);
  // The resolved text parses back to the same values.
  auto again = Config::from_string(root.resolved_yaml(), "resolved.yaml");
  EXPECT_EQ(again.child("env").get("max_steps", 0), 200);
}

TEST(Config, UnknownKeyNamesFileLineAndPath) {
  std::string text = kYaml;
  text.insert(text.find("seeds:"), "  tua: 0.1\n");
  auto root = Config::from_string(text, "exp.yaml");
  auto agent = root.child("agent");
  agent.get("tau", 0.005);
  agent.get("hidden", std::vector<int>{});
  root.child("env").get("goal_radius", 1.0);
  root.child("env").get<std::string>("name", "");
  root.get("seeds", std::vector<int>{});
  EXPECT_CONTAINS(error_of([&] { root.finish(); }), "exp.yaml:7: agent.tua: unknown key in agent");
}

TEST(Config, WrongTypeNamesTheKeyAndTheValue) {
  auto root = Config::from_string("agent:\n  batch_size: many\n", "exp.yaml");
  auto agent = root.child("agent");
  EXPECT_CONTAINS(error_of([&] { agent.get("batch_size", 256); }),
                  "exp.yaml:2: agent.batch_size: expected an integer, got 'many'");
  auto root2 = Config::from_string("agent:\n  hidden: 256\n", "exp.yaml");
  auto agent2 = root2.child("agent");
  EXPECT_CONTAINS(error_of([&] { agent2.get("hidden", std::vector<int>{}); }),
                  "agent.hidden: expected a list of integers, got '256'");
  auto root3 = Config::from_string("env: 3\n", "exp.yaml");
  EXPECT_CONTAINS(error_of([&] { root3.child("env"); }),
                  "env: expected a mapping of keys, got '3'");
  auto root4 = Config::from_string("seed: -1\n", "exp.yaml");
  EXPECT_CONTAINS(error_of([&] { root4.get<uint64_t>("seed", 0); }),
                  "seed: expected a non-negative integer, got '-1'");
}

TEST(Config, OutOfRangeNamesTheRule) {
  auto root = Config::from_string("agent:\n  tau: 1.5\n", "exp.yaml");
  auto agent = root.child("agent");
  EXPECT_CONTAINS(error_of([&] { agent.get("tau", 0.005, in_open_closed(0.0, 1.0)); }),
                  "exp.yaml:2: agent.tau: expected a value in (0, 1], got 1.5");
  auto root2 = Config::from_string("algo: sacc\n", "exp.yaml");
  EXPECT_CONTAINS(error_of([&] {
                    root2.get<std::string>("algo", "sac", one_of({"sac", "ddpg"}));
                  }),
                  "algo: expected one of {sac, ddpg}, got sacc");
}

TEST(Config, MalformedYamlNamesTheLine) {
  EXPECT_CONTAINS(error_of([] { Config::from_string("env:\n  a: [1, 2\n", "bad.yaml"); }),
                  "bad.yaml:");
  EXPECT_CONTAINS(error_of([] { Config::from_string("env:\n  a: [1, 2\n", "bad.yaml"); }),
                  "malformed YAML");
  EXPECT_CONTAINS(error_of([] { Config::from_string("- 1\n- 2\n", "list.yaml"); }),
                  "list.yaml: expected a mapping of keys at the top level");
}

TEST(Config, MissingFileNamesThePath) {
  EXPECT_CONTAINS(error_of([] { Config::load_file("/nonexistent/exp.yaml"); }),
                  "/nonexistent/exp.yaml: cannot open the config file");
}

TEST(Config, OverridesSetAnyKeyAndAreCheckedLikeTheFile) {
  auto root = Config::from_string(kYaml, "exp.yaml", {"env.goal_radius=0.25", "train.epochs=5"});
  EXPECT_DOUBLE_EQ(root.child("env").get("goal_radius", 1.0), 0.25);
  EXPECT_EQ(root.child("train").get("epochs", 1000), 5);
  // A bad override value names the override.
  auto bad = Config::from_string(kYaml, "exp.yaml", {"env.goal_radius=-2"});
  auto env = bad.child("env");
  EXPECT_CONTAINS(
      error_of([&] { env.get("goal_radius", 1.0, greater_than(0.0)); }),
      "exp.yaml (--set env.goal_radius): env.goal_radius: expected a value > 0, got -2");
  // An override of a key nobody reads is an unknown key.
  auto typo = Config::from_string(kYaml, "exp.yaml", {"env.goal_radus=0.5"});
  typo.child("env").get("goal_radius", 1.0);
  typo.child("env").get<std::string>("name", "");
  typo.child("agent").get("tau", 0.0);
  typo.child("agent").get("hidden", std::vector<int>{});
  typo.get("seeds", std::vector<int>{});
  EXPECT_CONTAINS(error_of([&] { typo.finish(); }),
                  "(--set env.goal_radus): env.goal_radus: unknown key");
  EXPECT_CONTAINS(error_of([] { Config::from_string(kYaml, "exp.yaml", {"env.goal_radius"}); }),
                  "expected key.path=value");
  EXPECT_CONTAINS(error_of([] { Config::from_string(kYaml, "exp.yaml", {"env.goal_radius.x=1"}); }),
                  "env.goal_radius is not a mapping");
}

TEST(Config, ListsOfMappingsHaveIndexedPaths) {
  auto root = Config::from_string(
      "algorithms:\n  - name: sac\n  - name: ddpg\n    lr: fast\n    typo: 1\n", "exp.yaml");
  auto algos = root.child_list("algorithms");
  ASSERT_EQ(algos.size(), 2u);
  EXPECT_EQ(algos[0].get<std::string>("name", ""), "sac");
  EXPECT_CONTAINS(error_of([&] { algos[1].get("lr", 0.1); }),
                  "exp.yaml:4: algorithms[1].lr: expected a number, got 'fast'");
  algos[1].get<std::string>("name", "");
  EXPECT_CONTAINS(error_of([&] { root.finish(); }), "exp.yaml:5: algorithms[1].typo: unknown key");
}

TEST(Config, RequiredKeyMissingIsAnError) {
  auto root = Config::from_string("a: 1\n", "exp.yaml");
  EXPECT_CONTAINS(error_of([&] { root.require<std::string>("name"); }),
                  "name: this key is required");
}

TEST(Config, LoadsFromFile) {
  const auto path = std::filesystem::temp_directory_path() / "sacher_test_config.yaml";
  std::ofstream(path) << kYaml;
  auto root = Config::load_file(path.string());
  EXPECT_EQ(root.source(), path.string());
  EXPECT_DOUBLE_EQ(root.child("env").get("goal_radius", 1.0), 0.5);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sacher::core

namespace sacher::core {
namespace {
// What sacher writes (held-out results, status, checkpoints' counters) prints each decimal
// fraction in its shortest form that reads back the same; integers and text stay as they are.
TEST(Config, WrittenYamlPrintsNumbersInTheirShortestForm) {
  YAML::Node y;
  y["share"] = 0.064;
  y["sum"] = 0.1 + 0.2;  // needs all 17 digits
  y["small"] = 1e-6;
  y["interval"].push_back(0.049549663211729086);
  y["seed"] = uint64_t{18446744073709551615u};
  y["label"] = "ddpg+exploration_noise=0.1";
  y["quoted"] = YAML::Load("'0.10'");
  const std::string text = to_yaml_text(y);
  EXPECT_NE(text.find("share: 0.064\n"), std::string::npos) << text;
  EXPECT_NE(text.find("sum: 0.30000000000000004\n"), std::string::npos) << text;
  EXPECT_NE(text.find("small: 1e-06\n"), std::string::npos) << text;
  EXPECT_NE(text.find("seed: 18446744073709551615\n"), std::string::npos) << text;
  EXPECT_NE(text.find("label: ddpg+exploration_noise=0.1\n"), std::string::npos) << text;
  const YAML::Node back = YAML::Load(text);
  EXPECT_EQ(back["share"].as<double>(), 0.064);
  EXPECT_EQ(back["sum"].as<double>(), 0.1 + 0.2);
  EXPECT_EQ(back["interval"][0].as<double>(), 0.049549663211729086);
  EXPECT_EQ(back["quoted"].as<std::string>(), "0.10");
}
}  // namespace
}  // namespace sacher::core
