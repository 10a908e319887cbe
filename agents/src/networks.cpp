// The torch networks and their pieces (networks.h): MLPs, the squashed-Gaussian actor,
// initialisation, parameter copies and the observation normaliser.
#include "networks.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <cstring>

#include "sacher/core/check.h"
#include "sacher/core/rng.h"

namespace sacher::agents {

torch::Tensor activate(const torch::Tensor& x, Activation activation) {
  return activation == Activation::kRelu ? torch::relu(x) : torch::tanh(x);
}

DenseImpl::DenseImpl(int64_t in, int64_t out) {
  weight = register_parameter("weight", torch::zeros({out, in}));
  bias = register_parameter("bias", torch::zeros({out}));
}

torch::Tensor DenseImpl::forward(const torch::Tensor& x) {
  return torch::nn::functional::linear(x, weight, bias);
}

void DenseImpl::replace_parameter(const std::string& name, const torch::Tensor& value) {
  SACHER_DEMAND(name == "weight" || name == "bias", "a Dense layer has weight and bias");
  torch::Tensor& held = name == "weight" ? weight : bias;
  SACHER_DEMAND(value.sizes() == held.sizes(), "replace_parameter: another shape");
  parameters_[name] = value;
  held = value;
}

MlpImpl::MlpImpl(const std::vector<int64_t>& sizes, Activation activation, bool activate_last)
    : activation_(activation), activate_last_(activate_last) {
  SACHER_DEMAND(sizes.size() >= 2, "an MLP needs an input and an output size");
  for (size_t i = 0; i + 1 < sizes.size(); ++i) {
    layers_.push_back(register_module("layer" + std::to_string(i), Dense(sizes[i], sizes[i + 1])));
  }
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (size_t i = 0; i < layers_.size(); ++i) {
    x = layers_[i]->forward(x);
    if (i + 1 < layers_.size() || activate_last_) x = activate(x, activation_);
  }
  return x;
}

SquashedGaussianActorImpl::SquashedGaussianActorImpl(int64_t in, const std::vector<int>& hidden,
                                                     int64_t action_dim, Activation activation,
                                                     double log_std_min, double log_std_max,
                                                     bool state_dependent)
    : log_std_min_(log_std_min), log_std_max_(log_std_max) {
  std::vector<int64_t> sizes = {in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  trunk_ = register_module("trunk", Mlp(sizes, activation, /*activate_last=*/true));
  mean_ = register_module("mean", Dense(sizes.back(), action_dim));
  if (!state_dependent) log_std_ = register_module("log_std", Dense(sizes.back(), action_dim));
}

std::pair<torch::Tensor, torch::Tensor> SquashedGaussianActorImpl::forward(torch::Tensor x) {
  SACHER_DEMAND(log_std_, "a gSDE actor has no log-std head: use latent() and mean_head()");
  const torch::Tensor latent = trunk_->forward(x);
  return {mean_->forward(latent),
          torch::clamp(log_std_->forward(latent), log_std_min_, log_std_max_)};
}

SquashedSample sample_squashed_gaussian(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& generator) {
  const torch::Tensor noise =
      torch::randn(mean.sizes(), generator, torch::kFloat32).to(mean.device());
  const torch::Tensor pre_tanh = mean + log_std.exp() * noise;
  // log N(u; mean, std) with u = mean + std * noise is -noise^2 / 2 - log_std - log(2 pi) / 2.
  const torch::Tensor gaussian_log_prob =
      -0.5 * noise.square() - log_std - 0.5 * std::log(2 * M_PI);
  const torch::Tensor log_det_tanh =
      2.0 * (std::log(2.0) - pre_tanh - torch::nn::functional::softplus(-2.0 * pre_tanh));
  return {torch::tanh(pre_tanh), (gaussian_log_prob - log_det_tanh).sum(1, /*keepdim=*/true)};
}

torch::Tensor sample_sde_matrix(const torch::Tensor& log_std, at::Generator& generator) {
  const torch::Tensor z =
      torch::randn(log_std.sizes(), generator, torch::kFloat32).to(log_std.device());
  return z * log_std.exp();
}

at::Generator make_torch_generator(uint64_t trial_seed) {
  return at::detail::createCPUGenerator(core::derive_seed(trial_seed, "torch"));
}

void init_linear_layers(torch::nn::Module& module, at::Generator& generator) {
  torch::NoGradGuard no_grad;
  for (const auto& child : module.modules(/*include_self=*/true)) {
    auto* linear = child->as<Dense>();
    if (!linear) continue;
    const double bound = 1.0 / std::sqrt(static_cast<double>(linear->weight.size(1)));
    linear->weight.uniform_(-bound, bound, generator);
    linear->bias.uniform_(-bound, bound, generator);
  }
}

void copy_parameters(const std::vector<torch::Tensor>& target,
                     const std::vector<torch::Tensor>& source) {
  SACHER_DEMAND(target.size() == source.size(), "parameter lists differ in length");
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < target.size(); ++i) target[i].copy_(source[i]);
}

std::vector<torch::Tensor> parameters_of(const std::vector<torch::nn::Module*>& modules) {
  std::vector<torch::Tensor> out;
  for (const auto* module : modules) {
    const auto params = module->parameters();
    out.insert(out.end(), params.begin(), params.end());
  }
  return out;
}

ObsNormalizer::ObsNormalizer(int dim, bool enabled, double clip, double eps, torch::Device device)
    : dim_(dim),
      enabled_(enabled),
      clip_(clip),
      eps_(eps),
      device_(device),
      sum_(dim, 0.0),
      sum_sq_(dim, 0.0) {
  recompute();
}

void ObsNormalizer::update(const float* x, int n) {
  if (!enabled_) return;
  SACHER_CHECK(n >= 0, "observe: expected n >= 0 rows, got " << n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < dim_; ++j) {
      const double v = x[static_cast<size_t>(i) * dim_ + j];
      sum_[j] += v;
      sum_sq_[j] += v * v;
    }
  }
  count_ += n;
  recompute();
}

