// Agent hyperparameters from the `agent` YAML mapping (torch-free). Defaults: paper Table 1;
// where the paper is silent, Stable-Baselines3 (SAC log-std bounds, initial alpha) and the TD3
// paper (policy noise 0.2, clip 0.5, delay 2).
#include <cctype>

#include "sacher/agents/agent.h"
#include "sacher/core/check.h"

namespace sacher::agents {
namespace {

bool is_device_name(const std::string& name) {
  if (name == "cpu" || name == "cuda") return true;
  const std::string prefix = "cuda:";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  for (size_t i = prefix.size(); i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

}  // namespace

AgentConfig load_agent_config(core::Config& node) {
  using core::at_least;
  using core::greater_than;
  using core::in_open_closed;
  using core::in_range;
  AgentConfig c;
  c.algorithm =
      node.get<std::string>("algorithm", c.algorithm, core::one_of({"sac", "ddpg", "td3"}));
  c.input_features =
      node.get<std::string>("input_features", c.input_features,
                            core::Rule<std::string>{[](const std::string& v) { return !v.empty(); },
                                                    "a feature set name"});
  c.hidden = node.get<std::vector<int>>("hidden", c.hidden, at_least(1));
  if (c.hidden.empty()) node.fail("hidden", "expected at least one hidden layer width, got []");
  c.activation = node.get<std::string>("activation", c.activation, core::one_of({"relu", "tanh"}));
  c.lr_actor = node.get<double>("lr_actor", c.lr_actor, greater_than(0.0));
  c.lr_critic = node.get<double>("lr_critic", c.lr_critic, greater_than(0.0));
  c.lr_alpha = node.get<double>("lr_alpha", c.lr_alpha, greater_than(0.0));
  c.gamma = node.get<double>("gamma", c.gamma, in_range(0.0, 1.0));
  c.tau = node.get<double>("tau", c.tau, in_open_closed(0.0, 1.0));
  c.batch_size = node.get<int>("batch_size", c.batch_size, at_least(1));
  c.target_entropy = node.get<double>("target_entropy", c.target_entropy);
  c.initial_alpha = node.get<double>("initial_alpha", c.initial_alpha, greater_than(0.0));
  c.learn_alpha = node.get<bool>("learn_alpha", c.learn_alpha);
  c.log_std_min = node.get<double>("log_std_min", c.log_std_min);
  c.log_std_max = node.get<double>("log_std_max", c.log_std_max);
  if (!(c.log_std_min < c.log_std_max)) {
    node.fail("log_std_max", "expected a value > log_std_min (" + std::to_string(c.log_std_min) +
                                 "), got " + std::to_string(c.log_std_max));
  }
  c.actor_update_interval =
      node.get<int>("actor_update_interval", c.actor_update_interval, at_least(1));
  c.target_update_interval =
      node.get<int>("target_update_interval", c.target_update_interval, at_least(1));
  c.exploration_noise = node.get<double>("exploration_noise", c.exploration_noise, at_least(0.0));
  c.policy_noise = node.get<double>("policy_noise", c.policy_noise, at_least(0.0));
  c.noise_clip = node.get<double>("noise_clip", c.noise_clip, at_least(0.0));
  c.policy_delay = node.get<int>("policy_delay", c.policy_delay, at_least(1));
  c.normalize_observations = node.get<bool>("normalize_observations", c.normalize_observations);
  c.normalizer_clip = node.get<double>("normalizer_clip", c.normalizer_clip, greater_than(0.0));
  c.normalizer_eps = node.get<double>("normalizer_eps", c.normalizer_eps, greater_than(0.0));
  c.device = node.get<std::string>(
      "device", c.device,
      core::Rule<std::string>{is_device_name, "a torch device name (cpu, cuda or cuda:N)"});
  c.implementation = node.get<std::string>("implementation", c.implementation,
                                           core::one_of({"fast", "reference"}));
  return c;
}

void check_agent_config(const AgentConfig& c) {
  SACHER_CHECK(c.algorithm == "sac" || c.algorithm == "ddpg" || c.algorithm == "td3",
               "agent.algorithm: expected one of {sac, ddpg, td3}, got '" << c.algorithm << "'");
  SACHER_CHECK(!c.input_features.empty(), "agent.input_features: expected a feature set name");
  SACHER_CHECK(!c.hidden.empty(), "agent.hidden: expected at least one hidden layer width");
  for (int width : c.hidden)
    SACHER_CHECK(width >= 1, "agent.hidden: expected widths >= 1, got " << width);
  SACHER_CHECK(c.activation == "relu" || c.activation == "tanh",
               "agent.activation: expected one of {relu, tanh}, got '" << c.activation << "'");
  SACHER_CHECK(c.lr_actor > 0, "agent.lr_actor: expected a value > 0, got " << c.lr_actor);
  SACHER_CHECK(c.lr_critic > 0, "agent.lr_critic: expected a value > 0, got " << c.lr_critic);
  SACHER_CHECK(c.lr_alpha > 0, "agent.lr_alpha: expected a value > 0, got " << c.lr_alpha);
  SACHER_CHECK(0 <= c.gamma && c.gamma <= 1, "agent.gamma: expected [0, 1], got " << c.gamma);
  SACHER_CHECK(0 < c.tau && c.tau <= 1, "agent.tau: expected (0, 1], got " << c.tau);
  SACHER_CHECK(c.batch_size >= 1, "agent.batch_size: expected >= 1, got " << c.batch_size);
  SACHER_CHECK(c.initial_alpha > 0,
               "agent.initial_alpha: expected a value > 0, got " << c.initial_alpha);
  SACHER_CHECK(c.log_std_min < c.log_std_max, "agent.log_std_max: expected > log_std_min ("
                                                  << c.log_std_min << "), got " << c.log_std_max);
  SACHER_CHECK(c.actor_update_interval >= 1,
               "agent.actor_update_interval: expected >= 1, got " << c.actor_update_interval);
  SACHER_CHECK(c.target_update_interval >= 1,
               "agent.target_update_interval: expected >= 1, got " << c.target_update_interval);
  SACHER_CHECK(c.exploration_noise >= 0,
               "agent.exploration_noise: expected >= 0, got " << c.exploration_noise);
  SACHER_CHECK(c.policy_noise >= 0, "agent.policy_noise: expected >= 0, got " << c.policy_noise);
  SACHER_CHECK(c.noise_clip >= 0, "agent.noise_clip: expected >= 0, got " << c.noise_clip);
  SACHER_CHECK(c.policy_delay >= 1, "agent.policy_delay: expected >= 1, got " << c.policy_delay);
  SACHER_CHECK(c.normalizer_clip > 0,
               "agent.normalizer_clip: expected a value > 0, got " << c.normalizer_clip);
  SACHER_CHECK(c.normalizer_eps > 0,
               "agent.normalizer_eps: expected a value > 0, got " << c.normalizer_eps);
  SACHER_CHECK(is_device_name(c.device),
               "agent.device: expected cpu, cuda or cuda:N, got '" << c.device << "'");
  SACHER_CHECK(
      c.implementation == "fast" || c.implementation == "reference",
      "agent.implementation: expected one of {fast, reference}, got '" << c.implementation << "'");
}

}  // namespace sacher::agents
