#pragma once
// The tensors the agent suites compare, read from either family's shell (SacAgent,
// DeterministicAgent), whichever learner it has.
#include <torch/torch.h>

#include <vector>

#include "algorithms.h"

namespace sacher::agents::testing {

inline std::vector<torch::Tensor> cat(std::vector<std::vector<torch::Tensor>> lists) {
  std::vector<torch::Tensor> out;
  for (auto& l : lists) out.insert(out.end(), l.begin(), l.end());
  return out;
}

struct AgentParts {
  std::vector<torch::Tensor> actor, critics;  ///< in the optimisers' orders
  std::vector<torch::Tensor> trained;         ///< actor, critics (SAC: log alpha, gSDE's log std)
  std::vector<torch::Tensor> targets;         ///< target critics (DDPG/TD3: then target actor)
  std::vector<torch::Tensor> target_sources;  ///< their online networks, in the same order
  at::Generator generator;                    ///< the shell's (a handle sharing its state)
  const Learner* learner = nullptr;
  /// trained, then targets.
  std::vector<torch::Tensor> all() const { return cat({trained, targets}); }
};

inline AgentParts parts_of(Agent& agent) {
  AgentParts p;
  auto& shell = dynamic_cast<AgentShell&>(agent);
  p.generator = shell.generator();
  p.learner = &shell.learner();
  if (auto* sac = dynamic_cast<SacAgent*>(&agent)) {
    p.actor = sac->actor()->parameters();
    for (size_t j = 0; j < sac->critic_count(); ++j) {
      p.critics = cat({p.critics, sac->critic(j)->parameters()});
      p.targets = cat({p.targets, sac->target_critic(j)->parameters()});
    }
    p.target_sources = p.critics;
    p.trained = cat({p.actor, p.critics, {sac->log_alpha()}});
    if (sac->sde_log_std().defined()) p.trained.push_back(sac->sde_log_std());  // gSDE
    return p;
  }
  auto& det = dynamic_cast<DeterministicAgent&>(agent);
  p.actor = det.actor()->parameters();
  for (size_t j = 0; j < det.critic_count(); ++j) {
    p.critics = cat({p.critics, det.critic(j)->parameters()});
    p.targets = cat({p.targets, det.target_critic(j)->parameters()});
  }
  p.targets = cat({p.targets, det.target_actor()->parameters()});
  p.target_sources = cat({p.critics, p.actor});
  p.trained = cat({p.actor, p.critics});
  return p;
}

}  // namespace sacher::agents::testing
