#pragma once
// The engine under the library's learners (sac_update.h, deterministic_update.h: SacAgent's and
// DeterministicAgent's): explicit matrix products instead of autograd, on parameters kept in
// flat buffers. The autograd learners they are tested against are
// tests/agents/autograd_learners.cpp.
//
// - Each group of networks (the actor; the critics; the target critics; the target actor;
//   log alpha) lives in one contiguous buffer of values and one of gradients (FlatParameters),
//   owned by the agent's parameter store (parameter_store.h). The module parameters become
//   views of the buffers: modules, checkpoints, export and the autograd oracles see them.
// - Networks of the same sizes are stacked layer by layer, [W_l(net 1), W_l(net 2), b_l(net 1),
//   b_l(net 2)] (StackedMlps), so each layer of both critics is one [2, out, in] block; the
//   targets share that layout, so Polyak averaging is one pass over whole buffers.
// - Forward and backward passes are written out: one BLAS product per layer and network (sgemm
//   called directly: torch::mm_out adds ~7 us of dispatch per call, ~2 % of an update), layers
//   with few outputs (Q values, actor outputs) as dot products, the activation derivative (a
//   mask for ReLU) and the bias gradient fused in one pass (for ReLU below a layer with few
//   outputs, in the same pass as that layer's input gradient); the actor loss back-propagates
//   through the critics to the action only (no critic weight gradients).
// - Adam is one fused loop over each flat buffer (FlatAdam), torch::optim::Adam's formula;
//   Polyak averaging one pass over the target and online buffers (polyak_average). The Adam
//   states are the store's: checkpoints store their moments per parameter in the modules'
//   order (AdamMoments), no torch optimiser in between.
// - The batch is copied once into preallocated inputs; nothing is allocated per update once
//   the batch size has been seen. act() runs the actor the same way.
// Random draws, their order and their generators are those of the autograd references.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "networks.h"
#include "sacher/agents/agent.h"
#include "sacher/core/replay.h"

namespace sacher::agents {

/// One contiguous float32 buffer holding a list of parameters, in the given order, and a view of
/// it per parameter: the views are the parameters from then on. place_into() puts them in the
/// modules in place of the originals, once, when the networks are built; checkpoints load by
/// copying into them (CheckpointReader::module), so nothing rebinds later.
class FlatParameters {
 public:
  FlatParameters() = default;
  /// Copies `originals` (float32, one device) into a new buffer and makes the views (with the
  /// originals' requires_grad); with `with_grads` each view's grad() is a view of a zeroed
  /// gradient buffer.
  FlatParameters(const std::vector<torch::Tensor>& originals, bool with_grads);
  /// Puts each view in place of its original among the Dense layers of `module` (its own and
  /// its submodules'). Call it right after construction, while the modules hold the originals.
  void place_into(torch::nn::Module& module) const;

  /// Sets the gradient buffer to zero: backward passes add into it (one zero step per loss, or
  /// per sum of losses).
  void zero_grads();
  /// values: [size] float32 (written through by the parameters).
  const torch::Tensor& values() const { return values_; }
  /// grads: [size] float32; undefined without gradients.
  const torch::Tensor& grads() const { return grads_; }
  int64_t size() const { return values_.numel(); }
  const std::vector<torch::Tensor>& params() const { return params_; }
  /// Element offset of parameter `index` in the buffers.
  int64_t offset(size_t index) const { return offsets_.at(index); }
  /// The index of `param` (one of the views, the same tensor) among params().
  size_t index_of(const torch::Tensor& param) const;
  /// A view of the values starting at parameter `index`, shaped `shape`.
  torch::Tensor values_at(size_t index, at::IntArrayRef shape) const;
  /// A view of the gradients starting at parameter `index`, shaped `shape`.
  torch::Tensor grads_at(size_t index, at::IntArrayRef shape) const;

 private:
  std::vector<torch::Tensor> params_;              // the views
  std::vector<const c10::TensorImpl*> originals_;  // identities only, for place_into
  std::vector<int64_t> offsets_;
  torch::Tensor values_, grads_;
};

/// Polyak averaging of target networks: target = (1 - tau) target + tau source (two float
/// products and a float sum per value), one pass over two buffers of the same layout.
void polyak_average(FlatParameters& target, const FlatParameters& source, double tau);

/// Adam's state for a list of parameters, as checkpoints store it: the steps taken (one count
/// for all) and, once a step was taken, each parameter's first and second moments (its shape),
/// in the list's order.
struct AdamMoments {
  int64_t steps = 0;
  std::vector<torch::Tensor> exp_avg, exp_avg_sq;  ///< empty while steps == 0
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
  /// The steps from now on use lr * scale (the moments are kept).
  void set_lr_scale(double scale) { lr_scale_ = scale; }
  double lr() const { return lr_; }
  double lr_scale() const { return lr_scale_; }
  /// Steps taken so far.
  int64_t steps() const { return steps_; }
  /// Sets the count after a step another implementation of the formula took on these moments
  /// in place (the tests' torch::optim::Adam, whose states are views of them).
  void set_steps(int64_t steps) { steps_ = steps; }
  const torch::Tensor& exp_avg() const { return m_; }
  const torch::Tensor& exp_avg_sq() const { return v_; }
  /// The moments of `params` (each one of `flat`'s parameters, in any order), copied out.
  AdamMoments moments(const FlatParameters& flat, const std::vector<torch::Tensor>& params) const;
  /// Sets the state from `moments` of `params` (as moments() returns them); throws Error naming
  /// `source` when they do not fit (count, shapes).
  void set_moments(const FlatParameters& flat, const std::vector<torch::Tensor>& params,
                   const AdamMoments& moments, const std::string& source);

