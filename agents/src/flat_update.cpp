// Shared pieces of the updates (flat_update.h): flat parameter buffers, Adam on them,
// stacked networks with written-out passes, and the BLAS product they use.
#include "flat_update.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "flat_internal.h"
#include "flat_kernels.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

float* ptr(const torch::Tensor& t) { return t.data_ptr<float>(); }

// Layers with at most this many outputs, or passes over at most this many rows, run as dot
// products (kernels::narrow_*): a BLAS call costs more than such a product.
constexpr int64_t kNarrow = 8;

// The Fortran BLAS product LibTorch itself calls (column-major).
using SgemmFn = void (*)(const char* trans_a, const char* trans_b, const int* m, const int* n,
                         const int* k, const float* alpha, const float* a, const int* lda,
                         const float* b, const int* ldb, const float* beta, float* c,
                         const int* ldc);

// sgemm_ as loaded with LibTorch, or null when the process has none to find (then at::mm_out).
SgemmFn find_sgemm() {
  static const SgemmFn sgemm = reinterpret_cast<SgemmFn>(dlsym(RTLD_DEFAULT, "sgemm_"));
  return sgemm;
}

// Row-major c[m, n] = op(a)[m, k] op(b)[k, n] (c += ... with `accumulate`), op a transpose where
// asked; lda, ldb, ldc are the row strides. BLAS directly: a torch::mm_out call costs ~7 us of
// dispatch here, and an update makes about twenty of them. Added into zero, a product has the
// bits of the written one (BLAS sums each block into c either way).
void gemm(bool trans_a, bool trans_b, int64_t m, int64_t n, int64_t k, const float* a, int64_t lda,
          const float* b, int64_t ldb, float* c, int64_t ldc, bool accumulate = false) {
  if (const SgemmFn sgemm = find_sgemm()) {
    // Row-major C = op(A) op(B) is column-major C^T = op(B)^T op(A)^T.
    const int mi = static_cast<int>(n), ni = static_cast<int>(m), ki = static_cast<int>(k);
    const int lda_i = static_cast<int>(ldb), ldb_i = static_cast<int>(lda);
    const int ldc_i = static_cast<int>(ldc);
    const float one = 1.0f, beta = accumulate ? 1.0f : 0.0f;
    sgemm(trans_b ? "T" : "N", trans_a ? "T" : "N", &mi, &ni, &ki, &one, b, &lda_i, a, &ldb_i,
          &beta, c, &ldc_i);
    return;
  }
  const auto matrix = [](const float* p, int64_t rows, int64_t cols, int64_t ld, bool trans) {
    const torch::Tensor t =
        torch::from_blob(const_cast<float*>(p), {trans ? cols : rows, trans ? rows : cols}, {ld, 1},
                         torch::kFloat32);
    return trans ? t.t() : t;
  };
  torch::Tensor out = torch::from_blob(c, {m, n}, {ldc, 1}, torch::kFloat32);
  if (accumulate)
    out.addmm_(matrix(a, m, k, lda, trans_a), matrix(b, k, n, ldb, trans_b));
  else
    at::mm_out(out, matrix(a, m, k, lda, trans_a), matrix(b, k, n, ldb, trans_b));
}

// The hidden layer activation after a product without bias: z = act(z + b); z: [rows, cols].
void finish_hidden(float* z, const float* b, int64_t rows, int64_t cols, Activation activation) {
  if (activation == Activation::kRelu) {
    kernels::bias_relu(z, b, rows, cols);
  } else {
    kernels::add_bias(z, b, rows, cols);
    torch::from_blob(z, {rows * cols}, torch::kFloat32).tanh_();  // torch's vectorised tanh
  }
}

// g <- g * act'(h) from the activation output h, and gb = column sums of the result (if given).
void activation_backward(float* g, const float* h, int64_t rows, int64_t cols, float* gb,
                         Activation activation) {
  if (activation == Activation::kRelu) {
    kernels::relu_backward(g, h, rows, cols, gb);
  } else {
    kernels::tanh_backward(g, h, rows, cols, gb);
  }
}

}  // namespace

