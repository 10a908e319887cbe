// Agent checkpoints (checkpoint.h): the header check, the entries and the version-1 reader.
#include "checkpoint.h"

#include <algorithm>
#include <mutex>
#include <sstream>

#include "sacher/core/check.h"
#include "sacher/core/files.h"

namespace sacher::agents::detail {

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

// The state of a torch optimiser (one parameter group) as checkpoints store it (the version-1
// reader's); throws Error naming `source` when its parameters have different step counts.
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
}  // namespace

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

void CheckpointWriter::adam(const ParameterGroup& group) {
  const AdamMoments moments = group.moments();
  torch::serialize::OutputArchive nested;
  nested.write("steps", c10::IValue(moments.steps));
  for (size_t i = 0; i < moments.exp_avg.size(); ++i) {
    nested.write("exp_avg_" + std::to_string(i), moments.exp_avg[i].detach().to(torch::kCPU),
                 /*is_buffer=*/true);
    nested.write("exp_avg_sq_" + std::to_string(i), moments.exp_avg_sq[i].detach().to(torch::kCPU),
                 /*is_buffer=*/true);
  }
  archive_.write(group.optimizer, nested);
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

void CheckpointWriter::numbers(const std::string& key, const std::vector<double>& values) {
  archive_.write(key, torch::tensor(values, torch::kFloat64), /*is_buffer=*/true);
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

namespace {
// Reads what Module::save wrote into `module`'s own tensors, by copying: torch's Module::load
// would give them new storage (set_), and the agents' parameters are views of the updates'
// flat buffers. `where` names the entry in errors.
void copy_module_from(torch::serialize::InputArchive& archive, torch::nn::Module& module,
                      const std::string& where) {
  torch::NoGradGuard no_grad;
  const auto copy_into = [&](const std::string& name, torch::Tensor& into, bool is_buffer) {
    torch::Tensor read;
    SACHER_CHECK(archive.try_read(name, read, is_buffer),
                 "no tensor '" << where << "." << name << "'");
    SACHER_CHECK(read.sizes() == into.sizes(), "'" << where << "." << name << "' has shape "
                                                   << read.sizes() << ", expected "
                                                   << into.sizes());
    into.copy_(read);
  };
  for (auto& p : module.named_parameters(/*recurse=*/false)) copy_into(p.key(), p.value(), false);
  for (auto& b : module.named_buffers(/*recurse=*/false)) copy_into(b.key(), b.value(), true);
  for (const auto& child : module.named_children()) {
    torch::serialize::InputArchive nested;
    SACHER_CHECK(archive.try_read(child.key(), nested),
                 "no module '" << where << "." << child.key() << "'");
    copy_module_from(nested, *child.value(), where + "." + child.key());
  }
}
}  // namespace

void CheckpointReader::module(const std::string& key, torch::nn::Module& module) {
  try {
    torch::serialize::InputArchive nested;
    SACHER_CHECK(archive_.try_read(key, nested), "no network '" << key << "'");
    copy_module_from(nested, module, key);
  } catch (const core::Error& e) {
    SACHER_CHECK(false, path_ << ": cannot read network '" << key << "' (" << e.what() << ")");
  } catch (const c10::Error& e) {
    SACHER_CHECK(false, path_ << ": cannot read network '" << key << "' ("
                              << e.what_without_backtrace() << ")");
  }
}

void CheckpointReader::adam(ParameterGroup& group) {
  const std::string& key = group.optimizer;
  group.adam.set_moments(group.flat, group.order, adam_moments(key, group.order),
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

void CheckpointReader::numbers(const std::string& key, std::vector<double>& into) {
  into.clear();
  torch::Tensor read;
  if (!archive_.try_read(key, read, /*is_buffer=*/true)) return;
  SACHER_CHECK(read.dim() == 1 && read.scalar_type() == torch::kFloat64,
               path_ << ": checkpoint entry '" << key << "' is not a list of float64 numbers");
  const torch::Tensor values = read.contiguous();
  into.assign(values.data_ptr<double>(), values.data_ptr<double>() + values.numel());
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

}  // namespace sacher::agents::detail
