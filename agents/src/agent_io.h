#pragma once
// Plumbing shared by the agent implementations (private to the library): the device, config,
// dims and batch checks, exploration noise, TorchScript export. Checkpoints: checkpoint.h.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"
#include "sacher/core/rng.h"

namespace sacher::agents::detail {

/// The torch device of config.device.
torch::Device torch_device(Device device);
/// Throws Error unless every dim is positive (goal_dim may be 0).
void check_dims(const AgentDims& dims);
/// obs_dim + goal_dim.
inline int64_t input_dim(const AgentDims& dims) { return dims.obs_dim + dims.goal_dim; }
/// Runs check_agent_config and check_dims, then returns `config` (for constructor lists).
const AgentConfig& checked(const AgentConfig& config, const AgentDims& dims);
/// Layer sizes {in, hidden..., out}.
std::vector<int64_t> mlp_sizes(int64_t in, const std::vector<int>& hidden, int64_t out);
/// `count` critics of layer sizes `sizes` (SAC, DDPG and TD3 alike), initialised from
/// `generator` one after the other, and their frozen target copies; all moved to `device`.
void make_critics(size_t count, const std::vector<int64_t>& sizes, Activation activation,
                  at::Generator& generator, const torch::Device& device, std::vector<Mlp>& critics,
                  std::vector<Mlp>& targets);

/// Throws Error naming the mismatch unless the batch's dims are the agent's and its arrays are
/// sized for batch.size rows (discount: none or one per row).
void check_batch(const core::Batch& batch, const AgentDims& dims);

/// action[i] = clip(action[i] + std * normal01(rng), -1, 1) for i in [0, count).
void add_exploration_noise(float* action, int64_t count, double std, core::Rng& rng);
/// One step of `count` Ornstein-Uhlenbeck processes of mean 0 (SB3's
/// OrnsteinUhlenbeckActionNoise, in double as its numpy state), then the noisy actions:
/// state[i] += theta (0 - state[i]) dt + sigma sqrt(dt) normal01(rng), then action[i] =
/// clip(action[i] + state[i], -1, 1), for i in [0, count) in order.
void add_ornstein_uhlenbeck_noise(float* action, int64_t count, double sigma, double theta,
                                  double dt, double* state, core::Rng& rng);

/// A deterministic policy as a chain of linear layers: the activation after every layer but
/// the last, tanh after the last (the agent's action in [-1, 1]).
struct PolicyChain {
  std::vector<torch::Tensor> weights;  ///< [out, in] each
  std::vector<torch::Tensor> biases;   ///< [out] each
  Activation activation = Activation::kRelu;
  /// > 0: the last layer's output clamped to [-clip_last, clip_last] before tanh (gSDE's mean).
  double clip_last = 0.0;
};

/// Builds the TorchScript module (normaliser, chain, tanh, clip, action_scale) and writes it
/// atomically to `path`; throws Error naming the path or a bad ExportInfo.
void export_tanh_policy(const std::string& path, const ExportInfo& info,
                        const std::string& algorithm, const AgentDims& dims,
                        const PolicyChain& chain, const ObsNormalizer& normalizer);

}  // namespace sacher::agents::detail
