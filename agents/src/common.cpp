// Shared torch pieces (networks.h), the agents' plumbing (agent_io.h) and make_agent().
#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>

#include "agent_io.h"
#include "sacher/agents/algorithms.h"
#include "sacher/agents/networks.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::agents {

// ---------------------------------------------------------------------------------------------
// Networks

Activation parse_activation(const std::string& name) {  // agent.h
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  SACHER_CHECK(false, "unknown activation '" << name << "' (expected relu or tanh)");
}

std::string activation_name(Activation activation) {
  return activation == Activation::kRelu ? "relu" : "tanh";
}

Device parse_device(const std::string& name) {  // agent.h
  if (name == "cpu") return Device::kCpu;
  SACHER_CHECK(false, "unknown device '"
                          << name
                          << "' (expected cpu: the updates are explicit products on the CPU)");
}

std::string device_name(Device) { return "cpu"; }

torch::Tensor activate(const torch::Tensor& x, Activation activation) {
  return activation == Activation::kRelu ? torch::relu(x) : torch::tanh(x);
}

MlpImpl::MlpImpl(const std::vector<int64_t>& sizes, Activation activation, bool activate_last)
    : activation_(activation), activate_last_(activate_last) {
  SACHER_DEMAND(sizes.size() >= 2, "an MLP needs an input and an output size");
  for (size_t i = 0; i + 1 < sizes.size(); ++i) {
    layers_.push_back(
        register_module("layer" + std::to_string(i), torch::nn::Linear(sizes[i], sizes[i + 1])));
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
                                                     double log_std_min, double log_std_max)
    : log_std_min_(log_std_min), log_std_max_(log_std_max) {
  std::vector<int64_t> sizes = {in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  trunk_ = register_module("trunk", Mlp(sizes, activation, /*activate_last=*/true));
  mean_ = register_module("mean", torch::nn::Linear(sizes.back(), action_dim));
  log_std_ = register_module("log_std", torch::nn::Linear(sizes.back(), action_dim));
}

std::pair<torch::Tensor, torch::Tensor> SquashedGaussianActorImpl::forward(torch::Tensor x) {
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

at::Generator make_torch_generator(uint64_t trial_seed) {
  return at::detail::createCPUGenerator(core::derive_seed(trial_seed, "torch"));
}

void init_linear_layers(torch::nn::Module& module, at::Generator& generator) {
  torch::NoGradGuard no_grad;
  for (const auto& child : module.modules(/*include_self=*/true)) {
    auto* linear = child->as<torch::nn::Linear>();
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

void polyak_update(const std::vector<torch::Tensor>& target,
                   const std::vector<torch::Tensor>& source, double tau) {
  SACHER_DEMAND(target.size() == source.size(), "parameter lists differ in length");
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < target.size(); ++i) target[i].mul_(1.0 - tau).add_(source[i], tau);
}

std::vector<torch::Tensor> parameters_of(const std::vector<torch::nn::Module*>& modules) {
  std::vector<torch::Tensor> out;
  for (const auto* module : modules) {
    const auto params = module->parameters();
    out.insert(out.end(), params.begin(), params.end());
  }
  return out;
}

std::unique_ptr<torch::optim::Adam> make_adam(const std::vector<torch::Tensor>& params, double lr) {
  return std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(lr));
}

void adam_step(torch::optim::Adam& optimizer, const torch::Tensor& loss) {
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
}

FrozenParameters::FrozenParameters(std::vector<torch::Tensor> params) : params_(std::move(params)) {
  for (auto& p : params_) p.requires_grad_(false);
}

FrozenParameters::~FrozenParameters() {
  for (auto& p : params_) p.requires_grad_(true);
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

// ---------------------------------------------------------------------------------------------
// Plumbing

namespace detail {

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

namespace {
torch::Tensor wrap(const float* data, std::vector<int64_t> shape, torch::Device device) {
  // from_blob neither copies nor owns: the tensor is only read while the caller's data lives.
  torch::Tensor view = torch::from_blob(const_cast<float*>(data), shape, torch::kFloat32);
  return device.is_cpu() ? view : view.to(device);
}
}  // namespace

BatchTensors batch_tensors(const core::Batch& batch, const AgentDims& dims, torch::Device device,
                           double gamma) {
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
  const torch::Tensor discount =
      batch.discount.empty()
          ? torch::full({b, 1}, static_cast<float>(gamma), torch::TensorOptions().device(device))
          : wrap(batch.discount.data(), {b, 1}, device);
  return {
      wrap(batch.obs_goal.data(), {b, d}, device), wrap(batch.action.data(), {b, a}, device),
      wrap(batch.reward.data(), {b, 1}, device),   wrap(batch.next_obs_goal.data(), {b, d}, device),
      wrap(batch.done.data(), {b, 1}, device),     discount};
}

torch::Tensor input_tensor(const float* obs_goal, int n, const AgentDims& dims,
                           torch::Device device) {
  SACHER_CHECK(n >= 1, "act: expected n >= 1 rows, got " << n);
  return wrap(obs_goal, {n, input_dim(dims)}, device);
}

void write_actions(const torch::Tensor& action, float* out) {
  const torch::Tensor cpu = action.to(torch::kCPU).to(torch::kFloat32).contiguous();
  std::memcpy(out, cpu.data_ptr<float>(), sizeof(float) * cpu.numel());
}

void add_exploration_noise(float* action, int64_t count, double std, core::Rng& rng) {
  for (int64_t i = 0; i < count; ++i) {
    const float noisy = action[i] + static_cast<float>(std * core::normal01(rng));
    action[i] = std::min(1.0f, std::max(-1.0f, noisy));
  }
}

// Checkpoints ----------------------------------------------------------------------------------

namespace {
constexpr const char* kCheckpointFormat = "sacher-agent-checkpoint";
constexpr int64_t kCheckpointVersion = 2;  // 1: optimisers as torch::optim::Adam archives

std::vector<int64_t> widths(const AgentConfig& config) {
  return std::vector<int64_t>(config.hidden.begin(), config.hidden.end());
}
std::string widths_text(const std::vector<int64_t>& w) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < w.size(); ++i) out << (i ? ", " : "") << w[i];
  out << "]";
  return out.str();
}
}  // namespace

AdamMoments torch_adam_moments(const torch::optim::Adam& optimizer, const std::string& source) {
  AdamMoments out;
  out.steps = -1;
  for (const torch::Tensor& p : optimizer.param_groups().at(0).params()) {
    const auto found = optimizer.state().find(c10::guts::to_string(p.unsafeGetTensorImpl()));
    const int64_t step =
        found == optimizer.state().end()
            ? 0
            : static_cast<const torch::optim::AdamParamState&>(*found->second).step();
    SACHER_CHECK(out.steps < 0 || step == out.steps,
                 source << ": parameters have different step counts (" << out.steps << " and "
                        << step << ")");
    out.steps = step;
    if (found == optimizer.state().end()) continue;
    const auto& state = static_cast<const torch::optim::AdamParamState&>(*found->second);
    out.exp_avg.push_back(state.exp_avg().clone());
    out.exp_avg_sq.push_back(state.exp_avg_sq().clone());
  }
  out.steps = std::max<int64_t>(out.steps, 0);
  return out;
}

CheckpointWriter::CheckpointWriter(const std::string& algorithm, const AgentDims& dims,
                                   const AgentConfig& config) {
  text("format", kCheckpointFormat);
  integer("format_version", kCheckpointVersion);
  text("algorithm", algorithm);
  integer("obs_dim", dims.obs_dim);
  integer("goal_dim", dims.goal_dim);
  integer("action_dim", dims.action_dim);
  archive_.write("hidden", c10::IValue(widths(config)));
  text("activation", activation_name(config.activation));
}

void CheckpointWriter::module(const std::string& key, const torch::nn::Module& module) {
  torch::serialize::OutputArchive nested;
  module.save(nested);
  archive_.write(key, nested);
}

void CheckpointWriter::adam(const std::string& key, const AdamSlot& slot) {
  adam_moments(key, slot.adam->moments(*slot.flat, slot.params));
}

void CheckpointWriter::adam_moments(const std::string& key, const AdamMoments& moments) {
  torch::serialize::OutputArchive nested;
  nested.write("steps", c10::IValue(moments.steps));
  for (size_t i = 0; i < moments.exp_avg.size(); ++i) {
    nested.write("exp_avg_" + std::to_string(i), moments.exp_avg[i].detach().to(torch::kCPU),
                 /*is_buffer=*/true);
    nested.write("exp_avg_sq_" + std::to_string(i), moments.exp_avg_sq[i].detach().to(torch::kCPU),
                 /*is_buffer=*/true);
  }
  archive_.write(key, nested);
}

void CheckpointWriter::tensor(const std::string& key, const torch::Tensor& tensor) {
  archive_.write(key, tensor.detach().to(torch::kCPU), /*is_buffer=*/true);
}

void CheckpointWriter::generator(const std::string& key, const at::Generator& generator) {
  std::lock_guard<std::mutex> lock(generator.unsafeGetGeneratorImpl()->mutex_);
  archive_.write(key, generator.get_state(), /*is_buffer=*/true);
}

void CheckpointWriter::integer(const std::string& key, int64_t value) {
  archive_.write(key, c10::IValue(value));
}
void CheckpointWriter::number(const std::string& key, double value) {
  archive_.write(key, c10::IValue(value));
}
void CheckpointWriter::text(const std::string& key, const std::string& value) {
  archive_.write(key, c10::IValue(value));
}

void CheckpointWriter::stats(const std::string& key, const UpdateStats& s) {
  torch::serialize::OutputArchive nested;
  for (const UpdateStats::Field& f : UpdateStats::fields())
    nested.write(f.name, c10::IValue(s.*f.value));
  archive_.write(key, nested);
}

void CheckpointWriter::write(const std::string& path) {
  std::ostringstream bytes;
  try {
    archive_.save_to(bytes);
  } catch (const c10::Error& e) {
    SACHER_CHECK(
        false, path << ": cannot serialise the checkpoint (" << e.what_without_backtrace() << ")");
  }
  core::write_file_atomic(path, bytes.str());
}

CheckpointReader::CheckpointReader(const std::string& path, const std::string& algorithm,
                                   const AgentDims& dims, const AgentConfig& config)
    : path_(path) {
  SACHER_CHECK(core::path_exists(path), path << ": cannot read the checkpoint (no such file)");
  try {
    archive_.load_from(path, torch::Device(torch::kCPU));
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path << ": not a sacher agent checkpoint (unreadable as a torch archive: "
                             << e.what_without_backtrace() << ")");
  }
  c10::IValue format;
  SACHER_CHECK(archive_.try_read("format", format) && format.isString() &&
                   format.toStringRef() == kCheckpointFormat,
               path << ": not a sacher agent checkpoint (no '" << kCheckpointFormat << "' header)");
  version_ = integer("format_version");
  SACHER_CHECK(version_ == 1 || version_ == kCheckpointVersion,
               path << ": checkpoint format version " << version_
                    << ", this build reads versions 1 to " << kCheckpointVersion);
  const std::string saved_algorithm = text("algorithm");
  SACHER_CHECK(saved_algorithm == algorithm,
               path << ": checkpoint of algorithm '" << saved_algorithm
                    << "' cannot be loaded into a '" << algorithm << "' agent");
  const int64_t obs = integer("obs_dim"), goal = integer("goal_dim"), act = integer("action_dim");
  SACHER_CHECK(obs == dims.obs_dim && goal == dims.goal_dim && act == dims.action_dim,
               path << ": checkpoint dims (obs " << obs << ", goal " << goal << ", action " << act
                    << ") differ from the agent's (obs " << dims.obs_dim << ", goal "
                    << dims.goal_dim << ", action " << dims.action_dim << ")");
  const c10::IValue hidden = value("hidden");
  SACHER_CHECK(hidden.isIntList(), path << ": checkpoint entry 'hidden' is not a list of widths");
  const std::vector<int64_t> saved_widths = hidden.toIntVector();
  SACHER_CHECK(saved_widths == widths(config),
               path << ": checkpoint hidden layers " << widths_text(saved_widths)
                    << " differ from the agent's " << widths_text(widths(config)));
  const std::string activation = text("activation");
  SACHER_CHECK(activation == activation_name(config.activation),
               path << ": checkpoint activation '" << activation << "' differs from the agent's '"
                    << activation_name(config.activation) << "'");
}

c10::IValue CheckpointReader::value(const std::string& key) {
  c10::IValue out;
  SACHER_CHECK(archive_.try_read(key, out), path_ << ": checkpoint has no entry '" << key << "'");
  return out;
}

void CheckpointReader::module(const std::string& key, torch::nn::Module& module) {
  try {
    torch::serialize::InputArchive nested;
    archive_.read(key, nested);
    // Module::load copies into the existing parameters, so optimisers keep pointing at them;
    // the header check above guarantees equal shapes.
    module.load(nested);
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path_ << ": cannot read network '" << key << "' ("
                              << e.what_without_backtrace() << ")");
  }
}

void CheckpointReader::adam(const std::string& key, const AdamSlot& slot) {
  slot.adam->set_moments(*slot.flat, slot.params, adam_moments(key, slot.params),
                         path_ + " (entry '" + key + "')");
}

AdamMoments CheckpointReader::adam_moments(const std::string& key,
                                           const std::vector<torch::Tensor>& params) {
  AdamMoments out;
  try {
    torch::serialize::InputArchive nested;
    archive_.read(key, nested);
    if (version_ >= 2) {
      c10::IValue steps;
      SACHER_CHECK(nested.try_read("steps", steps) && steps.isInt(),
                   path_ << ": optimiser '" << key << "' has no step count");
      out.steps = steps.toInt();
      if (out.steps == 0) return out;
      for (size_t i = 0; i < params.size(); ++i) {
        torch::Tensor m, v;
        nested.read("exp_avg_" + std::to_string(i), m, /*is_buffer=*/true);
        nested.read("exp_avg_sq_" + std::to_string(i), v, /*is_buffer=*/true);
        out.exp_avg.push_back(m.to(params[i].device()));
        out.exp_avg_sq.push_back(v.to(params[i].device()));
      }
      return out;
    }
    // Version 1: torch::optim::Adam's archive, read through a torch optimiser over the same
    // parameters (it keys each state by its parameter).
    torch::optim::Adam optimizer(params, torch::optim::AdamOptions(1e-3));
    optimizer.load(nested);
    out = torch_adam_moments(optimizer, path_ + " (optimiser '" + key + "')");
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path_ << ": cannot read optimiser '" << key << "' ("
                              << e.what_without_backtrace() << ")");
  }
  return out;
}

