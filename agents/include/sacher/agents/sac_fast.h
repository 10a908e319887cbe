#pragma once
// The fast SAC update (agent.implementation: fast): the update of SacAgent computed with
// explicit matrix products instead of autograd, on parameters kept in flat buffers.
//
// - Each group of networks (the actor; both critics; both target critics; log alpha) lives
//   in one contiguous buffer of values and one of gradients. The module parameters stay the
//   same tensors (same TensorImpl: modules, optimisers, checkpoints and tests still see them)
//   but become views of the buffers (FlatParameters).
// - The critics' buffer stacks the two critics layer by layer, [W_l(Q1), W_l(Q2), b_l(Q1),
//   b_l(Q2)], so each layer of both critics is one [2, out, in] block; the targets share that
//   layout, so Polyak averaging is two operations on whole buffers.
// - Forward and backward passes are written out: one BLAS product per layer and critic (sgemm
//   called directly: torch::mm_out adds ~7 us of dispatch per call, ~2 % of an update), layers with
//   few outputs (the critics' Q, the actor's heads) as dot products, the activation derivative (a
//   mask for ReLU) and the bias gradient fused in one pass; the actor loss back-propagates through
//   the critics to the action only (no critic weight gradients).
// - Adam is one fused loop over each flat buffer (FlatAdam), torch::optim::Adam's formula.
// - The batch is copied once into preallocated inputs; nothing is allocated per update once
//   the batch size has been seen. act() runs the actor the same way.
// Random draws, their order and their generator are those of the reference update.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sacher/agents/agent.h"
#include "sacher/agents/networks.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

/// Parameters bound to one contiguous float32 buffer, in the given order: each parameter keeps
/// its TensorImpl but its data (and its gradient, when kept) become views of the buffers.
class FlatParameters {
 public:
  FlatParameters() = default;
  /// Copies `params` (float32, one device) into new buffers and binds them; with
  /// `with_grads` each parameter's grad() becomes a view of a zeroed gradient buffer.
  FlatParameters(std::vector<torch::Tensor> params, bool with_grads);

  /// values: [size] float32 (written through by the parameters).
  const torch::Tensor& values() const { return values_; }
  /// grads: [size] float32; undefined without gradients.
  const torch::Tensor& grads() const { return grads_; }
  int64_t size() const { return values_.numel(); }
  const std::vector<torch::Tensor>& params() const { return params_; }
  /// Element offset of parameter `index` in the buffers.
  int64_t offset(size_t index) const { return offsets_.at(index); }
  /// A view of the values starting at parameter `index`, shaped `shape`.
  torch::Tensor values_at(size_t index, at::IntArrayRef shape) const;
  /// A view of the gradients starting at parameter `index`, shaped `shape`.
  torch::Tensor grads_at(size_t index, at::IntArrayRef shape) const;
  /// Whether every parameter still aliases its slot (Module::load replaces storages).
  bool bound() const;
  /// Copies every parameter's current values into its slot and binds it again.
  void rebind();

 private:
  void bind(size_t index);

  std::vector<torch::Tensor> params_;
  std::vector<int64_t> offsets_;
  torch::Tensor values_, grads_;
};

/// Adam on a flat buffer, torch::optim::Adam's update (PyTorch 1.13, no weight decay):
/// m = beta1 m + (1 - beta1) g, v = beta2 v + (1 - beta2) g^2, t = t + 1,
/// p = p - lr / (1 - beta1^t) * m / (sqrt(v) / sqrt(1 - beta2^t) + eps).
class FlatAdam {
 public:
  FlatAdam() = default;
  /// Zero moments for `size` values on `device`; betas 0.9, 0.999 and eps 1e-8 as make_adam.
  FlatAdam(int64_t size, double lr, torch::Device device);
  /// One step: values -= update(grads) (both [size] float32, CPU).
  void step(const torch::Tensor& values, const torch::Tensor& grads);
  /// Steps taken so far.
  int64_t steps() const { return steps_; }
  const torch::Tensor& exp_avg() const { return m_; }
  const torch::Tensor& exp_avg_sq() const { return v_; }
  /// Writes the state into `optimizer` (whose parameters are `flat`'s) as per-parameter
  /// AdamParamStates, as torch's own steps would have left them (for checkpoints).
  void export_state(const FlatParameters& flat, torch::optim::Adam& optimizer) const;
  /// Reads the per-parameter states of `optimizer` (e.g. just loaded from a checkpoint);
  /// throws Error naming `source` when they do not fit (shapes, unequal step counts).
  void import_state(const FlatParameters& flat, torch::optim::Adam& optimizer,
                    const std::string& source);

