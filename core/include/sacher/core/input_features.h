#pragma once
// Input features: a fixed function from a network's raw input row [observation, desired_goal]
// to the vector the networks see (torch-free). An environment declares the feature sets it
// offers (GoalEnv::input_feature_sets); an agent applies the chosen one to every network input
// (acting, the normaliser, both sides of every update, relabelled goals included), and the
// exported policy computes it inside from the raw input with the TorchScript source given here,
// so a policy file still takes the raw [B, obs_dim + goal_dim] input.
//
// The features carry the same information as the raw input, in a form an MLP reads easily
// (e.g. the bearing to the goal as cos / sin instead of absolute positions and a wrapped
// heading). "raw" is the identity every environment offers.
#include <functional>
#include <string>

namespace sacher::core {

struct InputFeatures {
  std::string name = "raw";
  int obs_dim = 0;     ///< raw observation size
  int goal_dim = 0;    ///< raw goal size
  int output_dim = 0;  ///< features per row (obs_dim + goal_dim for "raw")
  /// out: [n, output_dim] from raw: [n, obs_dim + goal_dim], both row-major float32.
  std::function<void(const float* raw, int n, float* out)> compute;
  /// TorchScript source of a method `def features(self, x: Tensor) -> Tensor` that computes
  /// the same function on a [B, obs_dim + goal_dim] float32 tensor; empty for "raw".
  std::string torchscript;

  int input_dim() const { return obs_dim + goal_dim; }
  bool identity() const { return name == "raw"; }
};

/// The identity feature set of an environment with these sizes.
inline InputFeatures raw_features(int obs_dim, int goal_dim) {
  InputFeatures f;
  f.obs_dim = obs_dim;
  f.goal_dim = goal_dim;
  f.output_dim = obs_dim + goal_dim;
  const int width = obs_dim + goal_dim;
  f.compute = [width](const float* raw, int n, float* out) {
    for (long i = 0; i < static_cast<long>(n) * width; ++i) out[i] = raw[i];
  };
  return f;
}

}  // namespace sacher::core