 private:
  double lr_ = 0, lr_scale_ = 1, beta1_ = 0.9, beta2_ = 0.999, eps_ = 1e-8;
  int64_t steps_ = 0;
  torch::Tensor m_, v_;
};

/// One linear layer's parameters; several modules side by side along the outputs act as one
/// layer (the SAC actor's mean and log-std heads).
struct LayerParameters {
  std::vector<torch::Tensor> weights;  ///< [out_i, in] each; the layer's outputs in this order
  std::vector<torch::Tensor> biases;   ///< [out_i] each
};
/// A network's layers, input to output.
using NetworkParameters = std::vector<LayerParameters>;
/// The layers of an Mlp.
NetworkParameters network_parameters(const Mlp& mlp);
/// The layers of each Mlp, in order (StackedMlps' networks).
std::vector<NetworkParameters> network_parameters(const std::vector<Mlp>& mlps);

/// `count` networks of the same layer sizes (an activation after every layer but the last) bound
/// to one FlatParameters, stacked layer by layer: [W(net 0), ..., W(net count-1), b(net 0), ...]
/// (layout()). Forward and backward passes are written out (see the file comment). CPU only.
class StackedMlps {
 public:
  /// The activations of the `count` networks for some number of rows.
  struct Workspace {
    int64_t rows = 0;
    std::vector<std::vector<float>> h;   ///< per layer [count, rows, out_l]: its outputs
    std::vector<std::vector<float>> dh;  ///< per layer: dLoss/d(those outputs)
  };

  /// The parameters of `nets` (same sizes) in the stacked order: a buffer laid out so binds.
  static std::vector<torch::Tensor> layout(const std::vector<NetworkParameters>& nets);

  StackedMlps() = default;
  /// Binds `nets` (same sizes) to `flat`, a buffer of layout(nets) whose views the nets' layers
  /// hold (the parameter store's group); with gradients when `flat` has them. `flat` must
  /// outlive this.
  StackedMlps(const std::vector<NetworkParameters>& nets, FlatParameters& flat,
              Activation activation);

  FlatParameters& parameters() { return *flat_; }
  const FlatParameters& parameters() const { return *flat_; }
  int count() const { return count_; }
  int64_t in_dim() const { return layers_.front().in; }
  int64_t out_dim() const { return layers_.back().out; }
  /// Width of layer `l`'s outputs.
  int64_t width(size_t l) const { return layers_.at(l).out; }

  /// Sizes `ws` for `rows` rows (no allocation when it already fits).
  void prepare(Workspace& ws, int64_t rows) const;
  /// Network `net` on x: [ws.rows, in_dim] with row stride x_stride; fills its ws.h.
  void forward(int net, const float* x, int64_t x_stride, Workspace& ws) const;
  /// The outputs of `net` after forward: [rows, out_dim].
  float* output(int net, Workspace& ws) const;
  /// Where the caller puts dLoss/d(outputs of `net`) before backward: [rows, out_dim].
  float* output_grad(int net, Workspace& ws) const;
  /// The outputs of `net`'s last hidden layer after forward, the features its output layer reads:
  /// [rows, width(depth - 2)] (at least one hidden layer).
  const float* last_hidden(int net, const Workspace& ws) const;
  /// Back-propagates `net`'s output gradient (after its forward on the same x): with
  /// `weights`, adds the net's weight and bias gradients into the gradient buffer; with
  /// `d_input`, writes the input gradient's columns [first, first + n) into d_input [rows, n];
  /// with `last_hidden_grad` [rows, width(depth - 2)], adds it to the gradient of the last hidden
  /// layer's outputs (a loss that reads them besides the output layer: gSDE's noise).
  void backward(int net, const float* x, int64_t x_stride, bool weights, Workspace& ws,
                float* d_input = nullptr, int64_t first = 0, int64_t n = 0,
                const float* last_hidden_grad = nullptr) const;

 private:
  struct Layer {
    int64_t in = 0, out = 0;
    torch::Tensor w, b, gw, gb;  // [count, out, in], [count, out] views of the buffers
  };
  int count_ = 0;
  Activation activation_ = Activation::kRelu;
  FlatParameters* flat_ = nullptr;
  std::vector<Layer> layers_;
  mutable std::vector<float> columns_;  // backward's gathered input columns of layer 0
};

}  // namespace sacher::agents