void ObsNormalizer::recompute() {
  std::vector<float> mean(dim_, 0.0f), std(dim_, 1.0f);
  if (count_ > 0) {
    for (int j = 0; j < dim_; ++j) {
      const double m = sum_[j] / static_cast<double>(count_);
      const double var = sum_sq_[j] / static_cast<double>(count_) - m * m;
      mean[j] = static_cast<float>(m);
      std[j] = static_cast<float>(std::sqrt(std::max(eps_ * eps_, var)));
    }
  }
  mean_ = torch::tensor(mean, torch::kFloat32).to(device_);
  std_ = torch::tensor(std, torch::kFloat32).to(device_);
}

torch::Tensor ObsNormalizer::normalize(const torch::Tensor& x) const {
  if (!enabled_) return x;
  return torch::clamp((x - mean_) / std_, -clip_, clip_);
}

void ObsNormalizer::save(torch::serialize::OutputArchive& archive) const {
  const auto f64 = torch::TensorOptions().dtype(torch::kFloat64);
  archive.write("normalizer_enabled", c10::IValue(enabled_));
  archive.write("normalizer_count", c10::IValue(count_));
  archive.write("normalizer_sum", torch::tensor(sum_, f64), /*is_buffer=*/true);
  archive.write("normalizer_sum_sq", torch::tensor(sum_sq_, f64), /*is_buffer=*/true);
}

void ObsNormalizer::load(torch::serialize::InputArchive& archive, const std::string& path) {
  c10::IValue enabled, count;
  torch::Tensor sum, sum_sq;
  try {
    archive.read("normalizer_enabled", enabled);
    archive.read("normalizer_count", count);
    archive.read("normalizer_sum", sum, /*is_buffer=*/true);
    archive.read("normalizer_sum_sq", sum_sq, /*is_buffer=*/true);
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path << ": checkpoint has no readable normaliser state ("
                             << e.what_without_backtrace() << ")");
  }
  SACHER_CHECK(enabled.isBool() && enabled.toBool() == enabled_,
               path << ": checkpoint normalize_observations differs from this agent's ("
                    << (enabled_ ? "true" : "false") << ")");
  SACHER_CHECK(count.isInt() && sum.numel() == dim_ && sum_sq.numel() == dim_ &&
                   sum.scalar_type() == torch::kFloat64 && sum_sq.scalar_type() == torch::kFloat64,
               path << ": checkpoint normaliser state does not fit " << dim_ << " inputs");
  count_ = count.toInt();
  const torch::Tensor s = sum.contiguous(), s2 = sum_sq.contiguous();
  std::memcpy(sum_.data(), s.data_ptr<double>(), sizeof(double) * dim_);
  std::memcpy(sum_sq_.data(), s2.data_ptr<double>(), sizeof(double) * dim_);
  recompute();
}

}  // namespace sacher::agents
