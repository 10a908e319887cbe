// TorchScript export of deterministic policies and the PolicyFile reader. The module is built in
// C++ (a torch::nn module saved with torch::save is not TorchScript): weight copies registered
// under names without dots, a `training` attribute so eval() works, and a forward written with
// builtins (torch.linear, torch.relu, torch.tanh, torch.clamp).
#include <torch/script.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "agent_io.h"
#include "sacher/agents/policy_file.h"
#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::agents {
namespace detail {

namespace {
torch::Tensor frozen_copy(const torch::Tensor& t) {
  return t.detach().to(torch::kCPU).to(torch::kFloat32).clone();
}
}  // namespace

void export_tanh_policy(const std::string& path, const ExportInfo& info,
                        const std::string& algorithm, const AgentDims& dims,
                        const PolicyChain& chain, const ObsNormalizer& normalizer) {
  SACHER_CHECK(info.action_scale.size() == static_cast<size_t>(dims.action_dim),
               path << ": export: action_scale has " << info.action_scale.size()
                    << " values, expected action_dim = " << dims.action_dim);
  for (float s : info.action_scale)
    SACHER_CHECK(std::isfinite(s), path << ": export: action_scale values must be finite");
  SACHER_DEMAND(!chain.weights.empty() && chain.weights.size() == chain.biases.size(),
                "a policy chain needs matching weights and biases");

  // With input features the file still takes the raw input; features() computes what the
  // networks saw (its source comes from the environment, core/input_features.h).
  const bool featured = !info.features.identity();
  SACHER_CHECK(!featured || (info.features.output_dim == dims.obs_dim && dims.goal_dim == 0),
               path << ": export: feature set '" << info.features.name << "' gives "
                    << info.features.output_dim << " inputs, the networks take "
                    << dims.obs_dim + dims.goal_dim);
  const int64_t raw_obs = featured ? info.features.obs_dim : dims.obs_dim;
  const int64_t raw_goal = featured ? info.features.goal_dim : dims.goal_dim;
  torch::jit::Module module("SacherPolicy");
  module.register_attribute("training", c10::BoolType::get(), false);
  module.register_attribute("obs_dim", c10::IntType::get(), raw_obs);
  module.register_attribute("goal_dim", c10::IntType::get(), raw_goal);
  module.register_attribute("input_features", c10::StringType::get(), info.features.name);
  module.register_attribute("action_dim", c10::IntType::get(),
                            static_cast<int64_t>(dims.action_dim));
  c10::List<double> scale_list;
  for (float s : info.action_scale) scale_list.push_back(static_cast<double>(s));
  module.register_attribute("action_scale", c10::ListType::ofFloats(), scale_list);
  module.register_attribute("env_id", c10::StringType::get(), info.env_id);
  module.register_attribute("algorithm", c10::StringType::get(), algorithm);
  module.register_attribute("normalize_observations", c10::BoolType::get(), normalizer.enabled());
  module.register_attribute("norm_clip", c10::FloatType::get(), normalizer.clip());
  module.register_buffer("norm_mean", frozen_copy(normalizer.mean()));
  module.register_buffer("norm_std", frozen_copy(normalizer.std()));
  module.register_buffer("scale", torch::tensor(info.action_scale, torch::kFloat32));

  std::ostringstream src;
  if (featured) src << info.features.torchscript << "\n";
  src << "def forward(self, obs_goal):\n"
      << (featured ? "    x = self.features(obs_goal)\n" : "    x = obs_goal\n");
  // The same operations, in the same order, as ObsNormalizer::normalize and the agent's actor.
  if (normalizer.enabled())
    src << "    x = torch.clamp((x - self.norm_mean) / self.norm_std, -self.norm_clip, "
           "self.norm_clip)\n";
  const std::string hidden = activation_name(chain.activation);
  for (size_t i = 0; i < chain.weights.size(); ++i) {
    const std::string w = "w" + std::to_string(i), b = "b" + std::to_string(i);
    module.register_parameter(w, frozen_copy(chain.weights[i]), /*is_buffer=*/false);
    module.register_parameter(b, frozen_copy(chain.biases[i]), /*is_buffer=*/false);
    const bool last = i + 1 == chain.weights.size();
    std::string z = "torch.linear(x, self." + w + ", self." + b + ")";
    if (last && chain.clip_last > 0) {
      module.register_attribute("clip_mean", c10::FloatType::get(), chain.clip_last);
      z = "torch.clamp(" + z + ", -self.clip_mean, self.clip_mean)";
    }
    src << "    x = torch." << (last ? "tanh" : hidden) << "(" << z << ")\n";
  }
  src << "    return torch.clamp(x, -1.0, 1.0) * self.scale\n";

  std::ostringstream bytes;
  try {
    module.define(src.str());
    module.eval();
    module.save(bytes);
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path << ": cannot build the TorchScript policy ("
                             << e.what_without_backtrace() << ")");
  }
  core::write_file_atomic(path, bytes.str());
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// PolicyFile

struct PolicyFile::Impl {
  std::string path;
  mutable torch::jit::Module module;
  int obs_dim = 0;
  int goal_dim = 0;
  int action_dim = 0;
  std::vector<float> action_scale;
  std::string env_id;
  std::string algorithm;
};

namespace {
c10::IValue policy_attribute(const torch::jit::Module& module, const std::string& path,
                             const std::string& name) {
  SACHER_CHECK(module.hasattr(name),
               path << ": not a sacher policy file (no attribute '" << name << "')");
  return module.attr(name);
}
}  // namespace

PolicyFile::PolicyFile(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  SACHER_CHECK(core::path_exists(path), path << ": cannot read the policy file (no such file)");
  try {
    impl_->module = torch::jit::load(path, torch::Device(torch::kCPU));
  } catch (const c10::Error& e) {
    SACHER_CHECK(false,
                 path << ": not a TorchScript policy file (" << e.what_without_backtrace() << ")");
  }
  const torch::jit::Module& m = impl_->module;
  SACHER_CHECK(m.find_method("forward").has_value(),
               path << ": not a sacher policy file (no forward method)");
  const c10::IValue obs = policy_attribute(m, path, "obs_dim");
  const c10::IValue goal = policy_attribute(m, path, "goal_dim");
  const c10::IValue act = policy_attribute(m, path, "action_dim");
  const c10::IValue scale = policy_attribute(m, path, "action_scale");
  const c10::IValue env_id = policy_attribute(m, path, "env_id");
  const c10::IValue algorithm = policy_attribute(m, path, "algorithm");
  SACHER_CHECK(obs.isInt() && goal.isInt() && act.isInt() && scale.isDoubleList() &&
                   env_id.isString() && algorithm.isString(),
               path << ": not a sacher policy file (attributes of unexpected types)");
  impl_->obs_dim = static_cast<int>(obs.toInt());
  impl_->goal_dim = static_cast<int>(goal.toInt());
  impl_->action_dim = static_cast<int>(act.toInt());
  for (double s : scale.toDoubleVector()) impl_->action_scale.push_back(static_cast<float>(s));
  SACHER_CHECK(impl_->action_scale.size() == static_cast<size_t>(impl_->action_dim),
               path << ": action_scale has " << impl_->action_scale.size()
                    << " values, expected action_dim = " << impl_->action_dim);
  impl_->env_id = env_id.toStringRef();
  impl_->algorithm = algorithm.toStringRef();
  impl_->module.eval();
}

PolicyFile::~PolicyFile() = default;
PolicyFile::PolicyFile(PolicyFile&&) noexcept = default;
PolicyFile& PolicyFile::operator=(PolicyFile&&) noexcept = default;

void PolicyFile::act(const float* obs_goal, int n, float* env_action) const {
  SACHER_CHECK(n >= 1, impl_->path << ": act: expected n >= 1 rows, got " << n);
  c10::InferenceMode inference;
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs_goal),
                                           {n, impl_->obs_dim + impl_->goal_dim}, torch::kFloat32);
  const torch::Tensor y = impl_->module.forward({x}).toTensor().contiguous();
  SACHER_CHECK(y.dim() == 2 && y.size(0) == n && y.size(1) == impl_->action_dim &&
                   y.scalar_type() == torch::kFloat32,
               impl_->path << ": forward returned shape " << y.sizes() << ", expected [" << n
                           << ", " << impl_->action_dim << "] float32");
  std::memcpy(env_action, y.data_ptr<float>(), sizeof(float) * y.numel());
}

int PolicyFile::obs_dim() const { return impl_->obs_dim; }
int PolicyFile::goal_dim() const { return impl_->goal_dim; }
int PolicyFile::action_dim() const { return impl_->action_dim; }
const std::vector<float>& PolicyFile::action_scale() const { return impl_->action_scale; }
std::string PolicyFile::env_id() const { return impl_->env_id; }
std::string PolicyFile::algorithm() const { return impl_->algorithm; }
const std::string& PolicyFile::path() const { return impl_->path; }

}  // namespace sacher::agents
