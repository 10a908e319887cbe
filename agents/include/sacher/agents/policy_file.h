#pragma once
// Reads a policy written by Agent::export_policy (TorchScript) and runs it (torch-free header).
//
// The file's forward takes raw inputs [B, obs_dim + goal_dim] float32, exactly as the
// environment gives [observation, desired_goal], and returns environment actions
// [B, action_dim] = clip(a, -1, 1) * action_scale; the observation normaliser is inside. In
// Python: torch.jit.load(path)(x), with the attributes obs_dim, goal_dim, action_dim,
// action_scale, env_id, algorithm.
#include <memory>
#include <string>
#include <vector>

namespace sacher::agents {

/// A loaded TorchScript policy file.
class PolicyFile {
 public:
  /// Loads `path`; throws core::Error naming the file when it is missing, not TorchScript or
  /// not a sacher policy (missing attributes).
  explicit PolicyFile(const std::string& path);
  ~PolicyFile();
  PolicyFile(PolicyFile&&) noexcept;
  PolicyFile& operator=(PolicyFile&&) noexcept;

  /// Environment actions for `n` raw inputs. obs_goal: [n, obs_dim + goal_dim] float32
  /// row-major; env_action: [n, action_dim], written by the call.
  void act(const float* obs_goal, int n, float* env_action) const;

  int obs_dim() const;
  int goal_dim() const;
  int action_dim() const;
  /// [action_dim]: env action = clip(a, -1, 1) * action_scale.
  const std::vector<float>& action_scale() const;
  /// The environment the policy was trained on, e.g. "uav-landing-v0".
  std::string env_id() const;
  /// "sac", "ddpg" or "td3".
  std::string algorithm() const;
  /// The file it was loaded from.
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sacher::agents
