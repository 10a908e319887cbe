#pragma once
// Helpers for the agent suites: fake batches from a seeded core::Rng, small configs, tensor
// snapshots and temporary folders.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "sacher/agents/agent.h"
#include "sacher/core/files.h"
#include "sacher/core/replay.h"
#include "sacher/core/rng.h"

namespace sacher::agents::testing {

/// UAV sizes: [x, y, z, psi, psi_dot] + [gx, gy] -> yaw torque.
inline AgentDims uav_dims() { return {5, 2, 1}; }

/// Table 1 defaults for `algorithm` (default_agent_config).
inline AgentConfig table1_config(const std::string& algorithm) {
  return default_agent_config(algorithm);
}

/// Small networks for fast tests.
inline AgentConfig small_config(const std::string& algorithm) {
  AgentConfig c = table1_config(algorithm);
  c.hidden = {16, 16};
  c.batch_size = 32;
  return c;
}

/// Fills one row of raw UAV-like inputs: positions in [0, 20], z in [0, 10], angles, goals.
inline void fill_inputs(float* row, int dim, core::Rng& rng) {
  for (int j = 0; j < dim; ++j) {
    const double hi = (j == 2) ? 10.0 : (j == 3 || j == 4) ? 3.0 : 20.0;
    const double lo = (j == 3 || j == 4) ? -3.0 : 0.0;
    row[j] = static_cast<float>(core::uniform(rng, lo, hi));
  }
}

/// A fake batch of `size` transitions with UAV-like inputs, rewards in [-1, 0] and ~10% terminals.
inline core::Batch fake_batch(core::Rng& rng, int size, const AgentDims& dims) {
  core::Batch batch;
  batch.resize(size, dims.obs_dim, dims.goal_dim, dims.action_dim);
  const int d = dims.obs_dim + dims.goal_dim;
  for (int i = 0; i < size; ++i) {
    fill_inputs(&batch.obs_goal[static_cast<size_t>(i) * d], d, rng);
    for (int j = 0; j < d; ++j) {
      batch.next_obs_goal[static_cast<size_t>(i) * d + j] =
          batch.obs_goal[static_cast<size_t>(i) * d + j] +
          static_cast<float>(core::uniform(rng, -0.2, 0.2));
    }
    for (int j = 0; j < dims.action_dim; ++j)
      batch.action[static_cast<size_t>(i) * dims.action_dim + j] =
          static_cast<float>(core::uniform(rng, -1.0, 1.0));
    batch.reward[i] = static_cast<float>(core::uniform(rng, -1.0, 0.0));
    batch.done[i] = core::uniform01(rng) < 0.1 ? 1.0f : 0.0f;
  }
  return batch;
}

/// The batch of step `step`: the same for every agent and run. Odd steps carry a per-row
/// discount gamma^m (m in 1..3, gamma 0.99), as the n-step sampler writes it, so the updates'
/// n-step targets meet the oracles too.
inline core::Batch batch_for_step(int step, int size, const AgentDims& dims) {
  core::Rng rng = core::make_rng(1234, "batch-" + std::to_string(step));
  core::Batch batch = fake_batch(rng, size, dims);
  if (step % 2 == 1) {
    batch.discount.resize(static_cast<size_t>(size));
    for (int i = 0; i < size; ++i)
      batch.discount[i] =
          static_cast<float>(std::pow(0.99, 1 + static_cast<int>(core::uniform01(rng) * 3)));
  }
  return batch;
}

/// `n` rows of raw inputs from `rng`.
inline std::vector<float> fake_inputs(core::Rng& rng, int n, const AgentDims& dims) {
  const int d = dims.obs_dim + dims.goal_dim;
  std::vector<float> x(static_cast<size_t>(n) * d);
  for (int i = 0; i < n; ++i) fill_inputs(&x[static_cast<size_t>(i) * d], d, rng);
  return x;
}

/// Deep copies of tensors (values at this instant).
inline std::vector<torch::Tensor> snapshot(const std::vector<torch::Tensor>& tensors) {
  std::vector<torch::Tensor> out;
  for (const auto& t : tensors) out.push_back(t.detach().clone());
  return out;
}

/// Whether two tensor lists are elementwise identical (bit for bit).
inline bool identical(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!torch::equal(a[i], b[i])) return false;
  return true;
}

/// Whether every tensor of `after` differs somewhere from its counterpart in `before`.
inline bool all_moved(const std::vector<torch::Tensor>& before,
                      const std::vector<torch::Tensor>& after) {
  for (size_t i = 0; i < before.size(); ++i)
    if (torch::equal(before[i], after[i])) return false;
  return true;
}

/// A fresh folder under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("sacher_agents_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Single-threaded torch for every test (bitwise reproducibility).
class AgentTest : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }
};

/// The same, parameterised by algorithm name.
class AlgorithmTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { at::set_num_threads(1); }
};

}  // namespace sacher::agents::testing
