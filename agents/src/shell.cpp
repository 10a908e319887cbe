// What both families' shells share (algorithms.h): the policy and the update through the
// learner, the normaliser, the update count, and the checkpoint walk around each family's parts.
#include <cmath>

#include "agent_io.h"
#include "algorithms.h"
#include "checkpoint.h"
#include "sacher/core/check.h"

namespace sacher::agents {

AgentShell::AgentShell(const AgentConfig& config, const AgentDims& dims, uint64_t trial_seed)
    : config_(detail::checked(config, dims)),
      dims_(dims),
      device_(detail::torch_device(config.device)),
      generator_(make_torch_generator(trial_seed)),
      normalizer_(static_cast<int>(detail::input_dim(dims)), config.normalize_observations,
                  config.normalizer_clip, config.normalizer_eps, device_) {}

AgentShell::~AgentShell() = default;

void AgentShell::act(const float* obs_goal, int n, bool deterministic, float* action) {
  learner_->act(obs_goal, n, deterministic, action, normalizer_, generator_);
}

PolicyStats AgentShell::policy_stats(const float* obs_goal, int n) {
  return learner_->policy_stats(obs_goal, n, normalizer_);
}

void AgentShell::observe(const float* obs_goal, int n) { normalizer_.update(obs_goal, n); }

UpdateStats AgentShell::update(const core::Batch& batch) {
  last_ = learner_->update(batch, updates_ + 1, last_, normalizer_, generator_);
  ++updates_;
  return last_;
}

void AgentShell::set_learning_rate_scale(double scale) {
  SACHER_CHECK(std::isfinite(scale) && scale >= 0,
               "learning rate scale " << scale << ": expected a finite number >= 0");
  store_.set_learning_rate_scale(scale);
}

// The shell's checkpoint parts, after the family's; save() and load() both walk this list.
// Each stepped group's Adam under its optimiser key (actor_optimizer, critic_optimizer, ...).
template <class Archive>
void AgentShell::shell_parts(Archive& archive) {
  for (ParameterGroup& group : store_.groups())
    if (group.stepped()) archive.adam(group);
  archive.integer("updates", updates_);
  archive.stats("last_stats", last_);
  archive.generator("torch_generator", generator_);
  archive.normalizer(normalizer_);
}

void AgentShell::save(const std::string& path) const {
  detail::CheckpointWriter out(algorithm(), dims_, config_);
  // A writer only reads the parts; the walk is shared with load(), which writes them.
  auto& self = const_cast<AgentShell&>(*this);
  self.family_parts(out);
  self.shell_parts(out);
  out.write(path);
}

void AgentShell::load(const std::string& path) {
  detail::CheckpointReader in(path, algorithm(), dims_, config_);
  family_parts(in);  // copies into the parameters: they keep their storage
  shell_parts(in);
}

}  // namespace sacher::agents
