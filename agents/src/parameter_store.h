#pragma once
// The parameter store (engine layer): the one owner of an agent's trained state. The shell
// builds it from its freshly initialised networks, before the learner: each group (the actor,
// the critics, their target copies, log alpha, gSDE's log-std matrix) is one flat buffer of
// values (FlatParameters), with a gradient buffer and Adam's moments (FlatAdam) where an
// optimiser steps it. From then on the torch::nn modules' parameters are views of the buffers,
// for export, checkpoints and the autograd oracles; the learners read and step the groups; the
// checkpoint writes each stepped group's Adam under the group's optimiser key, and a learning
// rate scale reaches every group's Adam here.
#include <torch/torch.h>

#include <deque>
#include <string>
#include <vector>

#include "flat_update.h"
#include "networks.h"
#include "sacher/agents/agent.h"

namespace sacher::agents {

/// One named group: a flat buffer, its parameters in the order checkpoints list them, and
/// Adam's state when an optimiser steps it.
struct ParameterGroup {
  std::string name;       ///< "actor", "critics", "target_critics", "target_actor", ...
  std::string optimizer;  ///< the checkpoint key of its Adam; empty: nothing steps it (targets)
  FlatParameters flat;    ///< the values (and gradients, when stepped); the views
  std::vector<torch::Tensor> order;  ///< flat's views in the modules' order (torch's Adam's)
  FlatAdam adam;                     ///< when stepped

  bool stepped() const { return !optimizer.empty(); }
  /// One Adam step of the values on the gradients.
  void step() { adam.step(flat.values(), flat.grads()); }
  /// The moments in `order`, as a checkpoint stores them.
  AdamMoments moments() const { return adam.moments(flat, order); }
};

/// The groups of one agent, in the order they were added; a group's address stays fixed.
class ParameterStore {
 public:
  ParameterStore() = default;
  ParameterStore(const ParameterStore&) = delete;
  ParameterStore& operator=(const ParameterStore&) = delete;

  /// Adds group `name` over `layout` (the buffer's order: the learner's), copying the values.
  /// With an `optimizer` key it gets gradients and an Adam at `lr`. `order` lists the same
  /// tensors in the modules' order; the views take their places in `order` and `layout`'s
  /// stead once placed (place()).
  ParameterGroup& add(const std::string& name, const std::vector<torch::Tensor>& layout,
                      const std::vector<torch::Tensor>& order, const std::string& optimizer = "",
                      double lr = 0);
  /// Puts group `name`'s views in place of the originals among the Dense layers of `module`.
  void place(const std::string& name, torch::nn::Module& module);
  /// The group of that name (it must exist).
  ParameterGroup& group(const std::string& name);
  const ParameterGroup& group(const std::string& name) const;
  bool contains(const std::string& name) const;
  std::deque<ParameterGroup>& groups() { return groups_; }
  const std::deque<ParameterGroup>& groups() const { return groups_; }
  /// Every Adam steps with its configured learning rate times `scale` from now on.
  void set_learning_rate_scale(double scale);

 private:
  std::deque<ParameterGroup> groups_;  // a deque: adding keeps the earlier groups in place
};

/// The SAC actor as one network in the stacked layout: the trunk's layers, then the mean and
/// log-std heads side by side as one layer (gSDE: the mean head alone).
NetworkParameters sac_actor_network(const SquashedGaussianActor& actor);

/// SAC's groups, built from `networks` into the empty `store`: actor (actor_optimizer), critics
/// (Q1's parameters then Q2's; critic_optimizer), target_critics, log_alpha (alpha_optimizer)
/// and with gSDE sde_log_std (sde_optimizer, the actor's learning rate as SB3). The modules'
/// parameters, networks.log_alpha and networks.sde_log_std become the views.
void build_sac_parameters(const AgentConfig& config, SacNetworks& networks, ParameterStore& store);
/// DDPG's and TD3's groups: actor (actor_optimizer), critics (critic_optimizer), target_actor,
/// target_critics; the modules' parameters become the views.
void build_deterministic_parameters(const AgentConfig& config, DeterministicNetworks& networks,
                                    ParameterStore& store);

}  // namespace sacher::agents