void CheckpointReader::tensor(const std::string& key, const torch::Tensor& into) {
  torch::Tensor read;
  try {
    archive_.read(key, read, /*is_buffer=*/true);
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path_ << ": checkpoint has no tensor '" << key << "'");
  }
  SACHER_CHECK(read.sizes() == into.sizes() && read.scalar_type() == into.scalar_type(),
               path_ << ": checkpoint tensor '" << key << "' has shape " << read.sizes()
                     << ", expected " << into.sizes());
  torch::NoGradGuard no_grad;
  into.copy_(read);
}

void CheckpointReader::generator(const std::string& key, at::Generator& generator) {
  torch::Tensor state;
  try {
    archive_.read(key, state, /*is_buffer=*/true);
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(state);
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path_ << ": cannot restore random generator '" << key << "' ("
                              << e.what_without_backtrace() << ")");
  }
}

int64_t CheckpointReader::integer(const std::string& key) {
  const c10::IValue v = value(key);
  SACHER_CHECK(v.isInt(), path_ << ": checkpoint entry '" << key << "' is not an integer");
  return v.toInt();
}

double CheckpointReader::number(const std::string& key) {
  const c10::IValue v = value(key);
  SACHER_CHECK(v.isDouble(), path_ << ": checkpoint entry '" << key << "' is not a number");
  return v.toDouble();
}