namespace detail {

void normalized_rows(const float* x, int64_t rows, int64_t dim, const ObsNormalizer& normalizer,
                     float* out, int64_t out_stride) {
  if (!normalizer.enabled()) {
    for (int64_t i = 0; i < rows; ++i)
      std::copy(x + i * dim, x + (i + 1) * dim, out + i * out_stride);
    return;
  }
  // ObsNormalizer::normalize's formula: clamp((x - mean) / std, -clip, clip), in float.
  const float* mean = normalizer.mean().data_ptr<float>();
  const float* sd = normalizer.std().data_ptr<float>();
  const float clip = static_cast<float>(normalizer.clip());
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t k = 0; k < dim; ++k)
      out[i * out_stride + k] = std::min(std::max((x[i * dim + k] - mean[k]) / sd[k], -clip), clip);
}

void critic_inputs(const core::Batch& batch, const ObsNormalizer& normalizer, float* in,
                   float* next_in) {
  const int64_t b = batch.size, d = batch.obs_dim + batch.goal_dim, a = batch.action_dim;
  normalized_rows(batch.obs_goal.data(), b, d, normalizer, in, d + a);
  normalized_rows(batch.next_obs_goal.data(), b, d, normalizer, next_in, d + a);
  for (int64_t i = 0; i < b; ++i)
    std::copy(batch.action.data() + i * a, batch.action.data() + (i + 1) * a, in + i * (d + a) + d);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// FlatParameters

FlatParameters::FlatParameters(const std::vector<torch::Tensor>& originals, bool with_grads) {
  SACHER_DEMAND(!originals.empty(), "FlatParameters needs at least one parameter");
  int64_t total = 0;
  for (const auto& p : originals) {
    SACHER_CHECK(p.scalar_type() == torch::kFloat32 && p.device() == originals[0].device(),
                 "FlatParameters: expected float32 parameters on one device");
    offsets_.push_back(total);
    total += p.numel();
  }
  const auto options = torch::TensorOptions().dtype(torch::kFloat32).device(originals[0].device());
  values_ = torch::empty({total}, options);
  if (with_grads) grads_ = torch::zeros({total}, options);
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < originals.size(); ++i) {
    const torch::Tensor& p = originals[i];
    torch::Tensor view = values_at(i, p.sizes());
    view.copy_(p);
    if (p.requires_grad()) view.requires_grad_(true);
    if (with_grads) view.mutable_grad() = grads_at(i, p.sizes());
    params_.push_back(view);
    originals_.push_back(p.unsafeGetTensorImpl());
  }
}

void FlatParameters::place_into(torch::nn::Module& module) const {
  for (const auto& child : module.modules(/*include_self=*/true)) {
    auto* dense = child->as<Dense>();
    if (!dense) continue;
    for (const char* name : {"weight", "bias"}) {
      const torch::Tensor& held = std::string(name) == "weight" ? dense->weight : dense->bias;
      const auto it = std::find(originals_.begin(), originals_.end(), held.unsafeGetTensorImpl());
      if (it != originals_.end()) dense->replace_parameter(name, params_[it - originals_.begin()]);
    }
  }
}

size_t FlatParameters::index_of(const torch::Tensor& param) const {
  for (size_t i = 0; i < params_.size(); ++i)
    if (params_[i].unsafeGetTensorImpl() == param.unsafeGetTensorImpl()) return i;
  SACHER_DEMAND(false, "FlatParameters: a parameter outside the buffer");
  return 0;
}

torch::Tensor FlatParameters::values_at(size_t index, at::IntArrayRef shape) const {
  const int64_t n = c10::multiply_integers(shape);
  return values_.narrow(0, offsets_.at(index), n).view(shape);
}

torch::Tensor FlatParameters::grads_at(size_t index, at::IntArrayRef shape) const {
  const int64_t n = c10::multiply_integers(shape);
  return grads_.narrow(0, offsets_.at(index), n).view(shape);
}

void FlatParameters::zero_grads() {
  if (grads_.defined()) std::fill(ptr(grads_), ptr(grads_) + grads_.numel(), 0.0f);
}

void polyak_average(FlatParameters& target, const FlatParameters& source, double tau) {
  SACHER_DEMAND(target.size() == source.size(), "polyak_average: buffer sizes differ");
  kernels::polyak(ptr(target.values()), ptr(source.values()), target.size(),
                  static_cast<float>(1.0 - tau), static_cast<float>(tau));
}