 private:
  double lr_ = 0, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  int64_t steps_ = 0;
  torch::Tensor m_, v_;
};

/// The fast path of SacAgent::update on the agent's own networks (bound to flat buffers by
/// the constructor). CPU only.
class SacFastUpdate {
 public:
  SacFastUpdate(const AgentConfig& config, const AgentDims& dims, SquashedGaussianActor actor,
                Mlp q1, Mlp q2, Mlp q1_target, Mlp q2_target, torch::Tensor log_alpha);

  /// Update number `update_index` (1-based, as SacAgent counts) on `batch`; `stats` holds the
  /// previous update's figures (kept where this update has no actor step). The same random
  /// draws as the reference: next-action noise [B, A], then policy noise [B, A].
  UpdateStats update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                     const ObsNormalizer& normalizer, at::Generator& generator);

  /// SacAgent::act on the same networks without torch dispatch: obs_goal [n, D] raw inputs,
  /// action [n, A]; the stochastic action draws noise [n, A] from `generator` as the reference.
  void act(const float* obs_goal, int n, bool deterministic, float* action,
           const ObsNormalizer& normalizer, at::Generator& generator);

  /// Writes the Adam states into the agent's torch optimisers (before a checkpoint is saved).
  void export_optimizers(torch::optim::Adam& actor, torch::optim::Adam& critic,
                         torch::optim::Adam& alpha) const;
  /// Re-binds the networks and reads the optimisers' states (after a checkpoint was loaded).
  void import_checkpoint(torch::optim::Adam& actor, torch::optim::Adam& critic,
                         torch::optim::Adam& alpha, const std::string& source);

  const FlatParameters& actor_parameters() const { return actor_; }
  const FlatParameters& critic_parameters() const { return critics_; }
  const FlatParameters& target_parameters() const { return targets_; }

 private:
  struct Layer {  // views of one linear layer's slots
    torch::Tensor w, b, gw, gb;
  };
  void ensure_bound();
  void ensure_workspace(int64_t batch);
  void actor_forward(const float* x);
  void sample_policy(at::Generator& generator, float* action_out, int64_t action_stride,
                     float* log_prob);
  void critics_forward(const std::vector<Layer>& layers, const float* x);
  void critics_backward(const float* x, bool weights);
  void actor_backward(const float* x);

  AgentConfig config_;
  AgentDims dims_;
  int64_t in_dim_, action_dim_, critic_in_;
  Activation activation_;
  FlatParameters actor_, critics_, targets_, log_alpha_;
  FlatAdam actor_adam_, critic_adam_, alpha_adam_;
  std::vector<Layer> actor_layers_;   // trunk layers, then the fused [mean; log_std] head
  std::vector<Layer> critic_layers_;  // stacked: w [2, out, in], b [2, out]
  std::vector<Layer> target_layers_;

  // Workspace for batch size batch_ (see ensure_workspace).
  int64_t batch_ = 0;
  torch::Tensor in_, next_in_, pi_in_;               // [B, D + A]: [normalised s (or s'), action]
  std::vector<torch::Tensor> actor_h_, actor_dh_;    // [B, h_l]
  torch::Tensor head_, dhead_;                       // [B, 2A]: [mean, raw log std]
  torch::Tensor noise_, pre_tanh_, std_;             // [B, A]
  std::vector<float> log_prob_, next_log_prob_, y_;  // [B]
  std::vector<torch::Tensor> critic_h_, critic_dh_;  // [2, B, h_l]
  torch::Tensor q_, dq_;                             // [2, B, 1]
  torch::Tensor d_action_;                           // [2, B, A]
  std::vector<float> action_columns_;                // [A, h_1]: W_1[:, D:] of one critic
  // act() workspace for its row count.
  std::vector<float> act_in_, act_head_;
  std::vector<std::vector<float>> act_h_;
  torch::Tensor act_noise_;  // [n, A]
};

}  // namespace sacher::agents
