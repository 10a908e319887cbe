// Seeded streams, atomic files and CSV round trips.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sacher/core/check.h"
#include "sacher/core/csv.h"
#include "sacher/core/files.h"
#include "sacher/core/rng.h"

namespace sacher::core {
namespace {

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sacher_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(Rng, StreamsAreDerivedFromTheTrialSeedByTheDocumentedFormula) {
  // splitmix64(seed ^ fnv1a64(name)): FNV-1a of "" is the offset basis.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafull);
  EXPECT_EQ(derive_seed(7, "env"), splitmix64(7 ^ fnv1a64("env")));
  EXPECT_NE(derive_seed(7, "env"), derive_seed(7, "sampler"));
  EXPECT_NE(derive_seed(7, "env"), derive_seed(8, "env"));
  Rng a = make_rng(3, "env"), b = make_rng(3, "env");
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
}

TEST(Rng, StateRoundTripContinuesTheSameSequence) {
  Rng rng(42);
  for (int i = 0; i < 5; ++i) rng();
  const std::string state = rng_state(rng);
  Rng restored;
  set_rng_state(restored, state);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(rng(), restored());
  EXPECT_THROW(set_rng_state(restored, "not a state"), Error);
}

TEST(Rng, UniformAndNormalHaveTheirMoments) {
  Rng rng(1);
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u;
    const double z = normal01(rng);
    nsum += z, nsum2 += z * z;
    ASSERT_LT(uniform_index(rng, 7), 7u);
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12, 0.003);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum2 / n, 1.0, 0.01);
}

TEST(Files, AtomicWriteReplacesAndLeavesNoTemporary) {
  const std::string dir = temp_dir("files");
  const std::string path = dir + "/a.txt";
  write_file_atomic(path, "first");
  write_file_atomic(path, "second");
  EXPECT_EQ(read_file(path), "second");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(write_file_atomic(dir + "/missing/a.txt", "x"), Error);
  EXPECT_THROW(read_file(dir + "/nothing"), Error);
}

TEST(Files, StaleTemporariesOfDeadProcessesAreRemoved) {
  const std::string dir = temp_dir("stale");
  // A pid above the kernel's limit (pid_max <= 2^22) belongs to no process.
  const std::string dead = dir + "/status.yaml.tmp.99999999";
  const std::string mine = dir + "/progress.csv.tmp." + std::to_string(::getpid());
  write_file_atomic(dir + "/status.yaml", "kept");
  write_file_atomic(dir + "/notes.tmp.txt", "kept: not a pid suffix");
  for (const std::string& path : {dead, mine}) std::ofstream(path) << "half";
  std::filesystem::create_directories(dir + "/sub");
  std::ofstream(dir + "/sub/a.tmp.99999999") << "subfolders are left alone";
  EXPECT_EQ(remove_stale_temporaries(dir), 1);
  EXPECT_FALSE(path_exists(dead));
  EXPECT_TRUE(path_exists(mine));
  EXPECT_TRUE(path_exists(dir + "/status.yaml"));
  EXPECT_TRUE(path_exists(dir + "/notes.tmp.txt"));
  EXPECT_TRUE(path_exists(dir + "/sub/a.tmp.99999999"));
  EXPECT_EQ(remove_stale_temporaries(dir + "/missing"), 0);
}

TEST(Csv, RoundTripAndResumeKeepTheFirstRows) {
  const std::string dir = temp_dir("csv");
  const std::string path = dir + "/progress.csv";
  CsvWriter w(path, {"epoch", "success"});
  w.append({1, 0.25});
  w.append({2, 0.5});
  w.append({3, 1.0 / 3.0});
  CsvTable t = read_csv(path);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"epoch", "success"}));
  EXPECT_NEAR(t.rows[2][t.column("success")], 1.0 / 3.0, 1e-10);
  EXPECT_EQ(read_file(path), "epoch,success\n1,0.25\n2,0.5\n3,0.3333333333\n");
  CsvWriter again(path, {"epoch", "success"});
  again.resume(2);
  again.append({3, 0.75});
  EXPECT_EQ(read_file(path), "epoch,success\n1,0.25\n2,0.5\n3,0.75\n");
  CsvWriter other(path, {"epoch", "loss"});
  EXPECT_THROW(other.resume(1), Error);
  EXPECT_THROW(t.column("nope"), Error);
  EXPECT_EQ(format_number(std::nan("")), "nan");
}

TEST(Checks, ErrorCarriesTheMessageAndTheCheckLocation) {
  try {
    SACHER_CHECK(1 + 1 == 3, "arithmetic broke: " << 2);
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arithmetic broke: 2 [at tests/core/test_core_util.cpp:"),
              std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace sacher::core