// ---------------------------------------------------------------------------------------------
// FlatAdam

FlatAdam::FlatAdam(int64_t size, double lr, torch::Device device) : lr_(lr) {
  const auto options = torch::TensorOptions().dtype(torch::kFloat32).device(device);
  m_ = torch::zeros({size}, options);
  v_ = torch::zeros({size}, options);
}

void FlatAdam::step(const torch::Tensor& values, const torch::Tensor& grads) {
  SACHER_DEMAND(values.numel() == m_.numel() && grads.numel() == m_.numel(),
                "FlatAdam: buffer sizes differ");
  ++steps_;
  // The scalars as torch::optim::Adam (1.13) forms them: double arithmetic, used as float.
  const double bias_correction1 = 1.0 - std::pow(beta1_, static_cast<double>(steps_));
  const double bias_correction2 = 1.0 - std::pow(beta2_, static_cast<double>(steps_));
  kernels::AdamStep step;
  step.beta1 = static_cast<float>(beta1_);
  step.beta2 = static_cast<float>(beta2_);
  step.one_minus_beta1 = static_cast<float>(1.0 - beta1_);
  step.one_minus_beta2 = static_cast<float>(1.0 - beta2_);
  step.sqrt_bias_correction2 = static_cast<float>(std::sqrt(bias_correction2));
  step.eps = static_cast<float>(eps_);
  step.neg_step_size = static_cast<float>(-(lr_ * lr_scale_ / bias_correction1));
  kernels::adam(ptr(values), ptr(grads), ptr(m_), ptr(v_), m_.numel(), step);
}

namespace {
// Where each of `params` sits in `flat`: its index among flat's parameters.
std::vector<size_t> slots_of(const FlatParameters& flat, const std::vector<torch::Tensor>& params) {
  std::vector<size_t> slots;
  for (const torch::Tensor& p : params) slots.push_back(flat.index_of(p));
  return slots;
}
}  // namespace

AdamMoments FlatAdam::moments(const FlatParameters& flat,
                              const std::vector<torch::Tensor>& params) const {
  AdamMoments out;
  out.steps = steps_;
  if (steps_ == 0) return out;  // torch creates a parameter's state at its first step
  for (const size_t i : slots_of(flat, params)) {
    const torch::Tensor& p = flat.params()[i];
    const int64_t n = p.numel(), at = flat.offset(i);
    out.exp_avg.push_back(m_.narrow(0, at, n).view(p.sizes()).clone());
    out.exp_avg_sq.push_back(v_.narrow(0, at, n).view(p.sizes()).clone());
  }
  return out;
}

void FlatAdam::set_moments(const FlatParameters& flat, const std::vector<torch::Tensor>& params,
                           const AdamMoments& moments, const std::string& source) {
  SACHER_CHECK(moments.steps >= 0,
               source << ": optimiser state: negative step count " << moments.steps);
  const size_t count = moments.steps == 0 ? 0 : params.size();
  SACHER_CHECK(moments.exp_avg.size() == count && moments.exp_avg_sq.size() == count,
               source << ": optimiser state holds " << moments.exp_avg.size()
                      << " parameters, expected " << count);
  const std::vector<size_t> slots = slots_of(flat, params);
  torch::NoGradGuard no_grad;
  m_.zero_();
  v_.zero_();
  for (size_t k = 0; k < count; ++k) {
    const torch::Tensor& p = flat.params()[slots[k]];
    SACHER_CHECK(
        moments.exp_avg[k].sizes() == p.sizes() && moments.exp_avg_sq[k].sizes() == p.sizes(),
        source << ": optimiser state of a parameter of shape " << p.sizes() << " has shape "
               << moments.exp_avg[k].sizes());
    const int64_t n = p.numel(), at = flat.offset(slots[k]);
    m_.narrow(0, at, n).copy_(moments.exp_avg[k].reshape({n}));
    v_.narrow(0, at, n).copy_(moments.exp_avg_sq[k].reshape({n}));
  }
  steps_ = moments.steps;
}

// ---------------------------------------------------------------------------------------------
// StackedMlps

NetworkParameters network_parameters(const Mlp& mlp) {
  NetworkParameters out;
  for (const auto& layer : mlp->layers()) out.push_back({{layer->weight}, {layer->bias}});
  return out;
}

