#pragma once
// Torch building blocks shared by the agents: MLPs, the tanh-squashed Gaussian policy, Polyak
// averaging, Adam helpers and the running observation normaliser. They are called by each
// algorithm's update, never inherited. This header includes torch: keep it out of torch-free
// code (use agent.h there).
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sacher/agents/agent.h"

namespace sacher::agents {

/// Applies `activation` elementwise.
torch::Tensor activate(const torch::Tensor& x, Activation activation);

/// A fully connected layer y = x W^T + b: torch::nn::Linear's parameters, names and product
/// (functional::linear), zero until initialised (init_linear_layers). Its parameters can be
/// replaced once, when the networks are built, by views of a flat buffer (the parameter
/// store's; FlatParameters::place_into, flat_update.h).
class DenseImpl : public torch::nn::Module {
 public:
  DenseImpl(int64_t in, int64_t out);
  /// x: [B, in] -> [B, out].
  torch::Tensor forward(const torch::Tensor& x);
  /// Makes `value` (same shape) the parameter `name` ("weight" or "bias").
  void replace_parameter(const std::string& name, const torch::Tensor& value);

  torch::Tensor weight;  ///< [out, in]
  torch::Tensor bias;    ///< [out]
};
TORCH_MODULE(Dense);

/// Fully connected layers sizes[0] -> sizes[1] -> ... -> sizes.back(), the activation after
/// every layer except the last one (and after the last one too when `activate_last`).
class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(const std::vector<int64_t>& sizes, Activation activation, bool activate_last);
  /// x: [B, sizes[0]] -> [B, sizes.back()].
  torch::Tensor forward(torch::Tensor x);
  /// The linear layers in order (registered as "layer0", "layer1", ...).
  const std::vector<Dense>& layers() const { return layers_; }
  Activation activation() const { return activation_; }

 private:
  std::vector<Dense> layers_;
  Activation activation_;
  bool activate_last_;
};
TORCH_MODULE(Mlp);

/// gSDE's bound on the policy mean: mu = hardtanh(mean head, -2, 2) (SB3's SAC Actor clip_mean).
inline constexpr double kSdeClipMean = 2.0;

/// The SAC policy network: an MLP trunk and two linear heads, the mean and the log-std of a
/// Gaussian over pre-tanh actions; the log-std is clamped to [log_std_min, log_std_max] (SB3).
/// With `state_dependent` (gSDE, agent.use_sde) it has the mean head only, as SB3's Actor with
/// use_sde: the noise is the trunk's output (latent) times an exploration matrix, whose log-std
/// matrix lives outside the module (SacNetworks::sde_log_std).
class SquashedGaussianActorImpl : public torch::nn::Module {
 public:
  SquashedGaussianActorImpl(int64_t in, const std::vector<int>& hidden, int64_t action_dim,
                            Activation activation, double log_std_min, double log_std_max,
                            bool state_dependent = false);
  /// x: [B, in] -> (mean [B, A], log_std [B, A]); not with state_dependent.
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor x);
  /// The trunk's output, the features both heads read: x: [B, in] -> [B, hidden.back()].
  torch::Tensor latent(const torch::Tensor& x) { return trunk_->forward(x); }
  Mlp trunk() const { return trunk_; }
  Dense mean_head() const { return mean_; }
  /// Null with state_dependent.
  Dense log_std_head() const { return log_std_; }
  bool state_dependent() const { return !log_std_; }

 private:
  Mlp trunk_{nullptr};
  Dense mean_{nullptr};
  Dense log_std_{nullptr};
  double log_std_min_;
  double log_std_max_;
};
TORCH_MODULE(SquashedGaussianActor);

/// gSDE's exploration matrix (SB3 StateDependentNoiseDistribution.sample_weights, full_std, exp):
/// exp(log_std) * z, z ~ N(0, 1) of log_std's shape [H, A] drawn from `generator` (CPU);
/// differentiable in log_std (the reparameterisation SB3's rsample makes).
torch::Tensor sample_sde_matrix(const torch::Tensor& log_std, at::Generator& generator);

