// The parameter store (parameter_store.h) and each family's groups.
#include "parameter_store.h"

#include "sacher/core/check.h"

namespace sacher::agents {

ParameterGroup& ParameterStore::add(const std::string& name,
                                    const std::vector<torch::Tensor>& layout,
                                    const std::vector<torch::Tensor>& order,
                                    const std::string& optimizer, double lr) {
  SACHER_DEMAND(!contains(name), "a parameter group added twice");
  SACHER_DEMAND(layout.size() == order.size(), "a group's two orders list the same tensors");
  ParameterGroup& g = groups_.emplace_back();
  g.name = name;
  g.optimizer = optimizer;
  g.flat = FlatParameters(layout, /*with_grads=*/!optimizer.empty());
  // The views in the modules' order: the view made from each original.
  for (const torch::Tensor& p : order) {
    size_t i = 0;
    while (i < layout.size() && !layout[i].is_same(p)) ++i;
    SACHER_DEMAND(i < layout.size(), "a group's two orders list the same tensors");
    g.order.push_back(g.flat.params()[i]);
  }
  if (g.stepped()) g.adam = FlatAdam(g.flat.size(), lr, layout.front().device());
  return g;
}

void ParameterStore::place(const std::string& name, torch::nn::Module& module) {
  group(name).flat.place_into(module);
}

ParameterGroup& ParameterStore::group(const std::string& name) {
  for (ParameterGroup& g : groups_)
    if (g.name == name) return g;
  SACHER_DEMAND(false, "a parameter group of the store");
  return groups_.front();
}

const ParameterGroup& ParameterStore::group(const std::string& name) const {
  return const_cast<ParameterStore&>(*this).group(name);
}

bool ParameterStore::contains(const std::string& name) const {
  for (const ParameterGroup& g : groups_)
    if (g.name == name) return true;
  return false;
}

void ParameterStore::set_learning_rate_scale(double scale) {
  for (ParameterGroup& g : groups_)
    if (g.stepped()) g.adam.set_lr_scale(scale);
}

NetworkParameters sac_actor_network(const SquashedGaussianActor& actor) {
  NetworkParameters net = network_parameters(actor->trunk());
  if (actor->state_dependent()) {
    net.push_back({{actor->mean_head()->weight}, {actor->mean_head()->bias}});
    return net;
  }
  net.push_back({{actor->mean_head()->weight, actor->log_std_head()->weight},
                 {actor->mean_head()->bias, actor->log_std_head()->bias}});
  return net;
}

namespace {
std::vector<torch::Tensor> parameters_of(const std::vector<Mlp>& nets) {
  std::vector<torch::Tensor> out;
  for (const Mlp& q : nets)
    for (const auto& p : q->parameters()) out.push_back(p);
  return out;
}
}  // namespace

void build_sac_parameters(const AgentConfig& config, SacNetworks& networks, ParameterStore& store) {
  SACHER_DEMAND(store.groups().empty(), "an empty store");
  store.add("actor", StackedMlps::layout({sac_actor_network(networks.actor)}),
            networks.actor->parameters(), "actor_optimizer", config.lr_actor);
  store.add("critics", StackedMlps::layout(network_parameters(networks.critics)),
            parameters_of(networks.critics), "critic_optimizer", config.lr_critic);
  store.add("target_critics", StackedMlps::layout(network_parameters(networks.target_critics)),
            parameters_of(networks.target_critics));
  store.add("log_alpha", {networks.log_alpha}, {networks.log_alpha}, "alpha_optimizer",
            config.sac.lr_alpha);
  if (networks.sde_log_std.defined())  // SB3: an actor parameter, the actor's learning rate
    store.add("sde_log_std", {networks.sde_log_std}, {networks.sde_log_std}, "sde_optimizer",
              config.lr_actor);
  // From here on the modules' parameters and the two tensors are the views.
  store.place("actor", *networks.actor);
  for (Mlp q : networks.critics) store.place("critics", *q);  // holders share the module
  for (Mlp q : networks.target_critics) store.place("target_critics", *q);
  networks.log_alpha = store.group("log_alpha").flat.params().front();
  if (networks.sde_log_std.defined())
    networks.sde_log_std = store.group("sde_log_std").flat.params().front();
}

void build_deterministic_parameters(const AgentConfig& config, DeterministicNetworks& networks,
                                    ParameterStore& store) {
  SACHER_DEMAND(store.groups().empty(), "an empty store");
  store.add("actor", StackedMlps::layout({network_parameters(networks.actor)}),
            networks.actor->parameters(), "actor_optimizer", config.lr_actor);
  store.add("critics", StackedMlps::layout(network_parameters(networks.critics)),
            parameters_of(networks.critics), "critic_optimizer", config.lr_critic);
  store.add("target_actor", StackedMlps::layout({network_parameters(networks.target_actor)}),
            networks.target_actor->parameters());
  store.add("target_critics", StackedMlps::layout(network_parameters(networks.target_critics)),
            parameters_of(networks.target_critics));
  store.place("actor", *networks.actor);
  store.place("target_actor", *networks.target_actor);
  for (Mlp q : networks.critics) store.place("critics", *q);  // holders share the module
  for (Mlp q : networks.target_critics) store.place("target_critics", *q);
}

}  // namespace sacher::agents