std::vector<NetworkParameters> network_parameters(const std::vector<Mlp>& mlps) {
  std::vector<NetworkParameters> out;
  for (const Mlp& m : mlps) out.push_back(network_parameters(m));
  return out;
}

namespace {
// One layer of the stacked order (layout()): its sizes and where its weights and biases start.
struct StackedLayer {
  int64_t in = 0, out = 0;
  size_t weights_at = 0, biases_at = 0;
};
// The layers of `nets` (same sizes) in the stacked order, appending their parameters to `params`.
std::vector<StackedLayer> stacked_order(const std::vector<NetworkParameters>& nets,
                                        std::vector<torch::Tensor>& params) {
  SACHER_DEMAND(!nets.empty() && !nets.front().empty(), "StackedMlps needs layers");
  const size_t n_layers = nets.front().size();
  std::vector<StackedLayer> layers(n_layers);
  for (size_t l = 0; l < n_layers; ++l) {
    StackedLayer& layer = layers[l];
    layer.in = nets.front()[l].weights.front().size(1);
    for (const auto& w : nets.front()[l].weights) layer.out += w.size(0);
    layer.weights_at = params.size();
    for (const auto& net : nets) {
      SACHER_DEMAND(net.size() == n_layers, "stacked networks differ in depth");
      int64_t out = 0;
      for (const auto& w : net[l].weights) {
        SACHER_DEMAND(w.size(1) == layer.in, "stacked networks differ in layer sizes");
        out += w.size(0);
        params.push_back(w);
      }
      SACHER_DEMAND(out == layer.out, "stacked networks differ in layer sizes");
    }
    layer.biases_at = params.size();
    for (const auto& net : nets)
      for (const auto& b : net[l].biases) params.push_back(b);
  }
  return layers;
}
}  // namespace

std::vector<torch::Tensor> StackedMlps::layout(const std::vector<NetworkParameters>& nets) {
  std::vector<torch::Tensor> params;
  stacked_order(nets, params);
  return params;
}

StackedMlps::StackedMlps(const std::vector<NetworkParameters>& nets, FlatParameters& flat,
                         Activation activation)
    : count_(static_cast<int>(nets.size())), activation_(activation), flat_(&flat) {
  std::vector<torch::Tensor> params;
  const std::vector<StackedLayer> order = stacked_order(nets, params);
  SACHER_DEMAND(params.size() == flat.params().size(),
                "StackedMlps: the buffer holds another list of parameters");
  for (size_t i = 0; i < params.size(); ++i)
    SACHER_DEMAND(params[i].is_same(flat.params()[i]),
                  "StackedMlps: the networks do not hold the buffer's views in the stacked order");
  const bool with_grads = flat.grads().defined();
  for (const StackedLayer& at : order) {
    Layer layer;
    layer.in = at.in;
    layer.out = at.out;
    layer.w = flat.values_at(at.weights_at, {count_, layer.out, layer.in});
    layer.b = flat.values_at(at.biases_at, {count_, layer.out});
    if (with_grads) {
      layer.gw = flat.grads_at(at.weights_at, {count_, layer.out, layer.in});
      layer.gb = flat.grads_at(at.biases_at, {count_, layer.out});
    }
    layers_.push_back(layer);
  }
}

void StackedMlps::prepare(Workspace& ws, int64_t rows) const {
  ws.rows = rows;
  ws.h.resize(layers_.size());
  ws.dh.resize(layers_.size());
  for (size_t l = 0; l < layers_.size(); ++l) {
    ws.h[l].resize(static_cast<size_t>(count_ * rows * layers_[l].out));
    ws.dh[l].resize(static_cast<size_t>(count_ * rows * layers_[l].out));
  }
}

float* StackedMlps::output(int net, Workspace& ws) const {
  return ws.h.back().data() + net * ws.rows * layers_.back().out;
}

float* StackedMlps::output_grad(int net, Workspace& ws) const {
  return ws.dh.back().data() + net * ws.rows * layers_.back().out;
}

const float* StackedMlps::last_hidden(int net, const Workspace& ws) const {
  SACHER_DEMAND(layers_.size() >= 2, "last_hidden: a network with a hidden layer");
  const size_t l = layers_.size() - 2;
  return ws.h[l].data() + net * ws.rows * layers_[l].out;
}

