// The agents' plumbing (agent_io.h): the device, the config and dims checks, layer sizes, the
// batch check and exploration noise (Gaussian, Ornstein-Uhlenbeck).
#include "agent_io.h"

#include <algorithm>
#include <cmath>

#include "sacher/core/check.h"

namespace sacher::agents::detail {

torch::Device torch_device(Device) { return torch::Device(torch::kCPU); }

void check_dims(const AgentDims& dims) {
  SACHER_CHECK(dims.obs_dim >= 1 && dims.goal_dim >= 0 && dims.action_dim >= 1,
               "agent dims: expected obs_dim >= 1, goal_dim >= 0, action_dim >= 1, got "
                   << dims.obs_dim << ", " << dims.goal_dim << ", " << dims.action_dim);
}

const AgentConfig& checked(const AgentConfig& config, const AgentDims& dims) {
  check_agent_config(config);
  check_dims(dims);
  return config;
}

std::vector<int64_t> mlp_sizes(int64_t in, const std::vector<int>& hidden, int64_t out) {
  std::vector<int64_t> sizes = {in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

void make_critics(size_t count, const std::vector<int64_t>& sizes, Activation activation,
                  at::Generator& generator, const torch::Device& device, std::vector<Mlp>& critics,
                  std::vector<Mlp>& targets) {
  for (size_t i = 0; i < count; ++i) {
    critics.push_back(Mlp(sizes, activation, false));
    // A separate instance holding a copy (a holder copy would alias the network).
    targets.push_back(Mlp(sizes, activation, false));
  }
  for (Mlp& q : critics) init_linear_layers(*q, generator);
  for (size_t i = 0; i < count; ++i) {
    copy_parameters(targets[i]->parameters(), critics[i]->parameters());
    for (auto& p : targets[i]->parameters()) p.requires_grad_(false);
    critics[i]->to(device);
    targets[i]->to(device);
  }
}

void add_exploration_noise(float* action, int64_t count, double std, core::Rng& rng) {
  for (int64_t i = 0; i < count; ++i) {
    const float noisy = action[i] + static_cast<float>(std * core::normal01(rng));
    action[i] = std::min(1.0f, std::max(-1.0f, noisy));
  }
}

void add_ornstein_uhlenbeck_noise(float* action, int64_t count, double sigma, double theta,
                                  double dt, double* state, core::Rng& rng) {
  const double scale = sigma * std::sqrt(dt);
  for (int64_t i = 0; i < count; ++i) {
    state[i] = state[i] + theta * (0.0 - state[i]) * dt + scale * core::normal01(rng);
    const float noisy = action[i] + static_cast<float>(state[i]);
    action[i] = std::min(1.0f, std::max(-1.0f, noisy));
  }
}

void check_batch(const core::Batch& batch, const AgentDims& dims) {
  SACHER_CHECK(batch.size >= 1, "update: the batch is empty");
  SACHER_CHECK(batch.obs_dim == dims.obs_dim && batch.goal_dim == dims.goal_dim &&
                   batch.action_dim == dims.action_dim,
               "update: batch dims (obs "
                   << batch.obs_dim << ", goal " << batch.goal_dim << ", action "
                   << batch.action_dim << ") differ from the agent's (obs " << dims.obs_dim
                   << ", goal " << dims.goal_dim << ", action " << dims.action_dim << ")");
  const int64_t b = batch.size, d = input_dim(dims), a = dims.action_dim;
  SACHER_CHECK(batch.obs_goal.size() == static_cast<size_t>(b * d) &&
                   batch.next_obs_goal.size() == static_cast<size_t>(b * d) &&
                   batch.action.size() == static_cast<size_t>(b * a) &&
                   batch.reward.size() == static_cast<size_t>(b) &&
                   batch.done.size() == static_cast<size_t>(b),
               "update: the batch arrays are not sized for " << b << " rows (call resize)");
  SACHER_CHECK(batch.discount.empty() || batch.discount.size() == static_cast<size_t>(b),
               "update: batch.discount has " << batch.discount.size() << " values for " << b
                                             << " rows (expected none or one per row)");
}

}  // namespace sacher::agents::detail