std::string CheckpointReader::text(const std::string& key) {
  const c10::IValue v = value(key);
  SACHER_CHECK(v.isString(), path_ << ": checkpoint entry '" << key << "' is not a string");
  return v.toStringRef();
}

UpdateStats CheckpointReader::stats(const std::string& key) {
  UpdateStats out;
  torch::serialize::InputArchive nested;
  if (archive_.try_read(key, nested)) {  // by name; a statistic the file lacks reads 0
    for (const UpdateStats::Field& f : UpdateStats::fields()) {
      c10::IValue v;
      if (!nested.try_read(f.name, v)) continue;
      SACHER_CHECK(v.isDouble(),
                   path_ << ": statistic '" << key << "/" << f.name << "' is not a number");
      out.*f.value = v.toDouble();
    }
    return out;
  }
  // Checkpoints written before named statistics: a tensor of the first six, in order.
  const torch::Tensor t = torch::zeros({6}, torch::kFloat64);
  tensor(key, t);
  for (int i = 0; i < 6; ++i) out.*UpdateStats::fields()[i].value = t.data_ptr<double>()[i];
  return out;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Factory: the registration table

const std::vector<AlgorithmEntry>& algorithm_registry() {
  static const std::vector<AlgorithmEntry> table = {
      {"sac",
       "soft actor-critic (Haarnoja et al. 2018; paper Sec. 2.1, eqs. 2-6), learned temperature",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<SacAgent>(c, d, seed);
       }},
      {"ddpg",
       "deep deterministic policy gradient (Lillicrap et al. 2016): TD3 with one critic and no "
       "target smoothing",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<DeterministicAgent>(DeterministicRule::ddpg(), c, d, seed);
       }},
      {"td3",
       "twin delayed DDPG (Fujimoto et al. 2018): twin critics, target smoothing, delayed actor",
       [](const AgentConfig& c, const AgentDims& d, uint64_t seed) {
         return std::make_unique<DeterministicAgent>(DeterministicRule::td3(), c, d, seed);
       }},
  };
  return table;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& entry : algorithm_registry()) names.push_back(entry.name);
  return names;
}

std::unique_ptr<Agent> make_agent(const AgentConfig& config, const AgentDims& dims,
                                  uint64_t trial_seed) {
  check_agent_config(config);
  detail::check_dims(dims);
  for (const auto& entry : algorithm_registry())
    if (entry.name == config.algorithm) return entry.make(config, dims, trial_seed);
  SACHER_CHECK(false, "agent.algorithm: no algorithm '" << config.algorithm << "' is registered");
}

}  // namespace sacher::agents