void StackedMlps::forward(int net, const float* x, int64_t x_stride, Workspace& ws) const {
  const int64_t rows = ws.rows;
  const float* in = x;
  int64_t in_stride = x_stride;
  for (size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    const bool last = l + 1 == layers_.size();
    const float* w = ptr(layer.w) + net * layer.out * layer.in;
    const float* b = ptr(layer.b) + net * layer.out;
    float* out = ws.h[l].data() + net * rows * layer.out;
    if (layer.out <= kNarrow || rows <= kNarrow) {
      kernels::narrow_forward(in, in_stride, rows, layer.in, w, last ? b : nullptr, layer.out, out,
                              layer.out);
    } else {
      gemm(false, true, rows, layer.out, layer.in, in, in_stride, w, layer.in, out, layer.out);
      if (last) kernels::add_bias(out, b, rows, layer.out);
    }
    if (!last) finish_hidden(out, b, rows, layer.out, activation_);
    in = out;
    in_stride = layer.out;
  }
}

void StackedMlps::backward(int net, const float* x, int64_t x_stride, bool weights, Workspace& ws,
                           float* d_input, int64_t first, int64_t n,
                           const float* last_hidden_grad) const {
  const int64_t rows = ws.rows;
  const size_t last = layers_.size() - 1;
  bool through_activation = false;  // whether g already holds the gradient before the activation
  for (size_t l = last + 1; l-- > 0;) {
    const Layer& layer = layers_[l];
    float* g = ws.dh[l].data() + net * rows * layer.out;
    float* gb = weights ? ptr(layer.gb) + net * layer.out : nullptr;
    if (l < last && !through_activation)
      activation_backward(g, ws.h[l].data() + net * rows * layer.out, rows, layer.out, gb,
                          activation_);
    through_activation = false;
    const float* in = l > 0 ? ws.h[l - 1].data() + net * rows * layer.in : x;
    const int64_t in_stride = l > 0 ? layer.in : x_stride;
    const float* w = ptr(layer.w) + net * layer.out * layer.in;
    if (weights) {
      float* gw = ptr(layer.gw) + net * layer.out * layer.in;
      if (layer.out <= kNarrow) {
        // A hidden layer's bias gradient came with its activation's backward (above).
        kernels::narrow_weight_grad(g, layer.out, rows, layer.out, in, in_stride, layer.in, gw,
                                    l == last ? gb : nullptr);
      } else {
        gemm(true, false, layer.out, layer.in, rows, g, layer.out, in, in_stride, gw, layer.in,
             /*accumulate=*/true);
        if (l == last) kernels::column_sums(g, rows, layer.out, gb);
      }
    }
    if (l > 0) {
      float* d_prev = ws.dh[l - 1].data() + net * rows * layer.in;
      const bool add_hidden_grad = l == last && last_hidden_grad;
      if (layer.out <= kNarrow) {
        // With ReLU, the layer below's activation backward (and bias gradient) in the same pass,
        // unless a gradient is still to be added before it.
        through_activation = activation_ == Activation::kRelu && !add_hidden_grad;
        const float* h_prev =
            through_activation ? ws.h[l - 1].data() + net * rows * layer.in : nullptr;
        float* gb_prev =
            through_activation && weights ? ptr(layers_[l - 1].gb) + net * layer.in : nullptr;
        kernels::narrow_input_grad(g, layer.out, rows, layer.out, w, layer.in, d_prev, h_prev,
                                   gb_prev);
      } else {
        gemm(false, false, rows, layer.in, layer.out, g, layer.out, w, layer.in, d_prev, layer.in);
      }
      if (add_hidden_grad)
        for (int64_t k = 0; k < rows * layer.in; ++k) d_prev[k] += last_hidden_grad[k];
    } else if (d_input) {
      // Only columns [first, first + n) of the input gradient g W: W's columns gathered.
      columns_.resize(static_cast<size_t>(n * layer.out));
      for (int64_t j = 0; j < n; ++j)
        for (int64_t r = 0; r < layer.out; ++r)
          columns_[j * layer.out + r] = w[r * layer.in + first + j];
      kernels::narrow_forward(g, layer.out, rows, layer.out, columns_.data(), nullptr, n, d_input,
                              n);
    }
  }
}

}  // namespace sacher::agents