/// A reparameterised sample of the tanh-squashed Gaussian.
struct SquashedSample {
  torch::Tensor action;    ///< [B, A] tanh(mean + std * noise), in (-1, 1)
  torch::Tensor log_prob;  ///< [B, 1] log pi(action | s) with the tanh change of variables
};

/// Draws noise [B, A] ~ N(0, 1) from `generator` (CPU) and returns the squashed action and
/// its log-density: sum_i [log N(u_i; mean_i, std_i) - log(1 - tanh(u_i)^2)], the tanh term
/// computed stably as 2 (log 2 - u - softplus(-2 u)). Gradients flow to mean and log_std.
SquashedSample sample_squashed_gaussian(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& generator);

/// A torch CPU generator seeded with core::derive_seed(trial_seed, "torch") (the generator
/// keeps the low 32 bits of that seed, as torch's mt19937 does).
at::Generator make_torch_generator(uint64_t trial_seed);

/// Re-initialises every Dense layer of `module` from `generator` as torch's default does:
/// weight and bias ~ U(-1/sqrt(fan_in), 1/sqrt(fan_in)), layers in registration order.
void init_linear_layers(torch::nn::Module& module, at::Generator& generator);

/// Copies `source` values into `target` (same shapes), under NoGradGuard.
void copy_parameters(const std::vector<torch::Tensor>& target,
                     const std::vector<torch::Tensor>& source);

/// The parameters of several modules, concatenated in order.
std::vector<torch::Tensor> parameters_of(const std::vector<torch::nn::Module*>& modules);

/// Running mean/std of network inputs, as OpenAI HER's Normalizer: statistics from all
/// observed rows (sums in double), std = sqrt(max(eps^2, E[x^2] - E[x]^2)), normalised inputs
/// clip((x - mean) / std, -clip, clip). Before any observation mean = 0, std = 1. Disabled,
/// normalize() returns its input and update() does nothing.
class ObsNormalizer {
 public:
  ObsNormalizer(int dim, bool enabled, double clip, double eps, torch::Device device);
  /// Adds rows x: [n, dim] float32 row-major to the statistics.
  void update(const float* x, int n);
  /// x: [B, dim] -> normalised [B, dim] (x itself when disabled).
  torch::Tensor normalize(const torch::Tensor& x) const;
  bool enabled() const { return enabled_; }
  double clip() const { return clip_; }
  int64_t count() const { return count_; }
  /// Current mean and std: [dim] float32 on the agent's device.
  const torch::Tensor& mean() const { return mean_; }
  const torch::Tensor& std() const { return std_; }
  /// Writes or reads the statistics under keys "normalizer_*"; read checks the dim and the
  /// enabled flag and throws Error naming `path` on a mismatch.
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive, const std::string& path);

 private:
  void recompute();

  int dim_;
  bool enabled_;
  double clip_;
  double eps_;
  torch::Device device_;
  std::vector<double> sum_;
  std::vector<double> sum_sq_;
  int64_t count_ = 0;
  torch::Tensor mean_;
  torch::Tensor std_;
};

/// A SAC agent's networks, as SacAgent builds them (module holders share their modules):
/// config.sac.critics critics (1 or 2) and their target copies.
struct SacNetworks {
  SquashedGaussianActor actor{nullptr};
  std::vector<Mlp> critics, target_critics;
  torch::Tensor log_alpha;  ///< [1] float32, requires grad
  /// gSDE (config.sac.use_sde; undefined otherwise), H the last hidden width: the learned log-std
  /// matrix [H, A] float32 (requires grad; trained with the actor's learning rate, by its own
  /// optimiser "sde_optimizer"), and the exploration matrix [H, A] float32 that stochastic acts
  /// use, sampled by the shell (sample_sde_matrix) and read by the learner.
  torch::Tensor sde_log_std, sde_matrix;
};

/// A DDPG or TD3 agent's networks: the actor (the policy is tanh(actor(s))), its target copy,
/// rule.critics critics and their target copies.
struct DeterministicNetworks {
  Mlp actor{nullptr}, target_actor{nullptr};
  std::vector<Mlp> critics, target_critics;
};

}  // namespace sacher::agents
