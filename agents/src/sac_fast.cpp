// The fast SAC update (sac_fast.h): the reference update of sac.cpp (paper eqs. 2-6) with the
// backward passes written out. Notation: B batch rows, D = obs_dim + goal_dim, A = action_dim,
// C = D + A critic inputs; critic tensors are stacked [2, ...] (Q1, Q2).
#include "sacher/agents/sac_fast.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "agent_io.h"
#include "sac_fast_kernels.h"
#include "sacher/core/check.h"

namespace sacher::agents {

namespace {

float* ptr(const torch::Tensor& t) { return t.data_ptr<float>(); }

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

// Row-major c[m, n] = op(a)[m, k] op(b)[k, n], op a transpose where asked; lda, ldb, ldc are the
// row strides. BLAS directly: a torch::mm_out call costs ~7 us of dispatch here, and an update
// makes about twenty of them.
void gemm(bool trans_a, bool trans_b, int64_t m, int64_t n, int64_t k, const float* a, int64_t lda,
          const float* b, int64_t ldb, float* c, int64_t ldc) {
  if (const SgemmFn sgemm = find_sgemm()) {
    // Row-major C = op(A) op(B) is column-major C^T = op(B)^T op(A)^T.
    const int mi = static_cast<int>(n), ni = static_cast<int>(m), ki = static_cast<int>(k);
    const int lda_i = static_cast<int>(ldb), ldb_i = static_cast<int>(lda);
    const int ldc_i = static_cast<int>(ldc);
    const float one = 1.0f, zero = 0.0f;
    sgemm(trans_b ? "T" : "N", trans_a ? "T" : "N", &mi, &ni, &ki, &one, b, &lda_i, a, &ldb_i,
          &zero, c, &ldc_i);
    return;
  }
  const auto matrix = [](const float* p, int64_t rows, int64_t cols, int64_t ld, bool trans) {
    const torch::Tensor t =
        torch::from_blob(const_cast<float*>(p), {trans ? cols : rows, trans ? rows : cols}, {ld, 1},
                         torch::kFloat32);
    return trans ? t.t() : t;
  };
  torch::Tensor out = torch::from_blob(c, {m, n}, {ldc, 1}, torch::kFloat32);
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

// torch's softplus with beta 1 and threshold 20.
float softplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

std::string adam_key(const torch::Tensor& p) {
  return c10::guts::to_string(p.unsafeGetTensorImpl());
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// FlatParameters

FlatParameters::FlatParameters(std::vector<torch::Tensor> params, bool with_grads)
    : params_(std::move(params)) {
  SACHER_DEMAND(!params_.empty(), "FlatParameters needs at least one parameter");
  int64_t total = 0;
  for (const auto& p : params_) {
    SACHER_CHECK(p.scalar_type() == torch::kFloat32 && p.device() == params_[0].device(),
                 "FlatParameters: expected float32 parameters on one device");
    offsets_.push_back(total);
    total += p.numel();
  }
  const auto options = torch::TensorOptions().dtype(torch::kFloat32).device(params_[0].device());
  values_ = torch::empty({total}, options);
  if (with_grads) grads_ = torch::zeros({total}, options);
  for (size_t i = 0; i < params_.size(); ++i) bind(i);
}

torch::Tensor FlatParameters::values_at(size_t index, at::IntArrayRef shape) const {
  const int64_t n = c10::multiply_integers(shape);
  return values_.narrow(0, offsets_.at(index), n).view(shape);
}

torch::Tensor FlatParameters::grads_at(size_t index, at::IntArrayRef shape) const {
  const int64_t n = c10::multiply_integers(shape);
  return grads_.narrow(0, offsets_.at(index), n).view(shape);
}

void FlatParameters::bind(size_t index) {
  torch::NoGradGuard no_grad;
  torch::Tensor& p = params_[index];
  const torch::Tensor slot = values_at(index, p.sizes());
  if (p.data_ptr() != slot.data_ptr()) slot.copy_(p);
  // set_data keeps the parameter's TensorImpl (optimiser keys, module registration) and
  // points it at the slot.
  p.set_data(slot);
  if (grads_.defined()) p.mutable_grad() = grads_at(index, p.sizes());
}

bool FlatParameters::bound() const {
  for (size_t i = 0; i < params_.size(); ++i) {
    const torch::Tensor& p = params_[i];
    if (p.data_ptr() != static_cast<void*>(ptr(values_) + offsets_[i]) || !p.is_contiguous())
      return false;
    if (grads_.defined() && (!p.grad().defined() ||
                             p.grad().data_ptr() != static_cast<void*>(ptr(grads_) + offsets_[i])))
      return false;
  }
  return true;
}

void FlatParameters::rebind() {
  for (size_t i = 0; i < params_.size(); ++i) bind(i);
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
  step.neg_step_size = static_cast<float>(-(lr_ / bias_correction1));
  kernels::adam(ptr(values), ptr(grads), ptr(m_), ptr(v_), m_.numel(), step);
}

void FlatAdam::export_state(const FlatParameters& flat, torch::optim::Adam& optimizer) const {
  auto& state = optimizer.state();
  for (size_t i = 0; i < flat.params().size(); ++i) {
    const torch::Tensor& p = flat.params()[i];
    if (steps_ == 0) {  // torch creates a parameter's state at its first step
      state.erase(adam_key(p));
      continue;
    }
    const int64_t n = p.numel(), at = flat.offset(i);
    auto s = std::make_unique<torch::optim::AdamParamState>();
    s->step(steps_);
    s->exp_avg(m_.narrow(0, at, n).view(p.sizes()).clone());
    s->exp_avg_sq(v_.narrow(0, at, n).view(p.sizes()).clone());
    state[adam_key(p)] = std::move(s);
  }
}

void FlatAdam::import_state(const FlatParameters& flat, torch::optim::Adam& optimizer,
                            const std::string& source) {
  auto& state = optimizer.state();
  int64_t steps = -1;
  torch::NoGradGuard no_grad;
  m_.zero_();
  v_.zero_();
  for (size_t i = 0; i < flat.params().size(); ++i) {
    const torch::Tensor& p = flat.params()[i];
    const auto found = state.find(adam_key(p));
    const int64_t step =
        found == state.end()
            ? 0
            : static_cast<const torch::optim::AdamParamState&>(*found->second).step();
    SACHER_CHECK(steps < 0 || step == steps,
                 source << ": optimiser state: parameters have different step counts (" << steps
                        << " and " << step << ")");
    steps = step;
    if (found == state.end()) continue;
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*found->second);
    SACHER_CHECK(s.exp_avg().sizes() == p.sizes() && s.exp_avg_sq().sizes() == p.sizes(),
                 source << ": optimiser state of a parameter of shape " << p.sizes()
                        << " has shape " << s.exp_avg().sizes());
    const int64_t n = p.numel(), at = flat.offset(i);
    m_.narrow(0, at, n).copy_(s.exp_avg().reshape({n}));
    v_.narrow(0, at, n).copy_(s.exp_avg_sq().reshape({n}));
  }
  steps_ = std::max<int64_t>(steps, 0);
}

// ---------------------------------------------------------------------------------------------
// SacFastUpdate

SacFastUpdate::SacFastUpdate(const AgentConfig& config, const AgentDims& dims,
                             SquashedGaussianActor actor, Mlp q1, Mlp q2, Mlp q1_target,
                             Mlp q2_target, torch::Tensor log_alpha)
    : config_(config),
      dims_(dims),
      in_dim_(detail::input_dim(dims)),
      action_dim_(dims.action_dim),
      critic_in_(detail::input_dim(dims) + dims.action_dim),
      activation_(parse_activation(config.activation)) {
  const torch::Device device = log_alpha.device();
  SACHER_CHECK(device.is_cpu(), "the fast SAC update runs on the CPU only");

  // Actor: trunk layers, then the two heads' weights and biases side by side, so that the
  // heads are one [2A, h] product.
  std::vector<torch::Tensor> actor_params;
  for (const auto& layer : actor->trunk()->layers()) {
    actor_params.push_back(layer->weight);
    actor_params.push_back(layer->bias);
  }
  const size_t head_at = actor_params.size();
  actor_params.insert(actor_params.end(),
                      {actor->mean_head()->weight, actor->log_std_head()->weight,
                       actor->mean_head()->bias, actor->log_std_head()->bias});
  actor_ = FlatParameters(actor_params, /*with_grads=*/true);
  for (size_t k = 0; k < actor->trunk()->layers().size(); ++k) {
    const auto& w = actor->trunk()->layers()[k]->weight;
    const int64_t out = w.size(0), in = w.size(1);
    actor_layers_.push_back({actor_.values_at(2 * k, {out, in}), actor_.values_at(2 * k + 1, {out}),
                             actor_.grads_at(2 * k, {out, in}), actor_.grads_at(2 * k + 1, {out})});
  }
  const int64_t latent = actor->mean_head()->weight.size(1), heads = 2 * action_dim_;
  actor_layers_.push_back(
      {actor_.values_at(head_at, {heads, latent}), actor_.values_at(head_at + 2, {heads}),
       actor_.grads_at(head_at, {heads, latent}), actor_.grads_at(head_at + 2, {heads})});

  // Critics and targets: per layer [W(Q1), W(Q2), b(Q1), b(Q2)].
  const auto stacked = [](const Mlp& a, const Mlp& b) {
    std::vector<torch::Tensor> out;
    for (size_t l = 0; l < a->layers().size(); ++l)
      out.insert(out.end(), {a->layers()[l]->weight, b->layers()[l]->weight, a->layers()[l]->bias,
                             b->layers()[l]->bias});
    return out;
  };
  critics_ = FlatParameters(stacked(q1, q2), /*with_grads=*/true);
  targets_ = FlatParameters(stacked(q1_target, q2_target), /*with_grads=*/false);
  for (size_t l = 0; l < q1->layers().size(); ++l) {
    const auto& w = q1->layers()[l]->weight;
    const int64_t out = w.size(0), in = w.size(1);
    critic_layers_.push_back(
        {critics_.values_at(4 * l, {2, out, in}), critics_.values_at(4 * l + 2, {2, out}),
         critics_.grads_at(4 * l, {2, out, in}), critics_.grads_at(4 * l + 2, {2, out})});
    target_layers_.push_back(
        {targets_.values_at(4 * l, {2, out, in}), targets_.values_at(4 * l + 2, {2, out}), {}, {}});
  }
  log_alpha_ = FlatParameters({std::move(log_alpha)}, /*with_grads=*/true);
  action_columns_.assign(action_dim_ * critic_layers_.front().w.size(1), 0.0f);

  actor_adam_ = FlatAdam(actor_.size(), config_.lr_actor, device);
  critic_adam_ = FlatAdam(critics_.size(), config_.lr_critic, device);
  alpha_adam_ = FlatAdam(1, config_.lr_alpha, device);
}

void SacFastUpdate::ensure_bound() {
  for (FlatParameters* flat : {&actor_, &critics_, &targets_, &log_alpha_})
    if (!flat->bound()) flat->rebind();
}

void SacFastUpdate::ensure_workspace(int64_t batch) {
  if (batch == batch_) return;
  batch_ = batch;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  in_ = torch::zeros({batch, critic_in_}, f32);
  next_in_ = torch::zeros({batch, critic_in_}, f32);
  pi_in_ = torch::zeros({batch, critic_in_}, f32);
  actor_h_.clear();
  actor_dh_.clear();
  for (size_t k = 0; k + 1 < actor_layers_.size(); ++k) {
    actor_h_.push_back(torch::zeros({batch, actor_layers_[k].w.size(0)}, f32));
    actor_dh_.push_back(torch::zeros({batch, actor_layers_[k].w.size(0)}, f32));
  }
  head_ = torch::zeros({batch, 2 * action_dim_}, f32);
  dhead_ = torch::zeros({batch, 2 * action_dim_}, f32);
  noise_ = torch::zeros({batch, action_dim_}, f32);
  pre_tanh_ = torch::zeros({batch, action_dim_}, f32);
  std_ = torch::zeros({batch, action_dim_}, f32);
  log_prob_.assign(batch, 0.0f);
  next_log_prob_.assign(batch, 0.0f);
  y_.assign(batch, 0.0f);
  critic_h_.clear();
  critic_dh_.clear();
  for (size_t l = 0; l + 1 < critic_layers_.size(); ++l) {
    critic_h_.push_back(torch::zeros({2, batch, critic_layers_[l].w.size(1)}, f32));
    critic_dh_.push_back(torch::zeros({2, batch, critic_layers_[l].w.size(1)}, f32));
  }
  q_ = torch::zeros({2, batch, 1}, f32);
  dq_ = torch::zeros({2, batch, 1}, f32);
  d_action_ = torch::zeros({2, batch, action_dim_}, f32);
}

void SacFastUpdate::actor_forward(const float* x) {
  // x: [B, D] with row stride C (the first columns of a critic input).
  const float* in = x;
  int64_t in_width = in_dim_, in_stride = critic_in_;
  for (size_t k = 0; k < actor_h_.size(); ++k) {
    const Layer& layer = actor_layers_[k];
    const int64_t width = layer.w.size(0);
    float* out = ptr(actor_h_[k]);
    gemm(false, true, batch_, width, in_width, in, in_stride, ptr(layer.w), in_width, out, width);
    finish_hidden(out, ptr(layer.b), batch_, width, activation_);
    in = out;
    in_width = in_stride = width;
  }
  // The heads have 2A outputs: a narrow product (BLAS handles those poorly).
  const Layer& head = actor_layers_.back();
  kernels::narrow_forward(in, batch_, in_width, ptr(head.w), ptr(head.b), 2 * action_dim_,
                          ptr(head_), 2 * action_dim_);
}

void SacFastUpdate::sample_policy(at::Generator& generator, float* action_out,
                                  int64_t action_stride, float* log_prob) {
  // sample_squashed_gaussian: u = mean + exp(log_std) noise, a = tanh(u), log pi = sum_j
  // [-noise^2 / 2 - log_std - log(2 pi) / 2 - 2 (log 2 - u - softplus(-2 u))].
  noise_.normal_(0.0, 1.0, generator);
  const int64_t a_dim = action_dim_;
  const float lo = static_cast<float>(config_.log_std_min);
  const float hi = static_cast<float>(config_.log_std_max);
  const float half_log_2pi = static_cast<float>(0.5 * std::log(2 * M_PI));
  const float log2 = static_cast<float>(std::log(2.0));
  const float* head = ptr(head_);
  const float* noise = ptr(noise_);
  float* pre = ptr(pre_tanh_);
  float* sd = ptr(std_);
  for (int64_t i = 0; i < batch_; ++i) {
    float lp = 0.0f;
    for (int64_t j = 0; j < a_dim; ++j) {
      const float mean = head[i * 2 * a_dim + j];
      const float log_std = std::min(std::max(head[i * 2 * a_dim + a_dim + j], lo), hi);
      const float s = std::exp(log_std);
      const float n = noise[i * a_dim + j];
      const float u = mean + s * n;
      pre[i * a_dim + j] = u;
      sd[i * a_dim + j] = s;
      action_out[i * action_stride + j] = std::tanh(u);
      const float gaussian = -0.5f * (n * n) - log_std - half_log_2pi;
      const float log_det_tanh = 2.0f * (log2 - u - softplus(-2.0f * u));
      lp += gaussian - log_det_tanh;
    }
    log_prob[i] = lp;
  }
}

void SacFastUpdate::critics_forward(const std::vector<Layer>& layers, const float* x) {
  // x: [B, C]. Critic by critic (its weights stay in cache), layer by layer.
  const size_t last = layers.size() - 1;
  for (int64_t c = 0; c < 2; ++c) {
    const float* in = x;
    int64_t in_width = critic_in_;
    for (size_t l = 0; l < last; ++l) {
      const int64_t width = layers[l].w.size(1);
      float* out = ptr(critic_h_[l]) + c * batch_ * width;
      gemm(false, true, batch_, width, in_width, in, in_width,
           ptr(layers[l].w) + c * width * in_width, in_width, out, width);
      finish_hidden(out, ptr(layers[l].b) + c * width, batch_, width, activation_);
      in = out;
      in_width = width;
    }
    // Output layer: one value per row.
    kernels::narrow_forward(in, batch_, in_width, ptr(layers[last].w) + c * in_width,
                            ptr(layers[last].b) + c, 1, ptr(q_) + c * batch_, 1);
  }
}

void SacFastUpdate::critics_backward(const float* x, bool weights) {
  // dq_ holds dLoss/dQ [2, B, 1]. With `weights`, fills the critics' gradient buffer;
  // otherwise computes only d_action_ = dLoss/d(action input) [2, B, A].
  const size_t last = critic_layers_.size() - 1;
  for (int64_t c = 0; c < 2; ++c) {
    const float* dq = ptr(dq_) + c * batch_;
    {
      const Layer& out = critic_layers_[last];
      const int64_t width = out.w.size(2);
      if (weights)
        kernels::narrow_weight_grad(dq, 1, batch_, 1, ptr(critic_h_[last - 1]) + c * batch_ * width,
                                    width, ptr(out.gw) + c * width, ptr(out.gb) + c);
      kernels::narrow_input_grad(dq, 1, batch_, 1, ptr(out.w) + c * width, width,
                                 ptr(critic_dh_[last - 1]) + c * batch_ * width);
    }
    for (size_t l = last; l-- > 0;) {
      // critic_dh_[l] holds dLoss/d(output of hidden layer l).
      const Layer& layer = critic_layers_[l];
      const int64_t width = layer.w.size(1), in_width = layer.w.size(2);
      float* g = ptr(critic_dh_[l]) + c * batch_ * width;
      activation_backward(g, ptr(critic_h_[l]) + c * batch_ * width, batch_, width,
                          weights ? ptr(layer.gb) + c * width : nullptr, activation_);
      const float* w = ptr(layer.w) + c * width * in_width;
      if (weights) {
        const float* in = l > 0 ? ptr(critic_h_[l - 1]) + c * batch_ * in_width : x;
        gemm(true, false, width, in_width, batch_, g, width, in, in_width,
             ptr(layer.gw) + c * width * in_width, in_width);
      }
      if (l > 0) {
        gemm(false, false, batch_, in_width, width, g, width, w, in_width,
             ptr(critic_dh_[l - 1]) + c * batch_ * in_width, in_width);
      } else if (!weights) {
        // Only the action columns of the input gradient: d_action = g W[:, D:], narrow.
        for (int64_t j = 0; j < action_dim_; ++j)
          for (int64_t r = 0; r < width; ++r)
            action_columns_[j * width + r] = w[r * in_width + in_dim_ + j];
        kernels::narrow_forward(g, batch_, width, action_columns_.data(), nullptr, action_dim_,
                                ptr(d_action_) + c * batch_ * action_dim_, action_dim_);
      }
    }
  }
}

void SacFastUpdate::actor_backward(const float* x) {
  // dhead_ holds dLoss/d[mean, raw log std] [B, 2A]; fills the actor's gradient buffer.
  const size_t trunk = actor_h_.size();
  const Layer& head = actor_layers_.back();
  const int64_t latent = head.w.size(1), heads = 2 * action_dim_;
  kernels::narrow_weight_grad(ptr(dhead_), heads, batch_, heads, ptr(actor_h_[trunk - 1]), latent,
                              ptr(head.gw), ptr(head.gb));
  kernels::narrow_input_grad(ptr(dhead_), heads, batch_, heads, ptr(head.w), latent,
                             ptr(actor_dh_[trunk - 1]));
  for (size_t k = trunk; k-- > 0;) {
    const Layer& layer = actor_layers_[k];
    const int64_t width = layer.w.size(0), in_width = layer.w.size(1);
    float* g = ptr(actor_dh_[k]);
    activation_backward(g, ptr(actor_h_[k]), batch_, width, ptr(layer.gb), activation_);
    const float* in = k > 0 ? ptr(actor_h_[k - 1]) : x;
    gemm(true, false, width, in_width, batch_, g, width, in, k > 0 ? in_width : critic_in_,
         ptr(layer.gw), in_width);
    if (k > 0)
      gemm(false, false, batch_, in_width, width, g, width, ptr(layer.w), in_width,
           ptr(actor_dh_[k - 1]), in_width);
  }
}

UpdateStats SacFastUpdate::update(const core::Batch& batch, int64_t update_index, UpdateStats stats,
                                  const ObsNormalizer& normalizer, at::Generator& generator) {
  torch::NoGradGuard no_grad;
  detail::batch_tensors(batch, dims_, torch::kCPU);  // checks the batch's sizes
  ensure_bound();
  ensure_workspace(batch.size);
  const int64_t B = batch_, D = in_dim_, A = action_dim_, C = critic_in_;

  // Network inputs [normalised s, a] and [normalised s', .] (the normaliser's formula).
  {
    const bool normalize = normalizer.enabled();
    const float* mean = normalize ? normalizer.mean().data_ptr<float>() : nullptr;
    const float* sd = normalize ? normalizer.std().data_ptr<float>() : nullptr;
    const float clip = static_cast<float>(normalizer.clip());
    const auto input = [&](float x, int64_t k) {
      return normalize ? std::min(std::max((x - mean[k]) / sd[k], -clip), clip) : x;
    };
    float* in = ptr(in_);
    float* next_in = ptr(next_in_);
    for (int64_t i = 0; i < B; ++i) {
      for (int64_t k = 0; k < D; ++k) {
        in[i * C + k] = input(batch.obs_goal[i * D + k], k);
        next_in[i * C + k] = input(batch.next_obs_goal[i * D + k], k);
      }
      for (int64_t j = 0; j < A; ++j) in[i * C + D + j] = batch.action[i * A + j];
    }
  }
  const float* obs = ptr(in_);  // [B, D] with row stride C
  const float alpha = std::exp(ptr(log_alpha_.values())[0]);
  stats.alpha = alpha;

  // Critic target, eqs. (2) and (4): y = r + gamma (1 - done) (min_j Q_target_j(s', a') -
  // alpha log pi(a' | s')), a' ~ pi(. | s').
  actor_forward(ptr(next_in_));
  sample_policy(generator, ptr(next_in_) + D, C, next_log_prob_.data());
  critics_forward(target_layers_, ptr(next_in_));
  {
    const float gamma = static_cast<float>(config_.gamma);
    const float* q = ptr(q_);
    for (int64_t i = 0; i < B; ++i) {
      const float min_q = std::min(q[i], q[B + i]);
      y_[i] =
          batch.reward[i] + gamma * (1.0f - batch.done[i]) * (min_q - alpha * next_log_prob_[i]);
    }
  }

  // Critic step, eq. (4): J_Q = 1/2 sum_j mean (Q_j(s, a) - y)^2; dJ/dQ_j = (Q_j - y) / B.
  critics_forward(critic_layers_, ptr(in_));
  {
    const float* q = ptr(q_);
    float* dq = ptr(dq_);
    double sum_sq[2] = {0.0, 0.0}, sum_q1 = 0.0;
    const float inv_b = 1.0f / static_cast<float>(B);
    for (int64_t c = 0; c < 2; ++c)
      for (int64_t i = 0; i < B; ++i) {
        const float e = q[c * B + i] - y_[i];
        sum_sq[c] += static_cast<double>(e) * e;
        dq[c * B + i] = e * inv_b;
      }
    for (int64_t i = 0; i < B; ++i) sum_q1 += q[i];
    stats.critic_loss = 0.5 * (sum_sq[0] + sum_sq[1]) / static_cast<double>(B);
    stats.q_mean = sum_q1 / static_cast<double>(B);
  }
  critics_backward(ptr(in_), /*weights=*/true);
  critic_adam_.step(critics_.values(), critics_.grads());

  if (update_index % config_.actor_update_interval == 0) {
    // Actor step, eq. (5): J_pi = mean(alpha log pi(a | s) - min_j Q_j(s, a)) through the
    // updated critics, a reparameterised; back-propagated to the action only in the critics.
    pi_in_.narrow(1, 0, D).copy_(in_.narrow(1, 0, D));
    actor_forward(obs);
    sample_policy(generator, ptr(pi_in_) + D, C, log_prob_.data());
    critics_forward(critic_layers_, ptr(pi_in_));
    const float inv_b = 1.0f / static_cast<float>(B);
    double loss_sum = 0.0, log_prob_sum = 0.0;
    {
      const float* q = ptr(q_);
      float* dq = ptr(dq_);
      for (int64_t i = 0; i < B; ++i) {
        const float q1 = q[i], q2 = q[B + i];
        // torch::min's gradient: to the smaller input, split in half on a tie.
        const float w1 = q1 < q2 ? 1.0f : (q1 > q2 ? 0.0f : 0.5f);
        dq[i] = -w1 * inv_b;
        dq[B + i] = -(1.0f - w1) * inv_b;
        loss_sum += alpha * log_prob_[i] - std::min(q1, q2);
        log_prob_sum += log_prob_[i];
      }
    }
    critics_backward(ptr(pi_in_), /*weights=*/false);
    {
      // Through a = tanh(u), u = mean + exp(log_std) noise and log pi: dlog pi/du = 2 tanh(u),
      // dlog pi/dlog_std = -1 (direct), the log-std clamp passing gradient inside its bounds.
      const float coef = alpha * inv_b;  // dJ/dlog pi_i
      const float lo = static_cast<float>(config_.log_std_min);
      const float hi = static_cast<float>(config_.log_std_max);
      const float* da = ptr(d_action_);
      const float* action = ptr(pi_in_) + D;
      const float* head = ptr(head_);
      const float* noise = ptr(noise_);
      const float* sd = ptr(std_);
      float* dhead = ptr(dhead_);
      for (int64_t i = 0; i < B; ++i)
        for (int64_t j = 0; j < A; ++j) {
          const float a = action[i * C + j];
          const float d_action = da[i * A + j] + da[B * A + i * A + j];
          const float du = d_action * (1.0f - a * a) + coef * 2.0f * a;
          const float raw = head[i * 2 * A + A + j];
          const float d_log_std = du * sd[i * A + j] * noise[i * A + j] - coef;
          dhead[i * 2 * A + j] = du;
          dhead[i * 2 * A + A + j] = (raw >= lo && raw <= hi) ? d_log_std : 0.0f;
        }
    }
    actor_backward(obs);
    actor_adam_.step(actor_.values(), actor_.grads());
    stats.actor_loss = loss_sum / static_cast<double>(B);
    stats.entropy = -log_prob_sum / static_cast<double>(B);

    // Temperature step, eq. (6): J(alpha) = -mean(exp(log_alpha) (log pi + H_target)), whose
    // derivative with respect to log alpha is J itself.
    if (config_.learn_alpha) {
      double sum = 0.0;
      for (int64_t i = 0; i < B; ++i) sum += log_prob_[i] + config_.target_entropy;
      const float alpha_loss = static_cast<float>(-(alpha * sum) / static_cast<double>(B));
      ptr(log_alpha_.grads())[0] = alpha_loss;
      alpha_adam_.step(log_alpha_.values(), log_alpha_.grads());
      stats.alpha_loss = alpha_loss;
    }
  }

  // Target critics, Algorithm 1: theta_target <- (1 - tau) theta_target + tau theta.
  if (update_index % config_.target_update_interval == 0)
    targets_.values().mul_(1.0 - config_.tau).add_(critics_.values(), config_.tau);
  return stats;
}

void SacFastUpdate::act(const float* obs_goal, int n, bool deterministic, float* action,
                        const ObsNormalizer& normalizer, at::Generator& generator) {
  SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
  ensure_bound();
  const int64_t D = in_dim_, A = action_dim_;
  act_in_.resize(static_cast<size_t>(n) * D);
  if (normalizer.enabled()) {
    const float* mean = normalizer.mean().data_ptr<float>();
    const float* sd = normalizer.std().data_ptr<float>();
    const float clip = static_cast<float>(normalizer.clip());
    for (int64_t i = 0; i < n; ++i)
      for (int64_t k = 0; k < D; ++k)
        act_in_[i * D + k] =
            std::min(std::max((obs_goal[i * D + k] - mean[k]) / sd[k], -clip), clip);
  } else {
    std::copy(obs_goal, obs_goal + static_cast<size_t>(n) * D, act_in_.begin());
  }
  // A few rows: one dot product per output (a BLAS call would cost more than the work).
  constexpr int kNarrowRows = 8;
  act_h_.resize(actor_layers_.size() - 1);
  const float* in = act_in_.data();
  int64_t in_width = D;
  for (size_t k = 0; k + 1 < actor_layers_.size(); ++k) {
    const Layer& layer = actor_layers_[k];
    const int64_t width = layer.w.size(0);
    act_h_[k].resize(static_cast<size_t>(n) * width);
    float* out = act_h_[k].data();
    if (n <= kNarrowRows) {
      kernels::narrow_forward(in, n, in_width, ptr(layer.w), nullptr, width, out, width);
    } else {
      gemm(false, true, n, width, in_width, in, in_width, ptr(layer.w), in_width, out, width);
    }
    finish_hidden(out, ptr(layer.b), n, width, activation_);
    in = out;
    in_width = width;
  }
  const Layer& head = actor_layers_.back();
  act_head_.resize(static_cast<size_t>(n) * 2 * A);
  kernels::narrow_forward(in, n, in_width, ptr(head.w), ptr(head.b), 2 * A, act_head_.data(),
                          2 * A);
  if (deterministic) {
    for (int64_t i = 0; i < n; ++i)
      for (int64_t j = 0; j < A; ++j) action[i * A + j] = std::tanh(act_head_[i * 2 * A + j]);
    return;
  }
  // sample_squashed_gaussian's action: tanh(mean + exp(clamped log_std) noise).
  if (!act_noise_.defined() || act_noise_.size(0) != n)
    act_noise_ = torch::empty({n, A}, torch::kFloat32);
  act_noise_.normal_(0.0, 1.0, generator);
  const float* noise = ptr(act_noise_);
  const float lo = static_cast<float>(config_.log_std_min);
  const float hi = static_cast<float>(config_.log_std_max);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < A; ++j) {
      const float log_std = std::min(std::max(act_head_[i * 2 * A + A + j], lo), hi);
      action[i * A + j] =
          std::tanh(act_head_[i * 2 * A + j] + std::exp(log_std) * noise[i * A + j]);
    }
}

void SacFastUpdate::export_optimizers(torch::optim::Adam& actor, torch::optim::Adam& critic,
                                      torch::optim::Adam& alpha) const {
  actor_adam_.export_state(actor_, actor);
  critic_adam_.export_state(critics_, critic);
  alpha_adam_.export_state(log_alpha_, alpha);
}

void SacFastUpdate::import_checkpoint(torch::optim::Adam& actor, torch::optim::Adam& critic,
                                      torch::optim::Adam& alpha, const std::string& source) {
  ensure_bound();
  actor_adam_.import_state(actor_, actor, source);
  critic_adam_.import_state(critics_, critic, source);
  alpha_adam_.import_state(log_alpha_, alpha, source);
}

}  // namespace sacher::agents
