// ReplayStorage save/load: a resumed run samples the same batches bit for bit; bad files
// give errors that name the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "replay_test_util.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::replay_test {
namespace {

using core::Batch;
using core::Error;
using core::HerConfig;
using core::HerSampler;
using core::HerStrategy;
using core::ReplayStorage;
using core::UniformSampler;

// A fresh folder for one test's files.
std::string test_dir(const std::string& name) {
  const std::string dir = std::string(SACHER_BINARY_DIR) + "/test_replay_files/" + name + "." +
                          std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  core::make_dirs(dir);
  return dir;
}

void expect_error(const std::function<void()>& fn, const std::string& part1,
                  const std::string& part2) {
  try {
    fn();
    ADD_FAILURE() << "no error; expected one containing '" << part1 << "' and '" << part2 << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(part1), std::string::npos) << what;
    EXPECT_NE(what.find(part2), std::string::npos) << what;
  }
}

void expect_same_batch(const Batch& a, const Batch& b) {
  ASSERT_EQ(a.size, b.size);
  EXPECT_EQ(a.obs_goal, b.obs_goal);
  EXPECT_EQ(a.next_obs_goal, b.next_obs_goal);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.done, b.done);
}

// A storage that has wrapped and retired episodes.
ReplayStorage filled_storage(Rng& rng) {
  ReplayStorage storage(kDims, 300);
  for (int n = 0; n < 45; ++n) {
    storage.add_episode(make_episode(3 + static_cast<int>(core::uniform_index(rng, 18)), rng));
  }
  return storage;
}

TEST(ReplayFile, RoundTripGivesIdenticalBatches) {
  const std::string dir = test_dir("round_trip");
  const std::string path = dir + "/replay.bin";
  Rng rng(40);
  ReplayStorage storage = filled_storage(rng);
  ASSERT_GT(storage.episodes_added(), storage.num_episodes()) << "the test needs retired episodes";
  storage.save(path);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "replay.bin") << "a temporary file was left behind";
  }

  ReplayStorage loaded(kDims, 300);
  loaded.load(path);
  EXPECT_EQ(loaded.size(), storage.size());
  EXPECT_EQ(loaded.num_episodes(), storage.num_episodes());
  EXPECT_EQ(loaded.episodes_added(), storage.episodes_added());
  EXPECT_EQ(loaded.transitions_added(), storage.transitions_added());
  EXPECT_EQ(loaded.rows_per_step(), storage.rows_per_step());

  FakeGoalFunctions fake;
  HerSampler her_a(HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  HerSampler her_b(HerConfig{HerStrategy::kFuture, 4}, fake.bind());
  UniformSampler uni_a, uni_b;
  Rng sampler_rng(77);
  Rng resumed_rng;
  core::set_rng_state(resumed_rng, core::rng_state(sampler_rng));
  Batch a, b;
  // The same episodes keep arriving after the restart; both must stay identical.
  Rng episode_rng(41);
  for (int round = 0; round < 3; ++round) {
    for (int n = 0; n < 5; ++n) {
      her_a.sample(storage, 256, sampler_rng, a);
      her_b.sample(loaded, 256, resumed_rng, b);
      expect_same_batch(a, b);
      uni_a.sample(storage, 256, sampler_rng, a);
      uni_b.sample(loaded, 256, resumed_rng, b);
      expect_same_batch(a, b);
    }
    for (int n = 0; n < 7; ++n) {
      const EpisodeData e =
          make_episode(3 + static_cast<int>(core::uniform_index(episode_rng, 18)), episode_rng);
      storage.add_episode(e);
      loaded.add_episode(e);
    }
  }
}

TEST(ReplayFile, EmptyStorageRoundTrip) {
  const std::string path = test_dir("empty") + "/replay.bin";
  ReplayStorage empty(kDims, 50);
  empty.save(path);
  Rng rng(42);
  ReplayStorage target(kDims, 50);
  target.add_episode(make_episode(5, rng));
  target.load(path);
  EXPECT_FALSE(target.can_sample());
  EXPECT_EQ(target.episodes_added(), 0);
}

TEST(ReplayFile, BadFilesGiveErrorsNamingTheFile) {
  const std::string dir = test_dir("bad");
  const std::string path = dir + "/replay.bin";
  Rng rng(43);
  ReplayStorage storage = filled_storage(rng);
  storage.save(path);
  const std::string good = core::read_file(path);

  ReplayStorage target(kDims, 300);
  target.add_episode(make_episode(6, rng));
  const auto load = [&](const std::string& p) { return [&target, p] { target.load(p); }; };

  expect_error(load(dir + "/missing.bin"), dir + "/missing.bin", "cannot read");

  ReplayStorage other_dims(ReplayDims{kObs + 1, kGoal, kAct}, 300);
  expect_error([&] { other_dims.load(path); }, path, "dims obs 3, goal 2, action 2");
  ReplayStorage other_capacity(kDims, 301);
  expect_error([&] { other_capacity.load(path); }, path, "capacity 300");

  const auto write = [&](const std::string& name, const std::string& content) {
    const std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  };
  expect_error(load(write("truncated.bin", good.substr(0, good.size() - 100))), "truncated.bin",
               "truncated");
  expect_error(load(write("short.bin", good.substr(0, 40))), "short.bin", "truncated");
  expect_error(load(write("text.bin", std::string(200, 'x'))), "text.bin", "not a sacher replay");
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expect_error(load(write("flipped.bin", flipped)), "flipped.bin", "checksum");
  std::string version = good;
  version[8] = 9;
  expect_error(load(write("version.bin", version)), "version.bin", "version 9");
  std::string counters = good;
  counters[40] ^= 0x7f;  // inside the `filled` counter
  expect_error(load(write("counters.bin", counters)), "counters.bin", "replay file");

  // A failed load leaves the storage as it was.
  EXPECT_EQ(target.episodes_added(), 1);
  EXPECT_EQ(target.size(), 6);
  expect_error([&] { storage.save(dir + "/no/such/folder/replay.bin"); }, "no/such/folder",
               "cannot write");
}

}  // namespace
}  // namespace sacher::replay_test
