#pragma once
// The autograd learners: SAC's and DDPG/TD3's updates written with autograd and
// torch::optim::Adam, as the papers and Stable-Baselines3 / CleanRL write them. They are the
// oracles the library's learners (agents/, explicit gradients on flat buffers) are checked
// against: a reference agent is the library's own shell (SacAgent, DeterministicAgent: the
// same networks, initialisation, checkpoints and random draws from the same seed) with an
// autograd learner over its networks, so one update of each from the same batch must give the
// same losses, gradients, Adam steps and targets (to float rounding).
#include <memory>
#include <string>
#include <vector>

#include "learner.h"
#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"
#include "sacher/core/rng.h"

namespace sacher::agents::testing {

// The torch pieces the oracles use (the library's updates need none of them).

/// Polyak averaging under NoGradGuard: target = (1 - tau) * target + tau * source, computed
/// as target.mul_(1 - tau).add_(source, tau).
void polyak_update(const std::vector<torch::Tensor>& target,
                   const std::vector<torch::Tensor>& source, double tau);
/// Adam with torch's defaults (betas 0.9, 0.999, eps 1e-8) and learning rate `lr`.
std::unique_ptr<torch::optim::Adam> make_adam(const std::vector<torch::Tensor>& params, double lr);

/// Turns requires_grad off for `params` while alive (e.g. critics while the actor loss
/// back-propagates through them: only the action gradient is needed).
class FrozenParameters {
 public:
  explicit FrozenParameters(std::vector<torch::Tensor> params);
  ~FrozenParameters();
  FrozenParameters(const FrozenParameters&) = delete;
  FrozenParameters& operator=(const FrozenParameters&) = delete;

 private:
  std::vector<torch::Tensor> params_;
};

/// A core::Batch as CPU tensors (views of the batch's arrays).
struct BatchTensors {
  torch::Tensor obs_goal;       ///< [B, D]
  torch::Tensor action;         ///< [B, A]
  torch::Tensor reward;         ///< [B, 1]
  torch::Tensor next_obs_goal;  ///< [B, D]
  torch::Tensor done;           ///< [B, 1]
  torch::Tensor discount;       ///< [B, 1]: batch.discount, or gamma in every row when empty
};
/// Checks the batch (detail::check_batch) and wraps it.
BatchTensors batch_tensors(const core::Batch& batch, const AgentDims& dims, double gamma);
/// Raw inputs obs_goal: [n, D] as a CPU tensor (a view, not a copy).
torch::Tensor input_tensor(const float* obs_goal, int n, const AgentDims& dims);
/// Copies action: [n, A] into out (row-major float32).
void write_actions(const torch::Tensor& action, float* out);

/// SAC's autograd learner over a SacAgent's networks and parameter store (SacLearnerMaker).
std::unique_ptr<Learner> autograd_sac_learner(const AgentConfig& config, const AgentDims& dims,
                                              SacNetworks& networks, ParameterStore& store);
/// DDPG's and TD3's autograd learner over a DeterministicAgent's networks and store.
std::unique_ptr<Learner> autograd_deterministic_learner(const AgentConfig& config,
                                                        const AgentDims& dims,
                                                        DeterministicRule rule,
                                                        DeterministicNetworks& networks,
                                                        ParameterStore& store);

/// The reference agent for config.algorithm: the shell make_agent makes from the same seed,
/// with the autograd learner.
std::unique_ptr<Agent> make_reference_agent(const AgentConfig& config, const AgentDims& dims,
                                            uint64_t seed);

}  // namespace sacher::agents::testing
